/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-application"
#include "config.h"

#include <stdio.h>
#include <glib/gi18n.h>
/* g_memory_settings_backend_new() */
#define G_SETTINGS_ENABLE_BACKEND
#include <gio/gsettingsbackend.h>

#include "pl-application.h"
#include "pl-window.h"
#include "pl-preferences.h"
#include "pl-benchmark.h"
#include "pl-app-resources.h"

struct _PlApplication {
  GtkApplication parent_instance;
  GtkWindow     *preferences;

  /* portolan --benchmark-tour[=REPORT] */
  gboolean       benchmark;
  char          *benchmark_report;   /* where the JSON goes; NULL: nowhere, "-": standard output */
  PlBenchmarkOptions benchmark_options;
  PlBenchmark   *bench;
  int            exit_status;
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
  /* A benchmark run leaves the user's settings alone: its own live in memory. */
  GApplication *app = g_application_get_default ();
  gboolean benchmark = PL_IS_APPLICATION (app) && PL_APPLICATION (app)->benchmark;
  g_autoptr (GSettingsBackend) memory = benchmark ? g_memory_settings_backend_new () : NULL;
  GSettings *settings = g_settings_new_full (schema, memory, NULL);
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

/* ---- benchmark mode ---- */

static void
on_benchmark_finished (PlBenchmark *bench, gpointer data)
{
  PlApplication *self = data;
  g_autofree char *text = pl_benchmark_report_text (bench);
  g_autofree char *json = pl_benchmark_report_json (bench);
  if (g_strcmp0 (self->benchmark_report, "-") == 0)
    g_print ("%s\n", json);
  else
    {
      g_print ("%s", text);
      if (self->benchmark_report != NULL)
        {
          g_autoptr (GError) error = NULL;
          g_autofree char *line = g_strconcat (json, "\n", NULL);
          if (!g_file_set_contents (self->benchmark_report, line, -1, &error))
            {
              g_printerr ("portolan: %s\n", error->message);
              self->exit_status = 1;
            }
        }
    }
  if (pl_benchmark_get_error (bench) != NULL)
    {
      g_printerr ("portolan: benchmark failed: %s\n", pl_benchmark_get_error (bench));
      self->exit_status = 1;
    }
  g_application_quit (G_APPLICATION (self));
}

/* Measures `window` instead of letting the user work in it. */
static void
start_benchmark (PlApplication *self, PlWindow *window)
{
  self->bench = pl_benchmark_new (window, &self->benchmark_options);
  g_signal_connect (self->bench, "finished", G_CALLBACK (on_benchmark_finished), self);
  pl_benchmark_start (self->bench);
}

static void
pl_application_activate (GApplication *app)
{
  PlApplication *self = PL_APPLICATION (app);
  GtkWindow *active = gtk_application_get_active_window (GTK_APPLICATION (app));
  if (active != NULL)
    {
      gtk_window_present (active);
      return;
    }
  PlWindow *window = new_window (self);
  if (self->benchmark)
    {
      pl_window_set_benchmark_mode (window, TRUE);
      pl_window_open_default (window);
      start_benchmark (self, window);
      return;
    }
  pl_window_open_default (window);
  pl_window_offer_recovery (window);
}

static void
pl_application_open (GApplication *app, GFile **files, int n_files, const char *hint)
{
  PlApplication *self = PL_APPLICATION (app);
  if (self->benchmark && n_files > 0)
    {
      /* The first file's tour is measured. */
      PlWindow *window = new_window (self);
      pl_window_set_benchmark_mode (window, TRUE);
      pl_window_open (window, files[0]);
      start_benchmark (self, window);
      return;
    }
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
  /* The gestures' icons are GThemedIcons built by the builder. */
  g_type_ensure (G_TYPE_THEMED_ICON);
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
  g_autoptr (GSettings) settings = pl_settings_new ();
  pl_choose_window_drawing (settings);
  /* The application's own style sheet (GtkApplication loads none by itself). */
  GdkDisplay *display = gdk_display_get_default ();
  if (display != NULL)
    {
      g_autoptr (GtkCssProvider) css = gtk_css_provider_new ();
      gtk_css_provider_load_from_resource (css, "/org/portolan/Portolan/style.css");
      gtk_style_context_add_provider_for_display (display, GTK_STYLE_PROVIDER (css),
                                                  GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);
    }
}

static void
pl_application_finalize (GObject *object)
{
  PlApplication *self = PL_APPLICATION (object);
  g_clear_object (&self->bench);
  g_free (self->benchmark_report);
  G_OBJECT_CLASS (pl_application_parent_class)->finalize (object);
}

static void
pl_application_class_init (PlApplicationClass *klass)
{
  GApplicationClass *app_class = G_APPLICATION_CLASS (klass);
  G_OBJECT_CLASS (klass)->finalize = pl_application_finalize;
  app_class->activate = pl_application_activate;
  app_class->open = pl_application_open;
  app_class->startup = pl_application_startup;
}

/* --benchmark-tour takes an optional REPORT, which only a callback option
 * can: the option group has no data of its own, so the callback finds the
 * application as the process's default. */
static gboolean
on_benchmark_option (const char *name, const char *value, gpointer data, GError **error)
{
  GApplication *app = g_application_get_default ();
  if (!PL_IS_APPLICATION (app))
    return FALSE;
  PlApplication *self = PL_APPLICATION (app);
  self->benchmark = TRUE;
  g_free (self->benchmark_report);
  self->benchmark_report = value && value[0] ? g_strdup (value) : NULL;
  return TRUE;
}

static void
pl_application_init (PlApplication *self)
{
  pl_ui_register_resources ();
  pl_benchmark_options_init (&self->benchmark_options);
  static const GOptionEntry options[] = {
    { "version", 'v', 0, G_OPTION_ARG_NONE, NULL, N_("Print the version and exit"), NULL },
    { "benchmark-tour", 0, G_OPTION_FLAG_OPTIONAL_ARG, G_OPTION_ARG_CALLBACK, (gpointer) on_benchmark_option,
      N_("Measure the application on the scene's tour and quit (a 1280×720 3D view, a door closed half way, "
         "then idle); REPORT also gets the figures as JSON (- for standard output)"), N_("[REPORT]") },
    { "benchmark-seconds", 0, 0, G_OPTION_ARG_DOUBLE, NULL,
      N_("With --benchmark-tour: stop the tour after SECONDS (default: play it to its end)"), N_("SECONDS") },
    { "benchmark-speed", 0, 0, G_OPTION_ARG_DOUBLE, NULL,
      N_("With --benchmark-tour: play the tour FACTOR times faster than real time (default 1)"), N_("FACTOR") },
    { "benchmark-idle", 0, 0, G_OPTION_ARG_DOUBLE, NULL,
      N_("With --benchmark-tour: seconds of idle CPU time measured after the tour (default 5)"), N_("SECONDS") },
    { "benchmark-size", 0, 0, G_OPTION_ARG_STRING, NULL,
      N_("With --benchmark-tour: the size of the 3D view (default 1280x720)"), N_("WIDTHxHEIGHT") },
    { "benchmark-no-illumination", 0, 0, G_OPTION_ARG_NONE, NULL,
      N_("With --benchmark-tour: turn the illumination textures off, as the preferences can"), NULL },
    { "benchmark-view-only", 0, 0, G_OPTION_ARG_NONE, NULL,
      N_("With --benchmark-tour: hide the plan and the side panel, so the window is the 3D view alone"), NULL },
    { NULL }
  };
  g_application_add_main_option_entries (G_APPLICATION (self), options);
  g_application_set_option_context_parameter_string (G_APPLICATION (self), _("[FILE]"));
}

static int
on_handle_local_options (GApplication *app, GVariantDict *options, gpointer data)
{
  PlApplication *self = PL_APPLICATION (app);
  if (g_variant_dict_contains (options, "version"))
    {
      g_print ("portolan %s\n", PACKAGE_VERSION);
      return 0;
    }
  PlBenchmarkOptions *o = &self->benchmark_options;
  g_variant_dict_lookup (options, "benchmark-seconds", "d", &o->tour_seconds);
  g_variant_dict_lookup (options, "benchmark-speed", "d", &o->speed);
  g_variant_dict_lookup (options, "benchmark-idle", "d", &o->idle_seconds);
  if (g_variant_dict_contains (options, "benchmark-no-illumination"))
    o->illumination = FALSE;
  if (g_variant_dict_contains (options, "benchmark-view-only"))
    o->view_only = TRUE;
  const char *size = NULL;
  if (g_variant_dict_lookup (options, "benchmark-size", "&s", &size) &&
      (sscanf (size, "%ux%u", &o->width, &o->height) != 2 || o->width < 16 || o->height < 16 ||
       o->width > 8192 || o->height > 8192))
    {
      g_printerr ("portolan: --benchmark-size is WIDTHxHEIGHT, 16 to 8192 pixels each\n");
      return 2;
    }
  if (o->tour_seconds < 0 || o->speed <= 0 || o->idle_seconds <= 0)
    {
      g_printerr ("portolan: --benchmark-seconds must be >= 0, --benchmark-speed and --benchmark-idle > 0\n");
      return 2;
    }
  /* A measurement runs in a process of its own, beside a running Portolan. */
  if (self->benchmark)
    g_application_set_flags (app, g_application_get_flags (app) | G_APPLICATION_NON_UNIQUE);
  return -1;
}

int
pl_application_get_exit_status (PlApplication *self)
{
  return self->exit_status;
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
