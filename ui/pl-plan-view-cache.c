/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-view-cache.c: the plan view's picture, one image a frame.
 *
 * Most of the plan changes only with the scene, the storey, the zoom, the
 * theme or the culling marks of its cells and furniture; only the sight
 * (DV's wedges or the frustum) and the viewer change on every frame of a
 * walk. So the painter's layers are kept in two images — below the sight:
 * the background and the cells by culling state; above it: portals, walls,
 * doors, furniture by culling state, the selection and the names — each
 * repainted only when what it shows changed (a key of everything it was
 * drawn from, the marks included). A frame copies the lower image, paints
 * the sight over it, composites the upper image and paints the viewer,
 * all with cairo on the CPU into one image that is all GTK gets: one
 * opaque texture for its GL renderer to upload and draw, or one cairo node
 * for its cairo renderer to paint (pl-frame-ring.h), where a recorded
 * cairo node would have had GTK replay the whole painter and a stack of
 * textures would have had the GL renderer blend every layer (on a software
 * GL, as under Xvfb, every pixel filled costs).
 *
 * The frame images come from a ring, so no frame allocates (and
 * page-faults) a fresh one. With caching off, or while teaching mode
 * highlights a step, every layer is painted for every frame into the same
 * kind of image. */
#define G_LOG_DOMAIN "pl-plan-view"
#include "config.h"

#include <string.h>

#include "pl-plan-view-private.h"

/* ---- the cached layers ---- */

/* TRUE when `layer` was drawn for exactly this frame, area and marks. */
static gboolean
layer_current (const PlPlanLayerCache *layer, const PlPlanFrame *f, const PlPlanTransform *t,
               const PlPlanStyle *style, const cairo_rectangle_int_t *area, int scale, const GByteArray *marks,
               gint selected)
{
  return layer->surface != NULL && layer->scene == f->scene && layer->revision == f->scene->revision &&
         layer->storey == f->storey && layer->show == f->show && layer->selected == selected &&
         layer->scale == scale && memcmp (&layer->area, area, sizeof *area) == 0 &&
         memcmp (&layer->t, t, sizeof *t) == 0 && memcmp (&layer->style, style, sizeof *style) == 0 &&
         layer->marks->len == marks->len && memcmp (layer->marks->data, marks->data, marks->len) == 0;
}

/* Repaints `layer` (the painter's `layers` of `f`) when its key changed. The
 * lower layer is opaque (it paints the background); the upper one starts
 * transparent. */
static void
layer_ensure (PlPlanView *self, PlPlanLayerCache *layer, const PlPlanFrame *f, PlPlanLayers layers,
              const cairo_rectangle_int_t *area, int scale, const GByteArray *marks, gint selected)
{
  const PlPlanStyle *style = pl_plan_painter_get_style (self->painter);
  if (layer_current (layer, f, &self->t, style, area, scale, marks, selected))
    return;
  int w = area->width * scale, h = area->height * scale;
  if (layer->surface == NULL || cairo_image_surface_get_width (layer->surface) != w ||
      cairo_image_surface_get_height (layer->surface) != h)
    {
      g_clear_pointer (&layer->surface, cairo_surface_destroy);
      layer->surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, w, h);
      cairo_surface_set_device_scale (layer->surface, scale, scale);
    }
  cairo_t *cr = cairo_create (layer->surface);
  if (!(layers & PL_PLAN_LAYER_CELLS))
    {
      cairo_set_operator (cr, CAIRO_OPERATOR_CLEAR);
      cairo_paint (cr);
      cairo_set_operator (cr, CAIRO_OPERATOR_OVER);
    }
  cairo_translate (cr, -area->x, -area->y);
  pl_plan_painter_draw_layers (self->painter, cr, &self->t, f, layers);
  cairo_destroy (cr);
  cairo_surface_flush (layer->surface);

  layer->scene = f->scene;
  layer->revision = f->scene->revision;
  layer->storey = f->storey;
  layer->show = f->show;
  layer->selected = selected;
  layer->scale = scale;
  layer->area = *area;
  layer->t = self->t;
  layer->style = *style;
  g_byte_array_set_size (layer->marks, 0);
  g_byte_array_append (layer->marks, marks->data, marks->len);
  layer->builds++;
}

/* The culling marks a layer shows: one byte per cell (lower layer) or per
 * object (upper), 0xff for those of other storeys. */
static void
collect_marks (GByteArray *out, const PlPlanFrame *f, gboolean objects)
{
  const PlScene *s = f->scene;
  guint n = objects ? s->objects.n : s->cells.n;
  g_byte_array_set_size (out, n);
  for (guint i = 0; i < n; i++)
    {
      guint storey = objects ? s->objects.v[i].storey : s->cells.v[i].storey;
      out->data[i] = storey != f->storey ? 0xff
                     : (guint8) (objects ? pl_plan_object_mark (f, i) : pl_plan_cell_mark (f, i));
    }
}

static void
layer_clear (PlPlanLayerCache *layer)
{
  g_clear_pointer (&layer->surface, cairo_surface_destroy);
  g_clear_pointer (&layer->marks, g_byte_array_unref);
}

void
_pl_plan_view_init_cache (PlPlanView *self)
{
  self->cache.enabled = TRUE;
  self->cache.ring = pl_frame_ring_new ();
  self->cache.under.marks = g_byte_array_new ();
  self->cache.over.marks = g_byte_array_new ();
  self->cache.scratch = g_byte_array_new ();
}

void
_pl_plan_view_clear_cache (PlPlanView *self)
{
  layer_clear (&self->cache.under);
  layer_clear (&self->cache.over);
  g_clear_pointer (&self->cache.scratch, g_byte_array_unref);
  g_clear_pointer (&self->cache.ring, pl_frame_ring_free);
}

void
_pl_plan_view_invalidate_cache (PlPlanView *self)
{
  /* A scene replaced by another at the same address would match the key. */
  self->cache.under.scene = NULL;
  self->cache.over.scene = NULL;
}

/* ---- the frame ---- */

void
_pl_plan_view_append_plan (PlPlanView *self, GtkSnapshot *snapshot, const PlPlanFrame *f,
                           const graphene_rect_t *rect)
{
  int scale = MAX (gtk_widget_get_scale_factor (GTK_WIDGET (self)), 1);
  cairo_rectangle_int_t area = { (int) rect->origin.x, (int) rect->origin.y, (int) rect->size.width,
                                 (int) rect->size.height };
  if (area.width <= 0 || area.height <= 0)
    return;

  /* Teaching mode's highlight is drawn between the furniture and the
   * names: that frame is painted whole. */
  gboolean cached = self->cache.enabled && f->highlight_step < 0;
  if (cached)
    {
      collect_marks (self->cache.scratch, f, FALSE);
      layer_ensure (self, &self->cache.under, f, PL_PLAN_LAYER_CELLS, &area, scale, self->cache.scratch, -1);
      collect_marks (self->cache.scratch, f, TRUE);
      layer_ensure (self, &self->cache.over, f, PL_PLAN_LAYER_BUILT | PL_PLAN_LAYER_MARKS, &area, scale,
                    self->cache.scratch, f->selected_object);
    }

  cairo_surface_t *target = pl_frame_ring_next (self->cache.ring, area.width, area.height, scale);
  cairo_t *cr = cairo_create (target);
  cairo_translate (cr, -area.x, -area.y);
  if (cached)
    {
      cairo_set_operator (cr, CAIRO_OPERATOR_SOURCE);
      cairo_set_source_surface (cr, self->cache.under.surface, area.x, area.y);
      cairo_paint (cr);
      cairo_set_operator (cr, CAIRO_OPERATOR_OVER);
      pl_plan_painter_draw_layers (self->painter, cr, &self->t, f, PL_PLAN_LAYER_SIGHT);
      cairo_set_source_surface (cr, self->cache.over.surface, area.x, area.y);
      cairo_paint (cr);
      pl_plan_painter_draw_layers (self->painter, cr, &self->t, f, PL_PLAN_LAYER_VIEWER);
    }
  else
    pl_plan_painter_draw_layers (self->painter, cr, &self->t, f, PL_PLAN_LAYERS_ALL);
  cairo_destroy (cr);
  pl_frame_ring_append (target, snapshot, rect, pl_widget_drawn_in_software (GTK_WIDGET (self)));
}

void
pl_plan_view_set_caching (PlPlanView *self, gboolean caching)
{
  g_return_if_fail (PL_IS_PLAN_VIEW (self));
  self->cache.enabled = !!caching;
  if (!caching)
    {
      g_clear_pointer (&self->cache.under.surface, cairo_surface_destroy);
      g_clear_pointer (&self->cache.over.surface, cairo_surface_destroy);
    }
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
pl_plan_view_get_cache_builds (PlPlanView *self, guint *lower, guint *upper)
{
  g_return_if_fail (PL_IS_PLAN_VIEW (self));
  if (lower)
    *lower = self->cache.under.builds;
  if (upper)
    *upper = self->cache.over.builds;
}
