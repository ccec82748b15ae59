/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-edit-opening.h: semi-automatic cutting of doors and windows (paper §3).
 *
 * The user points at a wall in the plan; the rest is automatic. Planning
 * finds the wall under the point, the cells on either side of it there, and
 * the part of the wall those two cells share; it centres an opening of the
 * requested size on the point, fits it into that shared part (keeping a
 * jamb of PL_OPENING_JAMB at either end and from every other opening of the
 * wall) and under the wall's top. Building the cut then splits the wall at
 * the ends of the shared part (so the piece that carries the opening
 * separates exactly the two cells, as the paper's trimmed walls do), moves
 * the wall's other openings onto the piece they lie on, adds the opening,
 * and adds the portal between the two cells on the opening's segment. An
 * opening in an outside wall (a cell on one side only) gets no portal.
 *
 * Tolerance: PL_OPENING_TOL (metres) decides whether a point lies on a cell
 * boundary or at a wall's end; lengths below it are treated as zero. */
#pragma once

#include "pl-scene.h"
#include "pl-command.h"

G_BEGIN_DECLS

#define PL_OPENING_TOL  1e-4
#define PL_OPENING_JAMB 0.10

#define PL_EDIT_OPENING_ERROR (pl_edit_opening_error_quark ())
GQuark pl_edit_opening_error_quark (void);

typedef enum {
  PL_EDIT_OPENING_ERROR_NO_WALL,   /* no wall of the storey under the point */
  PL_EDIT_OPENING_ERROR_NO_CELL,   /* no cell on either side of the wall there */
  PL_EDIT_OPENING_ERROR_NO_ROOM,   /* the shared part is too short, or full of openings */
  PL_EDIT_OPENING_ERROR_TOO_LOW,   /* the wall is too low for the opening */
} PlEditOpeningError;

typedef struct {
  PlOpeningKind kind;
  double width;
  double sill;        /* bottom above the floor (doors: 0) */
  double head;        /* top above the floor */
} PlOpeningSpec;

/* Defaults: a door 0.9 m wide up to 2.1 m; a window 1.2 m wide from 0.9 m to 2.1 m. */
void pl_opening_spec_init (PlOpeningSpec *spec, PlOpeningKind kind);

typedef struct {
  PlOpening opening;    /* the new opening, on the original wall (offset from its a) */
  guint     wall;       /* the wall that is cut */
  gint      cells[2];   /* the cells to the left and to the right of a→b there; -1: none */
  double    span[2];    /* the part of the wall both cells share, metres from a */
} PlOpeningCut;

/* Plans a cut at plan point `point` on `storey`. The wall is the nearest one
 * whose centre line is within max(thickness / 2, pick_radius) of the point.
 * The width shrinks (down to 0.5 m) to fit a short shared part; the opening
 * slides along the wall to clear other openings. FALSE with
 * PL_EDIT_OPENING_ERROR when no opening fits. */
gboolean pl_edit_opening_plan   (const PlScene *scene, guint storey, PlVec2 point,
                                 const PlOpeningSpec *spec, double pick_radius,
                                 PlOpeningCut *cut, GError **error);

typedef struct {
  PL_ARRAY (PlWall)    walls;
  PL_ARRAY (PlOpening) openings;
  PL_ARRAY (PlPortal)  portals;
  guint opening;        /* index of the new opening */
  gint  portal;         /* index of the new portal, or -1 */
  guint n_split;        /* walls added by splitting (0, 1 or 2) */
} PlOpeningResult;

/* The scene's walls, openings and portals as they are after the cut (the
 * scene itself is not touched). Free with pl_opening_result_clear(). */
void pl_edit_opening_build      (const PlScene *scene, const PlOpeningCut *cut, PlOpeningResult *out);
void pl_opening_result_clear    (PlOpeningResult *result);

/* The undoable command that makes the cut (kind PL_COMMAND_CUT_OPENING). */
PlCommand *pl_edit_opening_command (const PlScene *scene, const PlOpeningCut *cut);

G_END_DECLS
