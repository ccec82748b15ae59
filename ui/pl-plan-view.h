/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-view.h: the 2D plan of one storey, drawn with the shared cairo
 * painter (core/draw/pl-plan-painter.h), live as the viewer moves.
 *
 * Cells and furniture are coloured by what the window's culling method
 * finds for the 3D view's camera; the DV trace's wedges show through each
 * portal sequence (paper Figure 5), or — with the overlay set to "pvs" —
 * the PVS + view frustum result (Figure 6). The results are computed when
 * the view is drawn, once per frame however often the camera moved.
 *
 * Input: drag the background with the primary button, or drag with the
 * middle button or with Ctrl held, to pan; the scroll wheel (or a pinch)
 * zooms around the pointer; + and − zoom, 0 fits, the arrow keys pan.
 * With the select tool a click on furniture selects it and a drag moves
 * it (through placement and the undo stack: one drag is one undo step), a
 * click on a door opens or closes it (win.toggle-door); R, Shift+R and
 * Delete act on the selection through the window's actions. With the door
 * or window tool a click on a wall cuts an opening (win.cut-opening).
 *
 * Actions (on the view): plan.fit, plan.zoom-in, plan.zoom-out,
 * plan.overlay ("dv" or "pvs"). */
#pragma once

#include <gtk/gtk.h>

#include "pl-document.h"
#include "pl-gl-view.h"
#include "pl-window.h"
#include "pl-plan-painter.h"

G_BEGIN_DECLS

#define PL_TYPE_PLAN_VIEW (pl_plan_view_get_type ())
G_DECLARE_FINAL_TYPE (PlPlanView, pl_plan_view, PL, PLAN_VIEW, GtkWidget)

GtkWidget  *pl_plan_view_new           (void);
void        pl_plan_view_set_document  (PlPlanView *view, PlDocument *doc);
/* The 3D view whose camera the plan shows (and follows between storeys). */
void        pl_plan_view_set_gl_view   (PlPlanView *view, PlGlView *gl_view);

/* The culling method by name ("dv-object", ...; property "method"). */
void        pl_plan_view_set_method    (PlPlanView *view, const char *method);
/* "select", "door" or "window" (property "tool"). */
void        pl_plan_view_set_tool      (PlPlanView *view, const char *tool);
/* PL_PLAN_OVERLAY_DV or PL_PLAN_OVERLAY_PVS (property "overlay": "dv", "pvs"). */
void        pl_plan_view_set_overlay   (PlPlanView *view, PlPlanOverlay overlay);
PlPlanOverlay pl_plan_view_get_overlay (PlPlanView *view);
/* The storey shown (property "storey"); it follows the viewer's storey
 * whenever the viewer changes storey. */
void        pl_plan_view_set_storey    (PlPlanView *view, guint storey);
guint       pl_plan_view_get_storey    (PlPlanView *view);

/* Fits the storey's plan into the view. */
void        pl_plan_view_fit           (PlPlanView *view);
/* The current view transform (for tests: widget pixels ↔ plan metres). */
const PlPlanTransform *pl_plan_view_get_transform (PlPlanView *view);

/* Teaching mode: shows `trace` (with the `view` and `set` it was recorded
 * for) instead of the live results, highlighting step `step` (-1: none).
 * All three are borrowed until the next call; NULL trace returns to the
 * live view. */
void        pl_plan_view_show_trace    (PlPlanView *view, const PlDvTrace *trace, const PlView *camera,
                                        const PlVisibleSet *set, gint step);

/* What the last drawing showed: the frame (valid until the next draw) and
 * the painter's time in microseconds. NULL before the first draw. */
const PlPlanFrame *pl_plan_view_get_last_frame (PlPlanView *view, double *draw_us);
/* Draws done so far (tests wait on it). */
guint       pl_plan_view_get_draw_count (PlPlanView *view);

/* The plan's static layers (cells by culling state below the sight;
 * walls, doors, furniture and names above it) are kept between frames and
 * repainted only when what they show changed. FALSE paints every layer on
 * every frame (tests compare the two); TRUE by default. */
void        pl_plan_view_set_caching   (PlPlanView *view, gboolean caching);
/* How many times the lower and the upper cached layer were painted. */
void        pl_plan_view_get_cache_builds (PlPlanView *view, guint *lower, guint *upper);

/* Makes a plan view for `window` (its document, its 3D view, its "method"
 * and "tool" properties) and puts it in the window's "plan_view_slot". */
PlPlanView *pl_plan_view_attach        (PlWindow *window);

G_END_DECLS
