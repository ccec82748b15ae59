/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-application.h: the GtkApplication (org.portolan.Portolan).
 *
 * Started with no file it opens the bundled department building; with files
 * it opens each in a window. After a session that did not end cleanly it
 * offers the autosaved changes back. With --benchmark-tour[=REPORT] it
 * measures itself on the department (or the first file) instead and quits
 * (pl-benchmark.h; the options are listed by `portolan --help`). */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define PL_TYPE_APPLICATION (pl_application_get_type ())
G_DECLARE_FINAL_TYPE (PlApplication, pl_application, PL, APPLICATION, GtkApplication)

PlApplication *pl_application_new (void);
/* What main() should return besides g_application_run()'s own status:
 * 1 when a benchmark run (--benchmark-tour) failed or its report could not
 * be written, else 0. */
int            pl_application_get_exit_status (PlApplication *app);

/* The application's settings (org.portolan.Portolan). Running uninstalled,
 * the schema compiled in the build tree is used when none is installed. */
GSettings     *pl_settings_new    (void);
/* Chooses how GTK draws the windows (pl-window-drawing.c): with cairo on a
 * software GL unless `settings`' "window-drawing" or GSK_RENDERER says
 * otherwise. Call before the first window is realized. */
void           pl_choose_window_drawing (GSettings *settings);

/* Registers the application's GResource (idempotent). */
void           pl_ui_register_resources (void);

G_END_DECLS
