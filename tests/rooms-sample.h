/* SPDX-License-Identifier: GPL-3.0-or-later */
/* rooms-sample.h: hand-built scenes for the PVS, reference and property tests.
 *
 * rooms_row_new(): n square rooms of side ROOM in a row along +x on one
 * storey (elevation 0, height 3): room i is [ROOM i, ROOM (i+1)] x [0, ROOM].
 * Walls 0.1 m thick, 3 m high; exterior walls all round; the wall between
 * rooms i-1 and i (x = ROOM i) has a 0.9 m door starting door_y[i-1] above
 * y = 0, open or closed as open[i-1] says (NULL: all open), linked to portal
 * i-1 between the two rooms. Each room holds one desk at its centre. The
 * whole plan is moved by `offset` (far-from-origin tests). */
#pragma once

#include "pl-scene.h"
#include "pl-catalog.h"

#define ROOM 4.0
#define DOOR_WIDTH 0.9

static inline PlScene *
rooms_row_new (guint n, const double *door_y, const gboolean *open, PlVec2 offset)
{
  PlScene *s = pl_scene_new (NULL);
  guint desk = 0;
  g_assert_true (pl_catalog_lookup (s->catalog, "desk", &desk));
  pl_scene_add_storey (s, "ground", 0, 3);
  double ox = offset.x, oy = offset.y, len = ROOM * n;
  pl_scene_add_wall (s, 0, pl_vec2 (ox, oy), pl_vec2 (ox + len, oy), 0.1, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (ox + len, oy), pl_vec2 (ox + len, oy + ROOM), 0.1, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (ox + len, oy + ROOM), pl_vec2 (ox, oy + ROOM), 0.1, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (ox, oy + ROOM), pl_vec2 (ox, oy), 0.1, 3);
  for (guint i = 0; i < n; i++)
    {
      const PlVec2 p[4] = { { ox + ROOM * i, oy }, { ox + ROOM * (i + 1), oy },
                            { ox + ROOM * (i + 1), oy + ROOM }, { ox + ROOM * i, oy + ROOM } };
      char *name = g_strdup_printf ("room %u", i);
      pl_scene_add_cell (s, name, PL_CELL_ROOM, 0, p, 4);
      g_free (name);
      pl_scene_add_object (s, desk, 0, pl_vec3 (ox + ROOM * i + ROOM / 2, oy + ROOM / 2, 0), 0, pl_vec3 (1, 1, 1));
    }
  for (guint i = 1; i < n; i++)
    {
      guint w = pl_scene_add_wall (s, 0, pl_vec2 (ox + ROOM * i, oy), pl_vec2 (ox + ROOM * i, oy + ROOM), 0.1, 3);
      PlOpening op = { PL_OPENING_DOOR, w, door_y[i - 1], DOOR_WIDTH, 0, 2.1,
                       open ? open[i - 1] : TRUE, PL_HINGE_START, 1 };
      guint o = pl_scene_add_opening (s, &op);
      pl_scene_add_portal (s, PL_PORTAL_DOOR, i - 1, i, pl_vec2 (ox + ROOM * i, oy + door_y[i - 1]),
                           pl_vec2 (ox + ROOM * i, oy + door_y[i - 1] + DOOR_WIDTH), (gint) o);
    }
  pl_scene_finish (s);
  return s;
}

/* A view from (x, y) at eye height 1.6 looking along yaw, pitch 0. */
static inline PlView
rooms_view (double x, double y, double yaw, double fov, guint storey, double floor_z)
{
  PlView v = { .eye = { x, y, floor_z + 1.6 }, .yaw = yaw, .pitch = 0, .fov = fov,
               .aspect = 1.25, .near = 0.05, .far = 1000, .storey = storey };
  return v;
}
