/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-wedge"
#include "config.h"

#include <math.h>

#include "pl-geom.h"
#include "pl-wedge.h"

/* Shewchuk's first-stage orientation bound eps (3 + 16 eps), rounded up. It
 * holds for a determinant formed from rounded differences, which is exactly
 * how the fast path below forms it. */
#define ORIENT_ERRBOUND 4.0e-16

/* Where a point lies with respect to a wedge. A wedge below pi is the
 * intersection of two half-planes: H_r (left of or on the right bound's line)
 * and H_l (right of or on the left bound's line). LEFT means in H_r but
 * strictly outside H_l (counter-clockwise beyond the left bound), RIGHT the
 * mirror image, BEHIND outside both. For a ray wedge both lines coincide and
 * a point on the line is IN or BEHIND according to its side of the apex. */
enum { C_IN, C_LEFT, C_RIGHT, C_BEHIND };

/* Exact sign of cross (d, p - apex) where d = fl (bpt - apex) and q = fl (p - apex). */
static inline int
bound_side (PlVec2 apex, PlVec2 bpt, PlVec2 d, PlVec2 p, PlVec2 q)
{
  double l = d.x * q.y, r = d.y * q.x;
  double det = l - r, bound = (fabs (l) + fabs (r)) * ORIENT_ERRBOUND;
  if (det > bound)
    return 1;
  if (-det > bound)
    return -1;
  return pl_orient2d (apex, bpt, p);
}

static inline int
classify (const PlWedge *w, PlVec2 p)
{
  if (w->full)
    return C_IN;
  PlVec2 q = pl_vec2_sub (p, w->apex);
  int sr = bound_side (w->apex, w->right_pt, w->right, p, q);
  if (w->ray)
    {
      if (sr > 0)
        return C_LEFT;
      if (sr < 0)
        return C_RIGHT;
      /* Exactly on the line: q is a nonzero multiple of `right` up to a
       * relative rounding of 2^-53, so the sign of the dot product is sure. */
      return pl_vec2_dot (q, w->right) >= 0 ? C_IN : C_BEHIND;
    }
  int sl = bound_side (w->apex, w->left_pt, w->left, p, q);
  gboolean in_r = sr >= 0, in_l = sl <= 0;
  if (in_r)
    return in_l ? C_IN : C_LEFT;
  return in_l ? C_RIGHT : C_BEHIND;
}

/* Does the closed segment ab meet the wedge, given its endpoints' classes? A
 * segment from the LEFT region to the RIGHT one sweeps either through the
 * wedge (clockwise, seen from the apex) or behind the apex; it passes in front
 * exactly when the apex is right of (or on) the directed line LEFT -> RIGHT. */
static inline gboolean
pair_meets (const PlWedge *w, int ca, int cb, PlVec2 a, PlVec2 b)
{
  if (ca == C_IN || cb == C_IN)
    return TRUE;
  if (ca == C_LEFT && cb == C_RIGHT)
    return pl_orient2d (a, b, w->apex) <= 0;
  if (ca == C_RIGHT && cb == C_LEFT)
    return pl_orient2d (b, a, w->apex) <= 0;
  return FALSE;
}

static inline gboolean
vec2_equal (PlVec2 a, PlVec2 b)
{
  return a.x == b.x && a.y == b.y;
}

/* Fills a wedge from apex and two bound points known to sweep below pi (or to
 * be the same ray when `ray`). */
static void
wedge_fill (PlWedge *out, PlVec2 apex, PlVec2 right_pt, PlVec2 left_pt, gboolean ray)
{
  out->apex = apex;
  out->right_pt = right_pt;
  out->left_pt = left_pt;
  out->right = pl_vec2_sub (right_pt, apex);
  out->left = pl_vec2_sub (left_pt, apex);
  out->right_len = sqrt (pl_vec2_dot (out->right, out->right));
  out->left_len = sqrt (pl_vec2_dot (out->left, out->left));
  out->full = FALSE;
  out->ray = ray;
}

void
pl_wedge_full (PlVec2 apex, PlWedge *out)
{
  memset (out, 0, sizeof *out);
  out->apex = apex;
  out->full = TRUE;
}

gboolean
pl_wedge_from_points (PlVec2 apex, PlVec2 right_pt, PlVec2 left_pt, PlWedge *out)
{
  if (vec2_equal (right_pt, apex) || vec2_equal (left_pt, apex))
    return FALSE;
  int o = pl_orient2d (apex, right_pt, left_pt);
  if (o < 0)
    return FALSE;
  if (o == 0)
    {
      /* Collinear through the apex: the same ray, or opposite rays (a sweep of
       * exactly pi, which a wedge cannot be). */
      PlVec2 r = pl_vec2_sub (right_pt, apex), l = pl_vec2_sub (left_pt, apex);
      if (pl_vec2_dot (r, l) <= 0)
        return FALSE;
    }
  wedge_fill (out, apex, right_pt, left_pt, o == 0);
  return TRUE;
}

void
pl_wedge_from_view (const PlView *view, PlWedge *out)
{
  PlVec2 apex = pl_vec2 (view->eye.x, view->eye.y);
  double fov = view->fov, aspect = view->aspect, pitch = view->pitch, yaw = view->yaw;

  /* Anything not finite, or a frustum of pi or more, can see everything. */
  if (!isfinite (apex.x) || !isfinite (apex.y) || !isfinite (yaw) || !isfinite (pitch) ||
      isnan (fov) || fov >= G_PI || !(aspect > 0) || !isfinite (aspect))
    {
      pl_wedge_full (isfinite (apex.x) && isfinite (apex.y) ? apex : pl_vec2 (0, 0), out);
      return;
    }
  double tx = fov > 0 ? tan (fov / 2) : 0;
  double cp = cos (pitch), sp = fabs (sin (pitch));
  /* The corner rays project to a_top h +- tx s and a_bottom h +- tx s (h the
   * plan heading, s its right); the widest pair is the one with the smaller
   * a = cos p - ty |sin p|. a <= 0 means the frustum reaches the vertical. The
   * subtraction may cancel: shrink a by its rounding error, a relative margin
   * and 1e-9 t (which tilts a nearly half-plane wedge outwards by about 1e-9
   * rad), and widen tx by a relative margin. */
  double t = MAX (tx * (1 + 1e-7) + 1e-12, 1e-9);
  double ty = t / aspect;
  double a = (cp - ty * sp) * (1 - 1e-7) - 1e-15 * (fabs (cp) + ty * sp) - 1e-9 * t;
  if (!(a > 0) || !isfinite (t))
    {
      pl_wedge_full (apex, out);
      return;
    }
  PlVec2 h = pl_vec2 (cos (yaw), sin (yaw)), s = pl_vec2 (h.y, -h.x);
  /* Bound points at a distance comparable to the apex's magnitude so that
   * rounding apex + direction moves the bound by about 1e-16 rad. */
  double norm = sqrt (a * a + t * t);
  double scale = MAX (1.0, MAX (fabs (apex.x), fabs (apex.y))) / norm;
  PlVec2 dr = pl_vec2 ((a * h.x + t * s.x) * scale, (a * h.y + t * s.y) * scale);
  PlVec2 dl = pl_vec2 ((a * h.x - t * s.x) * scale, (a * h.y - t * s.y) * scale);
  PlVec2 rpt = pl_vec2_add (apex, dr), lpt = pl_vec2_add (apex, dl);
  if (pl_orient2d (apex, rpt, lpt) <= 0 || vec2_equal (rpt, apex))
    {
      /* Rounding made the sweep reach pi: the whole plane is the safe answer. */
      pl_wedge_full (apex, out);
      return;
    }
  wedge_fill (out, apex, rpt, lpt, FALSE);
}

gboolean
pl_wedge_contains_point (const PlWedge *w, PlVec2 p)
{
  return classify (w, p) == C_IN;
}

gboolean
pl_wedge_meets_segment (const PlWedge *w, PlVec2 a, PlVec2 b)
{
  if (w->full)
    return TRUE;
  return pair_meets (w, classify (w, a), classify (w, b), a, b);
}

/* Some edge of the polygon meets the wedge, or the apex is inside the polygon;
 * in the second case the wedge's rays leave the polygon through an edge that
 * then meets the wedge, so the edge test alone decides. */
gboolean
pl_wedge_meets_polygon (const PlWedge *w, const PlVec2 *p, guint n)
{
  if (n == 0)
    return FALSE;
  if (w->full)
    return TRUE;
  int c0 = classify (w, p[0]);
  if (c0 == C_IN)
    return TRUE;
  int prev = c0;
  for (guint i = 1; i < n; i++)
    {
      int c = classify (w, p[i]);
      if (pair_meets (w, prev, c, p[i - 1], p[i]))
        return TRUE;
      prev = c;
    }
  return n > 2 && pair_meets (w, prev, c0, p[n - 1], p[0]);
}

gboolean
pl_wedge_contains_polygon (const PlWedge *w, const PlVec2 *p, guint n)
{
  for (guint i = 0; i < n; i++)
    if (classify (w, p[i]) != C_IN)
      return FALSE;
  return TRUE;
}

gboolean
pl_wedge_meets_box (const PlWedge *w, const PlBox2 *box)
{
  if (box->min.x > box->max.x || box->min.y > box->max.y)
    return FALSE;
  const PlVec2 c[4] = {
    { box->min.x, box->min.y }, { box->max.x, box->min.y },
    { box->max.x, box->max.y }, { box->min.x, box->max.y },
  };
  return pl_wedge_meets_polygon (w, c, 4);
}

gboolean
pl_wedge_meets_circle (const PlWedge *w, PlVec2 c, double radius)
{
  if (w->full || isnan (radius) || isnan (c.x) || isnan (c.y))
    return TRUE;
  if (radius < 0)
    radius = 0;
  PlVec2 q = pl_vec2_sub (c, w->apex);
  /* Right bound: the signed distance cross (right, q) / |right| must be at
   * least -radius; multiply through by |right| instead of dividing. */
  double l = w->right.x * q.y, r = w->right.y * q.x;
  double off = radius * w->right_len;
  if (l - r < -off - 1e-12 * (fabs (l) + fabs (r) + off))
    return FALSE;
  /* Left bound, mirrored: cross (left, q) / |left| at most radius. */
  l = w->left.x * q.y;
  r = w->left.y * q.x;
  off = radius * w->left_len;
  if (l - r > off + 1e-12 * (fabs (l) + fabs (r) + off))
    return FALSE;
  return TRUE;
}

gboolean
pl_wedge_intersect (const PlWedge *a, const PlWedge *b, PlWedge *out)
{
  if (a->full)
    {
      PlWedge t = *b;
      *out = t;
      return TRUE;
    }
  if (b->full)
    {
      PlWedge t = *a;
      *out = t;
      return TRUE;
    }
  /* The intersection of two cones below pi is a cone whose clockwise bound is
   * whichever clockwise bound lies inside the other cone, and likewise for
   * the counter-clockwise bound; if neither does, they share only the apex. */
  PlVec2 rpt, lpt;
  if (classify (a, b->right_pt) == C_IN)
    rpt = b->right_pt;
  else if (classify (b, a->right_pt) == C_IN)
    rpt = a->right_pt;
  else
    return FALSE;
  if (classify (a, b->left_pt) == C_IN)
    lpt = b->left_pt;
  else if (classify (b, a->left_pt) == C_IN)
    lpt = a->left_pt;
  else
    return FALSE;
  PlVec2 apex = a->apex;
  PlVec2 dr = pl_vec2_sub (rpt, apex), dl = pl_vec2_sub (lpt, apex);
  /* Both bounds lie in the intersection, which is below pi: collinear means
   * the same ray. */
  gboolean ray = bound_side (apex, rpt, dr, lpt, dl) == 0;
  wedge_fill (out, apex, rpt, lpt, ray);
  return TRUE;
}

gboolean
pl_wedge_contains_wedge (const PlWedge *outer, const PlWedge *inner)
{
  if (outer->full)
    return TRUE;
  if (inner->full)
    return FALSE;
  return classify (outer, inner->right_pt) == C_IN && classify (outer, inner->left_pt) == C_IN;
}

gboolean
pl_wedge_narrow_segment (const PlWedge *w, PlVec2 a, PlVec2 b, PlWedge *out)
{
  int o = pl_orient2d (w->apex, a, b);
  if (o == 0)
    {
      if (!pl_wedge_meets_segment (w, a, b))
        return FALSE;
      if (vec2_equal (a, b) && !vec2_equal (a, w->apex))
        {
          /* A zero-width portal away from the eye lets through one ray. */
          PlWedge r;
          wedge_fill (&r, w->apex, a, a, TRUE);
          return pl_wedge_intersect (w, &r, out);
        }
      /* The eye on the portal's line (on it, at an endpoint, or seeing it
       * edge-on): no proper span exists; pass the wedge unchanged. */
      if (out != w)
        *out = *w;
      return TRUE;
    }
  PlWedge span;
  if (o > 0)
    wedge_fill (&span, w->apex, a, b, FALSE);
  else
    wedge_fill (&span, w->apex, b, a, FALSE);
  return pl_wedge_intersect (w, &span, out);
}

gboolean
pl_wedge_narrow_polygon (const PlWedge *w, const PlVec2 *p, guint n, PlWedge *out)
{
  if (n == 0)
    return FALSE;
  if (n <= 2)
    return pl_wedge_narrow_segment (w, p[0], p[n - 1], out);
  if (pl_convex_contains (p, n, w->apex) >= 0)
    {
      if (out != w)
        *out = *w;
      return TRUE;
    }
  /* From a point strictly outside a convex polygon all its vertices lie in an
   * open half-plane, so "clockwise of" orders them totally. */
  PlVec2 r = p[0], l = p[0];
  for (guint i = 1; i < n; i++)
    {
      if (pl_orient2d (w->apex, r, p[i]) < 0)
        r = p[i];
      if (pl_orient2d (w->apex, l, p[i]) > 0)
        l = p[i];
    }
  PlWedge span;
  wedge_fill (&span, w->apex, r, l, pl_orient2d (w->apex, r, l) == 0);
  return pl_wedge_intersect (w, &span, out);
}

double
pl_wedge_angle (const PlWedge *w)
{
  if (w->full)
    return 2 * G_PI;
  if (w->ray)
    return 0;
  return atan2 (pl_vec2_cross (w->right, w->left), pl_vec2_dot (w->right, w->left));
}
