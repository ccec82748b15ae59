/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-transform.c: the plan view's screen ↔ world mapping, and the
 * helpers that draw nothing: styles, frames, culling marks, the PVS of the
 * eye's cells. */
#define G_LOG_DOMAIN "pl-draw"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-plan-painter.h"
#include "pl-geom.h"

void
pl_plan_transform_init (PlPlanTransform *t, double width, double height)
{
  t->center = pl_vec2 (0, 0);
  t->scale = 20;
  t->width = MAX (width, 1);
  t->height = MAX (height, 1);
}

void
pl_plan_transform_resize (PlPlanTransform *t, double width, double height)
{
  t->width = MAX (width, 1);
  t->height = MAX (height, 1);
}

void
pl_plan_transform_fit (PlPlanTransform *t, const PlBox2 *box, double margin)
{
  if (box->min.x > box->max.x || box->min.y > box->max.y)
    return;
  t->center = pl_vec2 ((box->min.x + box->max.x) / 2, (box->min.y + box->max.y) / 2);
  double w = box->max.x - box->min.x, h = box->max.y - box->min.y;
  /* Never let the margins eat the whole viewport. */
  double aw = MAX (t->width - 2 * margin, t->width / 4), ah = MAX (t->height - 2 * margin, t->height / 4);
  double s = G_MAXDOUBLE;
  if (w > 0)
    s = aw / w;
  if (h > 0)
    s = MIN (s, ah / h);
  if (s < G_MAXDOUBLE)
    t->scale = CLAMP (s, PL_PLAN_MIN_SCALE, PL_PLAN_MAX_SCALE);
}

PlVec2
pl_plan_transform_to_screen (const PlPlanTransform *t, PlVec2 p)
{
  return pl_vec2 (t->width / 2 + (p.x - t->center.x) * t->scale,
                  t->height / 2 - (p.y - t->center.y) * t->scale);
}

PlVec2
pl_plan_transform_to_world (const PlPlanTransform *t, PlVec2 s)
{
  return pl_vec2 (t->center.x + (s.x - t->width / 2) / t->scale,
                  t->center.y - (s.y - t->height / 2) / t->scale);
}

void
pl_plan_transform_zoom_at (PlPlanTransform *t, PlVec2 anchor, double factor)
{
  if (!(factor > 0) || !isfinite (factor))
    return;
  PlVec2 w = pl_plan_transform_to_world (t, anchor);
  t->scale = CLAMP (t->scale * factor, PL_PLAN_MIN_SCALE, PL_PLAN_MAX_SCALE);
  /* Solve for the centre that puts w back under the anchor. */
  t->center = pl_vec2 (w.x - (anchor.x - t->width / 2) / t->scale,
                       w.y + (anchor.y - t->height / 2) / t->scale);
}

void
pl_plan_transform_pan (PlPlanTransform *t, double dx, double dy)
{
  t->center.x -= dx / t->scale;
  t->center.y += dy / t->scale;
}

void
pl_plan_transform_world_box (const PlPlanTransform *t, PlBox2 *out)
{
  PlVec2 a = pl_plan_transform_to_world (t, pl_vec2 (0, t->height));
  PlVec2 b = pl_plan_transform_to_world (t, pl_vec2 (t->width, 0));
  out->min = a;
  out->max = b;
}

void
pl_plan_transform_apply (const PlPlanTransform *t, cairo_t *cr)
{
  cairo_matrix_t m;
  cairo_matrix_init (&m, t->scale, 0, 0, -t->scale,
                     t->width / 2 - t->center.x * t->scale,
                     t->height / 2 + t->center.y * t->scale);
  cairo_transform (cr, &m);
}

/* ---- styles ---- */

#define rgba pl_rgba_from_hex

/* The colours come from the GNOME palette: green for what is drawn, yellow
 * for what only the PVS keeps, grey for what is culled, blue for sight. */
void
pl_plan_style_init (PlPlanStyle *s, gboolean dark)
{
  if (!dark)
    {
      s->background = rgba (0xdeddda, 1);
      s->cell_neutral = rgba (0xffffff, 1);
      s->cell_visible = rgba (0xd5f5dd, 1);
      s->cell_pvs = rgba (0xfcefb4, 1);
      s->cell_culled = rgba (0xf2f2f0, 1);
      s->cell_outline = rgba (0x9a9996, 0.6);
      s->stair_hatch = rgba (0x77767b, 0.5);
      s->wall = rgba (0x3d3846, 1);
      s->window = rgba (0x62a0ea, 1);
      s->door_leaf = rgba (0x5e5c64, 1);
      s->door_closed = rgba (0xc01c28, 1);
      s->door_arc = rgba (0x77767b, 0.9);
      s->portal_open = rgba (0x3584e4, 0.8);
      s->portal_blocked = rgba (0xe01b24, 0.8);
      s->object_neutral = rgba (0xc0bfbc, 1);
      s->object_visible = rgba (0x2ec27e, 1);
      s->object_pvs = rgba (0xf5c211, 1);
      s->object_culled = rgba (0xc0bfbc, 1);
      s->object_outline = rgba (0x241f31, 0.55);
      s->wedge = rgba (0x3584e4, 0.18);
      s->wedge_edge = rgba (0x1c71d8, 0.7);
      s->frustum = rgba (0x3584e4, 0.14);
      s->highlight = rgba (0xff7800, 1);
      s->selection = rgba (0x1c71d8, 1);
      s->viewer = rgba (0x1a5fb4, 1);
      s->label = rgba (0x241f31, 0.75);
    }
  else
    {
      s->background = rgba (0x1e1e1e, 1);
      s->cell_neutral = rgba (0x3d3846, 1);
      s->cell_visible = rgba (0x1f4a30, 1);
      s->cell_pvs = rgba (0x574a12, 1);
      s->cell_culled = rgba (0x303030, 1);
      s->cell_outline = rgba (0x77767b, 0.6);
      s->stair_hatch = rgba (0x9a9996, 0.5);
      s->wall = rgba (0xdeddda, 1);
      s->window = rgba (0x99c1f1, 1);
      s->door_leaf = rgba (0xc0bfbc, 1);
      s->door_closed = rgba (0xf66151, 1);
      s->door_arc = rgba (0x9a9996, 0.9);
      s->portal_open = rgba (0x62a0ea, 0.8);
      s->portal_blocked = rgba (0xf66151, 0.8);
      s->object_neutral = rgba (0x77767b, 1);
      s->object_visible = rgba (0x33d17a, 1);
      s->object_pvs = rgba (0xf6d32d, 1);
      s->object_culled = rgba (0x5e5c64, 1);
      s->object_outline = rgba (0x000000, 0.6);
      s->wedge = rgba (0x62a0ea, 0.22);
      s->wedge_edge = rgba (0x99c1f1, 0.7);
      s->frustum = rgba (0x62a0ea, 0.16);
      s->highlight = rgba (0xffa348, 1);
      s->selection = rgba (0x99c1f1, 1);
      s->viewer = rgba (0x99c1f1, 1);
      s->label = rgba (0xffffff, 0.75);
    }
}

/* ---- frames and marks ---- */

void
pl_plan_frame_init (PlPlanFrame *f, const PlScene *scene, guint storey)
{
  memset (f, 0, sizeof *f);
  f->scene = scene;
  f->storey = storey;
  f->highlight_step = -1;
  f->selected_object = -1;
  f->overlay = PL_PLAN_OVERLAY_DV;
  f->show = PL_PLAN_SHOW_DEFAULT;
}

static gboolean
bit_ok (const PlBitset *b, guint n)
{
  return b != NULL && b->words != NULL && b->n_bits == n;
}

PlPlanMark
pl_plan_cell_mark (const PlPlanFrame *f, guint cell)
{
  guint n = f->scene->cells.n;
  if (f->set == NULL || !bit_ok (&f->set->cells, n) || cell >= n)
    return PL_PLAN_MARK_NEUTRAL;
  if (pl_bitset_get (&f->set->cells, cell))
    return PL_PLAN_MARK_VISIBLE;
  if (bit_ok (f->pvs_cells, n) && pl_bitset_get (f->pvs_cells, cell))
    return PL_PLAN_MARK_PVS;
  return PL_PLAN_MARK_CULLED;
}

/* TRUE when a polygon-level set lists a triangle of `object`. The object's
 * triangles are one contiguous range, so this is a range test per id. */
static gboolean
object_has_polygons (const PlPlanFrame *f, guint object)
{
  const PlModel *m = f->model;
  if (m == NULL || object >= m->n_objects)
    return FALSE;
  PlRange r = m->object_tris[object];
  for (guint i = 0; i < f->set->polygons.n; i++)
    if (f->set->polygons.v[i] - r.first < r.count)
      return TRUE;
  return FALSE;
}

PlPlanMark
pl_plan_object_mark (const PlPlanFrame *f, guint object)
{
  guint n = f->scene->objects.n;
  if (f->set == NULL || !bit_ok (&f->set->objects, n) || object >= n)
    return PL_PLAN_MARK_NEUTRAL;
  if (pl_bitset_get (&f->set->objects, object) || (f->set->polygon_level && object_has_polygons (f, object)))
    return PL_PLAN_MARK_VISIBLE;
  if (bit_ok (f->pvs_objects, n) && pl_bitset_get (f->pvs_objects, object))
    return PL_PLAN_MARK_PVS;
  return PL_PLAN_MARK_CULLED;
}

static void
fit_bitset (PlBitset *b, guint n)
{
  if (b->words == NULL || b->n_bits != n)
    {
      pl_bitset_clear (b);
      pl_bitset_init (b, n);
    }
  else
    pl_bitset_reset (b);
}

gboolean
pl_plan_pvs_of_view (const PlPvs *pvs, const PlScene *scene, const PlView *view,
                     PlBitset *cells, PlBitset *objects)
{
  fit_bitset (cells, scene->cells.n);
  fit_bitset (objects, scene->objects.n);
  if (pvs == NULL || view == NULL || scene->cells.n == 0 ||
      pl_pvs_cells (pvs, 0)->n_bits != scene->cells.n || pl_pvs_objects (pvs, 0)->n_bits != scene->objects.n)
    return FALSE;
  guint found[16];
  guint n = pl_scene_locate (scene, view->storey, pl_vec2 (view->eye.x, view->eye.y), found, G_N_ELEMENTS (found));
  for (guint k = 0; k < n; k++)
    {
      const PlBitset *c = pl_pvs_cells (pvs, found[k]), *o = pl_pvs_objects (pvs, found[k]);
      for (guint i = pl_bitset_next_set (c, 0); i < c->n_bits; i = pl_bitset_next_set (c, i + 1))
        pl_bitset_set (cells, i);
      for (guint i = pl_bitset_next_set (o, 0); i < o->n_bits; i = pl_bitset_next_set (o, i + 1))
        pl_bitset_set (objects, i);
    }
  return n > 0;
}

void
pl_plan_storey_bounds (const PlScene *scene, guint storey, PlBox2 *out)
{
  *out = pl_box2_empty ();
  for (guint i = 0; i < scene->cells.n; i++)
    if (scene->cells.v[i].storey == storey)
      for (guint k = 0; k < scene->cells.v[i].polygon.n; k++)
        pl_box2_add (out, scene->cells.v[i].polygon.v[k]);
}
