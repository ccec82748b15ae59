/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-dv.h: dynamic visibility (paper §4.4) and its trace for the teaching view.
 *
 * The traversal itself runs through pl_culler_run() with PL_CULL_DV_OBJECT or
 * PL_CULL_DV_POLYGON. It starts in every cell containing the eye (on
 * view->storey; a point on a shared boundary belongs to every cell it
 * touches) with the view wedge; for each passable portal of the current cell
 * that meets the wedge it narrows the wedge to the portal's span as seen from
 * the eye and recurses into the neighbour. No portal is crossed twice in one
 * sequence. A revisit of a cell whose wedge lies inside the wedge of an
 * earlier visit of the same cell (in this frame) is not expanded: every ray
 * it carries was already followed, so nothing visible is lost, and long
 * cycles of cells stay cheap. There is no depth limit. Stair portals (no
 * segment) narrow to the angular span of the lower cell's polygon, or pass
 * the wedge unchanged when the eye is over or on it. An eye inside a wall's
 * thickness sees through that wall (it is behind all its faces): it also
 * starts in every cell the wall's solid meets, and walls of other storeys
 * that hold the eye's plan position are crossed the same way when the
 * traversal reaches them by a stair.
 *
 * A PlDvTrace, when passed to pl_culler_run(), records every step of that
 * traversal: which step it came from, the cell entered and the portal
 * crossed (so the whole portal sequence can be read back), the narrowed
 * wedge, and the objects tested in that step with their outcome. It is owned
 * by the caller and reused between frames (it keeps its memory). */
#pragma once

#include "pl-cull.h"
#include "pl-wedge.h"

G_BEGIN_DECLS

typedef struct {
  gint     parent;          /* the step this one was entered from; -1 for a start step */
  guint    depth;           /* portals crossed from the start cell: 0 for a start step */
  guint    cell;            /* the cell entered */
  gint     portal;          /* the portal crossed to enter it; -1 for a start step or a wall crossing */
  /* Entered through the solid of a wall that the eye's plan position lies in
   * (the camera is behind all of that wall's faces and sees through it): a
   * start cell beside such a wall, or a cell beside such a wall of another
   * storey reached from its neighbour. No portal is crossed. */
  gboolean through_wall;
  PlWedge  wedge;           /* the wedge narrowed through every portal of the sequence */
  /* >= 0: this revisit was not expanded because the wedge of step
   * `covered_by` (same cell, earlier) contains its wedge; no objects were
   * tested. -1: the step was expanded. */
  gint     covered_by;
  /* Objects tested in this step (objects accepted by an earlier step are not
   * tested again), as ranges of pl_dv_trace_objects(). For dv-polygon an
   * accepted object either lies wholly inside the wedge or has its triangles
   * tested afterwards; `n_whole` of the accepted ones (listed first) were
   * wholly inside. */
  guint    accepted_first, n_accepted, n_whole;
  guint    rejected_first, n_rejected;
} PlDvStep;

PlDvTrace      *pl_dv_trace_new              (void);
void            pl_dv_trace_free             (PlDvTrace *trace);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlDvTrace, pl_dv_trace_free)

/* Empties the trace (pl_culler_run() does this at the start of a DV run). */
void            pl_dv_trace_reset            (PlDvTrace *trace);

/* The method and the view wedge of the recorded run (PL_CULL_NONE and a full
 * wedge when nothing was recorded). */
PlCullMethod    pl_dv_trace_method           (const PlDvTrace *trace);
const PlWedge  *pl_dv_trace_view_wedge       (const PlDvTrace *trace);

guint           pl_dv_trace_n_steps          (const PlDvTrace *trace);
/* Step i (i < n_steps); the pointer is valid until the next run or reset.
 * Steps are in the order the traversal made them, so a parent always comes
 * before its children. */
const PlDvStep *pl_dv_trace_get_step         (const PlDvTrace *trace, guint i);
/* The object pool that the steps' ranges index. */
const guint    *pl_dv_trace_objects          (const PlDvTrace *trace);

/* Writes the portal sequence that led to `step`, from its start cell
 * outwards, into portals[0 .. min (depth, max)) and returns its length
 * (the step's depth). Wall crossings are not portals and are skipped. */
guint           pl_dv_trace_portal_sequence  (const PlDvTrace *trace, guint step,
                                              guint *portals, guint max);

G_END_DECLS
