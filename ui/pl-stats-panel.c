/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-stats-panel.c: the panel's data — each frame and its comparison, the
 * labels, the PVS state, the recording and its export. The widgets and the
 * plot are built in pl-stats-panel-build.c. */
#define G_LOG_DOMAIN "pl-stats-panel"
#include "config.h"

#include <math.h>
#include <string.h>
#include <glib/gi18n.h>

#include "pl-stats-panel-private.h"
#include "pl-follow.h"

G_DEFINE_FINAL_TYPE (PlStatsPanel, pl_stats_panel, GTK_TYPE_WIDGET)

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
  if (_pl_stats_is_dv (frame->method))
    self->dv_method = frame->method;
  r.dv_method = self->dv_method;
  if (_pl_stats_is_dv (frame->method))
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
  gtk_widget_set_visible (self->pvs_cancel, computing);
  if (computing)
    {
      double f = pl_document_get_pvs_progress (self->doc);
      g_autofree char *pct = g_strdup_printf (_("%.0f %%"), f * 100);
      gtk_progress_bar_set_fraction (GTK_PROGRESS_BAR (self->pvs_progress), f);
      gtk_progress_bar_set_text (GTK_PROGRESS_BAR (self->pvs_progress), pct);
    }
  gtk_button_set_label (GTK_BUTTON (self->pvs_button), pvs ? _("_Recompute") : _("_Compute"));
  if (pvs == NULL)
    {
      set_text (self->pvs_state, computing ? _("Computing…") : _("Not computed"));
      set_text (self->pvs_detail, computing ? _("On a worker thread; the views stay live.")
                                            : _("Until it is, PVS + VFC culls by the view frustum alone."));
      gtk_widget_remove_css_class (self->pvs_state, "warning");
      return;
    }
  g_autofree char *mem = g_format_size (pl_pvs_memory_bytes (pvs));
  /* TRANSLATORS: "3.7 kB, computed in 0.02 s" */
  g_autofree char *detail = g_strdup_printf (_("%s, computed in %.2f s"), mem, pl_pvs_compute_ns (pvs) / 1e9);
  set_text (self->pvs_detail, detail);
  if (pl_document_pvs_is_stale (self->doc))
    {
      guint edits = pl_document_get_edits_since_pvs (self->doc);
      g_autofree char *state = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "Stale: %u edit since",
                                                             "Stale: %u edits since", edits), edits);
      set_text (self->pvs_state, computing ? _("Stale; recomputing…") : state);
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
      gboolean dv_drawn = _pl_stats_is_dv (r->method), pvs_drawn = r->method == PL_CULL_PVS_VFC;
      /* The method the 3D view drew is in the accent colour. */
      gboolean drawn[N_COLS] = { dv_drawn, pvs_drawn };
      /* Only on a change: a style class change restyles the label, and
       * setting a tooltip, even the same one, goes to the X server. */
      for (guint col = 0; col < N_COLS; col++)
        if (drawn[col] != gtk_widget_has_css_class (self->header[col], "pl-stats-drawn"))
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
  if (pl_follow (self, (gpointer *) &self->doc, doc, "changed", G_CALLBACK (on_document_changed), NULL))
    on_document_changed (doc, PL_DOCUMENT_SCENE, NULL, self);
}

void
pl_stats_panel_set_gl_view (PlStatsPanel *self, PlGlView *gl_view)
{
  pl_follow (self, (gpointer *) &self->gl_view, gl_view, "frame", G_CALLBACK (on_frame), NULL);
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
  _pl_stats_panel_build (self);
  update_labels (self);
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
  /* Ctrl+E is the window's (pl-window.c), whichever page is shown. */
  pl_stats_panel_set_document (self, pl_window_get_document (window));
  pl_stats_panel_set_gl_view (self, pl_window_get_gl_view (window));
  GtkBox *slot = pl_window_get_slot (window, "stats_slot");
  gtk_box_append (slot, GTK_WIDGET (self));
  gtk_widget_set_visible (GTK_WIDGET (slot), TRUE);
  update_export (self);
  return self;
}
