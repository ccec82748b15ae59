/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-wedge"
#include "config.h"

#include <math.h>

#include "pl-geom.h"
#include "pl-wedge.h"

/* Offsets every case is repeated at: the predicates work on exact
 * orientations, so a scene moved by 10^6 m must give the same answers. The
 * coordinates in the tables are small integers or dyadic fractions, so the
 * shifted values stay exact. */
static const double offsets[] = { 0.0, 1.0e6, -3.0e6 };

static PlVec2
sh (PlVec2 p, double off)
{
  return pl_vec2 (p.x + off, p.y + off * 0.5);
}

/* The quarter-plane wedge at the origin from direction (1,-1) to (1,1). */
static void
make_wedge (PlWedge *w, double off, PlVec2 apex, PlVec2 r, PlVec2 l)
{
  g_assert_true (pl_wedge_from_points (sh (apex, off), sh (r, off), sh (l, off), w));
}

typedef struct { PlVec2 apex, r, l; gboolean ok, ray; } FromPointsCase;

static void
test_from_points (void)
{
  static const FromPointsCase cases[] = {
    { { 0, 0 }, { 1, -1 }, { 1, 1 }, TRUE, FALSE },
    { { 0, 0 }, { 1, 1 }, { 1, -1 }, FALSE, FALSE },     /* reflex sweep */
    { { 0, 0 }, { 1, 0 }, { -1, 0 }, FALSE, FALSE },     /* exactly pi */
    { { 0, 0 }, { 1, 0 }, { 5, 0 }, TRUE, TRUE },        /* same ray */
    { { 0, 0 }, { 0, 0 }, { 1, 1 }, FALSE, FALSE },      /* bound point at the apex */
    { { 0, 0 }, { 1, -1e-300 }, { 1, 1e-300 }, TRUE, FALSE },
    { { 0, 0 }, { -1, -1e-9 }, { 1, -1e-9 }, TRUE, FALSE },  /* just below pi */
    { { 0, 0 }, { 1, -1e-9 }, { -1, -1e-9 }, FALSE, FALSE }, /* just above pi */
  };
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
      {
        const FromPointsCase *c = &cases[i];
        if (o > 0 && i >= 5)
          continue;  /* sub-ulp coordinates do not survive the shift */
        PlWedge w;
        gboolean ok = pl_wedge_from_points (sh (c->apex, offsets[o]), sh (c->r, offsets[o]),
                                            sh (c->l, offsets[o]), &w);
        g_assert_cmpint (ok, ==, c->ok);
        if (ok)
          {
            g_assert_cmpint (w.ray, ==, c->ray);
            g_assert_false (w.full);
          }
      }
}

typedef struct { PlVec2 p; gboolean in; } PointCase;

static void
test_point (void)
{
  static const PointCase cases[] = {
    { { 1, 0 }, TRUE }, { { 5, 4.5 }, TRUE }, { { 1, 1 }, TRUE }, { { 3, -3 }, TRUE },
    { { 0, 0 }, TRUE },                        /* the apex */
    { { -1, 0 }, FALSE }, { { 0, 1 }, FALSE }, { { 0, -1 }, FALSE }, { { -1, -1 }, FALSE },
    { { 1, 1.0000000000000002 }, FALSE },      /* one ulp beyond the left bound */
    { { 1.0000000000000002, 1 }, TRUE },       /* one ulp inside */
    { { 1e300, 1e300 }, TRUE }, { { 1e300, -1e300 }, TRUE }, { { -1e300, 0 }, FALSE },
  };
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    {
      PlWedge w;
      make_wedge (&w, offsets[o], pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
      for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
        {
          if (o > 0 && (i == 9 || i == 10 || i >= 11))
            continue;  /* not representable after the shift */
          g_assert_cmpint (pl_wedge_contains_point (&w, sh (cases[i].p, offsets[o])), ==, cases[i].in);
        }
    }
}

/* Points exactly on a bound through (3, 7): k (3, 7) is exact for small k,
 * and the nearest neighbours one ulp off decide by the exact side. */
static void
test_point_exact_on_bound (void)
{
  PlWedge w;
  g_assert_true (pl_wedge_from_points (pl_vec2 (0, 0), pl_vec2 (7, 3), pl_vec2 (3, 7), &w));
  for (int k = 1; k < 2000; k++)
    {
      PlVec2 p = pl_vec2 (3.0 * k, 7.0 * k);
      g_assert_true (pl_wedge_contains_point (&w, p));
      g_assert_false (pl_wedge_contains_point (&w, pl_vec2 (p.x, nextafter (p.y, INFINITY))));
      g_assert_true (pl_wedge_contains_point (&w, pl_vec2 (p.x, nextafter (p.y, -INFINITY))));
    }
}

static void
test_ray_and_full (void)
{
  PlWedge w;
  g_assert_true (pl_wedge_from_points (pl_vec2 (1, 1), pl_vec2 (2, 3), pl_vec2 (3, 5), &w));
  g_assert_true (w.ray);
  g_assert_true (pl_wedge_contains_point (&w, pl_vec2 (11, 21)));
  g_assert_true (pl_wedge_contains_point (&w, pl_vec2 (1, 1)));
  g_assert_false (pl_wedge_contains_point (&w, pl_vec2 (0, -1)));   /* behind, on the line */
  g_assert_false (pl_wedge_contains_point (&w, pl_vec2 (11, 21.000001)));
  g_assert_true (pl_wedge_meets_segment (&w, pl_vec2 (10, 0), pl_vec2 (0, 10)));
  g_assert_false (pl_wedge_meets_segment (&w, pl_vec2 (-10, 0), pl_vec2 (0, -10)));
  g_assert_cmpfloat (pl_wedge_angle (&w), ==, 0);

  PlWedge f;
  pl_wedge_full (pl_vec2 (0, 0), &f);
  g_assert_true (pl_wedge_contains_point (&f, pl_vec2 (-5, -5)));
  g_assert_true (pl_wedge_meets_circle (&f, pl_vec2 (-5, -5), 0));
  g_assert_cmpfloat (pl_wedge_angle (&f), ==, 2 * G_PI);
}

typedef struct { PlVec2 a, b; gboolean meets; } SegCase;

static void
test_segment (void)
{
  static const SegCase cases[] = {
    { { 2, 5 }, { 2, -5 }, TRUE },      /* crosses in front, both ends outside */
    { { -2, 5 }, { -2, -5 }, FALSE },   /* crosses behind the apex */
    { { 1, 5 }, { 1, -5 }, TRUE },
    { { 0, 5 }, { 0, -5 }, TRUE },      /* through the apex */
    { { 1, 0 }, { 9, 0 }, TRUE },       /* inside */
    { { 0, 2 }, { 1, 3 }, FALSE },      /* beyond the left bound */
    { { 1, 3 }, { 3, 3 }, TRUE },       /* touches the left bound at (3,3) */
    { { 1, 3 }, { 2.5, 3 }, FALSE },
    { { -3, 1 }, { -1, 5 }, FALSE },    /* left region to behind */
    { { -5, 1 }, { -5, -1 }, FALSE },
    { { 4, 4 }, { 4, 4 }, TRUE },       /* a point on the bound */
    { { -4, 4 }, { -4, 4 }, FALSE },
    { { -1, 2 }, { 2, -1 }, TRUE },     /* passes the apex's front by a hair: (0.5, 0.5) */
    { { -1, 1 }, { 1, -1 }, TRUE },     /* through the apex exactly */
    { { -2, 1 }, { 1, -2 }, FALSE },    /* passes behind */
  };
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    {
      PlWedge w;
      make_wedge (&w, offsets[o], pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
      for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
        {
          PlVec2 a = sh (cases[i].a, offsets[o]), b = sh (cases[i].b, offsets[o]);
          g_assert_cmpint (pl_wedge_meets_segment (&w, a, b), ==, cases[i].meets);
          g_assert_cmpint (pl_wedge_meets_segment (&w, b, a), ==, cases[i].meets);
        }
    }
}

typedef struct { PlVec2 p[4]; guint n; gboolean meets, inside; } PolyCase;

static void
test_polygon_and_box (void)
{
  static const PolyCase cases[] = {
    { { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } }, 4, TRUE, FALSE },   /* holds the apex */
    { { { 2, -0.5 }, { 3, -0.5 }, { 3, 0.5 }, { 2, 0.5 } }, 4, TRUE, TRUE },
    { { { 2, 1 }, { 3, 1 }, { 3, 4 }, { 2, 4 } }, 4, TRUE, FALSE },       /* straddles the left bound */
    { { { -3, -1 }, { -2, -1 }, { -2, 1 }, { -3, 1 } }, 4, FALSE, FALSE },/* behind */
    { { { 1, 3 }, { 2, 3 }, { 2, 9 }, { 1, 9 } }, 4, FALSE, FALSE },      /* beyond the left bound */
    { { { 2, 6 }, { 3, -6 }, { 2.5, 6.5 }, { 0, 0 } }, 3, TRUE, FALSE },  /* edge crosses, no vertex in */
    { { { 5, 0 }, { 0, 0 }, { 0, 0 }, { 0, 0 } }, 1, TRUE, TRUE },        /* a single point */
    { { { 0.5, 0.5 }, { 1, 0 }, { 0.5, -0.5 }, { 0, 0 } }, 4, TRUE, TRUE },/* touches both bounds and the apex */
  };
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    {
      PlWedge w;
      make_wedge (&w, offsets[o], pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
      for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
        {
          PlVec2 p[4];
          for (guint k = 0; k < cases[i].n; k++)
            p[k] = sh (cases[i].p[k], offsets[o]);
          g_assert_cmpint (pl_wedge_meets_polygon (&w, p, cases[i].n), ==, cases[i].meets);
          g_assert_cmpint (pl_wedge_contains_polygon (&w, p, cases[i].n), ==, cases[i].inside);
        }
      PlBox2 in = { sh (pl_vec2 (2, 1), offsets[o]), sh (pl_vec2 (3, 4), offsets[o]) };
      PlBox2 out = { sh (pl_vec2 (-3, -1), offsets[o]), sh (pl_vec2 (-2, 1), offsets[o]) };
      PlBox2 empty = pl_box2_empty ();
      g_assert_true (pl_wedge_meets_box (&w, &in));
      g_assert_false (pl_wedge_meets_box (&w, &out));
      g_assert_false (pl_wedge_meets_box (&w, &empty));
    }
  PlWedge w;
  make_wedge (&w, 0, pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
  g_assert_false (pl_wedge_meets_polygon (&w, NULL, 0));
}

typedef struct { PlVec2 c; double r; gboolean meets; } CircleCase;

static void
test_circle (void)
{
  /* Distance from (0, 3) to the bound y = x is 3 / sqrt 2 = 2.1213. */
  static const CircleCase cases[] = {
    { { 5, 0 }, 0, TRUE },
    { { 0, 3 }, 2.13, TRUE },
    { { 0, 3 }, 2.12, FALSE },
    { { 0, -3 }, 2.13, TRUE },
    { { 0, -3 }, 2.12, FALSE },
    { { -10, 0 }, 1, FALSE },          /* behind, far from both lines */
    { { -1, 0 }, 0.8, TRUE },          /* behind but within reach of both lines: conservative */
    { { 3, 3 }, 0, TRUE },             /* on the bound */
    { { 3, 4 }, -1, FALSE },           /* a negative radius is a point */
    { { 3, 4 }, NAN, TRUE },           /* doubtful: meets */
  };
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    {
      PlWedge w;
      make_wedge (&w, offsets[o], pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
      for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
        g_assert_cmpint (pl_wedge_meets_circle (&w, sh (cases[i].c, offsets[o]), cases[i].r), ==,
                         cases[i].meets);
    }
}

typedef struct {
  PlVec2 a, b;
  gboolean ok;
  gboolean unchanged;
  double angle;       /* expected opening angle when ok and not unchanged; < 0: skip */
  PlVec2 inside, outside;
} NarrowCase;

static void
test_narrow_segment (void)
{
  /* Automatic, not static: the expected angles are computed. */
  const NarrowCase cases[] = {
    /* A portal inside the wedge: the span of the portal. */
    { { 2, -1 }, { 2, 1 }, TRUE, FALSE, 2 * atan (0.5), { 4, 0 }, { 4, 2.5 } },
    { { 2, 1 }, { 2, -1 }, TRUE, FALSE, 2 * atan (0.5), { 4, 1.9 }, { 4, -2.1 } },
    /* Straddling the left bound: from (2,0) up to the bound. */
    { { 2, 0 }, { 2, 5 }, TRUE, FALSE, G_PI / 4, { 4, 3.9 }, { 4, -0.1 } },
    /* Wider than the wedge on both sides: the wedge itself. */
    { { 1, -9 }, { 1, 9 }, TRUE, FALSE, G_PI / 2, { 5, 4.9 }, { 5, 5.1 } },
    /* Outside: nothing passes. */
    { { -1, -9 }, { -1, 9 }, FALSE, FALSE, -1, { 0, 0 }, { 0, 0 } },
    { { 1, 2 }, { 1, 9 }, FALSE, FALSE, -1, { 0, 0 }, { 0, 0 } },
    /* The eye on the portal, at an endpoint, or seeing it edge-on: unchanged. */
    { { 0, -1 }, { 0, 1 }, TRUE, TRUE, -1, { 0, 0 }, { 0, 0 } },
    { { 0, 0 }, { 0, 1 }, TRUE, TRUE, -1, { 0, 0 }, { 0, 0 } },
    { { 0, 0 }, { 3, 0 }, TRUE, TRUE, -1, { 0, 0 }, { 0, 0 } },
    { { 1, 0 }, { 3, 0 }, TRUE, TRUE, -1, { 0, 0 }, { 0, 0 } },
    /* Touching the left bound in one point: a single ray. */
    { { 2, 2 }, { 1, 5 }, TRUE, FALSE, 0, { 7, 7 }, { 7, 6.99 } },
    /* A zero-width portal: one ray. */
    { { 3, 1 }, { 3, 1 }, TRUE, FALSE, 0, { 6, 2 }, { 6, 2.01 } },
  };
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
      {
        const NarrowCase *c = &cases[i];
        PlWedge w, n;
        make_wedge (&w, offsets[o], pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
        gboolean ok = pl_wedge_narrow_segment (&w, sh (c->a, offsets[o]), sh (c->b, offsets[o]), &n);
        g_assert_cmpint (ok, ==, c->ok);
        if (!ok)
          continue;
        if (c->unchanged)
          {
            g_assert_true (pl_wedge_contains_wedge (&n, &w) && pl_wedge_contains_wedge (&w, &n));
            continue;
          }
        g_assert_true (pl_wedge_contains_wedge (&w, &n));
        if (c->angle >= 0)
          g_assert_cmpfloat_with_epsilon (pl_wedge_angle (&n), c->angle, 1e-9);
        g_assert_true (pl_wedge_contains_point (&n, sh (c->inside, offsets[o])));
        g_assert_false (pl_wedge_contains_point (&n, sh (c->outside, offsets[o])));
        /* Narrowing in place gives the same wedge. */
        PlWedge in_place = w;
        g_assert_true (pl_wedge_narrow_segment (&in_place, sh (c->a, offsets[o]), sh (c->b, offsets[o]),
                                                &in_place));
        g_assert_true (pl_wedge_contains_wedge (&in_place, &n) && pl_wedge_contains_wedge (&n, &in_place));
      }
}

/* A 10^-9 m portal 3 m away, at the origin and 10^6 m away: the narrowed
 * wedge is a proper (non-ray) wedge holding the portal's midpoint direction
 * and excluding points just beside it. */
static void
test_narrow_tiny_portal (void)
{
  const double base[] = { 0.0, 1.0e6, 5.0e6 };
  for (guint o = 0; o < G_N_ELEMENTS (base); o++)
    {
      PlVec2 eye = pl_vec2 (base[o] + 0.25, base[o] - 0.5);
      PlWedge w, n;
      g_assert_true (pl_wedge_from_points (eye, pl_vec2 (eye.x + 1, eye.y - 1), pl_vec2 (eye.x + 1, eye.y + 1), &w));
      PlVec2 a = pl_vec2 (eye.x + 3, eye.y), b = pl_vec2 (eye.x + 3, eye.y + 1e-9);
      g_assert_true (pl_wedge_narrow_segment (&w, a, b, &n));
      if (a.y != b.y)
        {
          g_assert_false (n.ray);
          g_assert_true (pl_wedge_contains_point (&n, pl_vec2 (eye.x + 6, eye.y + 1e-9)));
        }
      g_assert_true (pl_wedge_contains_point (&n, pl_vec2 (eye.x + 6, eye.y)));
      g_assert_true (pl_wedge_contains_point (&n, a));
      g_assert_true (pl_wedge_contains_point (&n, b));
      g_assert_false (pl_wedge_contains_point (&n, pl_vec2 (eye.x + 6, eye.y + 1e-3)));
      g_assert_false (pl_wedge_contains_point (&n, pl_vec2 (eye.x + 6, eye.y - 1e-3)));
      g_assert_false (isnan (pl_wedge_angle (&n)));
    }
}

static void
test_narrow_polygon (void)
{
  PlWedge w, n;
  make_wedge (&w, 0, pl_vec2 (0, 0), pl_vec2 (1, -1), pl_vec2 (1, 1));
  const PlVec2 sq[4] = { { 2, -1 }, { 3, -1 }, { 3, 1 }, { 2, 1 } };
  g_assert_true (pl_wedge_narrow_polygon (&w, sq, 4, &n));
  /* The span is from (2,-1) to (2,1): half-angle atan (1/2). */
  g_assert_cmpfloat_with_epsilon (pl_wedge_angle (&n), 2 * atan (0.5), 1e-12);
  g_assert_true (pl_wedge_contains_point (&n, pl_vec2 (3, 1)));
  /* Eye over the polygon, or on its edge: unchanged. */
  const PlVec2 around[4] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  g_assert_true (pl_wedge_narrow_polygon (&w, around, 4, &n));
  g_assert_true (pl_wedge_contains_wedge (&n, &w));
  const PlVec2 edge[4] = { { 0, -1 }, { 1, -1 }, { 1, 1 }, { 0, 1 } };
  g_assert_true (pl_wedge_narrow_polygon (&w, edge, 4, &n));
  g_assert_true (pl_wedge_contains_wedge (&n, &w));
  /* Behind: nothing. */
  const PlVec2 back[4] = { { -3, -1 }, { -2, -1 }, { -2, 1 }, { -3, 1 } };
  g_assert_false (pl_wedge_narrow_polygon (&w, back, 4, &n));
}

typedef struct { PlVec2 r1, l1, r2, l2; gboolean ok, ray; double angle; } IsectCase;

static void
test_intersect_and_contain (void)
{
  const IsectCase cases[] = {
    { { 1, 0 }, { 0, 1 }, { 1, 1 }, { -1, 1 }, TRUE, FALSE, G_PI / 4 },    /* overlap */
    { { 1, 0 }, { 0, 1 }, { 2, 1 }, { 1, 2 }, TRUE, FALSE, -1 },            /* nested */
    { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 }, FALSE, FALSE, 0 },          /* opposite */
    { { 1, 0 }, { 0, 1 }, { 0, 1 }, { -1, 0 }, TRUE, TRUE, 0 },             /* share one ray */
    { { 1, 0 }, { 0, 1 }, { -1, 1 }, { -1, -1 }, FALSE, FALSE, 0 },         /* disjoint */
    { { 1, 0 }, { -1, 1e-3 }, { 1, 2e-3 }, { -1, -1e-3 }, TRUE, FALSE,
      G_PI - atan (1e-3) - atan (2e-3) },                                     /* two nearly half-planes */
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      const IsectCase *c = &cases[i];
      PlWedge a, b, x, y;
      g_assert_true (pl_wedge_from_points (pl_vec2 (0, 0), c->r1, c->l1, &a));
      g_assert_true (pl_wedge_from_points (pl_vec2 (0, 0), c->r2, c->l2, &b));
      gboolean ok = pl_wedge_intersect (&a, &b, &x);
      g_assert_cmpint (ok, ==, c->ok);
      g_assert_cmpint (pl_wedge_intersect (&b, &a, &y), ==, c->ok);
      if (!ok)
        continue;
      g_assert_cmpint (x.ray, ==, c->ray);
      g_assert_true (pl_wedge_contains_wedge (&a, &x) && pl_wedge_contains_wedge (&b, &x));
      g_assert_true (pl_wedge_contains_wedge (&x, &y) && pl_wedge_contains_wedge (&y, &x));
      if (c->angle >= 0)
        g_assert_cmpfloat_with_epsilon (pl_wedge_angle (&x), c->angle, 1e-12);
    }
  PlWedge a, f, x;
  g_assert_true (pl_wedge_from_points (pl_vec2 (0, 0), pl_vec2 (1, 0), pl_vec2 (0, 1), &a));
  pl_wedge_full (pl_vec2 (0, 0), &f);
  g_assert_true (pl_wedge_intersect (&f, &a, &x));
  g_assert_true (pl_wedge_contains_wedge (&x, &a) && pl_wedge_contains_wedge (&a, &x));
  g_assert_true (pl_wedge_contains_wedge (&f, &a));
  g_assert_false (pl_wedge_contains_wedge (&a, &f));
}

/* Random directions inside the 3D frustum, projected to the plan, must lie in
 * the view wedge (the GL convention of pl-wedge.h). */
static gboolean
frustum_sample_inside (const PlView *v, const PlWedge *w, GRand *rng, guint samples)
{
  double tx = tan (v->fov / 2), ty = tx / v->aspect;
  double cy = cos (v->yaw), sy = sin (v->yaw), cp = cos (v->pitch), sp = sin (v->pitch);
  PlVec3 f = pl_vec3 (cp * cy, cp * sy, sp), r = pl_vec3 (sy, -cy, 0), u = pl_vec3 (-sp * cy, -sp * sy, cp);
  for (guint i = 0; i < samples; i++)
    {
      /* Corners half the time, the rest uniform over the image. */
      double a = i % 2 ? g_rand_double_range (rng, -1, 1) : (g_rand_boolean (rng) ? 1 : -1);
      double b = i % 2 ? g_rand_double_range (rng, -1, 1) : (g_rand_boolean (rng) ? 1 : -1);
      PlVec3 d = pl_vec3_add (f, pl_vec3_add (pl_vec3_scale (r, a * tx), pl_vec3_scale (u, b * ty)));
      double len = hypot (d.x, d.y);
      if (len < 1e-12)
        continue;  /* vertical: the wedge must then be full, checked by the caller */
      PlVec2 p = pl_vec2 (v->eye.x + d.x / len * 10, v->eye.y + d.y / len * 10);
      if (!pl_wedge_contains_point (w, p))
        return FALSE;
    }
  return TRUE;
}

typedef struct { double yaw, pitch, fov, aspect; gboolean full; } ViewCase;

static void
test_from_view (void)
{
  static const ViewCase cases[] = {
    { 0, 0, G_PI / 3, 1.25, FALSE },
    { 2.5, 0, G_PI / 2, 16.0 / 9, FALSE },
    { -1, 0.6, G_PI / 3, 1.25, FALSE },         /* pitched: wider than the fov */
    { 1, -0.9, G_PI / 3, 1.25, FALSE },
    { 0.3, G_PI / 2 - 0.05, G_PI / 3, 1.25, TRUE },   /* nearly straight up */
    { 0.3, -G_PI / 2, G_PI / 3, 1.25, TRUE },          /* straight down */
    { 4, 0, 1e-7, 1, FALSE },                   /* fov near 0 */
    { 4, 0, G_PI - 1e-6, 1, FALSE },            /* fov near 180 degrees */
    { 4, 0.2, G_PI - 1e-6, 1, TRUE },           /* ... pitched: the whole plane */
    { 4, 0, G_PI, 1, TRUE },
  };
  g_autoptr (GRand) rng = g_rand_new_with_seed (7);
  for (guint o = 0; o < G_N_ELEMENTS (offsets); o++)
    for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
      {
        const ViewCase *c = &cases[i];
        PlView v = { pl_vec3 (offsets[o] + 1.5, -offsets[o] + 2.25, 1.6), c->yaw, c->pitch, c->fov,
                     c->aspect, 0.05, 100, 0 };
        PlWedge w;
        pl_wedge_from_view (&v, &w);
        g_assert_cmpint (w.full, ==, c->full);
        g_assert_true (frustum_sample_inside (&v, &w, rng, 2000));
        double ang = pl_wedge_angle (&w);
        g_assert_false (isnan (ang));
        if (!c->full && c->pitch == 0)
          {
            /* Tight: the wedge of a level camera is its fov, up to the margins. */
            g_assert_cmpfloat (ang, >=, c->fov);
            g_assert_cmpfloat (ang, <=, c->fov + 1e-6 + 1e-6 * c->fov);
          }
      }
  /* Not finite: the whole plane, never NaN. */
  PlView bad = { pl_vec3 (NAN, 0, 0), 0, 0, 1, 1, 0.1, 10, 0 };
  PlWedge w;
  pl_wedge_from_view (&bad, &w);
  g_assert_true (w.full);
  bad.eye.x = 0;
  bad.aspect = 0;
  pl_wedge_from_view (&bad, &w);
  g_assert_true (w.full);
}

/* Near-parallel rays: two bounds a few ulps apart in angle far from the
 * origin still give consistent, exact answers. */
static void
test_near_parallel (void)
{
  PlVec2 apex = pl_vec2 (1e6, 1e6);
  PlVec2 r = pl_vec2 (apex.x + 1000, apex.y + 1), l = pl_vec2 (apex.x + 1000, nextafter (apex.y + 1, INFINITY));
  PlWedge w;
  g_assert_true (pl_wedge_from_points (apex, r, l, &w));
  g_assert_false (w.ray);
  g_assert_true (pl_wedge_contains_point (&w, pl_vec2 (apex.x + 2000, apex.y + 2)));
  g_assert_true (pl_wedge_contains_point (&w, l));
  g_assert_false (pl_wedge_contains_point (&w, pl_vec2 (apex.x + 2000, nextafter (apex.y + 2, -INFINITY))));
  /* A segment crossing the sliver between the two bounds. */
  g_assert_true (pl_wedge_meets_segment (&w, pl_vec2 (apex.x + 500, apex.y + 100), pl_vec2 (apex.x + 500, apex.y - 100)));
  g_assert_false (pl_wedge_meets_segment (&w, pl_vec2 (apex.x + 500, apex.y + 100), pl_vec2 (apex.x + 500, apex.y + 0.6)));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/wedge/from-points", test_from_points);
  g_test_add_func ("/wedge/point", test_point);
  g_test_add_func ("/wedge/point/exact-on-bound", test_point_exact_on_bound);
  g_test_add_func ("/wedge/ray-and-full", test_ray_and_full);
  g_test_add_func ("/wedge/segment", test_segment);
  g_test_add_func ("/wedge/polygon-and-box", test_polygon_and_box);
  g_test_add_func ("/wedge/circle", test_circle);
  g_test_add_func ("/wedge/narrow/segment", test_narrow_segment);
  g_test_add_func ("/wedge/narrow/tiny-portal", test_narrow_tiny_portal);
  g_test_add_func ("/wedge/narrow/polygon", test_narrow_polygon);
  g_test_add_func ("/wedge/intersect-and-contain", test_intersect_and_contain);
  g_test_add_func ("/wedge/from-view", test_from_view);
  g_test_add_func ("/wedge/near-parallel", test_near_parallel);
  return g_test_run ();
}
