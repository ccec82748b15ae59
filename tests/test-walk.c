/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-walk.c: the walking viewer (walls, doors, stairs) and sight-ray picking. */
#define G_LOG_DOMAIN "test-walk"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-walk.h"
#include "pl-scene-io.h"
#include "edit-fixture.h"

static PlWalker
walker_at (const PlScene *s, double x, double y)
{
  PlWalker w;
  g_assert_true (pl_walker_place (&w, s, 0, pl_vec2 (x, y)));
  return w;
}

typedef struct {
  const char *name;
  double x, y, dx, dy;
  gboolean open_door_1;
  guint cell;             /* where the walk ends */
  double min_x, max_x, min_y, max_y;
} WalkCase;

/* Door 0 (open) spans x in [1.5, 2.4] of the wall y = 4; door 1 (closed)
 * spans y in [1.5, 2.4] of the wall x = 4; the body's radius is 0.25. */
static const WalkCase walk_cases[] = {
  { "free", 1.0, 1.0, 1.0, 0.5, FALSE, 0, 1.999, 2.001, 1.499, 1.501 },
  { "closed-door", 3.0, 1.95, 2.0, 0.0, FALSE, 0, 3.74, 3.75, 1.94, 1.96 },
  { "opened-door", 3.0, 1.95, 2.0, 0.0, TRUE, 1, 4.99, 5.01, 1.94, 1.96 },
  { "open-door", 1.95, 3.0, 0.0, 2.0, FALSE, 2, 1.94, 1.96, 4.99, 5.01 },
  { "wall-beside-door", 1.0, 3.0, 0.0, 2.0, FALSE, 0, 0.99, 1.01, 3.74, 3.75 },
  /* Into the corner at an angle: slides along the wall, stays in the room. */
  { "slide", 3.0, 3.0, 2.0, 0.5, FALSE, 0, 3.74, 3.75, 3.49, 3.51 },
};

static void
test_walk (gconstpointer data)
{
  const WalkCase *wc = data;
  g_autoptr (PlScene) s = fixture_scene_new ();
  if (wc->open_door_1)
    pl_scene_set_door_open (s, 1, TRUE);
  PlWalker w = walker_at (s, wc->x, wc->y);
  pl_walker_move (&w, s, pl_vec2 (wc->dx, wc->dy), PL_WALK_RADIUS);
  g_test_message ("ended at (%.4f, %.4f) in cell %u", w.pos.x, w.pos.y, w.cell);
  g_assert_cmpuint (w.cell, ==, wc->cell);
  g_assert_cmpfloat (w.pos.x, >=, wc->min_x);
  g_assert_cmpfloat (w.pos.x, <=, wc->max_x);
  g_assert_cmpfloat (w.pos.y, >=, wc->min_y);
  g_assert_cmpfloat (w.pos.y, <=, wc->max_y);
  g_assert_cmpfloat (w.ground_z, ==, 0.0);
}

/* Two storeys joined by a staircase in a stairwell:
 *   storey 0: cell 0 stairwell [0,3]x[0,6], flight along x = 1.5 rising to -y,
 *             foot at y = 4.7, head at y = 0.2 (3.2 m up)
 *   storey 1 (elevation 3.2): cell 1 over the stairwell, cell 2 landing
 *             [0,3]x[-3,0] through an open boundary at y = 0. */
static PlScene *
stairs_scene_new (void)
{
  PlScene *s = pl_scene_new (NULL);
  pl_scene_add_storey (s, "ground", 0, 3);
  pl_scene_add_storey (s, "first", 3.2, 3);
  const PlVec2 well[4] = { { 0, 0 }, { 3, 0 }, { 3, 6 }, { 0, 6 } };
  const PlVec2 landing[4] = { { 0, -3 }, { 3, -3 }, { 3, 0 }, { 0, 0 } };
  guint lower = pl_scene_add_cell (s, "stairs down", PL_CELL_STAIRWELL, 0, well, 4);
  guint upper = pl_scene_add_cell (s, "stairs up", PL_CELL_STAIRWELL, 1, well, 4);
  guint land = pl_scene_add_cell (s, "landing", PL_CELL_CORRIDOR, 1, landing, 4);
  pl_scene_add_portal (s, PL_PORTAL_STAIR, lower, upper, pl_vec2 (0, 0), pl_vec2 (0, 0), -1);
  pl_scene_add_portal (s, PL_PORTAL_OPEN, upper, land, pl_vec2 (0, 0), pl_vec2 (3, 0), -1);
  guint stairs;
  g_assert_true (pl_catalog_lookup (s->catalog, "staircase", &stairs));
  const PlFurnitureType *t = pl_catalog_get (s->catalog, stairs);
  PlVec3 scale = pl_vec3 (0.6 / t->half_extent.x, 2.25 / t->half_extent.y, 3.2 / t->height);
  /* The catalog's flight rises towards its -y: yaw 0 keeps that towards -y. */
  pl_scene_add_object (s, stairs, 0, pl_vec3 (1.5, 2.45, 0), 0, scale);
  pl_scene_finish (s);
  return s;
}

static void
test_stairs (void)
{
  g_autoptr (PlScene) s = stairs_scene_new ();
  PlWalker w;
  g_assert_true (pl_walker_place (&w, s, 0, pl_vec2 (1.5, 5.5)));
  g_assert_cmpuint (w.cell, ==, 0);
  g_assert_cmpfloat (w.ground_z, ==, 0.0);

  /* Up the flight: the eye rises with it, the storey changes half way. */
  double last_z = w.ground_z;
  gboolean switched = FALSE;
  for (int i = 0; i < 60; i++)
    {
      pl_walker_move (&w, s, pl_vec2 (0, -0.1), PL_WALK_RADIUS);
      g_assert_cmpfloat (w.ground_z, >=, last_z - 1e-12);
      last_z = w.ground_z;
      if (!switched && w.storey == 1)
        {
          switched = TRUE;
          g_assert_cmpfloat (w.ground_z, >=, 1.6 - 0.2);
          g_assert_cmpfloat (w.ground_z, <=, 1.6 + 0.2);
          g_assert_cmpuint (w.cell, ==, 1);
        }
    }
  g_assert_true (switched);
  /* Over the head and onto the landing. */
  g_assert_cmpuint (w.cell, ==, 2);
  g_assert_cmpfloat_with_epsilon (w.ground_z, 3.2, 1e-9);
  PlVec3 eye = pl_walker_eye (&w);
  g_assert_cmpfloat_with_epsilon (eye.z, 3.2 + PL_WALK_EYE_HEIGHT, 1e-9);

  /* And back down to the ground floor. */
  for (int i = 0; i < 60; i++)
    pl_walker_move (&w, s, pl_vec2 (0, 0.1), PL_WALK_RADIUS);
  g_assert_cmpuint (w.storey, ==, 0);
  g_assert_cmpuint (w.cell, ==, 0);
  g_assert_cmpfloat (w.ground_z, ==, 0.0);

  /* The side of the flight is in the way: no climbing it from beside. */
  g_assert_true (pl_walker_place (&w, s, 0, pl_vec2 (2.6, 3.5)));
  pl_walker_move (&w, s, pl_vec2 (-1.5, 0), PL_WALK_RADIUS);
  g_assert_cmpfloat (w.pos.x, >=, 2.1 - 1e-9);
  g_assert_cmpfloat (w.ground_z, ==, 0.0);

  /* Placed by an eye on the stairs: the storey below, standing on the flight. */
  g_assert_true (pl_walker_place_eye (&w, s, pl_vec3 (1.5, 3.0, 1.2 + PL_WALK_EYE_HEIGHT)));
  g_assert_cmpuint (w.storey, ==, 0);
  g_assert_cmpfloat (w.ground_z, >, 0.5);
}

/* The bundled department: from the foot of its flight to the first floor. */
static void
test_department_stairs (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *path = g_build_filename (src ? src : PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  GError *error = NULL;
  g_autoptr (PlScene) s = pl_scene_load (path, NULL, &error);
  if (s == NULL)
    {
      g_test_skip (error->message);
      g_error_free (error);
      return;
    }
  /* The staircase and the way it climbs: its local -y runs up the flight. */
  guint stairs;
  g_assert_true (pl_catalog_lookup (s->catalog, "staircase", &stairs));
  const PlObject *flight = NULL;
  for (guint i = 0; i < s->objects.n && flight == NULL; i++)
    if (s->objects.v[i].type == stairs)
      flight = &s->objects.v[i];
  g_assert_nonnull (flight);
  const PlFurnitureType *t = pl_catalog_get (s->catalog, stairs);
  double hy = t->half_extent.y * flight->scale.y;
  PlVec2 up = pl_vec2 (sin (flight->yaw), -cos (flight->yaw));   /* local -y in the world */
  PlVec2 foot = pl_vec2 (flight->position.x - up.x * (hy + 0.3), flight->position.y - up.y * (hy + 0.3));

  PlWalker w;
  g_assert_true (pl_walker_place (&w, s, flight->storey, foot));
  g_assert_cmpfloat (w.ground_z, ==, pl_scene_floor_z (s, flight->storey));
  for (int i = 0; i < (int) ((2 * hy + 0.3) / 0.1); i++)
    pl_walker_move (&w, s, pl_vec2_scale (up, 0.1), PL_WALK_RADIUS);
  g_test_message ("at the head: (%.2f, %.2f) cell %u storey %u ground %.3f", w.pos.x, w.pos.y, w.cell, w.storey,
                  w.ground_z);
  g_assert_cmpuint (w.storey, ==, flight->storey + 1);
  /* At the top step, the wall ahead keeping the body's radius. */
  g_assert_cmpfloat_with_epsilon (w.ground_z, pl_scene_floor_z (s, w.storey), 0.15);
  g_assert_cmpint (s->cells.v[w.cell].kind, ==, PL_CELL_STAIRWELL);
}

static void
test_trace (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlRayHit hit;
  /* Level, from A straight at the open door 0 (wall y = 4, x in [1.5, 2.4]). */
  pl_walk_trace (s, 0, pl_vec3 (1.95, 1.0, 1.6), pl_vec3 (0, 1, 0), &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_DOOR);
  g_assert_cmpint (hit.opening, ==, 0);
  g_assert_cmpfloat_with_epsilon (hit.distance, 3.0, 1e-9);
  /* Above the door's head (2.1 m): the wall over it. */
  pl_walk_trace (s, 0, pl_vec3 (1.95, 1.0, 1.6), pl_vec3 (0, 3, 0.9), &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_WALL);
  /* At the closed door 1 (wall x = 4). */
  pl_walk_trace (s, 0, pl_vec3 (1.0, 1.95, 1.6), pl_vec3 (1, 0, 0), &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_DOOR);
  g_assert_cmpint (hit.opening, ==, 1);
  /* Beside it: the wall, at its point on the centre line. */
  pl_walk_trace (s, 0, pl_vec3 (1.0, 0.5, 1.6), pl_vec3 (1, 0, 0), &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_WALL);
  g_assert_cmpfloat_with_epsilon (hit.point.x, 4.0, 1e-9);
  g_assert_cmpfloat_with_epsilon (hit.point.y, 0.5, 1e-9);
  /* Steeply down: the floor first. */
  pl_walk_trace (s, 0, pl_vec3 (1.0, 0.5, 1.6), pl_vec3 (1, 0, -1), &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_FLOOR);
  g_assert_cmpfloat_with_epsilon (hit.point.z, 0.0, 1e-9);
  g_assert_cmpfloat_with_epsilon (hit.point.x, 2.6, 1e-9);
}

static void
test_pick_object (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  double d;
  /* From the door of A towards desk A at (2, 1.5), 0.74 high: its top. */
  gint o = pl_walk_pick_object (s, 0, pl_vec3 (2.0, 3.5, 1.6), pl_vec3 (0, -1, -0.6), 100, NULL, &d);
  g_assert_cmpint (o, ==, 0);
  g_assert_cmpfloat (d, >, 0);
  /* Over everything: nothing. */
  o = pl_walk_pick_object (s, 0, pl_vec3 (2.0, 3.5, 1.6), pl_vec3 (0, -1, 0.3), 100, NULL, &d);
  g_assert_cmpint (o, ==, -1);
  /* Beyond the distance allowed: nothing. */
  o = pl_walk_pick_object (s, 0, pl_vec3 (2.0, 3.5, 1.6), pl_vec3 (0, -1, -0.6), 0.5, NULL, &d);
  g_assert_cmpint (o, ==, -1);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  for (guint i = 0; i < G_N_ELEMENTS (walk_cases); i++)
    {
      g_autofree char *path = g_strdup_printf ("/walk/move/%s", walk_cases[i].name);
      g_test_add_data_func (path, &walk_cases[i], test_walk);
    }
  g_test_add_func ("/walk/stairs", test_stairs);
  g_test_add_func ("/walk/department-stairs", test_department_stairs);
  g_test_add_func ("/walk/trace", test_trace);
  g_test_add_func ("/walk/pick-object", test_pick_object);
  return g_test_run ();
}
