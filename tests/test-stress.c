/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-stress"
#include "config.h"

#include <math.h>

#include "pl-model.h"
#include "pl-dv.h"
#include "pl-vfc.h"
#include "cull-fixtures.h"

/* Numerical stress suite: adversarial scenes and views. For every view, no
 * crash, no NaN in the trace or the stats, DV within VFC, and nothing that
 * the brute-force ray sampler (cull-fixtures.h) reaches is culled. */

typedef struct {
  const PlScene *s;
  PlCuller      *c;
  PlVisibleSet   vfc, dvo, dvp;
  PlBitset       bc, bo;
  PlDvTrace     *trace;
  GRand         *rng;
  guint          views;
} Checker;

static void
checker_init (Checker *k, const PlScene *s, const PlModel *m, guint32 seed)
{
  memset (k, 0, sizeof *k);
  k->s = s;
  k->c = pl_culler_new (s, m);
  pl_visible_set_init (&k->vfc, s);
  pl_visible_set_init (&k->dvo, s);
  pl_visible_set_init (&k->dvp, s);
  pl_bitset_init (&k->bc, s->cells.n);
  pl_bitset_init (&k->bo, s->objects.n);
  k->trace = pl_dv_trace_new ();
  k->rng = g_rand_new_with_seed (seed);
}

static void
checker_clear (Checker *k)
{
  pl_culler_free (k->c);
  pl_visible_set_clear (&k->vfc);
  pl_visible_set_clear (&k->dvo);
  pl_visible_set_clear (&k->dvp);
  pl_bitset_clear (&k->bc);
  pl_bitset_clear (&k->bo);
  pl_dv_trace_free (k->trace);
  g_rand_free (k->rng);
}

static void
assert_wedge_finite (const PlWedge *w)
{
  g_assert_false (isnan (w->apex.x) || isnan (w->apex.y));
  if (w->full)
    return;
  const double v[] = { w->left.x, w->left.y, w->right.x, w->right.y, w->left_pt.x, w->left_pt.y,
                       w->right_pt.x, w->right_pt.y, w->left_len, w->right_len };
  for (guint i = 0; i < G_N_ELEMENTS (v); i++)
    g_assert_true (isfinite (v[i]));
  g_assert_false (isnan (pl_wedge_angle (w)));
}

/* Runs every method on v and checks the properties; `brute_rays` > 0 also
 * compares with the sampler (level views only). */
static void
check_view (Checker *k, const PlView *v, guint brute_rays)
{
  gboolean in_cell = pl_culler_run (k->c, PL_CULL_DV_OBJECT, v, &k->dvo, k->trace);
  for (guint i = 0; i < pl_dv_trace_n_steps (k->trace); i++)
    assert_wedge_finite (&pl_dv_trace_get_step (k->trace, i)->wedge);
  g_assert_cmpint (pl_culler_run (k->c, PL_CULL_DV_POLYGON, v, &k->dvp, NULL), ==, in_cell);
  g_assert_true (pl_culler_run (k->c, PL_CULL_VFC_BOX, v, &k->vfc, NULL));
  for (PlCullMethod m = PL_CULL_NONE; m < PL_CULL_N_METHODS; m++)
    if (m != PL_CULL_PVS_VFC)
      {
        PlVisibleSet tmp;
        pl_visible_set_init (&tmp, k->s);
        pl_culler_run (k->c, m, v, &tmp, NULL);
        g_assert_cmpuint (tmp.stats.objects_accepted, <=, k->s->objects.n);
        pl_visible_set_clear (&tmp);
      }
  g_assert_true (fx_bitset_subset (&k->dvo.objects, &k->vfc.objects));
  g_assert_true (fx_bitset_subset (&k->dvo.cells, &k->vfc.cells));
  g_assert_true (fx_bitset_subset (&k->dvp.cells, &k->dvo.cells));
  g_assert_true (fx_bitset_subset (&k->dvp.objects, &k->dvo.objects));
  if (brute_rays > 0 && in_cell)
    {
      pl_bitset_reset (&k->bc);
      pl_bitset_reset (&k->bo);
      fx_brute_view (k->s, v, brute_rays, k->rng, &k->bc, &k->bo);
      gint cell = fx_first_missing (&k->bc, &k->dvo.cells);
      gint obj = fx_first_missing (&k->bo, &k->dvo.objects);
      if (cell >= 0 || obj >= 0 || !fx_bitset_subset (&k->bc, &k->dvp.cells))
        g_error ("view (%.17g, %.17g) yaw %.17g fov %.17g: cell %d / object %d reached by a ray but culled",
                 v->eye.x, v->eye.y, v->yaw, v->fov, cell, obj);
    }
  k->views++;
}

/* Cells [2i, 2i+2] x [-1, 1] in a row; the portal between cell i and i+1 at
 * x = 2i + 2 spans y in [0, 1] after even cells and [-1, 0] after odd ones,
 * so the line y = 0 grazes every portal endpoint. `jitter` moves each
 * shared endpoint off that line by that many ulps (alternating sign). */
static PlScene *
grazing_row (PlCatalog *cat, guint n, double ox, int jitter)
{
  PlScene *s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  for (guint i = 0; i < n; i++)
    fx_rect (s, 0, ox + 2.0 * i, -1, ox + 2.0 * i + 2, 1);
  for (guint i = 0; i + 1 < n; i++)
    {
      double x = ox + 2.0 * i + 2, y0 = 0;
      for (int j = 0; j < abs (jitter); j++)
        y0 = nextafter (y0, (jitter > 0) == (i % 2 == 0) ? 1 : -1);
      if (i % 2 == 0)
        pl_scene_add_portal (s, PL_PORTAL_OPEN, i, i + 1, pl_vec2 (x, y0), pl_vec2 (x, 1), -1);
      else
        pl_scene_add_portal (s, PL_PORTAL_OPEN, i, i + 1, pl_vec2 (x, -1), pl_vec2 (x, y0), -1);
    }
  for (guint i = 0; i < n; i += 3)
    fx_object (s, "bin", 0, ox + 2.0 * i + 1, 0, 0, 0);
  pl_scene_finish (s);
  return s;
}

static void
test_grazing_portals (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  const double offs[] = { 0, 1.0e6 };
  const int jitters[] = { 0, 1, -1, 3 };
  for (guint o = 0; o < G_N_ELEMENTS (offs); o++)
    for (guint j = 0; j < G_N_ELEMENTS (jitters); j++)
      {
        g_autoptr (PlScene) s = grazing_row (cat, 24, offs[o], jitters[j]);
        Checker k;
        checker_init (&k, s, NULL, 5 + j);
        /* On the line, a hair above and below it, at several fovs. */
        const double ys[] = { 0, 1e-300, -1e-300, 1e-12, -1e-12, 0.25 };
        const double fovs[] = { 1e-7, 10, 90, 179.99 };
        for (guint y = 0; y < G_N_ELEMENTS (ys); y++)
          for (guint f = 0; f < G_N_ELEMENTS (fovs); f++)
            {
              PlView v = fx_view (offs[o] + 1, ys[y], 0, fovs[f]);
              check_view (&k, &v, 200);
              if (jitters[j] == 0 && ys[y] == 0)
                {
                  /* The grazing ray reaches the end of the row. */
                  g_assert_true (pl_bitset_get (&k.dvo.cells, s->cells.n - 1));
                  g_assert_true (pl_bitset_get (&k.dvo.objects, (s->cells.n - 1) / 3));
                }
            }
        checker_clear (&k);
      }
}

/* Random grids at large offsets, with 10^-9 m doors among the ordinary ones. */
static void
test_huge_coordinates (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  const double offs[][2] = { { 1.0e6, 1.0e6 }, { -5.0e6, 3.0e6 }, { 9.5e6, -9.5e6 } };
  for (guint o = 0; o < G_N_ELEMENTS (offs); o++)
    {
      FxGridSpec g = { 6, 5, 3.7, 4.1, offs[o][0], offs[o][1], 0.2, 0.6, 0.2, 0.7, 1e-9, 2, 40 + o };
      g_autoptr (PlScene) s = fx_grid_scene (&g, cat);
      Checker k;
      checker_init (&k, s, NULL, 17 + o);
      for (guint i = 0; i < 80; i++)
        {
          PlView v = fx_view (g.ox + g_rand_double_range (k.rng, 0, g.nx * g.w),
                              g.oy + g_rand_double_range (k.rng, 0, g.ny * g.h),
                              g_rand_double_range (k.rng, -G_PI, G_PI), g_rand_double_range (k.rng, 5, 170));
          check_view (&k, &v, 150);
        }
      checker_clear (&k);
    }
}

/* Zero-width portals (a == b) and 10^-9 m ones, seen straight on and
 * exactly through their points. */
static void
test_degenerate_portals (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  const double widths[] = { 0, 1e-9, 1e-300 };
  for (guint w = 0; w < G_N_ELEMENTS (widths); w++)
    {
      g_autoptr (PlScene) s = pl_scene_new (cat);
      pl_scene_add_storey (s, "ground", 0, 3);
      guint a = fx_rect (s, 0, 0, 0, 4, 4), b = fx_rect (s, 0, 4, 0, 8, 4), c = fx_rect (s, 0, 8, 0, 12, 4);
      pl_scene_add_portal (s, PL_PORTAL_OPEN, a, b, pl_vec2 (4, 2), pl_vec2 (4, 2 + widths[w]), -1);
      pl_scene_add_portal (s, PL_PORTAL_OPEN, b, c, pl_vec2 (8, 3), pl_vec2 (8, 3 + widths[w]), -1);
      fx_object (s, "bin", 0, 6, 2.5, 0, 0);
      fx_object (s, "bin", 0, 10, 3.5, 0, 0);
      pl_scene_finish (s);
      Checker k;
      checker_init (&k, s, NULL, 3);
      const double ex[] = { 0.5, 2, 3.999, 4 };
      for (guint e = 0; e < G_N_ELEMENTS (ex); e++)
        for (guint yaw = 0; yaw < 8; yaw++)
          {
            PlView v = fx_view (ex[e], 1, yaw * G_PI / 4 - G_PI, 120);
            check_view (&k, &v, 100);
          }
      /* Through both points at once: eye (0,1), (4,2), (8,3) are collinear. */
      PlView v = fx_view (0, 1, atan2 (1, 4), 30);
      check_view (&k, &v, 100);
      g_assert_true (pl_bitset_get (&k.dvo.cells, c));
      checker_clear (&k);
    }
}

/* A ring of n trapezoidal cells between two concentric n-gons joined by open
 * portals (one long cycle), and a straight corridor of n cells in a row. */
static PlScene *
ring_scene (PlCatalog *cat, guint n, double r_in, double r_out)
{
  PlScene *s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  for (guint i = 0; i < n; i++)
    {
      double t0 = 2 * G_PI * i / n, t1 = 2 * G_PI * (i + 1) / n;
      const PlVec2 p[4] = { { r_in * cos (t0), r_in * sin (t0) }, { r_out * cos (t0), r_out * sin (t0) },
                            { r_out * cos (t1), r_out * sin (t1) }, { r_in * cos (t1), r_in * sin (t1) } };
      pl_scene_add_cell (s, "ring", PL_CELL_CORRIDOR, 0, p, 4);
    }
  for (guint i = 0; i < n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      pl_scene_add_portal (s, PL_PORTAL_OPEN, i, (i + 1) % n, c->polygon.v[2], c->polygon.v[3], -1);
    }
  for (guint i = 0; i < n; i += 7)
    {
      double t = 2 * G_PI * (i + 0.5) / n, r = (r_in + r_out) / 2;
      fx_object (s, "bin", 0, r * cos (t), r * sin (t), 0, t);
    }
  pl_scene_finish (s);
  return s;
}

static void
test_long_cycle (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = ring_scene (cat, 3000, 1000, 1004);
  Checker k;
  checker_init (&k, s, NULL, 23);
  const PlCell *c0 = &s->cells.v[0];
  PlVec2 mid = pl_vec2 ((c0->polygon.v[0].x + c0->polygon.v[2].x) / 2, (c0->polygon.v[0].y + c0->polygon.v[2].y) / 2);
  const double yaws[] = { G_PI / 2, -G_PI / 2, 0, G_PI, G_PI / 2 + 0.003 };
  for (guint i = 0; i < G_N_ELEMENTS (yaws); i++)
    {
      PlView v = fx_view (mid.x, mid.y, yaws[i], 90);
      check_view (&k, &v, 200);
      /* Along the ring: the cells up to where the outer wall cuts the view. */
      g_assert_cmpint (k.dvo.method, ==, PL_CULL_DV_OBJECT);
      g_assert_cmpuint (k.dvo.stats.cells_visited, <, 400);
    }
  /* The whole plane (a pitched, wide camera) from every cell of a sample. */
  for (guint i = 0; i < s->cells.n; i += 150)
    {
      const PlCell *c = &s->cells.v[i];
      PlView v = fx_view ((c->polygon.v[0].x + c->polygon.v[2].x) / 2, (c->polygon.v[0].y + c->polygon.v[2].y) / 2,
                          0, 170);
      v.pitch = 1.2;
      check_view (&k, &v, 0);
      g_assert_cmpuint (pl_bitset_count (&k.dvo.cells), >=, 2);
    }
  checker_clear (&k);

  /* 2000 cells in a straight line: every one is visible from the end, and no
   * depth limit may stop the walk. */
  g_autoptr (PlScene) row = pl_scene_new (cat);
  pl_scene_add_storey (row, "ground", 0, 3);
  for (guint i = 0; i < 2000; i++)
    fx_rect (row, 0, i, 0, i + 1, 2);
  for (guint i = 0; i + 1 < 2000; i++)
    pl_scene_add_portal (row, PL_PORTAL_OPEN, i, i + 1, pl_vec2 (i + 1, 0), pl_vec2 (i + 1, 2), -1);
  fx_object (row, "bin", 0, 1999.5, 1, 0, 0);
  pl_scene_finish (row);
  checker_init (&k, row, NULL, 29);
  PlView v = fx_view (0.25, 1, 0, 30);
  check_view (&k, &v, 50);
  g_assert_cmpuint (pl_bitset_count (&k.dvo.cells), ==, 2000);
  g_assert_true (pl_bitset_get (&k.dvo.objects, 0));
  checker_clear (&k);
}

/* The eye in every corner of every cell, at edge midpoints and on every
 * portal endpoint (on cell boundaries and inside wall thickness), looking
 * every way, also at fov near 0 and near 180 degrees. */
static void
test_eye_on_boundaries (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  FxGridSpec g = { 4, 3, 4, 3, 0, 0, 0.3, 0.6, 0.2, 0.8, 0, 3, 77 };
  g_autoptr (PlScene) s = fx_grid_scene (&g, cat);
  g_autoptr (PlModel) m = pl_model_build (s);
  Checker k;
  checker_init (&k, s, m, 31);
  PL_ARRAY (PlVec2) eyes = { 0 };
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      for (guint j = 0; j < c->polygon.n; j++)
        {
          PlVec2 a = c->polygon.v[j], b = c->polygon.v[(j + 1) % c->polygon.n];
          PL_ARRAY_APPEND (eyes, a);
          PL_ARRAY_APPEND (eyes, pl_vec2_lerp (a, b, 0.5));
        }
    }
  for (guint p = 0; p < s->portals.n; p++)
    {
      PL_ARRAY_APPEND (eyes, s->portals.v[p].a);
      PL_ARRAY_APPEND (eyes, s->portals.v[p].b);
    }
  const double fovs[] = { 1e-6, 60, 179.9 };
  for (guint e = 0; e < eyes.n; e++)
    for (guint y = 0; y < 4; y++)
      {
        PlView v = fx_view (eyes.v[e].x, eyes.v[e].y, y * G_PI / 2 + 0.3, fovs[(e + y) % 3]);
        check_view (&k, &v, 60);
      }
  g_assert_cmpuint (k.views, >, 200);
  PL_ARRAY_CLEAR (eyes);
  checker_clear (&k);
}

/* Random scenes and views, pitched ones included: no crash, no NaN, DV
 * within VFC; level views also against the sampler. */
static void
test_fuzz (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (GRand) rng = g_rand_new_with_seed (97);
  for (guint sc = 0; sc < 8; sc++)
    {
      FxGridSpec g = { g_rand_int_range (rng, 1, 7), g_rand_int_range (rng, 1, 6),
                       g_rand_double_range (rng, 1.5, 6), g_rand_double_range (rng, 1.5, 6),
                       g_rand_double_range (rng, -1e4, 1e4), g_rand_double_range (rng, -1e4, 1e4),
                       g_rand_double (rng) * 0.5, 0.5, 0.3, g_rand_double (rng), sc % 2 ? 1e-9 : 0,
                       g_rand_int_range (rng, 0, 5), 1000 + sc };
      g_autoptr (PlScene) s = fx_grid_scene (&g, cat);
      g_autoptr (PlModel) m = pl_model_build (s);
      Checker k;
      checker_init (&k, s, m, 300 + sc);
      for (guint i = 0; i < 60; i++)
        {
          PlView v = fx_view (g.ox + g_rand_double_range (rng, -0.5, g.nx * g.w + 0.5),
                              g.oy + g_rand_double_range (rng, -0.5, g.ny * g.h + 0.5),
                              g_rand_double_range (rng, -10, 10), g_rand_double_range (rng, 0.001, 179.999));
          gboolean level = i % 3 != 0;
          if (!level)
            v.pitch = g_rand_double_range (rng, -1.6, 1.6);
          check_view (&k, &v, level ? 80 : 0);
        }
      checker_clear (&k);
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/cull/stress/grazing-portals", test_grazing_portals);
  g_test_add_func ("/cull/stress/huge-coordinates", test_huge_coordinates);
  g_test_add_func ("/cull/stress/degenerate-portals", test_degenerate_portals);
  g_test_add_func ("/cull/stress/long-cycle", test_long_cycle);
  g_test_add_func ("/cull/stress/eye-on-boundaries", test_eye_on_boundaries);
  g_test_add_func ("/cull/stress/fuzz", test_fuzz);
  return g_test_run ();
}
