/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-placement.h: gravity placement and bounding-box collision of furniture
 * (paper §3: "a gravity-based model ... a simple collision detection
 * algorithm ... between the bounding boxes of objects").
 *
 * Gravity: a piece dropped at a plan point rests on the floor of its storey
 * or on the supporting top surface (catalog top_height and top_half_extent,
 * scaled and turned with the supporting piece) of the highest piece whose top
 * contains the dropped piece's centre and is at least as large as the dropped
 * piece's footprint: a lamp on a desk, never a sofa on a lamp.
 *
 * Collision: the dropped piece's footprint rectangle, raised over its height,
 * must not overlap the solid of any wall of its storey (the wall's centre
 * line widened to its thickness, floor to wall height, openings included, so
 * doorways stay clear) nor another piece's footprint over an overlapping
 * height range, and every footprint corner must lie in a cell of the storey.
 * Touching is allowed: the footprint is shrunk by PL_PLACEMENT_EPS on every
 * side and heights overlap only by more than PL_PLACEMENT_EPS, so a piece
 * flush against a wall or resting on a desk never counts as colliding because
 * of rounding. */
#pragma once

#include "pl-types.h"
#include "pl-bitset.h"
#include "pl-scene.h"
#include "pl-command.h"

G_BEGIN_DECLS

/* Metres: the placement tolerance (see above). */
#define PL_PLACEMENT_EPS 1e-6

#define PL_PLACEMENT_ERROR (pl_placement_error_quark ())
GQuark pl_placement_error_quark (void);

typedef enum {
  PL_PLACEMENT_ERROR_INDEX,     /* no such object, type or storey */
  PL_PLACEMENT_ERROR_OUTSIDE,   /* not inside the building */
  PL_PLACEMENT_ERROR_COLLISION, /* no free place could be found */
} PlPlacementError;

typedef enum {
  PL_HIT_NONE,
  PL_HIT_WALL,
  PL_HIT_OBJECT,
  PL_HIT_OUTSIDE,
} PlHitKind;

/* A list of object indices. */
typedef PL_ARRAY (guint) PlObjectList;

typedef struct {
  PlHitKind kind;
  guint     index;   /* wall or object index */
} PlPlacementHit;

/* A piece as it would stand: type, storey, plan centre, turn and scale. */
typedef struct {
  guint  type;
  guint  storey;
  PlVec2 center;
  double yaw;
  PlVec3 scale;
} PlPlacementPiece;

/* The world footprint (counter-clockwise) and plan box of a piece, computed
 * exactly as pl_scene_update_object() does. */
void     pl_placement_footprint  (const PlScene *scene, const PlPlacementPiece *piece, PlVec2 fp[4]);

/* The absolute height at which `piece` comes to rest (see the file comment).
 * Objects whose bit is set in `ignore` (may be NULL) cannot support it.
 * *support (may be NULL) receives the supporting object or -1 for the floor. */
double   pl_placement_rest_z     (const PlScene *scene, const PlPlacementPiece *piece,
                                  const PlBitset *ignore, gint *support);

/* TRUE when `piece` with its base at z collides (see the file comment);
 * `hit` (may be NULL) says with what. Objects set in `ignore` (may be NULL)
 * are not obstacles. */
gboolean pl_placement_collides   (const PlScene *scene, const PlPlacementPiece *piece, double z,
                                  const PlBitset *ignore, PlPlacementHit *hit);

/* The objects resting on `object`, directly or on top of one another, in
 * increasing index order (the ones that ride along when it moves). `out` is
 * emptied first. */
void     pl_placement_dependents (const PlScene *scene, guint object, PlObjectList *out);

/* Moves `object` towards the plan point `target`: where it comes to rest at
 * the target if that place is free; otherwise the free place nearest to the
 * target on the way back towards where the piece stands now (sampled every
 * 2 cm, refined to 1 mm), or failing that the nearest free place around the
 * target. What rests on the piece rides along. `out` receives the poses of
 * the piece (first) and its dependents, ready for pl_command_new_set_poses().
 * FALSE with PL_PLACEMENT_ERROR when no free place exists within 3 m. */
gboolean pl_placement_move       (const PlScene *scene, guint object, PlVec2 target,
                                  PlPoseArray *out, GError **error);

/* Turns `object` by `delta_yaw` about its centre; dependents turn with it
 * about the same centre. FALSE with PL_PLACEMENT_ERROR_COLLISION when the
 * turned piece would collide. */
gboolean pl_placement_rotate     (const PlScene *scene, guint object, double delta_yaw,
                                  PlPoseArray *out, GError **error);

/* A free resting place for a new piece near `piece->center` (the centre is
 * updated; *z receives the base height): the target itself, else the nearest
 * free place on rings around it up to 3 m. */
gboolean pl_placement_find_free  (const PlScene *scene, PlPlacementPiece *piece, double *z,
                                  GError **error);

/* The new poses of what rests on `object` once it is gone: each dependent
 * falls onto whatever is under it (or the floor), carrying its own
 * dependents by the same drop. `out` is emptied first; it stays empty when
 * nothing rests on the object. */
void     pl_placement_fall       (const PlScene *scene, guint object, PlPoseArray *out);

G_END_DECLS
