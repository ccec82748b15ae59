/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-pick.c: what a click in the plan lands on — furniture by its
 * footprint, doors by their opening or their leaf as drawn. Exact point in
 * polygon tests (pl-geom.h); distances are ordinary floating point. */
#define G_LOG_DOMAIN "pl-draw"
#include "config.h"

#include <math.h>

#include "pl-plan-painter.h"
#include "pl-geom.h"

gint
pl_plan_pick_object (const PlScene *s, guint storey, PlVec2 q)
{
  gint best = -1;
  double best_z = -G_MAXDOUBLE;
  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      if (o->storey != storey || q.x < o->box.min.x || q.x > o->box.max.x || q.y < o->box.min.y ||
          q.y > o->box.max.y)
        continue;
      /* Footprints are counter-clockwise (pl-scene.h); the boundary counts. */
      if (pl_convex_contains (o->footprint, 4, q) < 0)
        continue;
      if (o->position.z >= best_z)
        {
          best_z = o->position.z;
          best = (gint) i;
        }
    }
  return best;
}

gint
pl_plan_pick_door (const PlScene *s, guint storey, PlVec2 q, double radius)
{
  gint best = -1;
  double best_d2 = radius * radius;
  for (guint o = 0; o < s->openings.n; o++)
    {
      const PlOpening *op = &s->openings.v[o];
      if (op->kind != PL_OPENING_DOOR || op->wall >= s->walls.n || s->walls.v[op->wall].storey != storey)
        continue;
      PlVec2 a, b, h, free_end;
      pl_scene_opening_segment (s, o, &a, &b);
      /* The doorway counts as wide as the wall is thick. */
      double half = s->walls.v[op->wall].thickness / 2;
      double d2 = pl_point_segment_dist2 (a, b, q);
      d2 = d2 <= half * half ? 0 : pow (sqrt (d2) - half, 2);
      if (pl_plan_door_leaf (s, o, &h, &free_end, NULL))
        d2 = MIN (d2, pl_point_segment_dist2 (h, free_end, q));
      if (d2 <= best_d2)
        {
          best_d2 = d2;
          best = (gint) o;
        }
    }
  return best;
}
