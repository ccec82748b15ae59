/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-conservative.c: property tests. Over 10,000 random views of the
 * department and 10,000 of three generated grids (eye uniformly inside a
 * random cell, random yaw; some eyes land inside a wall's thickness), every
 * culler draws everything the exact 2D reference sees (no false negative,
 * objects and triangles), DV never draws an object that PVS+VFC culls, and
 * every cell DV enters is in the PVS of the eye's cell. */
#define G_LOG_DOMAIN "test-conservative"
#include "config.h"

#include <math.h>
#include <stdio.h>

#include "pl-cull.h"
#include "pl-generate.h"
#include "pl-model.h"
#include "pl-pvs.h"
#include "pl-reference.h"
#include "pl-scene-io.h"

typedef struct {
  guint fn[PL_CULL_N_METHODS];
  guint fn_in_wall[PL_CULL_N_METHODS];   /* of which the eye was inside a wall's thickness */
  guint containment;
  guint views;
} Tally;

/* TRUE when the eye lies inside (or on) the solid of a wall of its storey. */
static gboolean
eye_in_wall (const PlScene *s, const PlView *v)
{
  for (guint i = 0; i < s->walls.n; i++)
    {
      const PlWall *w = &s->walls.v[i];
      if (w->storey != v->storey)
        continue;
      PlVec2 d = pl_vec2_sub (w->b, w->a), q = pl_vec2_sub (pl_vec2 (v->eye.x, v->eye.y), w->a);
      double len2 = pl_vec2_dot (d, d), u = pl_vec2_dot (q, d);
      if (u < 0 || u > len2)
        continue;
      double dist = fabs (pl_vec2_cross (d, q)) / sqrt (len2);
      if (dist <= w->thickness / 2)
        return TRUE;
    }
  return FALSE;
}

static void
report_view (const char *what, const char *scene, guint i, const PlView *v, PlCullMethod m, gint object, gint tri)
{
  g_test_message ("%s: %s view %u eye (%.17g, %.17g, %.17g) yaw %.17g storey %u: %s object %d triangle %d",
                  scene, what, i, v->eye.x, v->eye.y, v->eye.z, v->yaw, v->storey, pl_cull_method_name (m),
                  object, tri);
}

static void
run_views (const char *name, const PlScene *scene, guint n_views, guint32 seed, Tally *tally)
{
  g_autoptr (PlModel) model = pl_model_build (scene);
  g_autoptr (GError) error = NULL;
  g_autoptr (PlPvs) pvs = pl_pvs_compute (scene, NULL, NULL, NULL, &error);
  g_assert_no_error (error);
  g_autoptr (PlCuller) culler = pl_culler_new (scene, model);
  pl_culler_set_pvs (culler, pvs);
  g_autoptr (PlReference) ref = pl_reference_new (scene, model);
  PlReferenceResult truth;
  pl_reference_result_init (&truth, scene, model);
  PlVisibleSet sets[PL_CULL_N_METHODS];
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    pl_visible_set_init (&sets[m], scene);
  GRand *rand = g_rand_new_with_seed (seed);
  guint visible = 0;
  for (guint i = 0; i < n_views; i++)
    {
      PlView view;
      pl_reference_random_view (scene, rand, &view);
      pl_reference_run (ref, &view, &truth);
      visible += truth.n_objects;
      gboolean in_wall = eye_in_wall (scene, &view);
      for (guint m = 0; m < PL_CULL_N_METHODS; m++)
        {
          pl_culler_run (culler, m, &view, &sets[m], NULL);
          PlReferenceCheck ck;
          pl_reference_check (ref, &truth, &sets[m], &ck);
          if (ck.fn_objects || ck.fn_triangles)
            {
              tally->fn_in_wall[m] += in_wall;
              tally->fn[m]++;
              if ((in_wall ? tally->fn_in_wall[m] : tally->fn[m] - tally->fn_in_wall[m]) <= 3)
                report_view (in_wall ? "false negative (eye in a wall)" : "false negative", name, i, &view, m,
                             ck.first_fn_object, ck.first_fn_triangle);
            }
        }
      for (guint k = 0; k < 2; k++)
        {
          PlCullMethod m = k ? PL_CULL_DV_POLYGON : PL_CULL_DV_OBJECT;
          PlReferenceCheck ck;
          pl_reference_check (ref, &truth, &sets[m], &ck);
          gboolean outside = FALSE;
          for (guint o = 0; o < scene->objects.n && !outside; o++)
            if (pl_reference_set_draws_object (ref, &sets[m], o) && !pl_bitset_get (&sets[PL_CULL_PVS_VFC].objects, o))
              {
                if (tally->containment < 3)
                  report_view ("DV draws an object outside PVS+VFC", name, i, &view, m, (gint) o, -1);
                outside = TRUE;
              }
          /* Cells too: every cell DV enters is in the PVS of the eye's cells
           * (checked where those are just the cells containing the eye: an
           * eye inside a wall's thickness also starts in the cells beyond). */
          guint eye_cells[8];
          guint ne = in_wall ? 0 : pl_scene_locate (scene, view.storey, pl_vec2 (view.eye.x, view.eye.y), eye_cells, 8);
          for (guint c = 0; c < scene->cells.n && !outside && ne > 0; c++)
            {
              if (!pl_bitset_get (&sets[m].cells, c))
                continue;
              gboolean in_pvs = FALSE;
              for (guint k2 = 0; k2 < ne && !in_pvs; k2++)
                in_pvs = pl_bitset_get (pl_pvs_cells (pvs, eye_cells[k2]), c);
              if (!in_pvs)
                {
                  if (tally->containment < 3)
                    g_test_message ("%s view %u: %s enters cell %u, outside the PVS of the eye's cell", name, i,
                                    pl_cull_method_name (m), c);
                  outside = TRUE;
                }
            }
          tally->containment += outside;
        }
      tally->views++;
    }
  /* The property is not vacuous: the views do see things. */
  g_assert_cmpuint (visible, >, n_views);
  g_rand_free (rand);
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    pl_visible_set_clear (&sets[m]);
  pl_reference_result_clear (&truth);
}

static void
assert_clean (const Tally *t)
{
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    if (t->fn[m])
      g_test_message ("%s: false negatives in %u of %u views (%u with the eye inside a wall's thickness)",
                      pl_cull_method_name (m), t->fn[m], t->views, t->fn_in_wall[m]);
  if (t->containment)
    g_test_message ("DV drew objects or entered cells PVS+VFC culled in %u of %u (view, DV method) pairs",
                    t->containment, t->views);
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    g_assert_cmpuint (t->fn[m], ==, 0);
  g_assert_cmpuint (t->containment, ==, 0);
}

static PlScene *
department (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *file = g_build_filename (src ? src : PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  if (g_file_test (file, G_FILE_TEST_EXISTS))
    {
      g_autoptr (GError) error = NULL;
      PlScene *s = pl_scene_load (file, NULL, &error);
      g_assert_no_error (error);
      return s;
    }
  PlGenerateOptions opt = { .preset = "department", .seed = 1 };
  return pl_generate (&opt, NULL, NULL);
}

static void
test_department (void)
{
  g_autoptr (PlScene) s = department ();
  if (s == NULL)
    {
      g_test_skip ("neither resources/scenes/department.json nor the department generator is available");
      return;
    }
  Tally t = { 0 };
  run_views ("department", s, 10000, 1, &t);
  assert_clean (&t);
}

static void
test_grids (void)
{
  static const struct { guint cells; guint views; guint64 seed; } grids[] = {
    { 60, 4000, 1 }, { 200, 4000, 2 }, { 600, 2000, 3 },
  };
  Tally t = { 0 };
  for (guint k = 0; k < G_N_ELEMENTS (grids); k++)
    {
      PlGenerateOptions opt = { .preset = "grid", .seed = grids[k].seed, .cells = grids[k].cells };
      g_autoptr (GError) error = NULL;
      g_autoptr (PlScene) s = pl_generate (&opt, NULL, &error);
      if (s == NULL)
        {
          g_test_skip ("the grid generator is not available");
          return;
        }
      char name[32];
      g_snprintf (name, sizeof name, "grid %u", grids[k].cells);
      run_views (name, s, grids[k].views, (guint32) k + 11, &t);
    }
  assert_clean (&t);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/conservative/department", test_department);
  g_test_add_func ("/conservative/grids", test_grids);
  return g_test_run ();
}
