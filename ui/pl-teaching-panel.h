/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-teaching-panel.h: teaching mode — one frame's dynamic visibility
 * recursion, step by step.
 *
 * Capturing (win.trace-capture, Ctrl+T) records the 3D view's current
 * frame with its DV trace (pl-dv.h); the plan view then shows that frame
 * and highlights the current step: its portal sequence and its narrowed
 * wedge. Next and Previous (win.trace-next, Alt+Right; win.trace-prev,
 * Alt+Left) go through the steps one portal at a time, in the order the
 * traversal made them; the list shows the recursion as a tree, each step
 * with its cell, the portal crossed and what it accepted. An edit of the
 * scene re-records the same frame, so the steps show the edit at once;
 * win.trace-release (Done) returns the plan view to the live frame. */
#pragma once

#include <gtk/gtk.h>

#include "pl-document.h"
#include "pl-gl-view.h"
#include "pl-window.h"
#include "pl-plan-view.h"

G_BEGIN_DECLS

#define PL_TYPE_TEACHING_PANEL (pl_teaching_panel_get_type ())
G_DECLARE_FINAL_TYPE (PlTeachingPanel, pl_teaching_panel, PL, TEACHING_PANEL, GtkWidget)

GtkWidget       *pl_teaching_panel_new            (void);
void             pl_teaching_panel_set_document   (PlTeachingPanel *panel, PlDocument *doc);
void             pl_teaching_panel_set_gl_view    (PlTeachingPanel *panel, PlGlView *gl_view);
void             pl_teaching_panel_set_plan_view  (PlTeachingPanel *panel, PlPlanView *plan);
/* The DV level recorded: dv-object or dv-polygon ("method" of the window;
 * any other method records dv-object). */
void             pl_teaching_panel_set_method     (PlTeachingPanel *panel, const char *method);

/* Records the 3D view's current frame; FALSE when there is nothing to
 * record (no scene, or the eye is in no cell). The step becomes 0. */
gboolean         pl_teaching_panel_capture        (PlTeachingPanel *panel);
/* Back to the live frame. */
void             pl_teaching_panel_release        (PlTeachingPanel *panel);
/* One step on or back; FALSE at either end or with nothing recorded. */
gboolean         pl_teaching_panel_next           (PlTeachingPanel *panel);
gboolean         pl_teaching_panel_previous       (PlTeachingPanel *panel);
/* Goes to step `step` (< n_steps). */
void             pl_teaching_panel_set_step       (PlTeachingPanel *panel, guint step);
/* The current step, -1 with nothing recorded. */
gint             pl_teaching_panel_get_step       (PlTeachingPanel *panel);
/* The recorded trace, or NULL. */
const PlDvTrace *pl_teaching_panel_get_trace      (PlTeachingPanel *panel);
/* What the current step says, as shown under the buttons. */
const char      *pl_teaching_panel_get_description (PlTeachingPanel *panel);

/* Makes a panel for `window` showing its steps in `plan`, puts it in the
 * "teaching_slot" and adds the window actions win.trace-capture,
 * win.trace-next, win.trace-prev and win.trace-release. */
PlTeachingPanel *pl_teaching_panel_attach         (PlWindow *window, PlPlanView *plan);

G_END_DECLS
