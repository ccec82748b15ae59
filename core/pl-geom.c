/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-geom"
#include "config.h"

#include <math.h>

#include "pl-geom.h"

/* Error-free transforms (Knuth's TwoSum, and TwoProduct through fma). */
static inline void
two_sum (double a, double b, double *s, double *e)
{
  double x = a + b;
  double bv = x - a;
  double av = x - bv;
  *s = x;
  *e = (a - av) + (b - bv);
}

static inline void
two_prod (double a, double b, double *p, double *e)
{
  *p = a * b;
  *e = fma (a, b, -*p);
}

/* Adds x to the nonoverlapping expansion e[0..n) (increasing magnitude),
 * keeping it exact and dropping zero components. Returns the new length. */
static guint
grow_expansion (double *e, guint n, double x)
{
  guint m = 0;
  double q = x;
  for (guint i = 0; i < n; i++)
    {
      double s, err;
      two_sum (q, e[i], &s, &err);
      q = s;
      if (err != 0.0)
        e[m++] = err;
    }
  if (q != 0.0 || m == 0)
    e[m++] = q;
  return m;
}

/* Exact sign of ax*by - ax*cy - cx*by - ay*bx + ay*cx + cy*bx, which equals the
 * orientation determinant expanded so that no subtraction rounds. */
static int
orient2d_exact (PlVec2 a, PlVec2 b, PlVec2 c)
{
  const double terms[6][2] = {
    { a.x, b.y }, { -a.x, c.y }, { -c.x, b.y },
    { -a.y, b.x }, { a.y, c.x }, { c.y, b.x },
  };
  double e[12];
  guint n = 0;
  for (guint i = 0; i < 6; i++)
    {
      double p, err;
      two_prod (terms[i][0], terms[i][1], &p, &err);
      n = grow_expansion (e, n, p);
      n = grow_expansion (e, n, err);
    }
  /* The most significant component is the last nonzero one. */
  for (guint i = n; i-- > 0;)
    if (e[i] != 0.0)
      return e[i] > 0 ? 1 : -1;
  return 0;
}

int
pl_orient2d (PlVec2 a, PlVec2 b, PlVec2 c)
{
  double detleft = (b.x - a.x) * (c.y - a.y);
  double detright = (b.y - a.y) * (c.x - a.x);
  double det = detleft - detright;
  /* Shewchuk's bound for the first stage, slightly enlarged; it also accounts
   * for the rounding of the differences. */
  double bound = (fabs (detleft) + fabs (detright)) * 4.0e-16;
  if (det > bound)
    return 1;
  if (-det > bound)
    return -1;
  return orient2d_exact (a, b, c);
}

int
pl_cross_sign (PlVec2 u, PlVec2 v)
{
  return pl_orient2d (pl_vec2 (0, 0), u, v);
}

double
pl_polygon_area (const PlVec2 *p, guint n)
{
  double s = 0;
  if (n < 3)
    return 0;
  /* Relative to p[0] to keep precision far from the origin. */
  for (guint i = 1; i + 1 < n; i++)
    s += pl_vec2_cross (pl_vec2_sub (p[i], p[0]), pl_vec2_sub (p[i + 1], p[0]));
  return s * 0.5;
}

gboolean
pl_polygon_is_convex_ccw (const PlVec2 *p, guint n)
{
  if (n < 3)
    return FALSE;
  for (guint i = 0; i < n; i++)
    if (pl_orient2d (p[i], p[(i + 1) % n], p[(i + 2) % n]) <= 0)
      return FALSE;
  /* Every turn is left; also require the boundary to wind once (no star). */
  double turn = 0;
  for (guint i = 0; i < n; i++)
    {
      PlVec2 u = pl_vec2_sub (p[(i + 1) % n], p[i]);
      PlVec2 v = pl_vec2_sub (p[(i + 2) % n], p[(i + 1) % n]);
      turn += atan2 (pl_vec2_cross (u, v), pl_vec2_dot (u, v));
    }
  return fabs (turn - 2 * G_PI) < 1e-6;
}

int
pl_convex_contains (const PlVec2 *p, guint n, PlVec2 q)
{
  int result = 1;
  for (guint i = 0; i < n; i++)
    {
      int o = pl_orient2d (p[i], p[(i + 1) % n], q);
      if (o < 0)
        return -1;
      if (o == 0)
        result = 0;
    }
  return result;
}

gboolean
pl_point_on_segment (PlVec2 a, PlVec2 b, PlVec2 q)
{
  if (pl_orient2d (a, b, q) != 0)
    return FALSE;
  return q.x >= MIN (a.x, b.x) && q.x <= MAX (a.x, b.x) &&
         q.y >= MIN (a.y, b.y) && q.y <= MAX (a.y, b.y);
}

gboolean
pl_segments_intersect (PlVec2 a, PlVec2 b, PlVec2 c, PlVec2 d)
{
  int o1 = pl_orient2d (a, b, c);
  int o2 = pl_orient2d (a, b, d);
  int o3 = pl_orient2d (c, d, a);
  int o4 = pl_orient2d (c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0)
    return TRUE;
  return (o1 == 0 && pl_point_on_segment (a, b, c)) ||
         (o2 == 0 && pl_point_on_segment (a, b, d)) ||
         (o3 == 0 && pl_point_on_segment (c, d, a)) ||
         (o4 == 0 && pl_point_on_segment (c, d, b));
}

/* TRUE when every vertex of q is on or right of the edge a→b of a CCW polygon,
 * i.e. the edge's line separates the interiors. */
static gboolean
edge_separates (PlVec2 a, PlVec2 b, const PlVec2 *q, guint nq)
{
  for (guint j = 0; j < nq; j++)
    if (pl_orient2d (a, b, q[j]) > 0)
      return FALSE;
  return TRUE;
}

gboolean
pl_convex_overlap (const PlVec2 *p, guint np, const PlVec2 *q, guint nq)
{
  /* Two convex polygons have disjoint interiors iff some edge line of one
   * separates them. */
  for (guint i = 0; i < np; i++)
    if (edge_separates (p[i], p[(i + 1) % np], q, nq))
      return FALSE;
  for (guint i = 0; i < nq; i++)
    if (edge_separates (q[i], q[(i + 1) % nq], p, np))
      return FALSE;
  return TRUE;
}

double
pl_point_segment_dist2 (PlVec2 a, PlVec2 b, PlVec2 q)
{
  PlVec2 ab = pl_vec2_sub (b, a), aq = pl_vec2_sub (q, a);
  double len2 = pl_vec2_dot (ab, ab);
  double t = len2 > 0 ? CLAMP (pl_vec2_dot (aq, ab) / len2, 0.0, 1.0) : 0.0;
  PlVec2 d = pl_vec2_sub (q, pl_vec2_lerp (a, b, t));
  return pl_vec2_dot (d, d);
}

guint
pl_clip_halfplane (const PlVec2 *in, guint n, PlVec2 a, PlVec2 b, PlVec2 *out)
{
  guint m = 0;
  for (guint i = 0; i < n; i++)
    {
      PlVec2 p = in[i], q = in[(i + 1) % n];
      int op = pl_orient2d (a, b, p), oq = pl_orient2d (a, b, q);
      if (op >= 0)
        out[m++] = p;
      if (op * oq < 0)
        {
          PlVec2 ab = pl_vec2_sub (b, a);
          double dp = pl_vec2_cross (ab, pl_vec2_sub (p, a));
          double dq = pl_vec2_cross (ab, pl_vec2_sub (q, a));
          out[m++] = pl_vec2_lerp (p, q, dp / (dp - dq));
        }
    }
  return m;
}
