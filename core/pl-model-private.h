/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-model-private.h: the model builder's internals, shared by pl-model.c
 * (orchestration, floors, ceilings, door leaves, objects, updates) and
 * pl-model-walls.c (wall solids with their openings, split between cells). */
#pragma once

#include "pl-model.h"

G_BEGIN_DECLS

/* A uniform grid of buckets over the plan of one storey, each bucket listing
 * the items (cells or walls) whose bounding box overlaps it, in index order.
 * Buckets are stored compressed: items of bucket k are items[start[k] ..
 * start[k+1]). */
typedef struct {
  PlBox2  bounds;
  guint   nx, ny;
  double  inv_w, inv_h;   /* buckets per metre along x and y */
  guint  *start;          /* nx * ny + 1 */
  guint  *items;
} PlModelGrid;

/* A convex planar polygon of a wall solid, cut to one cell: its vertices are
 * pool[first .. first+n), counter-clockwise seen from the side `normal` faces. */
typedef struct {
  guint  cell;
  guint  first, n;
  PlVec3 normal;
  guint8 rgba[4];
} PlModelPiece;

typedef struct {
  const PlScene *scene;
  PlModelGrid   *cell_grids;      /* per storey */
  PlModelGrid   *wall_grids;      /* per storey */
  guint         *wall_open_start; /* openings of wall w: wall_open[wall_open_start[w] ..) */
  guint         *wall_open;       /* sorted by offset */
  /* Candidate collection: stamp[i] == stamp_now marks item i as already listed. */
  guint         *cell_stamp, *wall_stamp;
  guint          stamp_now;
  PL_ARRAY (guint) candidates;
  /* Output of the wall pass: pieces in generation order and their vertices. */
  PL_ARRAY (PlModelPiece) pieces;
  PL_ARRAY (PlVec3) pool;
  /* Clipping scratch, sized for the largest cell polygon. */
  PlVec3        *clip_a, *clip_b;
  guint          clip_cap;
} PlModelBuilder;

/* Colours (RGBA diffuse reflectance) of the architecture. */
extern const guint8 _pl_model_wall_rgba[4];
extern const guint8 _pl_model_frame_rgba[4];

/* Builds the grid of `n` boxes, keeping only items with keep[i] TRUE (keep
 * may be NULL: all); empty or non-finite boxes are left out. */
void  _pl_model_grid_init     (PlModelGrid *g, const PlBox2 *boxes, const gboolean *keep, guint n);
void  _pl_model_grid_clear    (PlModelGrid *g);
/* Appends to b->candidates every item of g whose bucket range overlaps `box`,
 * each once, then sorts them ascending so the result never depends on bucket
 * order. `stamp` is the per-item stamp array of that kind of item. */
void  _pl_model_grid_query    (PlModelBuilder *b, const PlModelGrid *g, guint *stamp, const PlBox2 *box);

/* Generates every polygon of wall `wall`'s solid (faces around its openings,
 * reveals, end caps, top, window frames), clips each against the cells of the
 * wall's storey that it may touch and appends the pieces that lie in a cell to
 * b->pieces. Pieces outside every cell (the outer face of an exterior wall)
 * are dropped. */
void  _pl_model_add_wall      (PlModelBuilder *b, guint wall);
/* Top of a cell's block: its ceiling, or for a cell open above (below a stair
 * portal) the floor of the storey above, so the stairwell's walls close the
 * gap of the slab between storeys and nothing can be seen through it. */
double _pl_model_cell_top     (const PlScene *s, const PlCell *cell);

/* Clips the convex planar polygon p[0..n) with outward `normal` to the prism
 * of cell `cell` (its vertical edge planes and floor..ceiling z) and appends
 * the piece, if any, to b->pieces. A polygon lying in one of the prism's
 * planes is kept only when its normal points into the cell. */
void  _pl_model_clip_to_cell  (PlModelBuilder *b, const PlVec3 *p, guint n, PlVec3 normal,
                               const guint8 rgba[4], guint cell);

/* Appends to `m` the leaf of door `opening` posed by its open state
 * (pl-model-doors.c); the triangle and vertex counts depend only on the
 * opening being a door on a wall, never on its state, so a swung door is
 * updated in place. Returns FALSE, appending nothing, for windows and
 * openings on no wall. */
gboolean _pl_model_add_door_leaf (PlMesh *m, const PlScene *s, guint opening);

G_END_DECLS
