/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-application.h: the GtkApplication (org.portolan.Portolan).
 *
 * Started with no file it opens the bundled department building; with files
 * it opens each in a window. After a session that did not end cleanly it
 * offers the autosaved changes back. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define PL_TYPE_APPLICATION (pl_application_get_type ())
G_DECLARE_FINAL_TYPE (PlApplication, pl_application, PL, APPLICATION, GtkApplication)

PlApplication *pl_application_new (void);

/* The application's settings (org.portolan.Portolan). Running uninstalled,
 * the schema compiled in the build tree is used when none is installed. */
GSettings     *pl_settings_new    (void);

/* Registers the application's GResource (idempotent). */
void           pl_ui_register_resources (void);

G_END_DECLS
