/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-wedge.h: the 2D view wedge and its predicates (paper §4.3, §4.4).
 *
 * A wedge is a closed cone in the plan with its apex at the eye: the set of
 * points p such that p - apex lies between the clockwise bound `right` and the
 * counter-clockwise bound `left`, sweeping counter-clockwise from right to
 * left. Its opening angle is always below pi, or the wedge is `full` (the
 * whole plane). A zero-angle wedge (`ray`: both bounds point the same way) is
 * legal and non-empty: it is what a grazing sight line through a portal
 * endpoint leaves, and conservative culling must keep it.
 *
 * Exactness. Each bound is the ray from `apex` through a point (`right_pt`,
 * `left_pt`) with double coordinates, so every side-of-bound decision is the
 * orientation of three double points and is decided exactly: a fast
 * floating-point cross product of eye-relative vectors with Shewchuk's
 * first-stage error bound (eps (3 + 16 eps) (|l| + |r|), which also covers the
 * rounding of the eye-relative differences), falling back to the exact
 * pl_orient2d() when the filter cannot decide. Points far from the origin
 * (10^6 m) therefore lose nothing. `left`/`right` are the rounded vectors
 * left_pt - apex, right_pt - apex, kept for the fast path and for constructions.
 * The circle test is the only one with a tolerance (it compares a distance);
 * its doubtful cases are decided as "meets".
 *
 * View convention (shared with the GL renderer). A PlView looks from `eye`
 * along yaw/pitch with z up: forward f = (cos p cos y, cos p sin y, sin p),
 * right r = (sin y, -cos y, 0), up u = r x f = (-sin p cos y, -sin p sin y,
 * cos p). The projection is perspective with PlView.fov the HORIZONTAL field
 * of view and vertical field of view 2 atan (tan (fov / 2) / aspect). The
 * frustum is the cone of the four corner rays f +- tan(fov/2) r +-
 * tan(fov/2)/aspect u (cut by near and far, which the wedge ignores:
 * conservative). pl_wedge_from_view() returns a wedge containing the plan
 * projection of that whole cone, so everything the GPU can draw for the view
 * lies inside it. Pitched cameras project wider than their horizontal fov;
 * when the cone contains (or touches) the vertical, the projection is the
 * whole plane and the wedge is `full`. */
#pragma once

#include "pl-types.h"
#include "pl-cull.h"

G_BEGIN_DECLS

typedef struct {
  PlVec2   apex;            /* the eye in the plan */
  PlVec2   left, right;     /* bound directions: left_pt - apex, right_pt - apex (rounded) */
  PlVec2   left_pt, right_pt; /* the bounds are exactly the rays apex->left_pt, apex->right_pt */
  double   left_len, right_len; /* |left|, |right|: the circle test needs no square root per test */
  gboolean full;            /* the whole plane; the other fields except apex are unused */
  gboolean ray;             /* zero opening angle: left and right are the same ray */
} PlWedge;

/* The conservative plan wedge of the 3D view frustum (convention above). The
 * tangent of the half-angle is widened by a relative 1e-7 (plus 1e-12) so that
 * rounding in the trigonometry, and the GPU's single-precision matrices, never
 * make it narrower than what is drawn; it is never narrower than 2e-9 rad. `full` when the camera looks so far up or
 * down that the frustum contains the vertical. fov is clamped into (0, pi). */
void     pl_wedge_from_view        (const PlView *view, PlWedge *out);

/* The whole plane around apex. */
void     pl_wedge_full             (PlVec2 apex, PlWedge *out);

/* The wedge from apex sweeping counter-clockwise from the ray through right_pt
 * to the ray through left_pt. Returns FALSE (out untouched) when the sweep is
 * not below pi (left_pt clockwise of, or opposite to, right_pt) or a point
 * equals the apex. Equal directions give a `ray` wedge. Exact. */
gboolean pl_wedge_from_points      (PlVec2 apex, PlVec2 right_pt, PlVec2 left_pt, PlWedge *out);

/* Closed point test: TRUE when p lies in the wedge or on a bound (the apex
 * itself is inside). Exact (two orientations, paper Figure 3). */
gboolean pl_wedge_contains_point   (const PlWedge *w, PlVec2 p);

/* TRUE when the closed segment ab shares a point with the wedge. Exact. */
gboolean pl_wedge_meets_segment    (const PlWedge *w, PlVec2 a, PlVec2 b);

/* TRUE when the closed polygon p[0..n) (simple, either orientation; n >= 1)
 * shares a point with the wedge. Exact. */
gboolean pl_wedge_meets_polygon    (const PlWedge *w, const PlVec2 *p, guint n);

/* TRUE when every point of the closed convex polygon p[0..n) lies in the wedge
 * (a wedge is convex, so this is "every vertex inside"). Exact. */
gboolean pl_wedge_contains_polygon (const PlWedge *w, const PlVec2 *p, guint n);

/* Axis-aligned box test (the box's four corners as a polygon). Exact. An
 * empty box (min > max) meets nothing. */
gboolean pl_wedge_meets_box        (const PlWedge *w, const PlBox2 *box);

/* Circular-bound test of paper Figure 4: the centre tested like a point
 * against the two bound lines moved outwards by `radius`, without a square
 * root per test. Conservative: it accepts every circle meeting the wedge and
 * some circles near the apex that do not; doubtful comparisons (within a
 * relative 1e-12 of the scale) count as meeting. radius < 0 is treated as 0. */
gboolean pl_wedge_meets_circle     (const PlWedge *w, PlVec2 c, double radius);

/* Narrowing to a portal (paper §4.4): `out` becomes the part of `w` whose
 * rays pass through the closed segment ab, as seen from w->apex. When the apex
 * lies on the line through a and b (on the portal itself, at an endpoint, or
 * seeing it edge-on) the span is not a proper wedge: `out` is `w` unchanged,
 * provided the segment meets `w`. A zero-width portal (a == b, away from the
 * apex) lets one ray through: `out` is then a `ray` wedge. The result may be a
 * `ray` wedge when the portal only touches a bound. Returns FALSE when the
 * segment does not meet `w` (out untouched). `out` may alias `w`. Exact. */
gboolean pl_wedge_narrow_segment   (const PlWedge *w, PlVec2 a, PlVec2 b, PlWedge *out);

/* Narrowing to the angular span of the convex CCW polygon p[0..n) (stair
 * footprints). When the apex is inside or on the polygon, `out` is `w`
 * unchanged. Returns FALSE when the polygon does not meet `w`. Exact. */
gboolean pl_wedge_narrow_polygon   (const PlWedge *w, const PlVec2 *p, guint n, PlWedge *out);

/* Intersection of two wedges with the same apex. Returns FALSE when it is
 * empty apart from the apex. `out` may alias either input. Exact. */
gboolean pl_wedge_intersect        (const PlWedge *a, const PlWedge *b, PlWedge *out);

/* TRUE when `inner` is a subset of `outer` (same apex assumed). Exact. */
gboolean pl_wedge_contains_wedge   (const PlWedge *outer, const PlWedge *inner);

/* Opening angle in radians (2 pi for a full wedge, 0 for a ray). For display
 * and tests only; no predicate uses angles. */
double   pl_wedge_angle            (const PlWedge *w);

G_END_DECLS
