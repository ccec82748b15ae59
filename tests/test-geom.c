/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Geometry predicates: exact orientation, convexity, containment, intersection. */
#include "config.h"

#include <math.h>

#include "pl-geom.h"

typedef struct { PlVec2 a, b, c; int expect; } OrientCase;

static void
test_orient_table (void)
{
  const double big = 1e6;
  const OrientCase cases[] = {
    { { 0, 0 }, { 1, 0 }, { 0, 1 }, 1 },
    { { 0, 0 }, { 1, 0 }, { 0, -1 }, -1 },
    { { 0, 0 }, { 1, 1 }, { 2, 2 }, 0 },                      /* collinear */
    { { 0, 0 }, { 1, 1 }, { 3, 3 }, 0 },
    { { 0.1, 0.1 }, { 0.2, 0.2 }, { 0.3, 0.3 }, 0 },          /* collinear in decimal, not in binary */
    { { big, big }, { big + 1, big + 1 }, { big + 2, big + 2 + 1e-9 }, 1 }, /* near-collinear far away */
    { { big, big }, { big + 1, big + 1 }, { big + 2, big + 2 - 1e-9 }, -1 },
    { { 0, 0 }, { 1e-9, 0 }, { 0.5e-9, 1e-20 }, 1 },          /* tiny segment */
    { { 0, 0 }, { 1, 0 }, { 1e30, 1e-300 }, 1 },              /* huge magnitude spread */
    { { 1, 1 }, { 1, 1 }, { 2, 3 }, 0 },                       /* repeated point */
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      const OrientCase *c = &cases[i];
      /* 0.1, 0.2, 0.3 are not exactly collinear in binary: compute the exact answer another way. */
      int expect = c->expect;
      if (i == 4)
        {
          long double d = ((long double) c->b.x - c->a.x) * ((long double) c->c.y - c->a.y) -
                          ((long double) c->b.y - c->a.y) * ((long double) c->c.x - c->a.x);
          expect = d > 0 ? 1 : d < 0 ? -1 : 0;
        }
      g_assert_cmpint (pl_orient2d (c->a, c->b, c->c), ==, expect);
      /* Antisymmetry and cyclic invariance must hold exactly. */
      g_assert_cmpint (pl_orient2d (c->b, c->a, c->c), ==, -expect);
      g_assert_cmpint (pl_orient2d (c->b, c->c, c->a), ==, expect);
    }
}

/* Points on a line through two far-off points: every integer-step point is exactly collinear. */
static void
test_orient_exact_collinear_far (void)
{
  PlVec2 a = { 1e6 + 0.5, -1e6 + 0.25 };
  PlVec2 d = { 0.125, 0.375 };
  for (int k = -50; k <= 50; k++)
    {
      PlVec2 q = { a.x + k * d.x, a.y + k * d.y };
      PlVec2 b = { a.x + 3 * d.x, a.y + 3 * d.y };
      g_assert_cmpint (pl_orient2d (a, b, q), ==, 0);
      /* One ulp off the line is never collinear. */
      PlVec2 q2 = { q.x, nextafter (q.y, INFINITY) };
      if (k != 0 && k != 3)
        g_assert_cmpint (pl_orient2d (a, b, q2), ==, 1);
    }
}

static void
test_convexity (void)
{
  const PlVec2 square[] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
  const PlVec2 cw[] = { { 0, 0 }, { 0, 1 }, { 1, 1 }, { 1, 0 } };
  const PlVec2 dent[] = { { 0, 0 }, { 2, 0 }, { 1, 0.5 }, { 2, 2 }, { 0, 2 } };
  const PlVec2 collinear[] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 2, 2 } };
  const PlVec2 star[] = { { 0, 0 }, { 2, 1 }, { -1, 1 }, { 1, 0 }, { 0.5, 2 } };
  g_assert_true (pl_polygon_is_convex_ccw (square, 4));
  g_assert_false (pl_polygon_is_convex_ccw (cw, 4));
  g_assert_false (pl_polygon_is_convex_ccw (dent, 5));
  g_assert_false (pl_polygon_is_convex_ccw (collinear, 4));
  g_assert_false (pl_polygon_is_convex_ccw (star, 5));
  g_assert_false (pl_polygon_is_convex_ccw (square, 2));
  g_assert_cmpfloat_with_epsilon (pl_polygon_area (square, 4), 1.0, 1e-12);
  g_assert_cmpfloat_with_epsilon (pl_polygon_area (cw, 4), -1.0, 1e-12);
}

static void
test_contains (void)
{
  const PlVec2 sq[] = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  struct { PlVec2 q; int expect; } cases[] = {
    { { 1, 1 }, 1 }, { { 0, 1 }, 0 }, { { 2, 2 }, 0 }, { { 3, 1 }, -1 },
    { { 1, -1e-300 }, -1 }, { { 1, 1e-300 }, 1 }, { { 2, 1 }, 0 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    g_assert_cmpint (pl_convex_contains (sq, 4, cases[i].q), ==, cases[i].expect);
}

static void
test_segments (void)
{
  struct { PlVec2 a, b, c, d; gboolean expect; } cases[] = {
    { { 0, 0 }, { 2, 2 }, { 0, 2 }, { 2, 0 }, TRUE },     /* crossing */
    { { 0, 0 }, { 1, 0 }, { 1, 0 }, { 2, 1 }, TRUE },     /* touching at an end */
    { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 3, 0 }, FALSE },    /* collinear, apart */
    { { 0, 0 }, { 2, 0 }, { 1, 0 }, { 3, 0 }, TRUE },     /* collinear, overlapping */
    { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 1, 1 }, FALSE },    /* parallel */
    { { 0, 0 }, { 1, 1e-12 }, { 0.5, 0 }, { 0.5, 1 }, TRUE },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_assert_cmpint (pl_segments_intersect (cases[i].a, cases[i].b, cases[i].c, cases[i].d), ==, cases[i].expect);
      g_assert_cmpint (pl_segments_intersect (cases[i].c, cases[i].d, cases[i].a, cases[i].b), ==, cases[i].expect);
    }
}

static void
test_overlap (void)
{
  const PlVec2 a[] = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  const PlVec2 touching[] = { { 2, 0 }, { 4, 0 }, { 4, 2 }, { 2, 2 } };
  const PlVec2 inside[] = { { 1, 1 }, { 1.5, 1 }, { 1.5, 1.5 } };
  const PlVec2 crossing[] = { { 1.9, -1 }, { 3, -1 }, { 3, 3 }, { 1.9, 3 } };
  const PlVec2 corner[] = { { 2, 2 }, { 3, 2 }, { 3, 3 } };
  g_assert_false (pl_convex_overlap (a, 4, touching, 4));
  g_assert_true (pl_convex_overlap (a, 4, inside, 3));
  g_assert_true (pl_convex_overlap (a, 4, crossing, 4));
  g_assert_false (pl_convex_overlap (a, 4, corner, 3));
}

static void
test_clip (void)
{
  const PlVec2 sq[] = { { 0, 0 }, { 2, 0 }, { 2, 2 }, { 0, 2 } };
  PlVec2 out[5];
  /* Keep the part left of the upward line x = 1 (i.e. x <= 1). */
  guint n = pl_clip_halfplane (sq, 4, pl_vec2 (1, 0), pl_vec2 (1, 1), out);
  g_assert_cmpuint (n, ==, 4);
  g_assert_cmpfloat_with_epsilon (pl_polygon_area (out, n), 2.0, 1e-12);
  n = pl_clip_halfplane (sq, 4, pl_vec2 (5, 0), pl_vec2 (5, 1), out);
  g_assert_cmpuint (n, ==, 4);
  n = pl_clip_halfplane (sq, 4, pl_vec2 (-1, 0), pl_vec2 (-1, 1), out);
  g_assert_cmpuint (n, ==, 0);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/geom/orient/table", test_orient_table);
  g_test_add_func ("/geom/orient/exact-collinear-far", test_orient_exact_collinear_far);
  g_test_add_func ("/geom/convexity", test_convexity);
  g_test_add_func ("/geom/contains", test_contains);
  g_test_add_func ("/geom/segments", test_segments);
  g_test_add_func ("/geom/overlap", test_overlap);
  g_test_add_func ("/geom/clip", test_clip);
  return g_test_run ();
}
