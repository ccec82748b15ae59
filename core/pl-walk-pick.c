/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-walk-pick.c: sight rays through cells and portals, and picking objects
 * by their boxes (pl-walk.h). */
#define G_LOG_DOMAIN "pl-walk"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-walk.h"
#include "pl-catalog.h"
#include "pl-geom.h"

/* Metres: how far off a portal's segment a ray's exit point may lie and
 * still pass through it. */
#define EDGE_TOL  1e-6
/* Rays give up after this many cells (a ray through a long enfilade of open
 * boundaries needs a few dozen at most). */
#define MAX_CELLS 512

void
pl_walk_trace (const PlScene *scene, guint cell, PlVec3 eye, PlVec3 dir, PlRayHit *hit)
{
  memset (hit, 0, sizeof *hit);
  hit->kind = PL_RAY_NONE;
  hit->opening = hit->portal = -1;
  hit->cell = cell;
  double dl = sqrt (pl_vec3_dot (dir, dir));
  if (!(dl > 0) || cell >= scene->cells.n)
    return;
  PlVec3 u = pl_vec3_scale (dir, 1.0 / dl);
  double h = hypot (u.x, u.y);   /* horizontal run per unit of ray */
  PlVec2 e2 = pl_vec2 (eye.x, eye.y);
  PlVec2 u2 = h > 0 ? pl_vec2 (u.x / h, u.y / h) : pl_vec2 (0, 0);
  guint storey = scene->cells.v[cell].storey;
  double floor_z = pl_scene_floor_z (scene, storey), ceil_z = pl_scene_ceiling_z (scene, storey);
  /* Where the ray meets the floor or the ceiling, in horizontal distance. */
  double t_flat = G_MAXDOUBLE;
  PlRayHitKind flat = PL_RAY_NONE;
  if (u.z < 0)
    t_flat = h > 0 ? (eye.z - floor_z) / (-u.z / h) : 0, flat = PL_RAY_FLOOR;
  else if (u.z > 0)
    t_flat = h > 0 ? (ceil_z - eye.z) / (u.z / h) : 0, flat = PL_RAY_CEILING;

  double t = 0;
  for (guint step = 0; step < MAX_CELLS && h > 0; step++)
    {
      const PlCell *c = &scene->cells.v[cell];
      double t_exit = G_MAXDOUBLE;
      for (guint k = 0; k < c->polygon.n; k++)
        {
          PlVec2 e0 = c->polygon.v[k], e1 = c->polygon.v[(k + 1) % c->polygon.n];
          PlVec2 nin = pl_vec2 (-(e1.y - e0.y), e1.x - e0.x);
          double kk = pl_vec2_dot (nin, u2);
          if (kk >= 0)
            continue;
          double te = -pl_vec2_dot (nin, pl_vec2_sub (e2, e0)) / kk;
          t_exit = MIN (t_exit, MAX (te, t));
        }
      if (t_exit == G_MAXDOUBLE)
        break;
      hit->cell = cell;
      if (t_flat <= t_exit)
        {
          hit->kind = flat;
          t = t_flat;
          break;
        }
      t = t_exit;
      PlVec2 x = pl_vec2_add (e2, pl_vec2_scale (u2, t));
      double z = eye.z + u.z / h * t;
      gint through = -1;
      hit->kind = PL_RAY_WALL;
      for (guint k = 0; k < c->portals.n; k++)
        {
          guint pi = c->portals.v[k];
          const PlPortal *p = &scene->portals.v[pi];
          if (p->kind == PL_PORTAL_STAIR || pl_point_segment_dist2 (p->a, p->b, x) > EDGE_TOL * EDGE_TOL)
            continue;
          if (p->kind == PL_PORTAL_OPEN)
            {
              through = (gint) pl_portal_other (p, cell);
              hit->kind = PL_RAY_NONE;
              break;
            }
          const PlOpening *op = &scene->openings.v[p->opening];
          if (z < floor_z + op->sill || z > floor_z + op->head)
            break;   /* above the lintel or below the sill: the wall */
          hit->kind = p->kind == PL_PORTAL_DOOR ? PL_RAY_DOOR : PL_RAY_WINDOW;
          hit->opening = p->opening;
          hit->portal = (gint) pi;
          break;
        }
      if (through < 0)
        break;
      cell = (guint) through;
    }
  if (h == 0)
    {
      hit->kind = flat;
      t = 0;
    }
  hit->distance = h > 0 ? t / h : (u.z < 0 ? eye.z - floor_z : ceil_z - eye.z);
  hit->point = pl_vec3_add (eye, pl_vec3_scale (u, hit->distance));
}

gint
pl_walk_pick_object (const PlScene *scene, guint storey, PlVec3 eye, PlVec3 dir,
                     double max_distance, const PlBitset *only, double *distance)
{
  double dl = sqrt (pl_vec3_dot (dir, dir));
  gint best = -1;
  double best_t = max_distance;
  if (!(dl > 0))
    return -1;
  PlVec3 u = pl_vec3_scale (dir, 1.0 / dl);
  for (guint i = 0; i < scene->objects.n; i++)
    {
      const PlObject *o = &scene->objects.v[i];
      if (o->storey != storey || (only && !pl_bitset_get (only, i)))
        continue;
      const PlFurnitureType *ty = pl_catalog_get (scene->catalog, o->type);
      double cs = cos (o->yaw), sn = sin (o->yaw);
      double px = eye.x - o->position.x, py = eye.y - o->position.y;
      /* The ray in the piece's frame: slabs against its local box. */
      const double org[3] = { px * cs + py * sn, -px * sn + py * cs, eye.z };
      const double dv[3] = { u.x * cs + u.y * sn, -u.x * sn + u.y * cs, u.z };
      const double lo[3] = { -ty->half_extent.x * fabs (o->scale.x), -ty->half_extent.y * fabs (o->scale.y), o->box.min.z };
      const double hi[3] = { -lo[0], -lo[1], o->box.max.z };
      double t0 = 0, t1 = best_t;
      gboolean miss = FALSE;
      for (int a = 0; a < 3 && !miss; a++)
        {
          if (fabs (dv[a]) < 1e-15)
            {
              miss = org[a] < lo[a] || org[a] > hi[a];
              continue;
            }
          double ta = (lo[a] - org[a]) / dv[a], tb = (hi[a] - org[a]) / dv[a];
          t0 = MAX (t0, MIN (ta, tb));
          t1 = MIN (t1, MAX (ta, tb));
          miss = t0 > t1;
        }
      if (!miss && t0 < best_t)
        {
          best = (gint) i;
          best_t = t0;
        }
    }
  if (distance)
    *distance = best_t;
  return best;
}
