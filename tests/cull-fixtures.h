/* SPDX-License-Identifier: GPL-3.0-or-later */
/* cull-fixtures.h: hand-built and random scenes for the culling tests, and a
 * brute-force ray sampler that says what dynamic visibility must not cull.
 *
 * The sampler follows one ray in the plan: it starts in every cell containing
 * the eye and passes from a cell to its neighbour whenever the ray (the
 * segment from the eye to a far point) meets a passable portal of the cell
 * (a stair portal: the lower cell's polygon). Inside a convex cell a ray
 * meets the boundary only where it enters and where it leaves, so every cell
 * it claims is one the ray really reaches through open portals; an object is
 * claimed when it belongs to a claimed cell and the ray meets its footprint.
 * Dynamic visibility must accept every claim: its wedge in a cell contains
 * every ray that reaches the cell. All tests are exact (pl-geom.h). */
#pragma once

#include <math.h>

#include "pl-geom.h"
#include "pl-scene.h"
#include "pl-catalog.h"
#include "pl-cull.h"

static inline guint
fx_rect (PlScene *s, guint storey, double x0, double y0, double x1, double y1)
{
  const PlVec2 p[4] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  return pl_scene_add_cell (s, "cell", PL_CELL_ROOM, storey, p, 4);
}

/* A wall from a to b with one opening at `offset` (width `width`), and the
 * portal through it between cells c0 and c1. Returns the portal. */
static inline guint
fx_door (PlScene *s, guint storey, PlVec2 a, PlVec2 b, double offset, double width,
         gboolean open, guint c0, guint c1)
{
  guint wall = pl_scene_add_wall (s, storey, a, b, 0.1, 3);
  PlOpening op = { PL_OPENING_DOOR, wall, offset, width, 0, 2.1, open, PL_HINGE_START, 1 };
  guint o = pl_scene_add_opening (s, &op);
  PlVec2 pa, pb;
  pl_scene_opening_segment (s, o, &pa, &pb);
  return pl_scene_add_portal (s, PL_PORTAL_DOOR, c0, c1, pa, pb, (gint) o);
}

static inline guint
fx_object (PlScene *s, const char *type, guint storey, double x, double y, double z, double yaw)
{
  guint t;
  g_assert_true (pl_catalog_lookup (s->catalog, type, &t));
  return pl_scene_add_object (s, t, storey, pl_vec3 (x, y, z), yaw, pl_vec3 (1, 1, 1));
}

static inline PlView
fx_view (double x, double y, double yaw, double fov_deg)
{
  PlView v = { pl_vec3 (x, y, 1.6), yaw, 0, fov_deg * G_PI / 180, 1.25, 0.05, 200, 0 };
  return v;
}

typedef struct {
  guint    nx, ny;
  double   w, h;           /* room size */
  double   ox, oy;         /* offset of the whole plan */
  double   p_open;         /* an interior edge is an open boundary (no wall) */
  double   p_door;         /* ... else a wall with a door (else a window, else solid) */
  double   p_window;
  double   p_door_open;
  double   tiny_width;     /* > 0: door width used for one door in ten */
  guint    objects_per_room;
  guint32  seed;
} FxGridSpec;

/* One interior edge from a to b between cells c0 and c1. */
static inline void
fx_grid_edge (PlScene *s, GRand *rng, const FxGridSpec *g, PlVec2 a, PlVec2 b, guint c0, guint c1,
              double len)
{
  double r = g_rand_double (rng);
  if (r < g->p_open)
    {
      pl_scene_add_portal (s, PL_PORTAL_OPEN, c0, c1, a, b, -1);
      return;
    }
  r = g_rand_double (rng);
  if (r < g->p_door + g->p_window)
    {
      double width = MIN (len * 0.8, g_rand_double_range (rng, 0.6, 1.2));
      if (g->tiny_width > 0 && g_rand_int_range (rng, 0, 10) == 0)
        width = g->tiny_width;
      double off = g_rand_double_range (rng, 0.05, len - width - 0.05);
      guint wall = pl_scene_add_wall (s, 0, a, b, 0.1, 3);
      gboolean door = r < g->p_door;
      PlOpening op = { door ? PL_OPENING_DOOR : PL_OPENING_WINDOW, wall, off, width,
                       door ? 0 : 0.9, 2.1, door && g_rand_double (rng) < g->p_door_open,
                       PL_HINGE_START, 1 };
      guint o = pl_scene_add_opening (s, &op);
      PlVec2 pa, pb;
      pl_scene_opening_segment (s, o, &pa, &pb);
      pl_scene_add_portal (s, door ? PL_PORTAL_DOOR : PL_PORTAL_WINDOW, c0, c1, pa, pb, (gint) o);
      return;
    }
  pl_scene_add_wall (s, 0, a, b, 0.1, 3);
}

static const char *const fx_types[] = { "desk", "chair", "plant", "bookshelf", "filing-cabinet",
                                        "office-chair", "bin", "computer" };

/* A finished nx × ny grid of rooms (cell (i, j) is index j * nx + i) with
 * random boundaries and furniture. */
static inline PlScene *
fx_grid_scene (const FxGridSpec *g, PlCatalog *catalog)
{
  PlScene *s = pl_scene_new (catalog);
  g_autoptr (GRand) rng = g_rand_new_with_seed (g->seed);
  pl_scene_add_storey (s, "ground", 0, 3);
  for (guint j = 0; j < g->ny; j++)
    for (guint i = 0; i < g->nx; i++)
      fx_rect (s, 0, g->ox + i * g->w, g->oy + j * g->h, g->ox + (i + 1) * g->w, g->oy + (j + 1) * g->h);
  for (guint j = 0; j < g->ny; j++)
    for (guint i = 0; i <= g->nx; i++)
      {
        PlVec2 a = pl_vec2 (g->ox + i * g->w, g->oy + j * g->h), b = pl_vec2 (a.x, g->oy + (j + 1) * g->h);
        if (i == 0 || i == g->nx)
          pl_scene_add_wall (s, 0, a, b, 0.2, 3);
        else
          fx_grid_edge (s, rng, g, a, b, j * g->nx + i - 1, j * g->nx + i, g->h);
      }
  for (guint j = 0; j <= g->ny; j++)
    for (guint i = 0; i < g->nx; i++)
      {
        PlVec2 a = pl_vec2 (g->ox + i * g->w, g->oy + j * g->h), b = pl_vec2 (g->ox + (i + 1) * g->w, a.y);
        if (j == 0 || j == g->ny)
          pl_scene_add_wall (s, 0, a, b, 0.2, 3);
        else
          fx_grid_edge (s, rng, g, a, b, (j - 1) * g->nx + i, j * g->nx + i, g->w);
      }
  for (guint c = 0; c < g->nx * g->ny; c++)
    for (guint k = 0; k < g->objects_per_room; k++)
      {
        const PlCell *cell = &s->cells.v[c];
        double x = g_rand_double_range (rng, cell->polygon.v[0].x + 0.6, cell->polygon.v[2].x - 0.6);
        double y = g_rand_double_range (rng, cell->polygon.v[0].y + 0.6, cell->polygon.v[2].y - 0.6);
        fx_object (s, fx_types[g_rand_int_range (rng, 0, G_N_ELEMENTS (fx_types))], 0, x, y, 0,
                   g_rand_double_range (rng, -G_PI, G_PI));
      }
  pl_scene_finish (s);
  return s;
}

/* TRUE when the closed segment pq meets the closed convex polygon. */
static inline gboolean
fx_segment_meets_convex (PlVec2 p, PlVec2 q, const PlVec2 *poly, guint n)
{
  if (pl_convex_contains (poly, n, p) >= 0 || pl_convex_contains (poly, n, q) >= 0)
    return TRUE;
  for (guint k = 0; k < n; k++)
    if (pl_segments_intersect (p, q, poly[k], poly[(k + 1) % n]))
      return TRUE;
  return FALSE;
}

/* Follows the ray eye -> far (see the top of this file); sets claimed cells
 * and objects in the two bitsets (sized for the scene). */
static inline void
fx_brute_ray (const PlScene *s, guint storey, PlVec2 eye, PlVec2 far, PlBitset *cells, PlBitset *objects)
{
  g_autofree guint *queue = g_new (guint, s->cells.n + 1);
  g_autofree gboolean *seen = g_new0 (gboolean, s->cells.n + 1);
  guint head = 0, tail = pl_scene_locate (s, storey, eye, queue, s->cells.n);
  for (guint k = 0; k < tail; k++)
    seen[queue[k]] = TRUE;
  while (head < tail)
    {
      guint c = queue[head++];
      const PlCell *cell = &s->cells.v[c];
      pl_bitset_set (cells, c);
      for (guint k = 0; k < cell->objects.n; k++)
        if (fx_segment_meets_convex (eye, far, s->objects.v[cell->objects.v[k]].footprint, 4))
          pl_bitset_set (objects, cell->objects.v[k]);
      for (guint k = 0; k < cell->portals.n; k++)
        {
          guint p = cell->portals.v[k];
          const PlPortal *po = &s->portals.v[p];
          guint other = pl_portal_other (po, c);
          if (seen[other] || !pl_scene_portal_passable (s, p))
            continue;
          gboolean through;
          if (po->kind == PL_PORTAL_STAIR)
            {
              const PlCell *fp = &s->cells.v[po->cell[0]];
              through = fx_segment_meets_convex (eye, far, fp->polygon.v, fp->polygon.n);
            }
          else
            through = pl_segments_intersect (eye, far, po->a, po->b);
          if (through)
            {
              seen[other] = TRUE;
              queue[tail++] = other;
            }
        }
    }
}

/* Claims of many rays of a level view (pitch 0): `n_random` directions
 * uniformly inside the horizontal fov, plus rays aimed exactly through every
 * portal endpoint and object footprint corner that lies strictly inside the
 * fov (kept only when eye, target and far point are exactly collinear). */
static inline void
fx_brute_view (const PlScene *s, const PlView *v, guint n_random, GRand *rng, PlBitset *cells,
               PlBitset *objects)
{
  PlVec2 eye = pl_vec2 (v->eye.x, v->eye.y);
  double reach = 1e5;
  for (guint i = 0; i < n_random; i++)
    {
      double a = v->yaw + (g_rand_double (rng) - 0.5) * v->fov * (1 - 1e-9);
      fx_brute_ray (s, v->storey, eye, pl_vec2 (eye.x + reach * cos (a), eye.y + reach * sin (a)), cells, objects);
    }
  PlVec2 fwd = pl_vec2 (cos (v->yaw), sin (v->yaw));
  double cos_half = cos (v->fov / 2 * (1 - 1e-6));
  for (guint p = 0; p < s->portals.n + s->objects.n; p++)
    for (guint k = 0; k < 4; k++)
      {
        PlVec2 t;
        if (p < s->portals.n)
          {
            if (k >= 2 || s->portals.v[p].kind == PL_PORTAL_STAIR)
              continue;
            t = k ? s->portals.v[p].b : s->portals.v[p].a;
          }
        else
          t = s->objects.v[p - s->portals.n].footprint[k];
        PlVec2 d = pl_vec2_sub (t, eye);
        double len = hypot (d.x, d.y);
        if (len == 0 || pl_vec2_dot (d, fwd) < cos_half * len)
          continue;
        PlVec2 far = pl_vec2_add (t, pl_vec2_scale (d, 64));
        if (pl_orient2d (eye, t, far) != 0)
          continue;
        fx_brute_ray (s, v->storey, eye, far, cells, objects);
      }
}

/* TRUE when every bit of a is set in b. */
static inline gboolean
fx_bitset_subset (const PlBitset *a, const PlBitset *b)
{
  for (guint i = pl_bitset_next_set (a, 0); i < a->n_bits; i = pl_bitset_next_set (a, i + 1))
    if (i >= b->n_bits || !pl_bitset_get (b, i))
      return FALSE;
  return TRUE;
}

static inline gint
fx_first_missing (const PlBitset *a, const PlBitset *b)
{
  for (guint i = pl_bitset_next_set (a, 0); i < a->n_bits; i = pl_bitset_next_set (a, i + 1))
    if (i >= b->n_bits || !pl_bitset_get (b, i))
      return (gint) i;
  return -1;
}
