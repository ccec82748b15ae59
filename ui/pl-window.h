/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-window.h: the main window: header bar, the plan and 3D views side by
 * side, and the side panel: one page at a time, chosen by its switcher or
 * win.show-page ("statistics": the statistics and the PVS; "teaching":
 * teaching mode; "editing": the tools, the selection and the furniture
 * catalog), each page scrolling so a short window reaches all of it. The
 * page shown is remembered (setting "side-page"), as are the panel's
 * visibility (F9) and the plan pane's width ("plan-position", 700 px).
 *
 * Every command is a window action (see pl-window.c's class_init for the
 * list and their accelerators); tests drive the window through them. The
 * plan view, the statistics panel and the teaching mode live in the slots
 * "plan_view_slot", "stats_slot" and "teaching_slot" of pl-window.ui: a
 * widget added there with pl_window_get_slot() and made visible takes its
 * place; each reaches the document with pl_window_get_document() and the
 * camera and per-frame results through pl_window_get_gl_view(). */
#pragma once

#include <gtk/gtk.h>

#include "pl-document.h"
#include "pl-gl-view.h"

G_BEGIN_DECLS

#define PL_TYPE_WINDOW (pl_window_get_type ())
G_DECLARE_FINAL_TYPE (PlWindow, pl_window, PL, WINDOW, GtkApplicationWindow)

PlWindow   *pl_window_new             (GtkApplication *app);
PlDocument *pl_window_get_document    (PlWindow *self);
PlGlView   *pl_window_get_gl_view     (PlWindow *self);
/* "plan_view_slot", "stats_slot" or "teaching_slot": an empty vertical box. */
GtkBox     *pl_window_get_slot        (PlWindow *self, const char *name);

/* Opens `file`, asking first about unsaved changes; a file that fails to
 * load leaves the current scene alone and shows the loader's message. */
void        pl_window_open            (PlWindow *self, GFile *file);
/* Opens the bundled department building (installed, or from the source tree
 * when running uninstalled). */
void        pl_window_open_default    (PlWindow *self);
/* Offers the recovery file of a session that did not end cleanly, if any. */
void        pl_window_offer_recovery  (PlWindow *self);
/* Benchmark mode (pl-benchmark.h): the window leaves the user's state
 * alone — no autosave, no recent files, its settings (from pl_settings_new
 * in benchmark mode) in memory only. */
void        pl_window_set_benchmark_mode (PlWindow *self, gboolean benchmark);
gboolean    pl_window_get_benchmark_mode (PlWindow *self);
/* The text of the last error shown in a dialog (for tests), or NULL. */
const char *pl_window_get_last_error  (PlWindow *self);
/* The modal dialog the window is waiting on, or NULL (for tests). */
GtkWindow  *pl_window_get_dialog      (PlWindow *self);
/* Answers that dialog as its button `response` would (for tests):
 * "cancel", "discard", "save", "recover" or "close". */
void        pl_window_respond         (PlWindow *self, const char *response);

G_END_DECLS
