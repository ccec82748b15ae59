/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-reference.c: the exact 2D reference on hand-built scenes with known answers. */
#define G_LOG_DOMAIN "test-reference"
#include "config.h"

#include <math.h>

#include "pl-reference.h"
#include "pl-geom.h"
#include "pl-model.h"
#include "rooms-sample.h"
#include "scene-sample.h"
#include "pl-scene-io.h"
#include "pl-generate.h"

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

/* ---- an independent check of the sweep by ray casting ----
 * Solids rebuilt here from the walls (openings cut, closed doors 4 cm slabs),
 * rays cast through the wedge against all their edges: every cell a ray
 * crosses for more than a millimetre before it stops must be in the
 * reference's visible cells. Views with the eye inside a solid are skipped
 * (there the reference sees through that solid, which a plain ray cast
 * would not). Only the eye's storey is cast. */

typedef struct { PlVec2 p[4]; } Solid;

static void
add_solid (GArray *solids, const PlWall *w, double u0, double u1, double v)
{
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  double len = sqrt (pl_vec2_dot (d, d));
  d = pl_vec2_scale (d, 1 / len);
  PlVec2 n = pl_vec2 (-d.y, d.x);
  Solid s;
  const double uu[4] = { u0, u1, u1, u0 }, vv[4] = { -v, -v, v, v };
  for (int k = 0; k < 4; k++)
    s.p[k] = pl_vec2_add (w->a, pl_vec2_add (pl_vec2_scale (d, uu[k]), pl_vec2_scale (n, vv[k])));
  g_array_append_val (solids, s);
}

static GArray *
build_solids (const PlScene *sc, guint storey)
{
  GArray *solids = g_array_new (FALSE, FALSE, sizeof (Solid));
  for (guint i = 0; i < sc->walls.n; i++)
    {
      const PlWall *w = &sc->walls.v[i];
      if (w->storey != storey)
        continue;
      double len = sqrt (pl_vec2_dot (pl_vec2_sub (w->b, w->a), pl_vec2_sub (w->b, w->a)));
      /* Openings of this wall, in order of offset (insertion sort). */
      guint ops[64], n = 0;
      for (guint o = 0; o < sc->openings.n && n < 64; o++)
        if (sc->openings.v[o].wall == i)
          {
            guint k = n++;
            while (k > 0 && sc->openings.v[ops[k - 1]].offset > sc->openings.v[o].offset)
              ops[k] = ops[k - 1], k--;
            ops[k] = o;
          }
      double cur = 0;
      for (guint k = 0; k < n; k++)
        {
          const PlOpening *op = &sc->openings.v[ops[k]];
          double u0 = CLAMP (op->offset, cur, len), u1 = CLAMP (op->offset + op->width, u0, len);
          if (u1 <= u0 || MIN (op->head, w->height) <= MAX (op->sill, 0))
            continue;
          if (u0 > cur)
            add_solid (solids, w, cur, u0, w->thickness / 2);
          if (op->kind == PL_OPENING_DOOR && !op->open)
            add_solid (solids, w, u0, u1, MIN (0.02, w->thickness / 2));
          cur = u1;
        }
      if (cur < len)
        add_solid (solids, w, cur, len, w->thickness / 2);
    }
  return solids;
}

/* Distance along the unit ray from e in direction d to the first solid edge. */
static double
cast (GArray *solids, PlVec2 e, PlVec2 d)
{
  double best = G_MAXDOUBLE;
  for (guint i = 0; i < solids->len; i++)
    {
      const Solid *s = &g_array_index (solids, Solid, i);
      for (int k = 0; k < 4; k++)
        {
          PlVec2 a = s->p[k], w = pl_vec2_sub (s->p[(k + 1) % 4], a);
          double den = pl_vec2_cross (d, w);
          if (den == 0)
            continue;
          PlVec2 ea = pl_vec2_sub (a, e);
          double t = pl_vec2_cross (ea, w) / den, u = pl_vec2_cross (ea, d) / den;
          if (t > 0 && u >= 0 && u <= 1)
            best = MIN (best, t);
        }
    }
  return best;
}

static gboolean
inside_solid (GArray *solids, PlVec2 e)
{
  for (guint i = 0; i < solids->len; i++)
    if (pl_convex_contains (g_array_index (solids, Solid, i).p, 4, e) >= 0)
      return TRUE;
  return FALSE;
}

/* The parameter interval of the ray inside the convex CCW cell polygon. */
static gboolean
ray_in_cell (const PlCell *c, PlVec2 e, PlVec2 d, double *t0, double *t1)
{
  *t0 = 0, *t1 = G_MAXDOUBLE;
  for (guint k = 0; k < c->polygon.n; k++)
    {
      PlVec2 a = c->polygon.v[k], w = pl_vec2_sub (c->polygon.v[(k + 1) % c->polygon.n], a);
      /* Inside: cross (w, p - a) >= 0, p = e + t d. */
      double s0 = pl_vec2_cross (w, pl_vec2_sub (e, a)), sd = pl_vec2_cross (w, d);
      if (sd == 0)
        {
          if (s0 < 0)
            return FALSE;
          continue;
        }
      double t = -s0 / sd;
      if (sd > 0)
        *t0 = MAX (*t0, t);
      else
        *t1 = MIN (*t1, t);
    }
  return *t1 > *t0;
}

static void
test_rays (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *file = g_build_filename (src ? src : PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  PlScene *scene = g_file_test (file, G_FILE_TEST_EXISTS) ? pl_scene_load (file, NULL, NULL) : NULL;
  if (scene == NULL)
    {
      PlGenerateOptions opt = { .preset = "department", .seed = 1 };
      scene = pl_generate (&opt, NULL, NULL);
    }
  if (scene == NULL)
    {
      g_test_skip ("no department scene");
      return;
    }
  Fixture f;
  fixture_init (&f, scene);
  GArray *solids[2] = { build_solids (scene, 0), scene->storeys.n > 1 ? build_solids (scene, 1) : NULL };
  GRand *rand = g_rand_new_with_seed (3);
  guint checked = 0, crossings = 0;
  for (guint i = 0; i < 300; i++)
    {
      PlView v;
      pl_reference_random_view (scene, rand, &v);
      GArray *so = solids[MIN (v.storey, 1u)];
      PlVec2 e = pl_vec2 (v.eye.x, v.eye.y);
      if (so == NULL || inside_solid (so, e))
        continue;
      pl_reference_run (f.ref, &v, &f.res);
      checked++;
      for (guint r = 0; r <= 600; r++)
        {
          /* Inside the horizontal fov, which the wedge contains. */
          double a = v.yaw - v.fov / 2 + v.fov * r / 600;
          PlVec2 d = pl_vec2 (cos (a), sin (a));
          double hit = cast (so, e, d);
          for (guint c = 0; c < scene->cells.n; c++)
            {
              const PlCell *cell = &scene->cells.v[c];
              double t0, t1;
              if (cell->storey != v.storey || !ray_in_cell (cell, e, d, &t0, &t1))
                continue;
              t1 = MIN (t1, hit);
              if (t1 - t0 > 1e-3)
                {
                  crossings++;
                  if (!pl_bitset_get (&f.res.cells, c))
                    g_error ("view %u ray %u: the ray crosses cell %u over [%g, %g] but the reference does not see it",
                             i, r, c, t0, t1);
                }
            }
        }
    }
  g_assert_cmpuint (checked, >, 200);
  g_assert_cmpuint (crossings, >, checked * 600);
  g_rand_free (rand);
  for (guint k = 0; k < 2; k++)
    if (solids[k])
      g_array_unref (solids[k]);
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
  g_test_add_func ("/reference/rays", test_rays);
  return g_test_run ();
}
