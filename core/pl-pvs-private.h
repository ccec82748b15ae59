/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-pvs-private.h: the line-stabbing test behind the PVS (pl-pvs-stab.c),
 * shared with pl-pvs.c and the unit tests. */
#pragma once

#include "pl-types.h"

G_BEGIN_DECLS

/* TRUE when some oriented line has every point of L[0..nl) on its closed left
 * and every point of R[0..nr) on its closed right (Teller's 2D stabbing
 * condition for portals with left endpoints L and right endpoints R). Exact:
 * every decision is an orientation of three input points (pl_orient2d), so
 * there is no tolerance; touching (a line through endpoints) counts as
 * stabbing, which decides every doubtful case as visible. Either set may be
 * empty (then TRUE). `scratch` must hold 2 * (nl + nr) + 4 points. When
 * feasible and `line` is not NULL, one such line is written as line[0]→line[1]
 * (two of the input points, or a point and a constructed direction). */
gboolean _pl_stab_feasible (const PlVec2 *L, guint nl, const PlVec2 *R, guint nr, PlVec2 *scratch,
                            PlVec2 *line);

/* The same test when hl[0..nhl) and hr[0..nhr) already are the convex hulls
 * (as _pl_convex_hull() writes them) of the left and right endpoints. */
gboolean _pl_stab_separable_hulls (const PlVec2 *hl, guint nhl, const PlVec2 *hr, guint nhr, PlVec2 *line);

/* TRUE when some line stabbing (L, R) as above also meets the closed convex
 * polygon g[0..ng) (ng >= 1, any vertex order). Exact. L and R are not
 * modified; `scratch` must hold 4 * (nl + nr) + 12 points. */
gboolean _pl_stab_meets_polygon (const PlVec2 *L, guint nl, const PlVec2 *R, guint nr,
                                 const PlVec2 *g, guint ng, PlVec2 *scratch);

/* Convex hull of p[0..n) (Andrew's monotone chain with exact orientation),
 * counter-clockwise, no repeated or collinear vertices; written to out (room
 * for 2 n + 1 points), returns its size (1 for a single point, 2 for a segment). */
guint    _pl_convex_hull    (const PlVec2 *p, guint n, PlVec2 *out);

G_END_DECLS
