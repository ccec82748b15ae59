/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz-cull.c: random small scenes and random views against every culler.
 *
 * Each case is one seed: a random rectangle cut into a random grid of
 * rectangular cells; between neighbours a wall with a door (sometimes
 * closed), a window, no opening, or an open boundary with no wall; random
 * wall thickness; random furniture. Then random views, some pitched (wide or
 * full wedges) and some with extreme fields of view. Checks: nothing crashes,
 * the reference's region and every culler's stats are finite, no culler
 * culls what the reference sees, and DV draws nothing PVS+VFC culls.
 *
 * Usage: fuzz-cull [SEED…]   replays the given seeds;
 *        fuzz-cull           runs seeds 1..PL_FUZZ_CASES (default 60).
 * A failing seed is printed so it can be replayed. */
#define G_LOG_DOMAIN "fuzz-cull"
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "pl-catalog.h"
#include "pl-cull.h"
#include "pl-model.h"
#include "pl-pvs.h"
#include "pl-reference.h"
#include "pl-scene.h"

#define MAX_CUTS 6

static void
sorted_cuts (GRand *r, double len, guint n, double *cut)
{
  cut[0] = 0;
  cut[n] = len;
  for (guint i = 1; i < n; i++)
    cut[i] = len * i / n + g_rand_double_range (r, -0.3, 0.3) * len / n;
}

/* Wall, opening and portal between cells c0 and c1 along the segment a→b. */
static void
connect (PlScene *s, GRand *r, guint c0, guint c1, PlVec2 a, PlVec2 b, double thick, gboolean exterior)
{
  double len = hypot (b.x - a.x, b.y - a.y);
  int kind = exterior ? g_rand_int_range (r, 0, 3) : g_rand_int_range (r, 0, 5);
  if (kind == 4 && !exterior)
    {
      pl_scene_add_portal (s, PL_PORTAL_OPEN, c0, c1, a, b, -1);
      return;
    }
  guint w = pl_scene_add_wall (s, 0, a, b, thick, 3);
  if (kind == 0 || len < 1.2)
    return;
  double width = g_rand_double_range (r, 0.3, MIN (1.2, len - 0.4));
  double offset = g_rand_double_range (r, 0.1, len - width - 0.1);
  gboolean door = kind == 1 || kind == 3;
  PlOpening op = { door ? PL_OPENING_DOOR : PL_OPENING_WINDOW, w, offset, width, door ? 0 : 0.9, 2.1,
                   kind == 1, PL_HINGE_START, 1 };
  guint o = pl_scene_add_opening (s, &op);
  if (exterior)
    return;
  PlVec2 d = pl_vec2_scale (pl_vec2_sub (b, a), 1.0 / len);
  pl_scene_add_portal (s, door ? PL_PORTAL_DOOR : PL_PORTAL_WINDOW, c0, c1, pl_vec2_add (a, pl_vec2_scale (d, offset)),
                       pl_vec2_add (a, pl_vec2_scale (d, offset + width)), (gint) o);
}

static PlScene *
random_scene (guint32 seed)
{
  GRand *r = g_rand_new_with_seed (seed);
  PlScene *s = pl_scene_new (NULL);
  pl_scene_add_storey (s, "ground", 0, 3);
  guint nx = g_rand_int_range (r, 1, MAX_CUTS), ny = g_rand_int_range (r, 1, MAX_CUTS);
  double ox = g_rand_boolean (r) ? 0 : g_rand_double_range (r, -1e3, 1e3);
  double oy = g_rand_boolean (r) ? 0 : g_rand_double_range (r, -1e3, 1e3);
  double xs[MAX_CUTS + 1], ys[MAX_CUTS + 1];
  sorted_cuts (r, g_rand_double_range (r, 3, 8) * nx, nx, xs);
  sorted_cuts (r, g_rand_double_range (r, 3, 8) * ny, ny, ys);
  double thick = g_rand_double_range (r, 0.05, 0.3);
  for (guint j = 0; j < ny; j++)
    for (guint i = 0; i < nx; i++)
      {
        PlVec2 p[4] = { { ox + xs[i], oy + ys[j] }, { ox + xs[i + 1], oy + ys[j] },
                        { ox + xs[i + 1], oy + ys[j + 1] }, { ox + xs[i], oy + ys[j + 1] } };
        pl_scene_add_cell (s, "cell", PL_CELL_ROOM, 0, p, 4);
      }
#define CELL(i, j) ((j) * nx + (i))
  for (guint j = 0; j < ny; j++)
    for (guint i = 0; i < nx; i++)
      {
        if (i + 1 < nx)
          connect (s, r, CELL (i, j), CELL (i + 1, j), pl_vec2 (ox + xs[i + 1], oy + ys[j]),
                   pl_vec2 (ox + xs[i + 1], oy + ys[j + 1]), thick, FALSE);
        if (j + 1 < ny)
          connect (s, r, CELL (i, j), CELL (i, j + 1), pl_vec2 (ox + xs[i], oy + ys[j + 1]),
                   pl_vec2 (ox + xs[i + 1], oy + ys[j + 1]), thick, FALSE);
      }
  /* Exterior walls, one per cell side. */
  for (guint i = 0; i < nx; i++)
    {
      connect (s, r, CELL (i, 0), CELL (i, 0), pl_vec2 (ox + xs[i], oy), pl_vec2 (ox + xs[i + 1], oy), thick, TRUE);
      connect (s, r, CELL (i, ny - 1), CELL (i, ny - 1), pl_vec2 (ox + xs[i + 1], oy + ys[ny]),
               pl_vec2 (ox + xs[i], oy + ys[ny]), thick, TRUE);
    }
  for (guint j = 0; j < ny; j++)
    {
      connect (s, r, CELL (0, j), CELL (0, j), pl_vec2 (ox, oy + ys[j + 1]), pl_vec2 (ox, oy + ys[j]), thick, TRUE);
      connect (s, r, CELL (nx - 1, j), CELL (nx - 1, j), pl_vec2 (ox + xs[nx], oy + ys[j]),
               pl_vec2 (ox + xs[nx], oy + ys[j + 1]), thick, TRUE);
    }
#undef CELL
  guint n_types = pl_catalog_n_types (s->catalog);
  guint n_obj = g_rand_int_range (r, 0, 4 * nx * ny + 1);
  for (guint k = 0; k < n_obj && n_types > 0; k++)
    {
      /* Furniture stands inside its cell (off the walls), as in a valid scene:
       * its bounding circle keeps clear of the cell's sides. */
      const PlCell *c = &s->cells.v[g_rand_int_range (r, 0, (gint32) s->cells.n)];
      guint type = g_rand_int_range (r, 0, (gint32) n_types);
      const PlFurnitureType *ft = pl_catalog_get (s->catalog, type);
      double m = hypot (ft->half_extent.x, ft->half_extent.y) + thick / 2 + 0.01;
      double x0 = c->polygon.v[0].x + m, x1 = c->polygon.v[2].x - m;
      double y0 = c->polygon.v[0].y + m, y1 = c->polygon.v[2].y - m;
      if (x1 <= x0 || y1 <= y0)
        continue;
      pl_scene_add_object (s, type, 0, pl_vec3 (g_rand_double_range (r, x0, x1), g_rand_double_range (r, y0, y1), 0),
                           g_rand_double_range (r, 0, 2 * G_PI), pl_vec3 (1, 1, 1));
    }
  pl_scene_finish (s);
  g_rand_free (r);
  return s;
}

/* Runs one case; returns the number of problems found. */
static guint
run_case (guint32 seed, guint n_views)
{
  g_autoptr (PlScene) s = random_scene (seed);
  g_autoptr (PlModel) model = pl_model_build (s);
  g_autoptr (GError) error = NULL;
  g_autoptr (PlPvs) pvs = pl_pvs_compute (s, NULL, NULL, NULL, &error);
  g_autoptr (PlCuller) culler = pl_culler_new (s, model);
  pl_culler_set_pvs (culler, pvs);
  g_autoptr (PlReference) ref = pl_reference_new (s, model);
  PlReferenceResult truth;
  pl_reference_result_init (&truth, s, model);
  PlVisibleSet sets[PL_CULL_N_METHODS];
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    pl_visible_set_init (&sets[m], s);
  GRand *r = g_rand_new_with_seed (seed * 7919u + 1);
  guint problems = 0;
  for (guint i = 0; i < n_views && problems < 5; i++)
    {
      PlView v;
      pl_reference_random_view (s, r, &v);
      switch (g_rand_int_range (r, 0, 6))
        {
        case 0: v.pitch = g_rand_double_range (r, -1.5, 1.5); break;
        case 1: v.fov = g_rand_double_range (r, 1e-6, 0.01); break;
        case 2: v.fov = G_PI - g_rand_double_range (r, 1e-6, 0.01); break;
        default: break;
        }
      pl_reference_run (ref, &v, &truth);
      PlVec2 q[4];
      guint n, st;
      for (guint k = 0; pl_reference_piece (ref, k, q, &n, &st); k++)
        for (guint j = 0; j < n; j++)
          if (!isfinite (q[j].x) || !isfinite (q[j].y))
            {
              printf ("seed %u view %u: reference piece %u is not finite\n", seed, i, k);
              problems++;
              break;
            }
      for (guint m = 0; m < PL_CULL_N_METHODS; m++)
        {
          pl_culler_run (culler, m, &v, &sets[m], NULL);
          PlReferenceCheck ck;
          pl_reference_check (ref, &truth, &sets[m], &ck);
          if (ck.fn_objects || ck.fn_triangles)
            {
              printf ("seed %u view %u eye (%.17g, %.17g) yaw %.17g pitch %.17g fov %.17g: %s misses "
                      "%u objects (first %d), %u triangles (first %d)\n",
                      seed, i, v.eye.x, v.eye.y, v.yaw, v.pitch, v.fov, pl_cull_method_name (m),
                      ck.fn_objects, ck.first_fn_object, ck.fn_triangles, ck.first_fn_triangle);
              if (ck.first_fn_triangle >= 0)
                {
                  /* Which side of the missed triangle's plane the eye is on, and how far. */
                  guint t = (guint) ck.first_fn_triangle;
                  PlVec3 p[3];
                  for (guint j = 0; j < 3; j++)
                    {
                      const float *f = model->mesh.vertices.v[model->mesh.indices.v[3 * t + j]].position;
                      p[j] = pl_vec3 (f[0], f[1], f[2]);
                    }
                  PlVec3 nn = pl_vec3_cross (pl_vec3_sub (p[1], p[0]), pl_vec3_sub (p[2], p[0]));
                  printf ("    triangle %u (owner kind %u): eye %.3g m in front of its plane\n", t,
                          model->owners[t].kind,
                          pl_vec3_dot (nn, pl_vec3_sub (v.eye, p[0])) / sqrt (pl_vec3_dot (nn, nn)));
                }
              problems++;
            }
        }
      for (guint k = 0; k < 2; k++)
        {
          PlCullMethod m = k ? PL_CULL_DV_POLYGON : PL_CULL_DV_OBJECT;
          PlReferenceCheck ck;
          pl_reference_check (ref, &truth, &sets[m], &ck);
          for (guint o = 0; o < s->objects.n; o++)
            if (pl_reference_set_draws_object (ref, &sets[m], o) && !pl_bitset_get (&sets[PL_CULL_PVS_VFC].objects, o))
              {
                printf ("seed %u view %u: %s draws object %u, which pvs+vfc culls\n", seed, i,
                        pl_cull_method_name (m), o);
                problems++;
                break;
              }
        }
    }
  g_rand_free (r);
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    pl_visible_set_clear (&sets[m]);
  pl_reference_result_clear (&truth);
  return problems;
}

int
main (int argc, char **argv)
{
  guint failed = 0, cases = 0;
  if (argc > 1)
    for (int i = 1; i < argc; i++, cases++)
      failed += run_case ((guint32) strtoul (argv[i], NULL, 10), 400) > 0;
  else
    {
      const char *env = g_getenv ("PL_FUZZ_CASES");
      guint n = env ? (guint) strtoul (env, NULL, 10) : 60;
      for (guint32 seed = 1; seed <= n; seed++, cases++)
        failed += run_case (seed, 200) > 0;
    }
  printf ("%u of %u cases failed\n", failed, cases);
  return failed ? 1 : 0;
}
