/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-placement.c: gravity placement and bounding-box collision. */
#define G_LOG_DOMAIN "test-placement"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-placement.h"
#include "pl-command.h"
#include "edit-fixture.h"

static guint
desk_type (const PlScene *s)
{
  guint t;
  g_assert_true (pl_catalog_lookup (s->catalog, "desk", &t));
  return t;
}

static PlPlacementPiece
desk_piece (const PlScene *s, double x, double y, double yaw)
{
  PlPlacementPiece p = { desk_type (s), 0, pl_vec2 (x, y), yaw, pl_vec3 (1, 1, 1) };
  return p;
}

static PlPlacementPiece
small_piece (const PlScene *s, double x, double y)
{
  guint t = fixture_small_type (s->catalog);
  PlPlacementPiece p = { t, 0, pl_vec2 (x, y), 0, fixture_small_scale (s->catalog, t) };
  return p;
}

/* A lamp on a desk rests at the desk's top height; off the desk, on the floor. */
static void
test_gravity (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  const PlFurnitureType *desk = pl_catalog_get (s->catalog, desk_type (s));
  gint support = -2;

  PlPlacementPiece lamp = small_piece (s, 1.5, 1.5);
  double z = pl_placement_rest_z (s, &lamp, NULL, &support);
  g_assert_cmpfloat (z, ==, desk->top_height);
  g_assert_cmpint (support, ==, 0);
  g_assert_false (pl_placement_collides (s, &lamp, z, NULL, NULL));

  /* Desk B is turned a quarter: its top runs along y. */
  lamp.center = pl_vec2 (6.1, 2.1);
  z = pl_placement_rest_z (s, &lamp, NULL, &support);
  g_assert_cmpfloat (z, ==, desk->top_height);
  g_assert_cmpint (support, ==, 1);
  lamp.center = pl_vec2 (6.7, 1.5);   /* beside it: x beyond the turned half depth */
  z = pl_placement_rest_z (s, &lamp, NULL, &support);
  g_assert_cmpfloat (z, ==, 0.0);
  g_assert_cmpint (support, ==, -1);

  /* A desk that ignores desk A falls to the floor. */
  PlBitset ignore;
  pl_bitset_init (&ignore, s->objects.n);
  pl_bitset_set (&ignore, 0);
  lamp.center = pl_vec2 (2.0, 1.5);
  g_assert_cmpfloat (pl_placement_rest_z (s, &lamp, &ignore, NULL), ==, 0.0);
  pl_bitset_clear (&ignore);

  /* A desk is too large to rest on a desk: it stays on the floor and collides. */
  PlPlacementPiece big = desk_piece (s, 2.0, 1.5, 0.2);
  PlPlacementHit hit;
  z = pl_placement_rest_z (s, &big, NULL, &support);
  g_assert_cmpfloat (z, ==, 0.0);
  g_assert_true (pl_placement_collides (s, &big, z, NULL, &hit));
  g_assert_cmpint (hit.kind, ==, PL_HIT_OBJECT);
  g_assert_cmpuint (hit.index, ==, 0);
}

typedef struct {
  const char *name;
  double x, y, yaw;
  double z;
  PlHitKind kind;
  guint index;
} CollisionCase;

/* Desk half sizes are 0.8 × 0.4; wall 5 (x = 4) is 0.1 thick, wall 0 (y = 0) 0.2. */
static const CollisionCase collision_cases[] = {
  { "free", 2.0, 3.2, 0, 0, PL_HIT_NONE, 0 },
  { "flush-against-wall", 4.0 - 0.05 - 0.8, 3.2, 0, 0, PL_HIT_NONE, 0 },
  { "into-wall-by-1mm", 4.0 - 0.05 - 0.8 + 0.001, 3.2, 0, 0, PL_HIT_WALL, 5 },
  { "across-wall", 4.0, 3.0, 0, 0, PL_HIT_WALL, 5 },
  { "into-outer-wall", 2.0, 0.45, 0, 0, PL_HIT_WALL, 0 },
  { "onto-desk-b", 6.5, 1.5, 0, 0, PL_HIT_OBJECT, 1 },
  { "above-desk-b", 6.5, 1.5, 0, 0.75, PL_HIT_NONE, 0 },
  { "through-doorway", 2.0, 4.0, G_PI / 2, 0, PL_HIT_WALL, 4 },
  { "outside", -1.0, 2.0, 0, 0, PL_HIT_OUTSIDE, 0 },
};

static void
test_collision (gconstpointer data)
{
  const CollisionCase *cc = data;
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlPlacementPiece p = desk_piece (s, cc->x, cc->y, cc->yaw);
  PlPlacementHit hit;
  gboolean collides = pl_placement_collides (s, &p, cc->z, NULL, &hit);
  g_assert_cmpint (collides, ==, cc->kind != PL_HIT_NONE);
  g_assert_cmpint (hit.kind, ==, cc->kind);
  if (cc->kind == PL_HIT_WALL || cc->kind == PL_HIT_OBJECT)
    g_assert_cmpuint (hit.index, ==, cc->index);
}

static void
test_dependents (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlObjectList deps = { 0 };
  pl_placement_dependents (s, 0, &deps);
  g_assert_cmpuint (deps.n, ==, 1);
  g_assert_cmpuint (deps.v[0], ==, 2);
  pl_placement_dependents (s, 1, &deps);
  g_assert_cmpuint (deps.n, ==, 0);
  PL_ARRAY_CLEAR (deps);
}

static void
apply_poses (PlScene *s, PlPoseArray *poses)
{
  g_autoptr (PlCommand) c = pl_command_new_set_poses (s, PL_COMMAND_MOVE, poses->v, poses->n, NULL);
  g_assert_nonnull (c);
  pl_command_do (c, s, NULL);
}

/* Moving desk A into the corridor: its membership changes, the lamp rides along. */
static void
test_move_across_cells (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlPoseArray poses = { 0 };
  GError *error = NULL;
  PlVec3 lamp_before = s->objects.v[2].position;
  g_assert_cmpuint (s->objects.v[0].cells.n, ==, 1);
  g_assert_cmpuint (s->objects.v[0].cells.v[0], ==, 0);

  g_assert_true (pl_placement_move (s, 0, pl_vec2 (2.0, 5.0), &poses, &error));
  g_assert_no_error (error);
  g_assert_cmpuint (poses.n, ==, 2);
  g_assert_cmpuint (poses.v[0].object, ==, 0);
  g_assert_cmpfloat (poses.v[0].position.x, ==, 2.0);
  g_assert_cmpfloat (poses.v[0].position.y, ==, 5.0);
  g_assert_cmpfloat (poses.v[0].position.z, ==, 0.0);
  g_assert_cmpuint (poses.v[1].object, ==, 2);
  g_assert_cmpfloat_with_epsilon (poses.v[1].position.y, lamp_before.y + 3.5, 1e-12);
  g_assert_cmpfloat (poses.v[1].position.z, ==, lamp_before.z);
  apply_poses (s, &poses);

  for (guint k = 0; k < 3; k += 2)
    {
      g_assert_cmpuint (s->objects.v[k].cells.n, ==, 1);
      g_assert_cmpuint (s->objects.v[k].cells.v[0], ==, 2);
    }
  g_assert_cmpuint (s->cells.v[0].objects.n, ==, 0);
  g_assert_cmpuint (s->cells.v[2].objects.n, ==, 2);

  /* Back into room A, off the desk: the lamp comes down to the floor. */
  g_assert_true (pl_placement_move (s, 2, pl_vec2 (2.0, 3.0), &poses, NULL));
  apply_poses (s, &poses);
  g_assert_cmpuint (s->objects.v[2].cells.v[0], ==, 0);
  g_assert_cmpfloat (s->objects.v[2].position.z, ==, 0.0);   /* off the desk: on the floor */
  PL_ARRAY_CLEAR (poses);
}

/* A target inside a wall: the desk stops against it, on the side it came from. */
static void
test_move_blocked (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlPoseArray poses = { 0 };
  g_assert_true (pl_placement_move (s, 0, pl_vec2 (2.0, 4.2), &poses, NULL));
  double y = poses.v[0].position.y;
  /* Wall 4's face is at 3.95 and the desk's half depth is 0.4. */
  g_assert_cmpfloat (y, <=, 3.55 + 2e-6);
  g_assert_cmpfloat (y, >=, 3.55 - 0.0011);
  g_assert_cmpfloat (poses.v[0].position.x, ==, 2.0);
  PlPlacementPiece p = desk_piece (s, 2.0, y, 0);
  PlBitset ignore;
  pl_bitset_init (&ignore, s->objects.n);
  pl_bitset_set (&ignore, 0);
  pl_bitset_set (&ignore, 2);
  g_assert_false (pl_placement_collides (s, &p, 0, &ignore, NULL));
  pl_bitset_clear (&ignore);

  /* Outside the building and nowhere free within reach: refused. */
  GError *error = NULL;
  g_assert_false (pl_placement_move (s, 0, pl_vec2 (-20, -20), &poses, &error));
  g_assert_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_COLLISION);
  g_clear_error (&error);
  PL_ARRAY_CLEAR (poses);
}

/* A lamp moved from the floor onto desk B comes to rest on its top. */
static void
test_move_onto_desk (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  const PlFurnitureType *desk = pl_catalog_get (s->catalog, desk_type (s));
  PlPoseArray poses = { 0 };
  g_assert_true (pl_placement_move (s, 2, pl_vec2 (6.0, 2.0), &poses, NULL));
  g_assert_cmpuint (poses.n, ==, 1);
  g_assert_cmpfloat (poses.v[0].position.z, ==, desk->top_height);
  apply_poses (s, &poses);
  g_assert_cmpuint (s->objects.v[2].cells.v[0], ==, 1);
  PL_ARRAY_CLEAR (poses);
}

static void
test_rotate (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlPoseArray poses = { 0 };
  GError *error = NULL;
  g_assert_true (pl_placement_rotate (s, 0, G_PI / 2, &poses, &error));
  g_assert_no_error (error);
  g_assert_cmpuint (poses.n, ==, 2);
  g_assert_cmpfloat_with_epsilon (poses.v[0].yaw, G_PI / 2, 1e-12);
  /* The lamp at (+0.3, +0.1) from the desk's centre turns to (-0.1, +0.3). */
  g_assert_cmpfloat_with_epsilon (poses.v[1].position.x, 1.9, 1e-12);
  g_assert_cmpfloat_with_epsilon (poses.v[1].position.y, 1.8, 1e-12);

  /* A desk along the east wall cannot turn across it. */
  guint d = pl_scene_add_object (s, desk_type (s), 0, pl_vec3 (7.4, 3.0, 0), G_PI / 2, pl_vec3 (1, 1, 1));
  pl_scene_update_object (s, d);
  g_assert_false (pl_placement_rotate (s, d, G_PI / 2, &poses, &error));
  g_assert_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_COLLISION);
  g_clear_error (&error);
  PL_ARRAY_CLEAR (poses);
}

static void
test_find_free (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  /* Where desk A stands: the new desk goes next to it. */
  PlPlacementPiece p = desk_piece (s, 2.0, 1.5, 0);
  double z = -1;
  GError *error = NULL;
  g_assert_true (pl_placement_find_free (s, &p, &z, &error));
  g_assert_no_error (error);
  g_assert_cmpfloat (z, ==, 0.0);
  g_assert_false (pl_placement_collides (s, &p, z, NULL, NULL));
  double moved = hypot (p.center.x - 2.0, p.center.y - 1.5);
  g_assert_cmpfloat (moved, >, 0.5);
  g_assert_cmpfloat (moved, <=, 3.0 + 1e-9);

  p = desk_piece (s, 20, 20, 0);
  g_assert_false (pl_placement_find_free (s, &p, &z, &error));
  g_assert_error (error, PL_PLACEMENT_ERROR, PL_PLACEMENT_ERROR_OUTSIDE);
  g_clear_error (&error);
}

static void
test_fall (void)
{
  g_autoptr (PlScene) s = fixture_scene_new ();
  PlPoseArray poses = { 0 };
  pl_placement_fall (s, 0, &poses);
  g_assert_cmpuint (poses.n, ==, 1);
  g_assert_cmpuint (poses.v[0].object, ==, 2);
  g_assert_cmpfloat (poses.v[0].position.z, ==, 0.0);
  g_assert_cmpfloat (poses.v[0].position.x, ==, s->objects.v[2].position.x);
  pl_placement_fall (s, 1, &poses);
  g_assert_cmpuint (poses.n, ==, 0);
  PL_ARRAY_CLEAR (poses);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/placement/gravity", test_gravity);
  for (guint i = 0; i < G_N_ELEMENTS (collision_cases); i++)
    {
      g_autofree char *path = g_strdup_printf ("/placement/collision/%s", collision_cases[i].name);
      g_test_add_data_func (path, &collision_cases[i], test_collision);
    }
  g_test_add_func ("/placement/dependents", test_dependents);
  g_test_add_func ("/placement/move/across-cells", test_move_across_cells);
  g_test_add_func ("/placement/move/blocked", test_move_blocked);
  g_test_add_func ("/placement/move/onto-desk", test_move_onto_desk);
  g_test_add_func ("/placement/rotate", test_rotate);
  g_test_add_func ("/placement/find-free", test_find_free);
  g_test_add_func ("/placement/fall", test_fall);
  return g_test_run ();
}
