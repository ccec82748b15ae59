/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-preferences.h: the preferences window, every control bound to GSettings. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define PL_TYPE_PREFERENCES (pl_preferences_get_type ())
G_DECLARE_FINAL_TYPE (PlPreferences, pl_preferences, PL, PREFERENCES, GtkWindow)

GtkWidget *pl_preferences_new (void);

G_END_DECLS
