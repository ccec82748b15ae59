/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-stats-panel-build.c: the statistics panel's widgets — the table of
 * both methods, the live plot drawn with the chart painter, the PVS row and
 * the recording row. */
#define G_LOG_DOMAIN "pl-stats-panel"
#include "config.h"

#include <math.h>
#include <glib/gi18n.h>

#include "pl-stats-panel-private.h"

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
      guint series = _pl_stats_is_dv (r->method) ? 0 : r->method == PL_CULL_PVS_VFC ? 1 : 2;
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

void
_pl_stats_panel_build (PlStatsPanel *self)
{
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_VERTICAL, 6);
  gtk_widget_set_parent (box, GTK_WIDGET (self));
  /* The page is called Statistics: the table starts with the two methods. */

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
      /* pl-stats-panel.c swaps it with the style class of the method drawn. */
      gtk_widget_set_tooltip_text (self->header[col], _("Run on the same view for comparison"));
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
  gtk_drawing_area_set_content_height (GTK_DRAWING_AREA (self->plot), 180);
  gtk_widget_set_margin_top (self->plot, 6);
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

  /* The PVS: its state beside the heading, its cost below, then the button
   * (Compute or Recompute), and a progress bar and Cancel while it runs. */
  GtkWidget *pvs_head = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_margin_top (pvs_head, 12);
  gtk_box_append (GTK_BOX (pvs_head), heading (_("Potential Visible Set")));
  self->pvs_state = cell_label ("—", 1, NULL);
  gtk_widget_set_hexpand (self->pvs_state, TRUE);
  gtk_box_append (GTK_BOX (pvs_head), self->pvs_state);
  gtk_box_append (GTK_BOX (box), pvs_head);
  self->pvs_detail = cell_label ("", 0, "dim-label");
  gtk_label_set_wrap (GTK_LABEL (self->pvs_detail), TRUE);
  gtk_label_set_max_width_chars (GTK_LABEL (self->pvs_detail), 36);
  gtk_widget_set_tooltip_text (self->pvs_detail, _("Memory of the cell-to-cell and cell-to-object bitsets, and the "
                                                   "time the last precomputation took"));
  gtk_box_append (GTK_BOX (box), self->pvs_detail);
  self->pvs_progress = gtk_progress_bar_new ();
  gtk_progress_bar_set_show_text (GTK_PROGRESS_BAR (self->pvs_progress), TRUE);
  gtk_widget_set_visible (self->pvs_progress, FALSE);
  gtk_box_append (GTK_BOX (box), self->pvs_progress);
  GtkWidget *pvs = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_halign (pvs, GTK_ALIGN_END);
  self->pvs_cancel = gtk_button_new_with_mnemonic (_("_Cancel"));
  gtk_actionable_set_action_name (GTK_ACTIONABLE (self->pvs_cancel), "win.cancel-pvs");
  gtk_widget_set_tooltip_text (self->pvs_cancel, _("Cancel the precomputation"));
  gtk_widget_set_visible (self->pvs_cancel, FALSE);
  gtk_box_append (GTK_BOX (pvs), self->pvs_cancel);
  self->pvs_button = gtk_button_new_with_mnemonic (_("_Compute"));
  gtk_actionable_set_action_name (GTK_ACTIONABLE (self->pvs_button), "win.recompute-pvs");
  gtk_widget_set_tooltip_text (self->pvs_button, _("Precompute the potential visible set of every cell for the current "
                                                   "doors and furniture, on a worker thread"));
  gtk_box_append (GTK_BOX (pvs), self->pvs_button);
  gtk_box_append (GTK_BOX (box), pvs);

  /* The tour's recording. */
  GtkWidget *rec_head = heading (_("Tour Recording"));
  gtk_widget_set_margin_top (rec_head, 12);
  gtk_box_append (GTK_BOX (box), rec_head);
  GtkWidget *rec = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  self->recording_label = cell_label ("", 0, "dim-label");
  gtk_label_set_wrap (GTK_LABEL (self->recording_label), TRUE);
  gtk_widget_set_hexpand (self->recording_label, TRUE);
  gtk_box_append (GTK_BOX (rec), self->recording_label);
  self->export_button = gtk_button_new_with_mnemonic (_("E_xport CSV…"));
  gtk_actionable_set_action_name (GTK_ACTIONABLE (self->export_button), "win.export-stats");
  gtk_widget_set_tooltip_text (self->export_button, _("Save the statistics of every recorded tour frame as CSV (Ctrl+E)"));
  gtk_widget_set_valign (self->export_button, GTK_ALIGN_CENTER);
  gtk_box_append (GTK_BOX (rec), self->export_button);
  gtk_box_append (GTK_BOX (box), rec);
}
