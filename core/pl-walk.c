/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-walk"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-walk.h"
#include "pl-catalog.h"
#include "pl-geom.h"

/* Metres: how far off a cell edge a portal end may lie and still count as on it. */
#define EDGE_TOL  1e-6
/* Metres above the eye that the walker's head needs. */
#define HEAD_ROOM 0.15

static gboolean
walk_passable (const PlScene *scene, const PlPortal *p)
{
  if (p->kind == PL_PORTAL_OPEN)
    return TRUE;
  if (p->kind == PL_PORTAL_DOOR && p->opening >= 0)
    return scene->openings.v[p->opening].open;
  return FALSE;
}

/* ---- ground ---- */

static gboolean
is_staircase (const PlScene *scene, const PlObject *o)
{
  return strcmp (pl_catalog_get (scene->catalog, o->type)->name, "staircase") == 0;
}

/* The side of the staircase mesh that is higher on average: +1 when it rises
 * towards local +y, -1 towards -y. */
static int
stair_rise_sign (const PlFurnitureType *t)
{
  double front = 0, back = 0;
  guint nf = 0, nb = 0;
  for (guint i = 0; i < t->mesh.vertices.n; i++)
    {
      const float *p = t->mesh.vertices.v[i].position;
      if (p[1] > 0)
        front += p[2], nf++;
      else if (p[1] < 0)
        back += p[2], nb++;
    }
  return (nf ? front / nf : 0) >= (nb ? back / nb : 0) ? 1 : -1;
}

/* The ramp height of staircase o at q, when q is over it. */
static gboolean
stair_height (const PlScene *scene, const PlObject *o, PlVec2 q, double *z)
{
  const PlFurnitureType *t = pl_catalog_get (scene->catalog, o->type);
  double hx = t->half_extent.x * fabs (o->scale.x), hy = t->half_extent.y * fabs (o->scale.y);
  double cs = cos (o->yaw), sn = sin (o->yaw);
  double dx = q.x - o->position.x, dy = q.y - o->position.y;
  double lx = dx * cs + dy * sn, ly = -dx * sn + dy * cs;
  if (fabs (lx) > hx || fabs (ly) > hy || !(hy > 0))
    return FALSE;
  double u = (hy + stair_rise_sign (t) * ly) / (2 * hy);
  *z = o->position.z + CLAMP (u, 0.0, 1.0) * t->height * fabs (o->scale.z);
  return TRUE;
}

/* Every surface one could stand on at q from `cell`: its floor, staircases
 * of its storey or the one below, and under a cell with no floor the floor
 * of the cell below it. Calls `visit` with each height. */
typedef void (*GroundVisit) (double z, gpointer data);

static void
ground_candidates (const PlScene *scene, guint cell, PlVec2 q, GroundVisit visit, gpointer data)
{
  const PlCell *c = &scene->cells.v[cell];
  if (c->has_floor)
    visit (pl_scene_floor_z (scene, c->storey), data);
  else
    for (guint k = 0; k < c->portals.n; k++)
      {
        const PlPortal *p = &scene->portals.v[c->portals.v[k]];
        if (p->kind == PL_PORTAL_STAIR && p->cell[1] == cell)
          visit (pl_scene_floor_z (scene, scene->cells.v[p->cell[0]].storey), data);
      }
  for (guint i = 0; i < scene->objects.n; i++)
    {
      const PlObject *o = &scene->objects.v[i];
      double z;
      if ((o->storey == c->storey || o->storey + 1 == c->storey) &&
          q.x >= o->box.min.x && q.x <= o->box.max.x && q.y >= o->box.min.y && q.y <= o->box.max.y &&
          is_staircase (scene, o) && stair_height (scene, o, q, &z))
        visit (z, data);
    }
}

typedef struct { double from, best; gboolean found; gboolean blocked; } GroundPick;

/* Within a step of `from`: the highest. A surface higher than a step but
 * lower than the walker's head is in its way (the side of a flight). */
static void
visit_step (double z, gpointer data)
{
  GroundPick *g = data;
  if (fabs (z - g->from) <= PL_WALK_STEP && (!g->found || z > g->best))
    {
      g->best = z;
      g->found = TRUE;
    }
  else if (z > g->from + PL_WALK_STEP && z < g->from + PL_WALK_EYE_HEIGHT + HEAD_ROOM)
    g->blocked = TRUE;
}

/* Any distance: the nearest to `from`. */
static void
visit_nearest (double z, gpointer data)
{
  GroundPick *g = data;
  if (!g->found || fabs (z - g->from) < fabs (g->best - g->from))
    {
      g->best = z;
      g->found = TRUE;
    }
}

/* Points of the body's footprint searched for ground when nothing is under
 * its centre: a walker can stand on the edge of a step or bridge a gap
 * narrower than its radius (the strip between a flight's head and a wall). */
#define FOOT_SAMPLES 8

gboolean
pl_walk_ground (const PlScene *scene, guint cell, PlVec2 q, double from_z, double *z)
{
  GroundPick g = { from_z, 0, FALSE, FALSE };
  ground_candidates (scene, cell, q, visit_step, &g);
  if (g.blocked)
    return FALSE;
  guint storey = scene->cells.v[cell].storey;
  gboolean centre = g.found;
  for (guint k = 0; k < FOOT_SAMPLES && !centre; k++)
    {
      double a = 2 * G_PI * k / FOOT_SAMPLES;
      PlVec2 p = pl_vec2 (q.x + PL_WALK_RADIUS * cos (a), q.y + PL_WALK_RADIUS * sin (a));
      guint cells[4];
      guint n = pl_scene_locate (scene, storey, p, cells, G_N_ELEMENTS (cells));
      for (guint i = 0; i < n; i++)
        ground_candidates (scene, cells[i], p, visit_step, &g);
    }
  if (g.found)
    *z = g.best;
  return g.found;
}

static gboolean
place_in_cell (PlWalker *w, const PlScene *scene, guint cell, PlVec2 p, double prefer_z)
{
  GroundPick g = { prefer_z, 0, FALSE, FALSE };
  ground_candidates (scene, cell, p, visit_nearest, &g);
  if (!g.found)
    return FALSE;
  w->pos = p;
  w->cell = cell;
  w->storey = scene->cells.v[cell].storey;
  w->ground_z = g.best;
  return TRUE;
}

gboolean
pl_walker_place (PlWalker *w, const PlScene *scene, guint storey, PlVec2 p)
{
  guint cell;
  if (storey >= scene->storeys.n || pl_scene_locate (scene, storey, p, &cell, 1) == 0)
    return FALSE;
  return place_in_cell (w, scene, cell, p, pl_scene_floor_z (scene, storey));
}

gboolean
pl_walker_place_eye (PlWalker *w, const PlScene *scene, PlVec3 eye)
{
  PlVec2 p = pl_vec2 (eye.x, eye.y);
  for (guint s = scene->storeys.n; s-- > 0;)
    {
      guint cell;
      if (pl_scene_floor_z (scene, s) > eye.z - 0.5 && s > 0)
        continue;
      if (pl_scene_locate (scene, s, p, &cell, 1) > 0 &&
          place_in_cell (w, scene, cell, p, eye.z - PL_WALK_EYE_HEIGHT))
        return TRUE;
    }
  return FALSE;
}

/* ---- moving ---- */

/* Calls `visit` with every stretch of the cell's boundary that the walker
 * cannot pass: each edge minus the walkable portals lying on it. */
typedef gboolean (*SegmentVisit) (PlVec2 a, PlVec2 b, gpointer data);

static gboolean
blocking_segments (const PlScene *scene, guint cell, SegmentVisit visit, gpointer data)
{
  const PlCell *c = &scene->cells.v[cell];
  for (guint k = 0; k < c->polygon.n; k++)
    {
      PlVec2 e0 = c->polygon.v[k], e1 = c->polygon.v[(k + 1) % c->polygon.n];
      PlVec2 e = pl_vec2_sub (e1, e0);
      double el2 = pl_vec2_dot (e, e);
      if (!(el2 > 0))
        continue;
      /* Open intervals of the edge (parameters in [0, 1]) covered by portals. */
      double lo[16], hi[16];
      guint n = 0;
      for (guint j = 0; j < c->portals.n && n < G_N_ELEMENTS (lo); j++)
        {
          const PlPortal *p = &scene->portals.v[c->portals.v[j]];
          if (p->kind == PL_PORTAL_STAIR || !walk_passable (scene, p))
            continue;
          if (pl_point_segment_dist2 (e0, e1, p->a) > EDGE_TOL * EDGE_TOL ||
              pl_point_segment_dist2 (e0, e1, p->b) > EDGE_TOL * EDGE_TOL)
            continue;
          double ta = pl_vec2_dot (pl_vec2_sub (p->a, e0), e) / el2;
          double tb = pl_vec2_dot (pl_vec2_sub (p->b, e0), e) / el2;
          lo[n] = MAX (MIN (ta, tb), 0.0);
          hi[n] = MIN (MAX (ta, tb), 1.0);
          n++;
        }
      /* Walk the edge from 0 to 1, emitting the gaps between covered parts. */
      double t = 0;
      while (t < 1)
        {
          double next = 1;
          gint cover = -1;
          for (guint j = 0; j < n; j++)
            if (hi[j] > t && lo[j] < next)
              {
                next = MAX (lo[j], t);
                cover = (gint) j;
              }
          if (next > t && !visit (pl_vec2_lerp (e0, e1, t), pl_vec2_lerp (e0, e1, next), data))
            return FALSE;
          if (cover < 0)
            break;
          t = hi[cover];
        }
    }
  return TRUE;
}

typedef struct { PlVec2 q; double r2; } Clearance;

static gboolean
visit_clear (PlVec2 a, PlVec2 b, gpointer data)
{
  const Clearance *c = data;
  return pl_point_segment_dist2 (a, b, c->q) >= c->r2;
}

/* TRUE when a body of radius r at q in `cell` keeps clear of everything that
 * blocks in the cell and in the cells it opens onto. */
static gboolean
clear_at (const PlScene *scene, guint cell, PlVec2 q, double r)
{
  Clearance c = { q, r * r };
  if (!blocking_segments (scene, cell, visit_clear, &c))
    return FALSE;
  const PlCell *ce = &scene->cells.v[cell];
  for (guint k = 0; k < ce->portals.n; k++)
    {
      const PlPortal *p = &scene->portals.v[ce->portals.v[k]];
      if (p->kind == PL_PORTAL_STAIR || !walk_passable (scene, p))
        continue;
      if (pl_point_segment_dist2 (p->a, p->b, q) > 4 * r * r)
        continue;
      if (!blocking_segments (scene, pl_portal_other (p, cell), visit_clear, &c))
        return FALSE;
    }
  return TRUE;
}

/* The cell the walker is in after stepping from w->pos to q, or -1 when the
 * step leaves its cell other than through a walkable portal. */
static gint
cell_after_step (const PlScene *scene, const PlWalker *w, PlVec2 q)
{
  const PlCell *c = &scene->cells.v[w->cell];
  if (pl_convex_contains (c->polygon.v, c->polygon.n, q) >= 0)
    return (gint) w->cell;
  for (guint k = 0; k < c->portals.n; k++)
    {
      const PlPortal *p = &scene->portals.v[c->portals.v[k]];
      if (p->kind == PL_PORTAL_STAIR || !walk_passable (scene, p) ||
          !pl_segments_intersect (w->pos, q, p->a, p->b))
        continue;
      guint o = pl_portal_other (p, w->cell);
      const PlCell *oc = &scene->cells.v[o];
      if (pl_convex_contains (oc->polygon.v, oc->polygon.n, q) >= 0)
        return (gint) o;
    }
  return -1;
}

/* Past half the rise of a stair portal, the walker belongs to the other storey. */
static void
follow_stairs (PlWalker *w, const PlScene *scene)
{
  const PlCell *c = &scene->cells.v[w->cell];
  for (guint k = 0; k < c->portals.n; k++)
    {
      const PlPortal *p = &scene->portals.v[c->portals.v[k]];
      if (p->kind != PL_PORTAL_STAIR)
        continue;
      double z0 = pl_scene_floor_z (scene, scene->cells.v[p->cell[0]].storey);
      double z1 = pl_scene_floor_z (scene, scene->cells.v[p->cell[1]].storey);
      double mid = (z0 + z1) / 2;
      gboolean below = p->cell[0] == w->cell;
      if (below ? w->ground_z < mid : w->ground_z >= mid)
        continue;
      guint other = pl_portal_other (p, w->cell);
      const PlCell *oc = &scene->cells.v[other];
      if (pl_convex_contains (oc->polygon.v, oc->polygon.n, w->pos) >= 0)
        {
          w->cell = other;
          w->storey = oc->storey;
          return;
        }
    }
}

static gboolean
try_step (PlWalker *w, const PlScene *scene, PlVec2 d, double radius)
{
  PlVec2 q = pl_vec2_add (w->pos, d);
  double z;
  gint cell = cell_after_step (scene, w, q);
  if (cell < 0 || !clear_at (scene, (guint) cell, q, radius) ||
      !pl_walk_ground (scene, (guint) cell, q, w->ground_z, &z))
    return FALSE;
  w->pos = q;
  w->cell = (guint) cell;
  w->storey = scene->cells.v[cell].storey;
  w->ground_z = z;
  follow_stairs (w, scene);
  return TRUE;
}

/* The blocking segment nearest to q, for sliding along it. */
typedef struct { PlVec2 q; double best; PlVec2 dir; } Nearest;

static gboolean
visit_nearest_segment (PlVec2 a, PlVec2 b, gpointer data)
{
  Nearest *n = data;
  double d2 = pl_point_segment_dist2 (a, b, n->q);
  if (d2 < n->best)
    {
      n->best = d2;
      n->dir = pl_vec2_sub (b, a);
    }
  return TRUE;
}

gboolean
pl_walker_move (PlWalker *w, const PlScene *scene, PlVec2 d, double radius)
{
  double len = hypot (d.x, d.y);
  if (!(len > 0))
    return FALSE;
  /* Long moves go in steps no longer than the radius, so no wall is skipped. */
  guint steps = (guint) ceil (len / MAX (radius * 0.5, 0.05));
  const PlVec2 full = pl_vec2_scale (d, 1.0 / steps);
  gboolean moved = FALSE;
  for (guint i = 0; i < steps; i++)
    {
      PlVec2 step = full;
      if (try_step (w, scene, step, radius))
        {
          moved = TRUE;
          continue;
        }
      /* Up to the obstacle: the longest part of the step that is free. */
      double lo = 0, hi = 1;
      for (int k = 0; k < 10; k++)
        {
          PlWalker probe = *w;
          double mid = (lo + hi) / 2;
          if (try_step (&probe, scene, pl_vec2_scale (step, mid), radius))
            lo = mid;
          else
            hi = mid;
        }
      if (lo > 0 && try_step (w, scene, pl_vec2_scale (step, lo), radius))
        moved = TRUE;
      step = pl_vec2_scale (step, 1 - lo);
      /* Then slide: along the nearest blocking stretch, or along an axis. */
      Nearest n = { pl_vec2_add (w->pos, step), G_MAXDOUBLE, { 0, 0 } };
      blocking_segments (scene, w->cell, visit_nearest_segment, &n);
      double dl2 = pl_vec2_dot (n.dir, n.dir);
      PlVec2 along = dl2 > 0 ? pl_vec2_scale (n.dir, pl_vec2_dot (step, n.dir) / dl2) : pl_vec2 (0, 0);
      const PlVec2 slides[3] = { along, { step.x, 0 }, { 0, step.y } };
      gboolean slid = FALSE;
      for (guint k = 0; k < 3 && !slid; k++)
        slid = pl_vec2_dot (slides[k], slides[k]) > 1e-24 && try_step (w, scene, slides[k], radius);
      if (!slid)
        break;
      moved = TRUE;
    }
  return moved;
}
