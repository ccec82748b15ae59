/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-application"
#include "config.h"

#include <glib/gi18n.h>

#include "pl-application.h"
#include "pl-window.h"
#include "pl-preferences.h"
#include "pl-app-resources.h"

struct _PlApplication {
  GtkApplication parent_instance;
  GtkWindow     *preferences;
};

G_DEFINE_FINAL_TYPE (PlApplication, pl_application, GTK_TYPE_APPLICATION)

void
pl_ui_register_resources (void)
{
  static gsize done = 0;
  if (g_once_init_enter (&done))
    {
      pl_app_register_resource ();
      g_once_init_leave (&done, 1);
    }
}

GSettings *
pl_settings_new (void)
{
  GSettingsSchemaSource *source = g_settings_schema_source_get_default ();
  GSettingsSchema *schema = source ? g_settings_schema_source_lookup (source, APPLICATION_ID, TRUE) : NULL;
  if (schema == NULL)
    {
      /* Uninstalled: the schema compiled in the build tree. */
      g_autoptr (GError) error = NULL;
      g_autoptr (GSettingsSchemaSource) build =
        g_settings_schema_source_new_from_directory (PL_SCHEMA_BUILD_DIR, source, FALSE, &error);
      if (build != NULL)
        schema = g_settings_schema_source_lookup (build, APPLICATION_ID, FALSE);
    }
  if (schema == NULL)
    g_error ("The settings schema %s is installed neither in the system nor in %s", APPLICATION_ID,
             PL_SCHEMA_BUILD_DIR);
  GSettings *settings = g_settings_new_full (schema, NULL, NULL);
  g_settings_schema_unref (schema);
  return settings;
}

static PlWindow *
new_window (PlApplication *self)
{
  PlWindow *window = pl_window_new (GTK_APPLICATION (self));
  gtk_window_present (GTK_WINDOW (window));
  return window;
}

static void
pl_application_activate (GApplication *app)
{
  GtkWindow *active = gtk_application_get_active_window (GTK_APPLICATION (app));
  if (active != NULL)
    {
      gtk_window_present (active);
      return;
    }
  PlWindow *window = new_window (PL_APPLICATION (app));
  pl_window_open_default (window);
  pl_window_offer_recovery (window);
}

static void
pl_application_open (GApplication *app, GFile **files, int n_files, const char *hint)
{
  for (int i = 0; i < n_files; i++)
    {
      PlWindow *window = new_window (PL_APPLICATION (app));
      pl_window_open (window, files[i]);
      if (i == 0)
        pl_window_offer_recovery (window);
    }
}

static void
quit_action (GSimpleAction *action, GVariant *param, gpointer data)
{
  /* Each window asks about its own unsaved changes; the application ends
   * when the last one has closed. */
  GList *windows = g_list_copy (gtk_application_get_windows (GTK_APPLICATION (data)));
  for (GList *l = windows; l != NULL; l = l->next)
    if (PL_IS_WINDOW (l->data))
      gtk_window_close (GTK_WINDOW (l->data));
  g_list_free (windows);
}

static void
about_action (GSimpleAction *action, GVariant *param, gpointer data)
{
  static const char *developers[] = { "The Portolan developers", NULL };
  gtk_show_about_dialog (gtk_application_get_active_window (GTK_APPLICATION (data)),
                         "program-name", _("Portolan"),
                         "logo-icon-name", APPLICATION_ID,
                         "version", PACKAGE_VERSION,
                         "comments", _("Walk through buildings and watch visibility culling at work: "
                                       "dynamic visibility against the potential visible set, "
                                       "with furniture and doors you can edit as you go."),
                         "license-type", GTK_LICENSE_GPL_3_0,
                         "authors", developers,
                         /* Translators: put your names here, one per line. */
                         "translator-credits", _("translator-credits"),
                         "copyright", "© 2026 The Portolan developers",
                         NULL);
}

static void
on_preferences_destroy (GtkWidget *window, gpointer data)
{
  PL_APPLICATION (data)->preferences = NULL;
}

static void
preferences_action (GSimpleAction *action, GVariant *param, gpointer data)
{
  PlApplication *self = data;
  if (self->preferences == NULL)
    {
      self->preferences = GTK_WINDOW (pl_preferences_new ());
      g_signal_connect (self->preferences, "destroy", G_CALLBACK (on_preferences_destroy), self);
    }
  gtk_window_set_transient_for (self->preferences, gtk_application_get_active_window (GTK_APPLICATION (self)));
  gtk_window_present (self->preferences);
}

static void
shortcuts_action (GSimpleAction *action, GVariant *param, gpointer data)
{
  g_autoptr (GtkBuilder) builder = gtk_builder_new_from_resource ("/org/portolan/Portolan/ui/pl-shortcuts.ui");
  GtkWindow *window = GTK_WINDOW (gtk_builder_get_object (builder, "shortcuts"));
  gtk_window_set_transient_for (window, gtk_application_get_active_window (GTK_APPLICATION (data)));
  gtk_window_present (window);
}

static const GActionEntry app_actions[] = {
  { "quit", quit_action, NULL, NULL, NULL, { 0 } },
  { "about", about_action, NULL, NULL, NULL, { 0 } },
  { "preferences", preferences_action, NULL, NULL, NULL, { 0 } },
  { "shortcuts", shortcuts_action, NULL, NULL, NULL, { 0 } },
};

static void
pl_application_startup (GApplication *app)
{
  G_APPLICATION_CLASS (pl_application_parent_class)->startup (app);
  g_action_map_add_action_entries (G_ACTION_MAP (app), app_actions, G_N_ELEMENTS (app_actions), app);
  static const struct { const char *action; const char *accels[3]; } accels[] = {
    { "app.quit", { "<Control>q", NULL } },
    { "app.preferences", { "<Control>comma", NULL } },
    { "app.shortcuts", { "<Control>question", "<Control>F1", NULL } },
  };
  for (guint i = 0; i < G_N_ELEMENTS (accels); i++)
    gtk_application_set_accels_for_action (GTK_APPLICATION (app), accels[i].action, accels[i].accels);
  gtk_window_set_default_icon_name (APPLICATION_ID);
}

static void
pl_application_class_init (PlApplicationClass *klass)
{
  GApplicationClass *app_class = G_APPLICATION_CLASS (klass);
  app_class->activate = pl_application_activate;
  app_class->open = pl_application_open;
  app_class->startup = pl_application_startup;
}

static void
pl_application_init (PlApplication *self)
{
  pl_ui_register_resources ();
  static const GOptionEntry options[] = {
    { "version", 'v', 0, G_OPTION_ARG_NONE, NULL, N_("Print the version and exit"), NULL },
    { NULL }
  };
  g_application_add_main_option_entries (G_APPLICATION (self), options);
}

static int
on_handle_local_options (GApplication *app, GVariantDict *options, gpointer data)
{
  if (g_variant_dict_contains (options, "version"))
    {
      g_print ("portolan %s\n", PACKAGE_VERSION);
      return 0;
    }
  return -1;
}

PlApplication *
pl_application_new (void)
{
  PlApplication *app = g_object_new (PL_TYPE_APPLICATION,
                                     "application-id", APPLICATION_ID,
                                     "flags", G_APPLICATION_HANDLES_OPEN,
                                     "resource-base-path", "/org/portolan/Portolan",
                                     NULL);
  g_signal_connect (app, "handle-local-options", G_CALLBACK (on_handle_local_options), NULL);
  return app;
}
