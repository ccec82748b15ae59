/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-walk.h: the walking viewer and picking along sight rays.
 *
 * Walking happens in the plan, cell by cell: the walker's body is a circle of
 * a given radius that stays inside its cell or passes into a neighbour
 * through a portal one can walk through (an open boundary or an open door;
 * not a window, not a closed door), keeping its radius from every stretch of
 * cell boundary that is not such a portal (walls lie on cell boundaries, so
 * this keeps it off the walls). Blocked moves slide along what blocks them.
 *
 * The ground under the walker is the floor of its cell, or a staircase (a
 * catalog piece named "staircase", walked as a ramp from its foot to its
 * head) when the walker stands over one; with nothing under its centre, what
 * lies under the rim of its body. The walker steps up or down at most
 * PL_WALK_STEP at a time, so a staircase is climbed from its foot, not from
 * its side. Past half the rise of a stair portal the walker passes into the
 * cell on the other storey: the view's storey follows the stairs.
 *
 * Picking traces the 2D projection of a 3D sight ray through cells and
 * portals to the first wall, door or window it meets, with the height it
 * meets it at; objects are picked against their bounding boxes in 3D. */
#pragma once

#include "pl-types.h"
#include "pl-scene.h"
#include "pl-bitset.h"

G_BEGIN_DECLS

#define PL_WALK_RADIUS     0.25   /* metres: the body */
#define PL_WALK_EYE_HEIGHT 1.60   /* metres above the ground */
#define PL_WALK_STEP       0.45   /* metres: the largest step up or down */

typedef struct {
  PlVec2 pos;        /* plan position */
  guint  cell;       /* the cell that holds pos */
  guint  storey;     /* the storey of `cell` */
  double ground_z;   /* absolute height of what the walker stands on */
} PlWalker;

/* Puts the walker at plan point p on storey (on the ground there). FALSE
 * when p is in no cell of that storey. */
gboolean pl_walker_place      (PlWalker *w, const PlScene *scene, guint storey, PlVec2 p);
/* Puts the walker under an eye position: the highest storey whose floor is
 * at least 0.5 m below the eye and that has a cell under it. */
gboolean pl_walker_place_eye  (PlWalker *w, const PlScene *scene, PlVec3 eye);
/* Moves by d in the plan (see the file comment). Returns TRUE when the
 * walker moved. The walker stays valid whatever happens. */
gboolean pl_walker_move       (PlWalker *w, const PlScene *scene, PlVec2 d, double radius);
static inline PlVec3 pl_walker_eye (const PlWalker *w)
{
  return pl_vec3 (w->pos.x, w->pos.y, w->ground_z + PL_WALK_EYE_HEIGHT);
}
/* The height of the ground at q for a walker in `cell` standing at height
 * `from_z` (see the file comment). FALSE when nothing there is within a step. */
gboolean pl_walk_ground       (const PlScene *scene, guint cell, PlVec2 q, double from_z, double *z);

typedef enum {
  PL_RAY_NONE,      /* left the building or ran out of cells */
  PL_RAY_WALL,
  PL_RAY_DOOR,      /* a door portal, open or closed */
  PL_RAY_WINDOW,
  PL_RAY_FLOOR,
  PL_RAY_CEILING,
} PlRayHitKind;

typedef struct {
  PlRayHitKind kind;
  gint   opening;   /* DOOR, WINDOW: the opening; else -1 */
  gint   portal;    /* DOOR, WINDOW: the portal; else -1 */
  guint  cell;      /* the cell the ray was in when it hit */
  PlVec3 point;     /* where it hit */
  double distance;  /* along the (unit) ray */
} PlRayHit;

/* Traces the ray from `eye` (in cell `cell`) along `dir` (any length, not
 * vertical-only) through passable portals. A door portal stops the ray
 * (open or closed: clicking a doorway means the door). Stair portals are
 * not followed: the ray stays on the cell's storey. */
void     pl_walk_trace        (const PlScene *scene, guint cell, PlVec3 eye, PlVec3 dir, PlRayHit *hit);

/* The nearest object whose oriented box (footprint rectangle × base..top)
 * the ray from eye along dir enters before
 * `max_distance` (along the unit ray), or -1. Objects on `storey` only; when
 * `only` is non-NULL, only the objects set in it (a visible set). */
gint     pl_walk_pick_object  (const PlScene *scene, guint storey, PlVec3 eye, PlVec3 dir,
                               double max_distance, const PlBitset *only, double *distance);

G_END_DECLS
