/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-generate-furnish.h: the placement engine behind the room recipes.
 * Internal to the generators (pl-generate-furnish.c, pl-generate-recipes.c). */
#pragma once

#include "pl-generate-private.h"

G_BEGIN_DECLS

/* Clearance kept between pieces, and between pieces and wall faces (m). */
#define PL_FURNISH_GAP 0.03

typedef struct { double x0, y0, x1, y1; } Rect;

typedef struct {
  guint           object;     /* scene index */
  PlFurnitureKind kind;
  guint           rot;        /* quarter turns counter-clockwise */
  Rect            rect;       /* world footprint */
  guint           n_on;       /* pieces standing on its top */
  Rect            on_rect;    /* footprint of the first of them */
  gboolean        on_top;     /* stands on another piece */
  gint            support;    /* index in Room.placed of the piece under it, or -1 */
} PlPlaced;

/* How room_place_wall() picks a spot among the free spans of a wall. */
typedef enum { WALL_LOW, WALL_HIGH, WALL_NEAR, WALL_RANDOM } WallPolicy;

typedef struct {
  PlFurnisher      *f;
  const PlPlan     *plan;
  guint             cell;
  const PlPlanCell *pc;
  guint             storey;
  double            floor_z;
  Rect              inner;          /* usable floor: the cell less its walls */
  PL_ARRAY (Rect)   blocked;        /* keep-outs first, then placed footprints */
  guint             n_keepout;
  PL_ARRAY (PlAperture) windows;    /* this cell's windows (tall pieces avoid them) */
  PL_ARRAY (PlPlaced)   placed;
  guint             added, quota;
  gboolean          has_door;       /* door_side names the side of the first door */
  PlSide            door_side;
  double            door_at;        /* centre of that door along its side */
  gboolean          has_window;     /* window_side: the side with the most glazing */
  PlSide            window_side;
  double           *scratch;        /* room_place_wall()'s span lists */
  guint             scratch_cap;    /* in pairs */
} Room;

/* Sets up the room state of plan cell `cell`: usable floor, keep-outs for
 * every door swing and doorway approach (and walkways for corridors and
 * open areas), windows. The quota is the plan cell's. */
void     room_begin       (Room *r, PlFurnisher *f, const PlPlan *plan, guint cell);
void     room_end         (Room *r);

const PlFurnitureType *room_type (const Room *r, PlFurnitureKind kind);
void     room_half        (const PlFurnitureType *t, guint rot, double *hx, double *hy);
PlVec2   rot_front        (guint rot);
guint    side_rot         (PlSide side);
void     room_block       (Room *r, Rect rect);
gboolean room_full        (const Room *r);
/* TRUE when rect lies on the usable floor clear of every keep-out and, by
 * `gap`, of every placed footprint. */
gboolean room_free        (const Room *r, const Rect *rect, double gap);

/* Each placer returns the index of the new piece in r->placed, or -1 when it
 * does not fit (or the quota is reached, or the catalog lacks the kind). */
gint     room_place       (Room *r, PlFurnitureKind kind, double cx, double cy, guint rot);
/* Against the wall of `side`, facing into the room; WALL_NEAR aims at
 * `target` (a coordinate along the wall). */
gint     room_place_wall  (Room *r, PlFurnitureKind kind, PlSide side, WallPolicy policy, double target);
/* Beside piece `anchor` on its side `dir`, `gap` away, shifted `along` (+x
 * or +y); facing the anchor or facing away from it. */
gint     room_place_beside (Room *r, guint anchor, PlFurnitureKind kind, PlSide dir, double along,
                            double gap, gboolean facing);
/* In front of piece `anchor`, `gap` away, shifted `along` to the anchor's
 * right; facing the anchor or facing the same way. */
gint     room_place_front (Room *r, guint anchor, PlFurnitureKind kind, double along, double gap, gboolean facing);
/* On the top surface of piece `support` (at most two pieces per top): u, v
 * in [-1, 1] place it from one edge of the top to the other in the
 * support's frame; `turn` quarter turns relative to the support. */
gint     room_place_on    (Room *r, guint support, PlFurnitureKind kind, double u, double v, guint turn);

/* The recipes: one per room use. */
void     recipe_furnish   (Room *r);

G_END_DECLS
