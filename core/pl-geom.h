/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-geom.h: 2D geometric predicates and constructions.
 *
 * Orientation is decided exactly: pl_orient2d() returns the sign of the determinant
 * | bx-ax  cx-ax ; by-ay  cy-ay | as if computed in exact arithmetic, using a fast
 * floating-point filter and an exact expansion fallback. Everything built on it
 * (convexity, point in polygon, segment intersection) is therefore exact for
 * finite input: no tolerance is needed to decide a sign. Constructions
 * (intersection points, distances) are ordinary floating point. */
#pragma once

#include "pl-types.h"

G_BEGIN_DECLS

/* +1 if c lies to the left of the directed line a→b (counter-clockwise turn),
 * -1 if to the right, 0 if the three points are exactly collinear. Exact. */
int      pl_orient2d              (PlVec2 a, PlVec2 b, PlVec2 c);

/* Sign of the 2D cross product u×v, exact. */
int      pl_cross_sign            (PlVec2 u, PlVec2 v);

/* Signed area of a polygon (positive when counter-clockwise). */
double   pl_polygon_area          (const PlVec2 *p, guint n);

/* TRUE when p[0..n) is a strictly convex counter-clockwise polygon (n >= 3,
 * no repeated or collinear consecutive vertices). Exact. */
gboolean pl_polygon_is_convex_ccw (const PlVec2 *p, guint n);

/* Where q lies with respect to the convex CCW polygon p:
 * +1 strictly inside, 0 on the boundary, -1 outside. Exact. */
int      pl_convex_contains       (const PlVec2 *p, guint n, PlVec2 q);

/* TRUE when the closed segments ab and cd share at least one point. Exact. */
gboolean pl_segments_intersect    (PlVec2 a, PlVec2 b, PlVec2 c, PlVec2 d);

/* TRUE when point q lies on the closed segment ab. Exact. */
gboolean pl_point_on_segment      (PlVec2 a, PlVec2 b, PlVec2 q);

/* TRUE when the interiors of two convex CCW polygons overlap (touching along
 * an edge or at a vertex is not overlap). Exact (separating axis on edges). */
gboolean pl_convex_overlap        (const PlVec2 *p, guint np, const PlVec2 *q, guint nq);

/* Squared distance from q to the closed segment ab. */
double   pl_point_segment_dist2   (PlVec2 a, PlVec2 b, PlVec2 q);

/* Clips the convex polygon in[0..n) to the half-plane left of (or on) the
 * directed line a→b. Writes at most n+1 vertices to out, returns the count. */
guint    pl_clip_halfplane        (const PlVec2 *in, guint n, PlVec2 a, PlVec2 b, PlVec2 *out);

G_END_DECLS
