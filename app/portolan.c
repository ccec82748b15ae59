/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan: the GTK application. `portolan` opens the bundled department
 * building, `portolan FILE` opens FILE; `portolan --benchmark-tour[=REPORT]`
 * measures the application on it and quits (see `portolan --help`). */
#define G_LOG_DOMAIN "portolan"
#include "config.h"

#include <locale.h>
#include <glib/gi18n.h>
#include <gtk/gtk.h>

#include "pl-application.h"

int
main (int argc, char **argv)
{
  setlocale (LC_ALL, "");
  /* Scene files are written and read with C numbers, whatever the language:
   * GTK must not set LC_NUMERIC back to the user's. */
  setlocale (LC_NUMERIC, "C");
  gtk_disable_setlocale ();
  bindtextdomain (GETTEXT_PACKAGE, LOCALEDIR);
  bind_textdomain_codeset (GETTEXT_PACKAGE, "UTF-8");
  textdomain (GETTEXT_PACKAGE);
  g_set_application_name (_("Portolan"));

  g_autoptr (PlApplication) app = pl_application_new ();
  int status = g_application_run (G_APPLICATION (app), argc, argv);
  return status != 0 ? status : pl_application_get_exit_status (app);
}
