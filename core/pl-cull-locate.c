/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-cull"
#include "config.h"

#include <math.h>

#include "pl-geom.h"
#include "pl-cull-private.h"

/* Locating the eye in O(1): a uniform grid of about one bucket per cell over
 * all cells' bounds. Each bucket lists, ascending, the cells (and separately
 * the wall solids) whose bounds overlap it. A point inside an item's bounds
 * falls in a bucket of that item's range because both use the same monotone
 * (clamped) bucket function.
 *
 * Walls. An eye whose plan position lies inside a wall's thickness is behind
 * every (vertical) face of that wall, so with back faces culled the camera
 * sees through the whole wall into every cell along it; this holds for walls
 * of other storeys too, seen down or up a stairwell (it is also what the 2D
 * reference assumes: a solid occludes only through edges that face the eye).
 * Such an eye belongs to every cell of its storey that the wall's solid
 * meets, and the cell-based methods start in all of them; dynamic visibility
 * also crosses such walls of other storeys when it gets there by a stair. */

static inline guint
grid_index (double v, double min, double scale, guint n)
{
  double f = floor ((v - min) * scale);
  if (!(f > 0))
    return 0;
  if (f >= n)
    return n - 1;
  return (guint) f;
}

/* CSR buckets of n boxes (skipping empty ones) on the culler's grid. */
static void
bucket_boxes (const PlCuller *c, const PlBox2 *boxes, guint n, guint **start_out, guint **items_out)
{
  guint nb = c->grid_nx * c->grid_ny;
  guint *start = g_new0 (guint, nb + 1), *items = NULL, *fill = NULL;
  const PlBox2 *g = &c->grid_bounds;
  for (int pass = 0; pass < 2; pass++)
    {
      for (guint i = 0; i < n; i++)
        {
          const PlBox2 *b = &boxes[i];
          if (!(b->min.x <= b->max.x && b->min.y <= b->max.y))
            continue;
          guint x0 = grid_index (b->min.x, g->min.x, c->grid_sx, c->grid_nx);
          guint x1 = grid_index (b->max.x, g->min.x, c->grid_sx, c->grid_nx);
          guint y0 = grid_index (b->min.y, g->min.y, c->grid_sy, c->grid_ny);
          guint y1 = grid_index (b->max.y, g->min.y, c->grid_sy, c->grid_ny);
          for (guint y = y0; y <= y1; y++)
            for (guint x = x0; x <= x1; x++)
              {
                guint k = y * c->grid_nx + x;
                if (pass == 0)
                  start[k + 1]++;
                else
                  items[fill[k]++] = i;
              }
        }
      if (pass == 0)
        {
          for (guint k = 0; k < nb; k++)
            start[k + 1] += start[k];
          items = g_new (guint, MAX (start[nb], 1u));
          fill = g_memdup2 (start, (nb + 1) * sizeof (guint));
        }
    }
  g_free (fill);
  *start_out = start;
  *items_out = items;
}

static inline guint
bucket_of (const PlCuller *c, PlVec2 q)
{
  const PlBox2 *g = &c->grid_bounds;
  return grid_index (q.y, g->min.y, c->grid_sy, c->grid_ny) * c->grid_nx +
         grid_index (q.x, g->min.x, c->grid_sx, c->grid_nx);
}

/* TRUE when the closed convex CCW polygons p and q share a point: they are
 * disjoint exactly when all of one lies strictly outside an edge line of the
 * other. Exact. */
static gboolean
convex_meet_closed (const PlVec2 *p, guint np, const PlVec2 *q, guint nq)
{
  for (int side = 0; side < 2; side++)
    {
      const PlVec2 *a = side ? q : p, *b = side ? p : q;
      guint na = side ? nq : np, nb = side ? np : nq;
      for (guint i = 0; i < na; i++)
        {
          PlVec2 e0 = a[i], e1 = a[(i + 1) % na];
          guint k = 0;
          while (k < nb && pl_orient2d (e0, e1, b[k]) < 0)
            k++;
          if (k == nb)
            return FALSE;
        }
    }
  return TRUE;
}

/* The enlarged solid of a wall as a CCW rectangle. */
static void
wall_rect (const PlCullWall *w, PlVec2 r[4])
{
  PlVec2 n = pl_vec2 (-w->dir.y * w->half, w->dir.x * w->half);
  PlVec2 a = pl_vec2_sub (w->a, pl_vec2_scale (w->dir, w->slack));
  PlVec2 b = pl_vec2_add (w->a, pl_vec2_scale (w->dir, w->len + w->slack));
  r[0] = pl_vec2_sub (a, n);
  r[1] = pl_vec2_sub (b, n);
  r[2] = pl_vec2_add (b, n);
  r[3] = pl_vec2_add (a, n);
}

void
_pl_culler_build_locate (PlCuller *c)
{
  const PlScene *s = c->scene;
  guint nc = s->cells.n;
  PlBox2 all = pl_box2_empty ();
  g_autofree PlBox2 *boxes = g_new (PlBox2, MAX (MAX (nc, s->walls.n), 1u));
  for (guint i = 0; i < nc; i++)
    {
      boxes[i] = s->cells.v[i].polygon.n > 0 ? s->cells.v[i].bounds : pl_box2_empty ();
      if (s->cells.v[i].polygon.n > 0)
        {
          pl_box2_add (&all, boxes[i].min);
          pl_box2_add (&all, boxes[i].max);
        }
    }
  if (nc == 0 || all.min.x > all.max.x)
    all = (PlBox2) { { 0, 0 }, { 1, 1 } };
  double w = MAX (all.max.x - all.min.x, 1e-9), h = MAX (all.max.y - all.min.y, 1e-9);
  double side = sqrt (w * h / MAX (nc, 1u));
  c->grid_nx = CLAMP ((guint) ceil (w / side), 1u, 4096u);
  c->grid_ny = CLAMP ((guint) ceil (h / side), 1u, 4096u);
  c->grid_bounds = all;
  c->grid_sx = c->grid_nx / w;
  c->grid_sy = c->grid_ny / h;
  bucket_boxes (c, boxes, nc, &c->grid_start, &c->grid_items);

  /* Wall solids, enlarged by 1e-9 of the coordinates' magnitude (plus 1e-9
   * m) so that an eye on a solid's face counts as inside: the visible side. */
  c->n_walls = s->walls.n;
  c->walls = g_new0 (PlCullWall, MAX (c->n_walls, 1u));
  for (guint i = 0; i < c->n_walls; i++)
    {
      const PlWall *wl = &s->walls.v[i];
      PlCullWall *cw = &c->walls[i];
      PlVec2 d = pl_vec2_sub (wl->b, wl->a);
      double len = sqrt (pl_vec2_dot (d, d));
      double mag = MAX (MAX (fabs (wl->a.x), fabs (wl->a.y)), MAX (fabs (wl->b.x), fabs (wl->b.y)));
      cw->storey = wl->storey;
      cw->a = wl->a;
      cw->len = len;
      cw->slack = 1e-9 * (1 + mag);
      cw->half = MAX (wl->thickness, 0) / 2 + cw->slack;
      cw->dir = len > 0 ? pl_vec2_scale (d, 1 / len) : pl_vec2 (1, 0);
      boxes[i] = pl_box2_empty ();
      if (!isfinite (len) || !isfinite (cw->half))
        continue;
      PlVec2 r[4];
      wall_rect (cw, r);
      for (guint k = 0; k < 4; k++)
        pl_box2_add (&boxes[i], r[k]);
    }
  bucket_boxes (c, boxes, c->n_walls, &c->wall_grid_start, &c->wall_grid_items);

  /* The cells each solid meets, found through the cell buckets it covers. */
  c->wall_cell_start = g_new0 (guint, c->n_walls + 1);
  PL_ARRAY (guint) list = { 0 };
  g_autofree guint *mark = g_new0 (guint, MAX (nc, 1u));
  for (guint i = 0; i < c->n_walls; i++)
    {
      const PlBox2 *b = &boxes[i];
      if (b->min.x <= b->max.x)
        {
          PlVec2 r[4];
          wall_rect (&c->walls[i], r);
          const PlBox2 *g = &c->grid_bounds;
          guint x0 = grid_index (b->min.x, g->min.x, c->grid_sx, c->grid_nx);
          guint x1 = grid_index (b->max.x, g->min.x, c->grid_sx, c->grid_nx);
          guint y0 = grid_index (b->min.y, g->min.y, c->grid_sy, c->grid_ny);
          guint y1 = grid_index (b->max.y, g->min.y, c->grid_sy, c->grid_ny);
          guint first = list.n;
          for (guint y = y0; y <= y1; y++)
            for (guint x = x0; x <= x1; x++)
              {
                guint k = y * c->grid_nx + x;
                for (guint j = c->grid_start[k]; j < c->grid_start[k + 1]; j++)
                  {
                    guint cell = c->grid_items[j];
                    const PlCell *cl = &s->cells.v[cell];
                    if (mark[cell] == i + 1 || cl->storey != c->walls[i].storey ||
                        !pl_box2_overlaps (&cl->bounds, b))
                      continue;
                    mark[cell] = i + 1;
                    if (convex_meet_closed (cl->polygon.v, cl->polygon.n, r, 4))
                      PL_ARRAY_APPEND (list, cell);
                  }
              }
          /* Ascending, so that start cells never depend on bucket order. */
          for (guint p = first + 1; p < list.n; p++)
            for (guint q = p; q > first && list.v[q - 1] > list.v[q]; q--)
              {
                guint t = list.v[q];
                list.v[q] = list.v[q - 1];
                list.v[q - 1] = t;
              }
        }
      c->wall_cell_start[i + 1] = list.n;
    }
  c->wall_cells = list.v ? list.v : g_new (guint, 1);
}

guint
_pl_culler_locate (PlCuller *c, guint storey, PlVec2 q, guint *cells)
{
  return _pl_culler_locate_max (c, storey, q, cells, G_MAXUINT);
}

guint
_pl_culler_locate_max (PlCuller *c, guint storey, PlVec2 q, guint *cells, guint max)
{
  const PlScene *s = c->scene;
  if (!isfinite (q.x) || !isfinite (q.y) || s->cells.n == 0)
    return 0;
  const PlBox2 *g = &c->grid_bounds;
  if (q.x < g->min.x || q.x > g->max.x || q.y < g->min.y || q.y > g->max.y)
    return 0;
  guint k = bucket_of (c, q), n = 0;
  for (guint j = c->grid_start[k]; j < c->grid_start[k + 1] && n < max; j++)
    {
      guint i = c->grid_items[j];
      const PlCell *cell = &s->cells.v[i];
      if (cell->storey != storey || q.x < cell->bounds.min.x || q.x > cell->bounds.max.x ||
          q.y < cell->bounds.min.y || q.y > cell->bounds.max.y)
        continue;
      if (pl_convex_contains (cell->polygon.v, cell->polygon.n, q) >= 0)
        cells[n++] = i;
    }
  return n;
}

/* Inside the enlarged solid; the rounding of the two products is far below
 * the slack. */
static inline gboolean
in_wall (const PlCullWall *w, PlVec2 q)
{
  PlVec2 r = pl_vec2_sub (q, w->a);
  double u = pl_vec2_dot (r, w->dir), v = pl_vec2_cross (w->dir, r);
  return u >= -w->slack && u <= w->len + w->slack && fabs (v) <= w->half;
}

gboolean
_pl_culler_wall_meets (const PlCuller *c, guint wall, guint cell)
{
  for (guint m = c->wall_cell_start[wall]; m < c->wall_cell_start[wall + 1]; m++)
    if (c->wall_cells[m] == cell)
      return TRUE;
  return FALSE;
}

guint
_pl_culler_eye_cells (PlCuller *c, const PlView *view, gboolean all_storeys, guint *cells)
{
  PlVec2 q = pl_vec2 (view->eye.x, view->eye.y);
  c->eye_walls.n = 0;
  guint n = _pl_culler_locate (c, view->storey, q, cells);
  if (n == 0)
    return 0;
  guint k = bucket_of (c, q), located = n;
  for (guint j = c->wall_grid_start[k]; j < c->wall_grid_start[k + 1]; j++)
    {
      guint wi = c->wall_grid_items[j];
      const PlCullWall *w = &c->walls[wi];
      if (!in_wall (w, q))
        continue;
      PL_ARRAY_APPEND (c->eye_walls, wi);
      if (w->storey != view->storey && !all_storeys)
        continue;
      for (guint m = c->wall_cell_start[wi]; m < c->wall_cell_start[wi + 1]; m++)
        {
          guint cell = c->wall_cells[m], e = 0;
          while (e < n && cells[e] != cell)
            e++;
          if (e == n)
            cells[n++] = cell;
        }
    }
  /* Keep the located cells first, the walls' neighbours after, each ascending. */
  for (guint p = located + 1; p < n; p++)
    for (guint r = p; r > located && cells[r - 1] > cells[r]; r--)
      {
        guint t = cells[r];
        cells[r] = cells[r - 1];
        cells[r - 1] = t;
      }
  return n;
}
