/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-view.c: the plan view — its live culling results, its drawing
 * through the plan painter, and the controls over it (storey, overlay,
 * zoom, legend). Pointer and key input are in pl-plan-view-input.c. */
#define G_LOG_DOMAIN "pl-plan-view"
#include "config.h"

#include <math.h>
#include <glib/gi18n.h>

#include "pl-plan-view-private.h"
#include "pl-follow.h"

G_DEFINE_FINAL_TYPE (PlPlanView, pl_plan_view, GTK_TYPE_WIDGET)

enum {
  PROP_0,
  PROP_METHOD,
  PROP_TOOL,
  PROP_OVERLAY,
  PROP_STOREY,
  N_PROPS
};
static GParamSpec *props[N_PROPS];

/* Margins around the plan when fitting, pixels: clear of the controls above
 * and of the legend below. */
#define FIT_MARGIN 12
#define FIT_TOP    48
#define FIT_BOTTOM 36

static gboolean
is_dv (PlCullMethod m)
{
  return m == PL_CULL_DV_OBJECT || m == PL_CULL_DV_POLYGON;
}

PlScene *
_pl_plan_view_scene (PlPlanView *self)
{
  return self->doc ? pl_document_get_scene (self->doc) : NULL;
}

void
_pl_plan_view_invalidate (PlPlanView *self)
{
  self->stale = TRUE;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
on_settings_notify (GObject *settings, GParamSpec *pspec, gpointer data)
{
  if (_pl_plan_view_update_style (PL_PLAN_VIEW (data)))
    _pl_plan_view_schedule_sync (PL_PLAN_VIEW (data));
}

void
pl_plan_view_set_storey (PlPlanView *self, guint storey)
{
  PlScene *scene = _pl_plan_view_scene (self);
  if (scene != NULL && storey >= scene->storeys.n)
    return;
  if (storey == self->storey)
    return;
  self->storey = storey;
  if (gtk_drop_down_get_selected (GTK_DROP_DOWN (self->storey_dropdown)) != storey)
    gtk_drop_down_set_selected (GTK_DROP_DOWN (self->storey_dropdown), storey);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_STOREY]);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

guint pl_plan_view_get_storey (PlPlanView *self) { return self->storey; }

/* ---- view transform ---- */

/* Keeps the transform's viewport the widget's size (centre and scale stay). */
static void
sync_size (PlPlanView *self)
{
  double w = MAX (gtk_widget_get_width (GTK_WIDGET (self)), 1);
  double h = MAX (gtk_widget_get_height (GTK_WIDGET (self)), 1);
  gboolean resized = w != self->t.width || h != self->t.height;
  if (resized)
    pl_plan_transform_resize (&self->t, w, h);
  /* Until the user pans or zooms, the plan keeps fitting the view. */
  PlScene *scene = _pl_plan_view_scene (self);
  if ((!self->fitted || (resized && self->auto_fit)) && scene != NULL && w > 1 && h > 1)
    pl_plan_view_fit (self);
}

void
pl_plan_view_fit (PlPlanView *self)
{
  PlScene *scene = _pl_plan_view_scene (self);
  if (scene == NULL)
    return;
  pl_plan_transform_resize (&self->t, MAX (gtk_widget_get_width (GTK_WIDGET (self)), 1),
                            MAX (gtk_widget_get_height (GTK_WIDGET (self)), 1));
  PlBox2 box;
  pl_plan_storey_bounds (scene, self->storey, &box);
  if (box.min.x > box.max.x)
    return;
  /* Fit into the band between the controls at the top and the legend at
   * the bottom, then move the centre so the plan sits in that band. */
  double w = self->t.width, h = self->t.height;
  double top = MIN (FIT_TOP, h / 4), bottom = MIN (FIT_BOTTOM, h / 4);
  PlPlanTransform band = self->t;
  pl_plan_transform_resize (&band, w, h - top - bottom);
  pl_plan_transform_fit (&band, &box, FIT_MARGIN);
  PlVec2 c = pl_vec2 ((box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2);
  double band_cy = top + (h - top - bottom) / 2;
  self->t.scale = band.scale;
  self->t.center = pl_vec2 (c.x, c.y + (band_cy - h / 2) / band.scale);
  self->fitted = w > 1;
  self->auto_fit = TRUE;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

const PlPlanTransform *
pl_plan_view_get_transform (PlPlanView *self)
{
  sync_size (self);
  return &self->t;
}

void
_pl_plan_view_zoom_at (PlPlanView *self, double x, double y, double factor)
{
  sync_size (self);
  self->auto_fit = FALSE;
  pl_plan_transform_zoom_at (&self->t, pl_vec2 (x, y), factor);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
_pl_plan_view_pan (PlPlanView *self, double dx, double dy)
{
  self->auto_fit = FALSE;
  pl_plan_transform_pan (&self->t, dx, dy);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

/* ---- results ---- */

/* The culler's set for the 3D view's camera, DV's trace (from dv-object
 * when the method is not DV), and the PVS of the eye's cells. */
static void
ensure_results (PlPlanView *self)
{
  if (!self->stale)
    return;
  self->stale = FALSE;
  PlScene *scene = _pl_plan_view_scene (self);
  PlCuller *culler = self->doc ? pl_document_get_culler (self->doc) : NULL;
  gboolean had_pvs = self->have_pvs;
  self->have_view = FALSE;
  self->have_pvs = FALSE;
  pl_dv_trace_reset (self->trace);
  if (scene == NULL || culler == NULL || self->gl_view == NULL)
    return;
  pl_gl_view_get_view (self->gl_view, &self->view);
  PlCullMethod m = self->overlay == PL_PLAN_OVERLAY_PVS ? PL_CULL_PVS_VFC : self->method;
  self->have_view = pl_culler_run (culler, m, &self->view, &self->set, is_dv (m) ? self->trace : NULL);
  if (self->have_view && !is_dv (m) && self->overlay == PL_PLAN_OVERLAY_DV)
    pl_culler_run (culler, PL_CULL_DV_OBJECT, &self->view, &self->dv_set, self->trace);
  if (self->have_view)
    self->have_pvs = pl_plan_pvs_of_view (pl_document_get_pvs (self->doc), scene, &self->view, &self->pvs_cells,
                                          &self->pvs_objects);

  /* The plan follows the viewer up and down the stairs. This may run while
   * the view is drawn, when widgets must not change: the storey is taken
   * now, the controls catch up from an idle. */
  if (self->have_view && (gint) self->view.storey != self->viewer_storey)
    {
      self->viewer_storey = (gint) self->view.storey;
      PlScene *s = _pl_plan_view_scene (self);
      if (self->view.storey < s->storeys.n && self->view.storey != self->storey)
        {
          self->storey = self->view.storey;
          _pl_plan_view_schedule_sync (self);
        }
    }
  if (had_pvs != self->have_pvs)
    _pl_plan_view_schedule_sync (self);
}

/* The part of the widget the painter must paint: the storey's cells, and
 * around them room for what reaches past them (walls, door leaves swinging
 * outwards, the viewer's sight lines: 2 m or 60 px from an eye inside). A
 * building fitted into the view is a band across it — the department is
 * 45 m by 10 m — so painting only that band keeps the cairo image, its
 * upload and GTK's redraw of it a fraction of the widget on every frame of
 * the tour. The whole widget when zoomed in. */
static graphene_rect_t
painted_area (PlPlanView *self, PlScene *scene, int w, int h)
{
  PlBox2 box;
  pl_plan_storey_bounds (scene, self->storey, &box);
  if (box.min.x > box.max.x)
    return GRAPHENE_RECT_INIT (0, 0, w, h);
  PlVec2 a = pl_plan_transform_to_screen (&self->t, box.min), b = pl_plan_transform_to_screen (&self->t, box.max);
  double margin = MAX (2.0 * self->t.scale, 60.0) + 1.5 * self->t.scale + 8;
  double x0 = MAX (floor (MIN (a.x, b.x) - margin), 0), x1 = MIN (ceil (MAX (a.x, b.x) + margin), w);
  double y0 = MAX (floor (MIN (a.y, b.y) - margin), 0), y1 = MIN (ceil (MAX (a.y, b.y) + margin), h);
  if (x1 <= x0 || y1 <= y0)
    return GRAPHENE_RECT_INIT (0, 0, 1, 1);   /* scrolled off: only the background */
  return GRAPHENE_RECT_INIT ((float) x0, (float) y0, (float) (x1 - x0), (float) (y1 - y0));
}

/* The painter's background around `area` as plain colour nodes: they stay
 * the same from frame to frame, and leaving the area out keeps GSK from
 * filling pixels that the plan's opaque texture covers anyway. */
static void
append_background (PlPlanView *self, GtkSnapshot *snapshot, const graphene_rect_t *area, int w, int h)
{
  const PlRgba *bg = &pl_plan_painter_get_style (self->painter)->background;
  const GdkRGBA color = { bg->r, bg->g, bg->b, bg->a };
  float x0 = area->origin.x, y0 = area->origin.y;
  float x1 = x0 + area->size.width, y1 = y0 + area->size.height;
  graphene_rect_t around[4] = {
    GRAPHENE_RECT_INIT (0, 0, w, y0),                 /* above */
    GRAPHENE_RECT_INIT (0, y1, w, h - y1),            /* below */
    GRAPHENE_RECT_INIT (0, y0, x0, y1 - y0),          /* left */
    GRAPHENE_RECT_INIT (x1, y0, w - x1, y1 - y0),     /* right */
  };
  for (guint k = 0; k < G_N_ELEMENTS (around); k++)
    if (around[k].size.width > 0 && around[k].size.height > 0)
      gtk_snapshot_append_color (snapshot, &color, &around[k]);
}

static void
pl_plan_view_snapshot (GtkWidget *widget, GtkSnapshot *snapshot)
{
  PlPlanView *self = PL_PLAN_VIEW (widget);
  int w = gtk_widget_get_width (widget), h = gtk_widget_get_height (widget);
  PlScene *scene = _pl_plan_view_scene (self);
  if (scene != NULL && w > 0 && h > 0)
    {
      /* The theme may have changed under us; the swatches follow from an idle. */
      if (_pl_plan_view_update_style (self))
        _pl_plan_view_schedule_sync (self);
      sync_size (self);
      ensure_results (self);
      PlPlanFrame *f = &self->last_frame;
      pl_plan_frame_init (f, scene, self->storey);
      f->model = pl_document_get_model (self->doc);
      f->overlay = self->overlay;
      f->selected_object = pl_document_get_selected (self->doc);
      if (self->shown_trace != NULL)
        {
          f->view = &self->shown_view;
          f->set = self->shown_set;
          f->trace = self->shown_trace;
          f->highlight_step = self->shown_step;
          f->overlay = PL_PLAN_OVERLAY_DV;
        }
      else if (self->have_view)
        {
          f->view = &self->view;
          f->set = &self->set;
          f->trace = self->overlay == PL_PLAN_OVERLAY_DV ? self->trace : NULL;
        }
      if (self->have_pvs)
        {
          f->pvs_cells = &self->pvs_cells;
          f->pvs_objects = &self->pvs_objects;
        }
      graphene_rect_t area = painted_area (self, scene, w, h);
      append_background (self, snapshot, &area, w, h);
      gint64 t0 = g_get_monotonic_time ();
      _pl_plan_view_append_plan (self, snapshot, f, &area);
      self->last_draw_us = (double) (g_get_monotonic_time () - t0);
      self->have_last = TRUE;
      self->draw_count++;
      if (self->draw_count % 200 == 1)
        g_debug ("plan of %d×%d drawn in %.0f µs", w, h, self->last_draw_us);
    }
  GTK_WIDGET_CLASS (pl_plan_view_parent_class)->snapshot (widget, snapshot);
}

const PlPlanFrame *
pl_plan_view_get_last_frame (PlPlanView *self, double *draw_us)
{
  if (draw_us)
    *draw_us = self->last_draw_us;
  return self->have_last ? &self->last_frame : NULL;
}

guint pl_plan_view_get_draw_count (PlPlanView *self) { return self->draw_count; }

void
pl_plan_view_show_trace (PlPlanView *self, const PlDvTrace *trace, const PlView *camera, const PlVisibleSet *set,
                         gint step)
{
  self->shown_trace = trace;
  self->shown_set = trace ? set : NULL;
  self->shown_step = trace ? step : -1;
  if (trace && camera)
    self->shown_view = *camera;
  /* Show the storey of the highlighted step (the stairs lead to another). */
  PlScene *scene = _pl_plan_view_scene (self);
  if (trace && scene && step >= 0 && (guint) step < pl_dv_trace_n_steps (trace))
    {
      guint cell = pl_dv_trace_get_step (trace, (guint) step)->cell;
      if (cell < scene->cells.n)
        pl_plan_view_set_storey (self, scene->cells.v[cell].storey);
    }
  else if (trace && camera)
    pl_plan_view_set_storey (self, camera->storey);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

/* ---- document and 3D view ---- */

static void
on_document_changed (PlDocument *doc, guint flags, gpointer changes, gpointer data)
{
  PlPlanView *self = data;
  if (flags & PL_DOCUMENT_SCENE)
    {
      self->fitted = FALSE;
      self->viewer_storey = -1;
      self->storey = 0;
      self->shown_trace = NULL;
      _pl_plan_view_fill_storeys (self);
    }
  _pl_plan_view_invalidate_cache (self);
  _pl_plan_view_invalidate (self);
}

static void
on_selected_notify (GObject *doc, GParamSpec *pspec, gpointer data)
{
  gtk_widget_queue_draw (GTK_WIDGET (data));
}

void
pl_plan_view_set_document (PlPlanView *self, PlDocument *doc)
{
  if (pl_follow (self, (gpointer *) &self->doc, doc, "changed", G_CALLBACK (on_document_changed),
                 "notify::selected", G_CALLBACK (on_selected_notify), NULL))
    on_document_changed (doc, PL_DOCUMENT_SCENE, NULL, self);
}

static void
on_view_changed (PlGlView *gl_view, gpointer data)
{
  _pl_plan_view_invalidate (PL_PLAN_VIEW (data));
}

void
pl_plan_view_set_gl_view (PlPlanView *self, PlGlView *gl_view)
{
  if (pl_follow (self, (gpointer *) &self->gl_view, gl_view, "view-changed", G_CALLBACK (on_view_changed), NULL))
    _pl_plan_view_invalidate (self);
}

void
pl_plan_view_set_method (PlPlanView *self, const char *name)
{
  PlCullMethod m;
  if (name == NULL || !pl_cull_method_from_name (name, &m) || m == self->method)
    return;
  self->method = m;
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_METHOD]);
  _pl_plan_view_invalidate (self);
}

void
pl_plan_view_set_tool (PlPlanView *self, const char *tool)
{
  if (g_strcmp0 (tool, self->tool) == 0)
    return;
  g_free (self->tool);
  self->tool = g_strdup (tool ? tool : "select");
  gtk_widget_set_cursor_from_name (GTK_WIDGET (self), g_strcmp0 (self->tool, "select") == 0 ? NULL : "crosshair");
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_TOOL]);
}

void
pl_plan_view_set_overlay (PlPlanView *self, PlPlanOverlay overlay)
{
  if (overlay == self->overlay)
    return;
  self->overlay = overlay;
  /* Figure 6 needs a PVS: ask for one, as choosing PVS + VFC does. */
  if (overlay == PL_PLAN_OVERLAY_PVS && self->doc && pl_document_get_pvs (self->doc) == NULL)
    pl_document_compute_pvs (self->doc);
  _pl_plan_view_update_legend (self);
  g_object_notify_by_pspec (G_OBJECT (self), props[PROP_OVERLAY]);
  _pl_plan_view_invalidate (self);
}

PlPlanOverlay pl_plan_view_get_overlay (PlPlanView *self) { return self->overlay; }

/* ---- actions ---- */

static void
fit_action (GtkWidget *widget, const char *name, GVariant *param)
{
  pl_plan_view_fit (PL_PLAN_VIEW (widget));
}

static void
zoom_action (GtkWidget *widget, const char *name, GVariant *param)
{
  PlPlanView *self = PL_PLAN_VIEW (widget);
  double factor = g_str_equal (name, "plan.zoom-in") ? 1.25 : 0.8;
  _pl_plan_view_zoom_at (self, gtk_widget_get_width (widget) / 2.0, gtk_widget_get_height (widget) / 2.0, factor);
}

/* ---- object ---- */

static void
pl_plan_view_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  PlPlanView *self = PL_PLAN_VIEW (object);
  switch (prop_id)
    {
    case PROP_METHOD: g_value_set_string (value, pl_cull_method_name (self->method)); break;
    case PROP_TOOL: g_value_set_string (value, self->tool); break;
    case PROP_OVERLAY: g_value_set_string (value, self->overlay == PL_PLAN_OVERLAY_PVS ? "pvs" : "dv"); break;
    case PROP_STOREY: g_value_set_uint (value, self->storey); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_plan_view_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  PlPlanView *self = PL_PLAN_VIEW (object);
  switch (prop_id)
    {
    case PROP_METHOD: pl_plan_view_set_method (self, g_value_get_string (value)); break;
    case PROP_TOOL: pl_plan_view_set_tool (self, g_value_get_string (value)); break;
    case PROP_OVERLAY:
      pl_plan_view_set_overlay (self, g_strcmp0 (g_value_get_string (value), "pvs") == 0 ? PL_PLAN_OVERLAY_PVS
                                                                                      : PL_PLAN_OVERLAY_DV);
      break;
    case PROP_STOREY: pl_plan_view_set_storey (self, g_value_get_uint (value)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
pl_plan_view_root (GtkWidget *widget)
{
  GTK_WIDGET_CLASS (pl_plan_view_parent_class)->root (widget);
  GtkSettings *settings = gtk_widget_get_settings (widget);
  g_signal_connect_object (settings, "notify::gtk-application-prefer-dark-theme", G_CALLBACK (on_settings_notify),
                           widget, 0);
  g_signal_connect_object (settings, "notify::gtk-theme-name", G_CALLBACK (on_settings_notify), widget, 0);
  _pl_plan_view_update_style (PL_PLAN_VIEW (widget));
}

static void
pl_plan_view_dispose (GObject *object)
{
  PlPlanView *self = PL_PLAN_VIEW (object);
  g_clear_handle_id (&self->sync_source, g_source_remove);
  GtkWidget *child;
  while ((child = gtk_widget_get_first_child (GTK_WIDGET (self))) != NULL)
    gtk_widget_unparent (child);
  if (self->doc)
    g_signal_handlers_disconnect_by_data (self->doc, self);
  if (self->gl_view)
    g_signal_handlers_disconnect_by_data (self->gl_view, self);
  g_clear_object (&self->doc);
  g_clear_object (&self->gl_view);
  g_clear_object (&self->storey_names);
  G_OBJECT_CLASS (pl_plan_view_parent_class)->dispose (object);
}

static void
pl_plan_view_finalize (GObject *object)
{
  PlPlanView *self = PL_PLAN_VIEW (object);
  pl_visible_set_clear (&self->set);
  pl_visible_set_clear (&self->dv_set);
  pl_bitset_clear (&self->pvs_cells);
  pl_bitset_clear (&self->pvs_objects);
  pl_dv_trace_free (self->trace);
  _pl_plan_view_clear_cache (self);
  pl_plan_painter_free (self->painter);
  g_free (self->tool);
  G_OBJECT_CLASS (pl_plan_view_parent_class)->finalize (object);
}

static void
pl_plan_view_class_init (PlPlanViewClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = pl_plan_view_dispose;
  object_class->finalize = pl_plan_view_finalize;
  object_class->get_property = pl_plan_view_get_property;
  object_class->set_property = pl_plan_view_set_property;
  widget_class->snapshot = pl_plan_view_snapshot;
  widget_class->root = pl_plan_view_root;

  props[PROP_METHOD] = g_param_spec_string ("method", NULL, NULL, "dv-object",
                                            G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_TOOL] = g_param_spec_string ("tool", NULL, NULL, "select",
                                          G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_OVERLAY] = g_param_spec_string ("overlay", NULL, NULL, "dv",
                                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  props[PROP_STOREY] = g_param_spec_uint ("storey", NULL, NULL, 0, G_MAXUINT, 0,
                                          G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, props);

  gtk_widget_class_install_action (widget_class, "plan.fit", NULL, fit_action);
  gtk_widget_class_install_action (widget_class, "plan.zoom-in", NULL, zoom_action);
  gtk_widget_class_install_action (widget_class, "plan.zoom-out", NULL, zoom_action);
  gtk_widget_class_install_property_action (widget_class, "plan.overlay", "overlay");

  gtk_widget_class_set_layout_manager_type (widget_class, GTK_TYPE_BIN_LAYOUT);
  gtk_widget_class_set_css_name (widget_class, "plplanview");
  gtk_widget_class_set_accessible_role (widget_class, GTK_ACCESSIBLE_ROLE_IMG);
}

static void
pl_plan_view_init (PlPlanView *self)
{
  GtkWidget *widget = GTK_WIDGET (self);
  self->painter = pl_plan_painter_new ();
  self->trace = pl_dv_trace_new ();
  self->method = PL_CULL_DV_OBJECT;
  self->overlay = PL_PLAN_OVERLAY_DV;
  self->tool = g_strdup ("select");
  self->viewer_storey = -1;
  self->shown_step = -1;
  self->drag_object = -1;
  self->press_door = -1;
  self->stale = TRUE;
  _pl_plan_view_init_cache (self);
  pl_plan_transform_init (&self->t, 1, 1);
  gtk_widget_set_focusable (widget, TRUE);
  gtk_widget_set_hexpand (widget, TRUE);
  gtk_widget_set_vexpand (widget, TRUE);
  gtk_widget_set_overflow (widget, GTK_OVERFLOW_HIDDEN);
  gtk_accessible_update_property (GTK_ACCESSIBLE (widget), GTK_ACCESSIBLE_PROPERTY_LABEL, _("Plan view"),
                                  GTK_ACCESSIBLE_PROPERTY_DESCRIPTION,
                                  _("The plan of the storey, coloured by what the culling method draws. Drag to pan, "
                                    "scroll to zoom, click a door to open or close it, drag furniture to move it"), -1);
  _pl_plan_view_build_controls (self);
  _pl_plan_view_init_input (self);
}

GtkWidget *
pl_plan_view_new (void)
{
  return g_object_new (PL_TYPE_PLAN_VIEW, NULL);
}

PlPlanView *
pl_plan_view_attach (PlWindow *window)
{
  PlPlanView *plan = PL_PLAN_VIEW (pl_plan_view_new ());
  pl_plan_view_set_document (plan, pl_window_get_document (window));
  pl_plan_view_set_gl_view (plan, pl_window_get_gl_view (window));
  g_object_bind_property (window, "method", plan, "method", G_BINDING_SYNC_CREATE);
  g_object_bind_property (window, "tool", plan, "tool", G_BINDING_SYNC_CREATE);
  GtkBox *slot = pl_window_get_slot (window, "plan_view_slot");
  gtk_box_append (slot, GTK_WIDGET (plan));
  gtk_widget_set_visible (GTK_WIDGET (slot), TRUE);
  return plan;
}
