/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-view-controls.c: what sits over the plan — the storey selector,
 * the DV/PVS overlay switch, the zoom buttons and the legend — and the
 * palette that follows the theme. */
#define G_LOG_DOMAIN "pl-plan-view"
#include "config.h"

#include <glib/gi18n.h>

#include "pl-plan-view-private.h"

typedef enum { SWATCH_VISIBLE, SWATCH_PVS, SWATCH_CULLED, SWATCH_WEDGE, SWATCH_FRUSTUM } SwatchKind;

/* A dark theme has light text: that holds for Adwaita's dark variant
 * chosen by the settings, by GTK_THEME or by a dark theme of its own. */
static gboolean
theme_is_dark (GtkWidget *widget)
{
  GdkRGBA fg;
  G_GNUC_BEGIN_IGNORE_DEPRECATIONS
  gtk_style_context_get_color (gtk_widget_get_style_context (widget), &fg);
  G_GNUC_END_IGNORE_DEPRECATIONS
  return 0.2126 * fg.red + 0.7152 * fg.green + 0.0722 * fg.blue > 0.5;
}

/* Returns TRUE when the palette changed. */
gboolean
_pl_plan_view_update_style (PlPlanView *self)
{
  gboolean dark = theme_is_dark (GTK_WIDGET (self));
  if (dark == self->dark)
    return FALSE;
  self->dark = dark;
  PlPlanStyle style;
  pl_plan_style_init (&style, dark);
  pl_plan_painter_set_style (self->painter, &style);
  gtk_widget_queue_draw (GTK_WIDGET (self));
  return TRUE;
}

void
_pl_plan_view_fill_storeys (PlPlanView *self)
{
  PlScene *scene = _pl_plan_view_scene (self);
  guint n = scene ? scene->storeys.n : 0;
  self->filling_storeys = TRUE;
  g_autoptr (GPtrArray) names = g_ptr_array_new ();
  for (guint i = 0; i < n; i++)
    g_ptr_array_add (names, scene->storeys.v[i].name);
  g_ptr_array_add (names, NULL);
  gtk_string_list_splice (self->storey_names, 0, g_list_model_get_n_items (G_LIST_MODEL (self->storey_names)),
                          (const char *const *) names->pdata);
  if (self->storey >= n)
    self->storey = 0;
  gtk_drop_down_set_selected (GTK_DROP_DOWN (self->storey_dropdown), self->storey);
  gtk_widget_set_visible (self->storey_dropdown, n > 1);
  self->filling_storeys = FALSE;
}

static void
on_storey_selected (GObject *dropdown, GParamSpec *pspec, gpointer data)
{
  PlPlanView *self = data;
  guint row = gtk_drop_down_get_selected (GTK_DROP_DOWN (dropdown));
  if (!self->filling_storeys && row != GTK_INVALID_LIST_POSITION)
    pl_plan_view_set_storey (self, row);
}

void
_pl_plan_view_update_legend (PlPlanView *self)
{
  gtk_widget_set_visible (self->legend_pvs, self->have_pvs);
  gtk_widget_set_visible (self->legend_wedge, self->overlay == PL_PLAN_OVERLAY_DV);
  gtk_widget_set_visible (self->legend_frustum, self->overlay == PL_PLAN_OVERLAY_PVS);
}

static gboolean
sync_controls (gpointer data)
{
  PlPlanView *self = data;
  self->sync_source = 0;
  _pl_plan_view_update_legend (self);
  for (GtkWidget *c = gtk_widget_get_first_child (self->legend); c; c = gtk_widget_get_next_sibling (c))
    gtk_widget_queue_draw (gtk_widget_get_first_child (c));
  if (gtk_drop_down_get_selected (GTK_DROP_DOWN (self->storey_dropdown)) != self->storey)
    {
      self->filling_storeys = TRUE;
      gtk_drop_down_set_selected (GTK_DROP_DOWN (self->storey_dropdown), self->storey);
      self->filling_storeys = FALSE;
      g_object_notify (G_OBJECT (self), "storey");
    }
  return G_SOURCE_REMOVE;
}

void
_pl_plan_view_schedule_sync (PlPlanView *self)
{
  if (self->sync_source == 0)
    self->sync_source = g_idle_add_full (G_PRIORITY_HIGH_IDLE, sync_controls, self, NULL);
}

static void
draw_swatch (GtkDrawingArea *area, cairo_t *cr, int w, int h, gpointer data)
{
  PlPlanView *self = PL_PLAN_VIEW (g_object_get_data (G_OBJECT (area), "plan-view"));
  const PlPlanStyle *st = pl_plan_painter_get_style (self->painter);
  SwatchKind kind = GPOINTER_TO_INT (data);
  const PlRgba *c = kind == SWATCH_VISIBLE ? &st->cell_visible : kind == SWATCH_PVS ? &st->cell_pvs
                    : kind == SWATCH_CULLED ? &st->cell_culled : kind == SWATCH_WEDGE ? &st->wedge : &st->frustum;
  cairo_rectangle (cr, 0.5, 0.5, w - 1, h - 1);
  if (kind >= SWATCH_WEDGE)
    {
      cairo_set_source_rgba (cr, st->cell_visible.r, st->cell_visible.g, st->cell_visible.b, 1);
      cairo_fill_preserve (cr);
    }
  cairo_set_source_rgba (cr, c->r, c->g, c->b, c->a);
  cairo_fill_preserve (cr);
  cairo_set_source_rgba (cr, st->cell_outline.r, st->cell_outline.g, st->cell_outline.b, 1);
  cairo_set_line_width (cr, 1);
  cairo_stroke (cr);
}

static GtkWidget *
legend_entry (PlPlanView *self, SwatchKind kind, const char *text, const char *tooltip)
{
  GtkWidget *box = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 4);
  GtkWidget *swatch = gtk_drawing_area_new ();
  gtk_drawing_area_set_content_width (GTK_DRAWING_AREA (swatch), 12);
  gtk_drawing_area_set_content_height (GTK_DRAWING_AREA (swatch), 12);
  gtk_widget_set_valign (swatch, GTK_ALIGN_CENTER);
  g_object_set_data (G_OBJECT (swatch), "plan-view", self);
  gtk_drawing_area_set_draw_func (GTK_DRAWING_AREA (swatch), draw_swatch, GINT_TO_POINTER (kind), NULL);
  gtk_box_append (GTK_BOX (box), swatch);
  gtk_box_append (GTK_BOX (box), gtk_label_new (text));
  gtk_widget_set_tooltip_text (box, tooltip);
  return box;
}

static GtkWidget *
icon_button (const char *icon, const char *action, const char *tooltip)
{
  GtkWidget *b = gtk_button_new_from_icon_name (icon);
  gtk_actionable_set_action_name (GTK_ACTIONABLE (b), action);
  gtk_widget_set_tooltip_text (b, tooltip);
  gtk_accessible_update_property (GTK_ACCESSIBLE (b), GTK_ACCESSIBLE_PROPERTY_LABEL, tooltip, -1);
  return b;
}

static GtkWidget *
overlay_button (const char *label, const char *target, const char *tooltip)
{
  GtkWidget *b = gtk_toggle_button_new_with_label (label);
  gtk_actionable_set_action_name (GTK_ACTIONABLE (b), "plan.overlay");
  gtk_actionable_set_action_target (GTK_ACTIONABLE (b), "s", target);
  gtk_widget_set_tooltip_text (b, tooltip);
  return b;
}

void
_pl_plan_view_build_controls (PlPlanView *self)
{
  GtkWidget *top = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 6);
  gtk_widget_set_valign (top, GTK_ALIGN_START);
  gtk_widget_set_margin_start (top, 8);
  gtk_widget_set_margin_end (top, 8);
  gtk_widget_set_margin_top (top, 8);
  gtk_widget_set_can_target (top, TRUE);

  self->storey_names = gtk_string_list_new (NULL);
  self->storey_dropdown = gtk_drop_down_new (G_LIST_MODEL (g_object_ref (self->storey_names)), NULL);
  gtk_widget_set_tooltip_text (self->storey_dropdown, _("Storey shown in the plan"));
  gtk_accessible_update_property (GTK_ACCESSIBLE (self->storey_dropdown), GTK_ACCESSIBLE_PROPERTY_LABEL,
                                  _("Storey"), -1);
  gtk_widget_set_valign (self->storey_dropdown, GTK_ALIGN_START);
  g_signal_connect_object (self->storey_dropdown, "notify::selected", G_CALLBACK (on_storey_selected), self, 0);
  gtk_box_append (GTK_BOX (top), self->storey_dropdown);

  GtkWidget *spacer = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 0);
  gtk_widget_set_hexpand (spacer, TRUE);
  gtk_widget_set_can_target (spacer, FALSE);
  gtk_box_append (GTK_BOX (top), spacer);

  GtkWidget *overlay = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 0);
  gtk_widget_add_css_class (overlay, "linked");
  gtk_widget_set_valign (overlay, GTK_ALIGN_START);
  gtk_box_append (GTK_BOX (overlay),
                  overlay_button (_("DV"), "dv", _("Show the wedges of dynamic visibility through each portal sequence")));
  gtk_box_append (GTK_BOX (overlay),
                  overlay_button (_("PVS"), "pvs", _("Show what the potential visible set and view frustum culling keep instead")));
  gtk_box_append (GTK_BOX (top), overlay);

  GtkWidget *zoom = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 0);
  gtk_widget_add_css_class (zoom, "linked");
  gtk_widget_set_valign (zoom, GTK_ALIGN_START);
  gtk_box_append (GTK_BOX (zoom), icon_button ("zoom-out-symbolic", "plan.zoom-out", _("Zoom out (−)")));
  gtk_box_append (GTK_BOX (zoom), icon_button ("zoom-in-symbolic", "plan.zoom-in", _("Zoom in (+)")));
  gtk_box_append (GTK_BOX (zoom), icon_button ("zoom-fit-best-symbolic", "plan.fit", _("Fit the plan to the view (0)")));
  gtk_box_append (GTK_BOX (top), zoom);
  gtk_widget_set_parent (top, GTK_WIDGET (self));

  GtkWidget *legend = gtk_box_new (GTK_ORIENTATION_HORIZONTAL, 10);
  gtk_widget_add_css_class (legend, "pl-plan-panel");
  gtk_widget_add_css_class (legend, "pl-plan-legend");
  gtk_widget_set_halign (legend, GTK_ALIGN_START);
  gtk_widget_set_valign (legend, GTK_ALIGN_END);
  gtk_widget_set_margin_start (legend, 8);
  gtk_widget_set_margin_bottom (legend, 8);
  gtk_widget_set_margin_end (legend, 8);
  gtk_box_append (GTK_BOX (legend), legend_entry (self, SWATCH_VISIBLE, _("Drawn"),
                                                  _("Cells visited and furniture drawn by the culling method")));
  self->legend_pvs = legend_entry (self, SWATCH_PVS, _("PVS only"),
                                   _("In the potential visible set of the viewer's cell, but not drawn"));
  gtk_box_append (GTK_BOX (legend), self->legend_pvs);
  gtk_box_append (GTK_BOX (legend), legend_entry (self, SWATCH_CULLED, _("Culled"), _("Not drawn")));
  self->legend_wedge = legend_entry (self, SWATCH_WEDGE, _("Sight wedges"),
                                     _("The view wedge narrowed through each portal it passes"));
  gtk_box_append (GTK_BOX (legend), self->legend_wedge);
  self->legend_frustum = legend_entry (self, SWATCH_FRUSTUM, _("View frustum"),
                                       _("The view frustum, which PVS + view frustum culling applies after the PVS"));
  gtk_box_append (GTK_BOX (legend), self->legend_frustum);
  gtk_widget_set_can_target (legend, FALSE);
  gtk_widget_set_parent (legend, GTK_WIDGET (self));
  self->legend = legend;
  _pl_plan_view_update_legend (self);
}
