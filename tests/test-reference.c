/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-reference.c: the exact 2D reference on hand-built scenes with known answers. */
#define G_LOG_DOMAIN "test-reference"
#include "config.h"

#include <math.h>

#include "pl-reference.h"
#include "pl-model.h"
#include "rooms-sample.h"
#include "scene-sample.h"

typedef struct {
  PlScene *scene;
  PlModel *model;
  PlReference *ref;
  PlReferenceResult res;
} Fixture;

static void
fixture_init (Fixture *f, PlScene *scene)
{
  f->scene = scene;
  f->model = pl_model_build (scene);
  f->ref = pl_reference_new (scene, f->model);
  pl_reference_result_init (&f->res, scene, f->model);
}

static void
fixture_clear (Fixture *f)
{
  pl_reference_result_clear (&f->res);
  pl_reference_free (f->ref);
  pl_model_free (f->model);
  pl_scene_free (f->scene);
}

static void
run (Fixture *f, double x, double y, double yaw, double fov)
{
  PlView v = rooms_view (x, y, yaw, fov, 0, 0);
  pl_reference_run (f->ref, &v, &f->res);
}

/* Every listed triangle is flagged, and belongs to a visible part. */
static void
check_consistent (const Fixture *f)
{
  for (guint k = 0; k < f->res.triangles.n; k++)
    {
      guint t = f->res.triangles.v[k];
      g_assert_true (pl_bitset_get (&f->res.triangle_bits, t));
      PlTriOwner ow = f->model->owners[t];
      if (ow.kind == PL_OWNER_OBJECT)
        g_assert_true (pl_bitset_get (&f->res.objects, ow.index));
      else if (ow.kind == PL_OWNER_DOOR)
        g_assert_true (pl_bitset_get (&f->res.doors, ow.index));
    }
  g_assert_cmpuint (f->res.n_objects, ==, pl_bitset_count (&f->res.objects));
}

static void
test_single_room (void)
{
  Fixture f;
  fixture_init (&f, rooms_row_new (1, NULL, NULL, pl_vec2 (0, 0)));
  run (&f, 0.8, 2, 0, G_PI / 3);
  g_assert_true (pl_bitset_get (&f.res.cells, 0));
  g_assert_true (pl_bitset_get (&f.res.objects, 0));
  g_assert_cmpuint (f.res.triangles.n, >, 10);
  check_consistent (&f);
  /* Looking away, the desk is outside the wedge. */
  run (&f, 0.8, 2, G_PI, G_PI / 3);
  g_assert_true (pl_bitset_get (&f.res.cells, 0));
  g_assert_false (pl_bitset_get (&f.res.objects, 0));
  check_consistent (&f);
  fixture_clear (&f);
}

static void
test_behind_wall (void)
{
  const double door_y[1] = { 0.2 };
  const gboolean closed[1] = { FALSE };
  Fixture f;
  fixture_init (&f, rooms_row_new (2, door_y, NULL, pl_vec2 (0, 0)));
  /* The door is far off the line of sight: the wall hides room 1. */
  run (&f, 1, 3.5, 0, G_PI / 6);
  g_assert_false (pl_bitset_get (&f.res.cells, 1));
  g_assert_false (pl_bitset_get (&f.res.objects, 1));
  check_consistent (&f);
  fixture_clear (&f);

  /* A closed door in the line of sight hides room 1 too. */
  const double mid[1] = { 1.55 };
  fixture_init (&f, rooms_row_new (2, mid, closed, pl_vec2 (0, 0)));
  run (&f, 1, 2, 0, G_PI / 3);
  g_assert_false (pl_bitset_get (&f.res.cells, 1));
  g_assert_false (pl_bitset_get (&f.res.objects, 1));
  /* ... but its leaf is seen. */
  g_assert_true (pl_bitset_get (&f.res.doors, 0));
  fixture_clear (&f);
}

static void
test_door_gap (void)
{
  const double mid[1] = { 1.55 };
  Fixture f;
  fixture_init (&f, rooms_row_new (2, mid, NULL, pl_vec2 (0, 0)));
  run (&f, 1, 2, 0, G_PI / 3);
  g_assert_true (pl_bitset_get (&f.res.cells, 1));
  g_assert_true (pl_bitset_get (&f.res.objects, 1));
  check_consistent (&f);
  /* Through the gap only a narrow sliver of room 1 is seen: looking
   * steeply past the jamb, the desk is hidden. */
  run (&f, 3.5, 0.5, G_PI / 4, G_PI / 8);
  g_assert_false (pl_bitset_get (&f.res.objects, 1));
  /* Eye inside the wall's thickness, in the gap: it sees into room 1. */
  run (&f, 3.99, 2, 0, G_PI / 3);
  g_assert_true (pl_bitset_get (&f.res.objects, 1));
  fixture_clear (&f);
}

static void
test_far_from_origin (void)
{
  const double door_y[3] = { 1.55, 0.3, 2.6 };
  Fixture near, far;
  fixture_init (&near, rooms_row_new (4, door_y, NULL, pl_vec2 (0, 0)));
  fixture_init (&far, rooms_row_new (4, door_y, NULL, pl_vec2 (1e6, -1e6)));
  GRand *rand = g_rand_new_with_seed (7);
  guint seen = 0;
  for (guint i = 0; i < 400; i++)
    {
      double x = g_rand_double_range (rand, 0.2, 3.8), y = g_rand_double_range (rand, 0.2, 3.8);
      double yaw = g_rand_double_range (rand, 0, 2 * G_PI);
      run (&near, x, y, yaw, G_PI / 3);
      run (&far, x + 1e6, y - 1e6, yaw, G_PI / 3);
      g_assert_cmpuint (near.res.cells.words[0], ==, far.res.cells.words[0]);
      g_assert_cmpuint (near.res.objects.words[0], ==, far.res.objects.words[0]);
      seen += pl_bitset_count (&near.res.cells);
    }
  g_assert_cmpuint (seen, >, 400);
  g_rand_free (rand);
  fixture_clear (&near);
  fixture_clear (&far);
}

static void
test_stair (void)
{
  Fixture f;
  fixture_init (&f, sample_scene_new (NULL));
  /* In the stairwell (cell 3, storey 0) looking west: the corridor door is
   * closed, but up the stair the landing's door opens on the lab. */
  PlView v = rooms_view (8.5, 1.5, G_PI, G_PI / 3, 0, 0);
  pl_reference_run (f.ref, &v, &f.res);
  g_assert_true (pl_bitset_get (&f.res.cells, 3));
  g_assert_true (pl_bitset_get (&f.res.cells, 4));
  g_assert_true (pl_bitset_get (&f.res.cells, 5));
  g_assert_false (pl_bitset_get (&f.res.cells, 0));
  guint storey_seen[2] = { 0, 0 };
  PlVec2 q[4];
  guint n, st;
  for (guint i = 0; pl_reference_piece (f.ref, i, q, &n, &st); i++)
    storey_seen[st]++;
  g_assert_cmpuint (storey_seen[0], >, 0);
  g_assert_cmpuint (storey_seen[1], >, 0);
  fixture_clear (&f);
}

static void
test_door_toggle (void)
{
  const double mid[1] = { 1.55 };
  Fixture f;
  fixture_init (&f, rooms_row_new (2, mid, NULL, pl_vec2 (0, 0)));
  run (&f, 1, 2, 0, G_PI / 3);
  g_assert_true (pl_bitset_get (&f.res.objects, 1));
  pl_scene_set_door_open (f.scene, (guint) f.scene->portals.v[0].opening, FALSE);
  pl_model_update_door (f.model, f.scene, (guint) f.scene->portals.v[0].opening);
  run (&f, 1, 2, 0, G_PI / 3);
  g_assert_false (pl_bitset_get (&f.res.objects, 1));
  fixture_clear (&f);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/reference/single-room", test_single_room);
  g_test_add_func ("/reference/behind-wall", test_behind_wall);
  g_test_add_func ("/reference/door-gap", test_door_gap);
  g_test_add_func ("/reference/far-from-origin", test_far_from_origin);
  g_test_add_func ("/reference/stair", test_stair);
  g_test_add_func ("/reference/door-toggle", test_door_toggle);
  return g_test_run ();
}
