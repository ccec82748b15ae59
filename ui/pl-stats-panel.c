/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-stats-panel"
#include "config.h"

#include <math.h>
#include <string.h>
#include <glib/gi18n.h>

#include "pl-stats-panel.h"
#include "pl-chart.h"

/* Labels change at most this often (ms), so numbers stay readable while
 * the tour plays; the last frame is always shown once things settle. */
#define LABEL_INTERVAL_MS 120
#define PLOT_INTERVAL_MS  50
/* Frames further apart than this are not a frame rate. */
#define CONTINUOUS_MS 250.0

typedef enum {
  ROW_CELLS,
  ROW_PORTALS,
  ROW_OBJECTS_TESTED,
  ROW_OBJECTS_DRAWN,
  ROW_TRIANGLES,
  ROW_CULLED,
  ROW_CULL_TIME,
  N_ROWS
} Row;

enum { COL_DV, COL_PVS, N_COLS };

struct _PlStatsPanel {
  GtkWidget     parent_instance;

  PlDocument   *doc;
  PlGlView     *gl_view;
  PlStatsLog   *history;        /* the plot's frames */
  PlStatsLog   *recording;      /* the tour being (or last) played */
  gboolean      recording_on;
  gint64        recording_start_us;
  gint64        history_start_us;
  guint         frame_counter;
  PlCullMethod  dv_method;      /* the DV level compared: the last DV method drawn */
  PlVisibleSet  scratch;
  double        fps;            /* smoothed over continuous frames, 0 when not continuous */

  gint64        last_labels_us;
  guint         labels_source;
  gint64        last_plot_us;
  guint         plot_source;

  GtkWidget    *header[N_COLS];
  GtkWidget    *value[N_ROWS][N_COLS];
  GtkWidget    *cpu_value, *rate_value;
  GtkWidget    *plot;
  PlChart      *tri_chart, *cpu_chart;
  GtkWidget    *pvs_memory, *pvs_time, *pvs_state;
  GtkWidget    *pvs_progress;
  GtkWidget    *recording_label;
  GtkWidget    *export_button;
  GtkFileChooserNative *chooser;
  GtkWindow    *window;          /* for win.export-stats; weak */
};

G_DEFINE_FINAL_TYPE (PlStatsPanel, pl_stats_panel, GTK_TYPE_WIDGET)

static gboolean
is_dv (PlCullMethod m)
{
  return m == PL_CULL_DV_OBJECT || m == PL_CULL_DV_POLYGON;
}

/* ---- per frame ---- */

static PlStatsPvsState
pvs_state (PlStatsPanel *self)
{
  if (pl_document_get_pvs (self->doc) == NULL)
    return PL_STATS_PVS_NONE;
  return pl_document_pvs_is_stale (self->doc) ? PL_STATS_PVS_STALE : PL_STATS_PVS_CURRENT;
}

static void schedule_labels (PlStatsPanel *self);
static void schedule_plot (PlStatsPanel *self);
static void update_export (PlStatsPanel *self);

/* The frame the 3D view drew, and the other method on the same view. */
static void
on_frame (PlGlView *gl_view, gpointer frame_ptr, gpointer data)
{
  PlStatsPanel *self = data;
  const PlGlFrame *frame = frame_ptr;
  PlCuller *culler = self->doc ? pl_document_get_culler (self->doc) : NULL;
  PlModel *model = self->doc ? pl_document_get_model (self->doc) : NULL;
  if (culler == NULL || model == NULL)
    return;
  PlView view;
  pl_gl_view_get_view (gl_view, &view);
  gint64 now = g_get_monotonic_time ();

  PlStatsRecord r = { 0 };
  r.frame = self->frame_counter++;
  r.tour_frame = frame->tour_frame;
  r.eye = view.eye;
  r.yaw = view.yaw;
  r.storey = frame->storey;
  r.method = frame->method;
  r.interval_ms = frame->interval_ms;
  r.cpu_ns = frame->cpu_ns;
  r.total_triangles = pl_model_n_triangles (model);
  if (is_dv (frame->method))
    self->dv_method = frame->method;
  r.dv_method = self->dv_method;
  if (is_dv (frame->method))
    r.dv = frame->cull;
  else
    {
      pl_culler_run (culler, self->dv_method, &view, &self->scratch, NULL);
      r.dv = self->scratch.stats;
    }
  if (frame->method == PL_CULL_PVS_VFC)
    r.pvs = frame->cull;
  else
    {
      pl_culler_run (culler, PL_CULL_PVS_VFC, &view, &self->scratch, NULL);
      r.pvs = self->scratch.stats;
    }
  r.pvs_state = pvs_state (self);

  if (frame->interval_ms > 0 && frame->interval_ms < CONTINUOUS_MS)
    {
      double f = 1000.0 / frame->interval_ms;
      self->fps = self->fps > 0 ? 0.9 * self->fps + 0.1 * f : f;
    }
  else
    self->fps = 0;

  if (pl_stats_log_length (self->history) == 0)
    self->history_start_us = now;
  r.time_s = (now - self->history_start_us) / 1e6;
  pl_stats_log_append (self->history, &r);

  /* The tour's frames are recorded from its first frame to its last. */
  if (frame->tour_frame >= 0)
    {
      if (!self->recording_on)
        {
          self->recording_on = TRUE;
          self->recording_start_us = now;
          pl_stats_log_clear (self->recording);
        }
      r.time_s = (now - self->recording_start_us) / 1e6;
      pl_stats_log_append (self->recording, &r);
    }
  else if (self->recording_on)
    self->recording_on = FALSE;
  schedule_labels (self);
  schedule_plot (self);
}

/* ---- labels ---- */

static void
set_text (GtkWidget *label, const char *text)
{
  if (g_strcmp0 (gtk_label_get_label (GTK_LABEL (label)), text) != 0)
    gtk_label_set_label (GTK_LABEL (label), text);
}

static char *
count_text (guint n)
{
  return g_strdup_printf ("%'u", n);
}

static void
fill_column (PlStatsPanel *self, guint col, const PlCullStats *s, guint total)
{
  char *t[N_ROWS];
  t[ROW_CELLS] = count_text (s->cells_visited);
  t[ROW_PORTALS] = count_text (s->portals_tested);
  t[ROW_OBJECTS_TESTED] = count_text (s->objects_tested);
  t[ROW_OBJECTS_DRAWN] = count_text (s->objects_accepted);
  t[ROW_TRIANGLES] = count_text (s->triangles_drawn);
  /* TRANSLATORS: a percentage of triangles */
  t[ROW_CULLED] = g_strdup_printf (_("%.1f %%"), pl_stats_culled_percent (s, total));
  /* TRANSLATORS: microseconds */
  t[ROW_CULL_TIME] = g_strdup_printf (_("%.1f µs"), s->ns / 1e3);
  for (guint r = 0; r < N_ROWS; r++)
    {
      set_text (self->value[r][col], t[r]);
      g_free (t[r]);
    }
}

static const char *
method_title (PlCullMethod m)
{
  switch (m)
    {
    case PL_CULL_NONE: return _("No culling");
    case PL_CULL_VFC_BOX: case PL_CULL_VFC_CIRCLE: return _("View frustum");
    case PL_CULL_PVS_VFC: return _("PVS + VFC");
    case PL_CULL_DV_OBJECT: return _("DV objects");
    case PL_CULL_DV_POLYGON: return _("DV polygons");
    case PL_CULL_N_METHODS: default: return "";
    }
}

static void
update_pvs (PlStatsPanel *self)
{
  const PlPvs *pvs = self->doc ? pl_document_get_pvs (self->doc) : NULL;
  gboolean computing = self->doc && pl_document_is_computing_pvs (self->doc);
  gtk_widget_set_visible (self->pvs_progress, computing);
  if (computing)
    {
      double f = pl_document_get_pvs_progress (self->doc);
      g_autofree char *pct = g_strdup_printf (_("%.0f %%"), f * 100);
      gtk_progress_bar_set_fraction (GTK_PROGRESS_BAR (self->pvs_progress), f);
      gtk_progress_bar_set_text (GTK_PROGRESS_BAR (self->pvs_progress), pct);
    }
  if (pvs == NULL)
    {
      set_text (self->pvs_memory, "");
      set_text (self->pvs_time, "");
      set_text (self->pvs_state, computing ? _("Computing…") : _("Not computed"));
      return;
    }
  g_autofree char *mem = g_format_size (pl_pvs_memory_bytes (pvs));
  g_autofree char *secs = g_strdup_printf (_("computed in %.2f s"), pl_pvs_compute_ns (pvs) / 1e9);
  set_text (self->pvs_memory, mem);
  set_text (self->pvs_time, secs);
  if (pl_document_pvs_is_stale (self->doc))
    {
      guint edits = pl_document_get_edits_since_pvs (self->doc);
      g_autofree char *state = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "Stale: %u edit since", "Stale: %u edits since",
                                                             edits), edits);
      set_text (self->pvs_state, state);
      gtk_widget_add_css_class (self->pvs_state, "warning");
    }
  else
    {
      set_text (self->pvs_state, computing ? _("Up to date; recomputing…") : _("Up to date"));
      gtk_widget_remove_css_class (self->pvs_state, "warning");
    }
}

static void
update_labels (PlStatsPanel *self)
{
  self->last_labels_us = g_get_monotonic_time ();
  const PlStatsRecord *r = pl_stats_log_last (self->history);
  if (r == NULL)
    {
      for (guint row = 0; row < N_ROWS; row++)
        for (guint col = 0; col < N_COLS; col++)
          set_text (self->value[row][col], "—");
      set_text (self->cpu_value, "—");
      set_text (self->rate_value, "—");
    }
  else
    {
      fill_column (self, COL_DV, &r->dv, r->total_triangles);
      fill_column (self, COL_PVS, &r->pvs, r->total_triangles);
      set_text (self->header[COL_DV], method_title (r->dv_method));
      gboolean dv_drawn = is_dv (r->method), pvs_drawn = r->method == PL_CULL_PVS_VFC;
      /* The method the 3D view drew is in the accent colour. */
      gboolean drawn[N_COLS] = { dv_drawn, pvs_drawn };
      for (guint col = 0; col < N_COLS; col++)
        {
          if (drawn[col])
            gtk_widget_add_css_class (self->header[col], "pl-stats-drawn");
          else
            gtk_widget_remove_css_class (self->header[col], "pl-stats-drawn");
          gtk_widget_set_tooltip_text (self->header[col], drawn[col] ? _("Drawn in the 3D view")
                                                                     : _("Run on the same view for comparison"));
        }
      g_autofree char *cpu = g_strdup_printf (_("%.2f ms (%s)"), r->cpu_ns / 1e6, method_title (r->method));
      set_text (self->cpu_value, cpu);
      g_autofree char *rate = self->fps > 0 ? g_strdup_printf (_("%.1f ms, %.0f fps"), r->interval_ms, self->fps)
                                            : g_strdup (_("idle: drawn on change"));
      set_text (self->rate_value, rate);
    }
  update_pvs (self);
  update_export (self);
}

static gboolean
labels_timeout (gpointer data)
{
  PlStatsPanel *self = data;
  self->labels_source = 0;
  update_labels (self);
  return G_SOURCE_REMOVE;
}

static void
schedule_labels (PlStatsPanel *self)
{
  if (self->labels_source != 0)
    return;
  gint64 wait_ms = LABEL_INTERVAL_MS - (g_get_monotonic_time () - self->last_labels_us) / 1000;
  self->labels_source = g_timeout_add (CLAMP (wait_ms, 0, LABEL_INTERVAL_MS), labels_timeout, self);
  g_source_set_name_by_id (self->labels_source, "[portolan] stats labels");
}

/* ---- live plot ---- */

static gboolean
plot_timeout (gpointer data)
{
  PlStatsPanel *self = data;
  self->plot_source = 0;
  self->last_plot_us = g_get_monotonic_time ();
  gtk_widget_queue_draw (self->plot);
  return G_SOURCE_REMOVE;
}

static void
schedule_plot (PlStatsPanel *self)
{
  if (self->plot_source != 0)
    return;
  gint64 wait_ms = PLOT_INTERVAL_MS - (g_get_monotonic_time () - self->last_plot_us) / 1000;
  self->plot_source = g_timeout_add (CLAMP (wait_ms, 0, PLOT_INTERVAL_MS), plot_timeout, self);
  g_source_set_name_by_id (self->plot_source, "[portolan] stats plot");
}

static void
widget_colors (GtkWidget *w, PlRgba *fg, PlRgba *grid)
{
  GdkRGBA c;
  G_GNUC_BEGIN_IGNORE_DEPRECATIONS
  gtk_style_context_get_color (gtk_widget_get_style_context (w), &c);
  G_GNUC_END_IGNORE_DEPRECATIONS
  *fg = (PlRgba) { c.red, c.green, c.blue, 0.85 };
  *grid = (PlRgba) { c.red, c.green, c.blue, 0.12 };
}

/* Two small charts, one above the other: triangles drawn by each method,
 * and the CPU time of each frame by the method that drew it. */
static void
draw_plot (GtkDrawingArea *area, cairo_t *cr, int width, int height, gpointer data)
{
  PlStatsPanel *self = data;
  PlRgba fg, grid;
  widget_colors (GTK_WIDGET (area), &fg, &grid);
  const PlRgba blue = pl_rgba_from_hex (0x3584e4, 1), orange = pl_rgba_from_hex (0xff7800, 1),
               grey = pl_rgba_from_hex (0x9a9996, 1);
  PlChart *charts[2] = { self->tri_chart, self->cpu_chart };
  for (guint k = 0; k < 2; k++)
    {
      pl_chart_set_colors (charts[k], &fg, NULL, &grid);
      for (guint s = 0; s < pl_chart_n_series (charts[k]); s++)
        pl_chart_clear_points (charts[k], s);
    }
  pl_chart_series_set_color (self->tri_chart, 0, &blue);
  pl_chart_series_set_color (self->tri_chart, 1, &orange);
  pl_chart_series_set_color (self->cpu_chart, 0, &blue);
  pl_chart_series_set_color (self->cpu_chart, 1, &orange);
  pl_chart_series_set_color (self->cpu_chart, 2, &grey);
  guint n = pl_stats_log_length (self->history);
  for (guint i = 0; i < n; i++)
    {
      const PlStatsRecord *r = pl_stats_log_get (self->history, i);
      pl_chart_add_point (self->tri_chart, 0, r->frame, r->dv.triangles_drawn / 1000.0);
      pl_chart_add_point (self->tri_chart, 1, r->frame, r->pvs.triangles_drawn / 1000.0);
      guint series = is_dv (r->method) ? 0 : r->method == PL_CULL_PVS_VFC ? 1 : 2;
      for (guint s = 0; s < 3; s++)
        pl_chart_add_point (self->cpu_chart, s, r->frame, s == series ? r->cpu_ns / 1e6 : NAN);
    }
  /* A steady window of frames, so the plot scrolls rather than stretches. */
  if (n > 0)
    {
      double first = pl_stats_log_get (self->history, 0)->frame;
      double last = pl_stats_log_last (self->history)->frame;
      for (guint k = 0; k < 2; k++)
        pl_chart_set_range (charts[k], PL_CHART_X, first, MAX (last, first + PL_STATS_PLOT_FRAMES - 1));
    }
  double half = floor (height / 2.0);
  pl_chart_draw (self->tri_chart, cr, width, half);
  cairo_save (cr);
  cairo_translate (cr, 0, half);
  pl_chart_draw (self->cpu_chart, cr, width, height - half);
  cairo_restore (cr);
}

/* ---- export ---- */

const PlStatsLog *pl_stats_panel_get_history (PlStatsPanel *self) { return self->history; }
const PlStatsLog *pl_stats_panel_get_recording (PlStatsPanel *self) { return self->recording; }

gboolean
pl_stats_panel_export (PlStatsPanel *self, GFile *file, GError **error)
{
  g_autofree char *path = g_file_get_path (file);
  if (path == NULL)
    {
      g_autofree char *uri = g_file_get_uri (file);
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED, _("%s is not a local file"), uri);
      return FALSE;
    }
  return pl_stats_log_save_csv (self->recording, path, error);
}

static void
update_export (PlStatsPanel *self)
{
  guint n = pl_stats_log_length (self->recording);
  g_autofree char *text = NULL;
  if (n == 0)
    text = g_strdup (_("Play the tour to record its frames."));
  else if (self->recording_on)
    text = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "Recording: %u frame", "Recording: %u frames", n), n);
  else
    text = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "Recorded %u frame of the tour", "Recorded %u frames of the tour",
                                         n), n);
  set_text (self->recording_label, text);
  if (self->window)
    {
      GAction *a = g_action_map_lookup_action (G_ACTION_MAP (self->window), "export-stats");
      if (a)
        g_simple_action_set_enabled (G_SIMPLE_ACTION (a), n > 0);
    }
}

static void
show_export_error (PlStatsPanel *self, const GError *error)
{
  GtkWidget *dialog = gtk_message_dialog_new (self->window, GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT,
                                              GTK_MESSAGE_ERROR, GTK_BUTTONS_CLOSE, "%s",
                                              _("Could not export the statistics"));
  gtk_message_dialog_format_secondary_text (GTK_MESSAGE_DIALOG (dialog), "%s", error->message);
  g_signal_connect (dialog, "response", G_CALLBACK (gtk_window_destroy), NULL);
  gtk_window_present (GTK_WINDOW (dialog));
}

static void
on_export_response (GtkNativeDialog *chooser, int response, gpointer data)
{
  PlStatsPanel *self = data;
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autoptr (GFile) file = gtk_file_chooser_get_file (GTK_FILE_CHOOSER (chooser));
      g_autoptr (GError) error = NULL;
      if (file != NULL && !pl_stats_panel_export (self, file, &error))
        show_export_error (self, error);
    }
  g_clear_object (&self->chooser);
}

static void
export_action (GSimpleAction *action, GVariant *param, gpointer data)
{
  PlStatsPanel *self = data;
  if (self->chooser != NULL || pl_stats_log_length (self->recording) == 0)
    return;
  self->chooser = gtk_file_chooser_native_new (_("Export Statistics"), self->window, GTK_FILE_CHOOSER_ACTION_SAVE,
                                               _("_Export"), _("_Cancel"));
  gtk_native_dialog_set_modal (GTK_NATIVE_DIALOG (self->chooser), TRUE);
  const char *title = self->doc ? pl_document_get_title (self->doc) : "portolan";
  g_autofree char *base = g_strdup (title);
  if (g_str_has_suffix (base, ".json"))
    base[strlen (base) - 5] = '\0';
  g_autofree char *name = g_strdup_printf ("%s-tour-stats.csv", base);
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (self->chooser), name);
  GtkFileFilter *filter = gtk_file_filter_new ();
  gtk_file_filter_set_name (filter, _("CSV files"));
  gtk_file_filter_add_mime_type (filter, "text/csv");
  gtk_file_filter_add_pattern (filter, "*.csv");
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (self->chooser), filter);
  g_object_unref (filter);
  g_signal_connect (self->chooser, "response", G_CALLBACK (on_export_response), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (self->chooser));
}

/* ---- document and view ---- */

static void
on_document_changed (PlDocument *doc, guint flags, gpointer changes, gpointer data)
{
  PlStatsPanel *self = data;
  if (flags & PL_DOCUMENT_SCENE)
    {
      pl_stats_log_clear (self->history);
      pl_stats_log_clear (self->recording);
      self->recording_on = FALSE;
      gtk_widget_queue_draw (self->plot);
    }
  schedule_labels (self);
}

void
pl_stats_panel_set_document (PlStatsPanel *self, PlDocument *doc)
{
  if (self->doc == doc)
    return;
  if (self->doc)
    g_signal_handlers_disconnect_by_data (self->doc, self);
  g_set_object (&self->doc, doc);
  if (doc)
    g_signal_connect_object (doc, "changed", G_CALLBACK (on_document_changed), self, 0);
  on_document_changed (doc, PL_DOCUMENT_SCENE, NULL, self);
}

void
pl_stats_panel_set_gl_view (PlStatsPanel *self, PlGlView *gl_view)
{
  if (self->gl_view == gl_view)
    return;
  if (self->gl_view)
    g_signal_handlers_disconnect_by_data (self->gl_view, self);
  g_set_object (&self->gl_view, gl_view);
  if (gl_view)
    g_signal_connect_object (gl_view, "frame", G_CALLBACK (on_frame), self, 0);
}

/* ---- building ---- */

static GtkWidget *
cell_label (const char *text, float xalign, const char *css)
{
  GtkWidget *l = gtk_label_new (text);
  gtk_label_set_xalign (GTK_LABEL (l), xalign);
  if (css)
    gtk_widget_add_css_class (l, css);
  return l;
}

static GtkWidget *
heading (const char *text)
{
  GtkWidget *l = cell_label (text, 0, "heading");
  return l;
}

static void
ensure_css (void)
{
  static gboolean done;
  if (done || gdk_display_get_default () == NULL)
    return;
  done = TRUE;
  g_autoptr (GtkCssProvider) css = gtk_css_provider_new ();
  gtk_css_provider_load_from_data (css, ".pl-stats-value { font-feature-settings: \"tnum\"; }"
                                        ".pl-stats-drawn { color: @theme_selected_bg_color; }", -1);
  gtk_style_context_add_provider_for_display (gdk_display_get_default (), GTK_STYLE_PROVIDER (css),
                                              GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);
}

static void
build (PlStatsPanel *self)
{
  ensure_css ();
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 6);
  gtk_widget_set_parent (box, GTK_WIDGET (self));
  gtk_box_append (GTK_BOX (box), heading (_("Statistics")));

  static const char *const row_names[N_ROWS] = {
    N_("Cells visited"), N_("Portals tested"), N_("Objects tested"), N_("Objects drawn"),
    N_("Triangles drawn"), N_("Culled"), N_("Cull time"),
  };
  GtkWidget *grid = gtk_grid_new ();
  gtk_grid_set_column_spacing (GTK_GRID (grid), 12);
  gtk_grid_set_row_spacing (GTK_GRID (grid), 2);
  for (guint col = 0; col < N_COLS; col++)
    {
      self->header[col] = cell_label (col == COL_DV ? _("DV objects") : _("PVS + VFC"), 1, "heading");
      gtk_widget_set_hexpand (self->header[col], TRUE);
      gtk_grid_attach (GTK_GRID (grid), self->header[col], 1 + col, 0, 1, 1);
    }
  for (guint row = 0; row < N_ROWS; row++)
    {
      gtk_grid_attach (GTK_GRID (grid), cell_label (_(row_names[row]), 0, "dim-label"), 0, 1 + row, 1, 1);
      for (guint col = 0; col < N_COLS; col++)
        {
          self->value[row][col] = cell_label ("—", 1, "pl-stats-value");
          gtk_grid_attach (GTK_GRID (grid), self->value[row][col], 1 + col, 1 + row, 1, 1);
        }
    }
  guint r = 1 + N_ROWS;
  gtk_grid_attach (GTK_GRID (grid), cell_label (_("CPU per frame"), 0, "dim-label"), 0, r, 1, 1);
  self->cpu_value = cell_label ("—", 1, "pl-stats-value");
  gtk_grid_attach (GTK_GRID (grid), self->cpu_value, 1, r, 2, 1);
  gtk_grid_attach (GTK_GRID (grid), cell_label (_("Frame rate"), 0, "dim-label"), 0, r + 1, 1, 1);
  self->rate_value = cell_label ("—", 1, "pl-stats-value");
  gtk_grid_attach (GTK_GRID (grid), self->rate_value, 1, r + 1, 2, 1);
  gtk_box_append (GTK_BOX (box), grid);

  self->plot = gtk_drawing_area_new ();
  gtk_drawing_area_set_content_height (GTK_DRAWING_AREA (self->plot), 120);
  gtk_drawing_area_set_draw_func (GTK_DRAWING_AREA (self->plot), draw_plot, self, NULL);
  gtk_widget_set_tooltip_text (self->plot, _("The last frames: triangles drawn by each method, and the CPU time of "
                                             "each frame by the method that drew it"));
  gtk_accessible_update_property (GTK_ACCESSIBLE (self->plot), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  _("Plot of the last frames"), -1);
  gtk_box_append (GTK_BOX (box), self->plot);
  self->tri_chart = pl_chart_new (NULL);
  pl_chart_set_compact (self->tri_chart, TRUE);
  pl_chart_set_axis (self->tri_chart, PL_CHART_Y, _("Triangles (thousands)"), PL_CHART_LINEAR);
  pl_chart_add_series (self->tri_chart, _("DV"), PL_CHART_LINES);
  pl_chart_add_series (self->tri_chart, _("PVS + VFC"), PL_CHART_LINES);
  self->cpu_chart = pl_chart_new (NULL);
  pl_chart_set_compact (self->cpu_chart, TRUE);
  pl_chart_set_axis (self->cpu_chart, PL_CHART_Y, _("CPU per frame (ms)"), PL_CHART_LINEAR);
  pl_chart_add_series (self->cpu_chart, _("DV"), PL_CHART_LINES);
  pl_chart_add_series (self->cpu_chart, _("PVS + VFC"), PL_CHART_LINES);
  pl_chart_add_series (self->cpu_chart, _("Other"), PL_CHART_LINES);

  /* The PVS: memory, precompute time and state on one line, then the buttons. */
  GtkWidget *pvs_head = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_margin_top (pvs_head, 6);
  gtk_box_append (GTK_BOX (pvs_head), heading (_("Potential Visible Set")));
  self->pvs_state = cell_label ("—", 1, NULL);
  gtk_widget_set_hexpand (self->pvs_state, TRUE);
  gtk_box_append (GTK_BOX (pvs_head), self->pvs_state);
  gtk_box_append (GTK_BOX (box), pvs_head);
  GtkWidget *pvs = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  self->pvs_memory = cell_label ("—", 0, "dim-label");
  gtk_widget_set_tooltip_text (self->pvs_memory, _("Memory of the cell-to-cell and cell-to-object bitsets"));
  self->pvs_time = cell_label ("—", 0, "dim-label");
  gtk_widget_set_tooltip_text (self->pvs_time, _("Time the last precomputation took"));
  gtk_widget_set_hexpand (self->pvs_time, TRUE);
  gtk_box_append (GTK_BOX (pvs), self->pvs_memory);
  gtk_box_append (GTK_BOX (pvs), self->pvs_time);
  GtkWidget *recompute = gtk_button_new_with_mnemonic (_("_Recompute"));
  gtk_actionable_set_action_name (GTK_ACTIONABLE (recompute), "win.recompute-pvs");
  gtk_widget_set_tooltip_text (recompute, _("Precompute the potential visible set of every cell for the current "
                                            "doors and furniture, on a worker thread"));
  gtk_box_append (GTK_BOX (pvs), recompute);
  GtkWidget *cancel = gtk_button_new_from_icon_name ("process-stop-symbolic");
  gtk_actionable_set_action_name (GTK_ACTIONABLE (cancel), "win.cancel-pvs");
  gtk_widget_set_tooltip_text (cancel, _("Cancel the precomputation"));
  gtk_accessible_update_property (GTK_ACCESSIBLE (cancel), GTK_ACCESSIBLE_PROPERTY_LABEL, _("Cancel"), -1);
  gtk_box_append (GTK_BOX (pvs), cancel);
  gtk_box_append (GTK_BOX (box), pvs);
  self->pvs_progress = gtk_progress_bar_new ();
  gtk_progress_bar_set_show_text (GTK_PROGRESS_BAR (self->pvs_progress), TRUE);
  gtk_widget_set_visible (self->pvs_progress, FALSE);
  gtk_box_append (GTK_BOX (box), self->pvs_progress);

  /* The tour's recording. */
  GtkWidget *rec = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  self->recording_label = cell_label ("", 0, "dim-label");
  gtk_label_set_wrap (GTK_LABEL (self->recording_label), TRUE);
  gtk_widget_set_hexpand (self->recording_label, TRUE);
  gtk_box_append (GTK_BOX (rec), self->recording_label);
  self->export_button = gtk_button_new_with_mnemonic (_("_Export CSV…"));
  gtk_actionable_set_action_name (GTK_ACTIONABLE (self->export_button), "win.export-stats");
  gtk_widget_set_tooltip_text (self->export_button, _("Save the statistics of every recorded tour frame as CSV (Ctrl+E)"));
  gtk_widget_set_valign (self->export_button, GTK_ALIGN_CENTER);
  gtk_box_append (GTK_BOX (rec), self->export_button);
  gtk_box_append (GTK_BOX (box), rec);
  update_labels (self);
}

/* ---- object ---- */

static void
pl_stats_panel_dispose (GObject *object)
{
  PlStatsPanel *self = PL_STATS_PANEL (object);
  g_clear_handle_id (&self->labels_source, g_source_remove);
  g_clear_handle_id (&self->plot_source, g_source_remove);
  if (self->chooser)
    gtk_native_dialog_destroy (GTK_NATIVE_DIALOG (self->chooser));
  g_clear_object (&self->chooser);
  if (self->doc)
    g_signal_handlers_disconnect_by_data (self->doc, self);
  if (self->gl_view)
    g_signal_handlers_disconnect_by_data (self->gl_view, self);
  g_clear_object (&self->doc);
  g_clear_object (&self->gl_view);
  /* The window's action must not outlive the panel it calls. */
  if (self->window)
    g_action_map_remove_action (G_ACTION_MAP (self->window), "export-stats");
  g_clear_weak_pointer (&self->window);
  GtkWidget *child;
  while ((child = gtk_widget_get_first_child (GTK_WIDGET (self))) != NULL)
    gtk_widget_unparent (child);
  G_OBJECT_CLASS (pl_stats_panel_parent_class)->dispose (object);
}

static void
pl_stats_panel_finalize (GObject *object)
{
  PlStatsPanel *self = PL_STATS_PANEL (object);
  pl_stats_log_free (self->history);
  pl_stats_log_free (self->recording);
  pl_visible_set_clear (&self->scratch);
  pl_chart_free (self->tri_chart);
  pl_chart_free (self->cpu_chart);
  G_OBJECT_CLASS (pl_stats_panel_parent_class)->finalize (object);
}

static void
pl_stats_panel_class_init (PlStatsPanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);
  object_class->dispose = pl_stats_panel_dispose;
  object_class->finalize = pl_stats_panel_finalize;
  gtk_widget_class_set_layout_manager_type (widget_class, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (widget_class, "plstatspanel");
}

static void
pl_stats_panel_init (PlStatsPanel *self)
{
  self->history = pl_stats_log_new (PL_STATS_PLOT_FRAMES);
  self->recording = pl_stats_log_new (0);
  self->dv_method = PL_CULL_DV_OBJECT;
  build (self);
}

GtkWidget *
pl_stats_panel_new (void)
{
  return g_object_new (PL_TYPE_STATS_PANEL, NULL);
}

PlStatsPanel *
pl_stats_panel_attach (PlWindow *window)
{
  PlStatsPanel *self = PL_STATS_PANEL (pl_stats_panel_new ());
  g_set_weak_pointer (&self->window, GTK_WINDOW (window));
  const GActionEntry entries[] = { { "export-stats", export_action, NULL, NULL, NULL } };
  g_action_map_add_action_entries (G_ACTION_MAP (window), entries, G_N_ELEMENTS (entries), self);
  GtkEventController *shortcuts = gtk_shortcut_controller_new ();
  gtk_shortcut_controller_set_scope (GTK_SHORTCUT_CONTROLLER (shortcuts), GTK_SHORTCUT_SCOPE_MANAGED);
  gtk_shortcut_controller_add_shortcut (GTK_SHORTCUT_CONTROLLER (shortcuts),
                                        gtk_shortcut_new (gtk_shortcut_trigger_parse_string ("<Control>e"),
                                                          gtk_named_action_new ("win.export-stats")));
  gtk_widget_add_controller (GTK_WIDGET (self), shortcuts);
  pl_stats_panel_set_document (self, pl_window_get_document (window));
  pl_stats_panel_set_gl_view (self, pl_window_get_gl_view (window));
  GtkBox *slot = pl_window_get_slot (window, "stats_slot");
  gtk_box_append (slot, GTK_WIDGET (self));
  gtk_widget_set_visible (GTK_WIDGET (slot), TRUE);
  update_export (self);
  return self;
}
