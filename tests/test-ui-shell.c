/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-ui-shell.c: the window around the views, under a display (Xvfb in
 * build-aux/test): the side panel's pages and their keys, the plan pane's
 * width, the keyboard shortcuts window against the keys the application
 * really has, and the benchmark mode (portolan --benchmark-tour) writing
 * its report. Exits 77 (skip) with no display. No timing is asserted. */
#define G_LOG_DOMAIN "test-ui-shell"
#include "config.h"

#include <string.h>
#include <gtk/gtk.h>
#include <cjson/cJSON.h>

#include "ui-harness.h"

static GtkStack *
side_stack (void)
{
  GtkWidget *switcher = pl_ui_find_widget (GTK_WIDGET (pl_ui_window ()), GTK_TYPE_STACK_SWITCHER);
  g_assert_nonnull (switcher);
  return gtk_stack_switcher_get_stack (GTK_STACK_SWITCHER (switcher));
}

/* The window has taken the default size asked for (its widget is the
 * default size less the frame around it, the same on every side). */
static gboolean
window_is (gpointer data)
{
  const int *want = data;
  int w = gtk_widget_get_width (GTK_WIDGET (pl_ui_window ())), h = gtk_widget_get_height (GTK_WIDGET (pl_ui_window ()));
  g_debug ("window %d×%d, want %d×%d", w, h, want[0], want[1]);
  return w > 0 && w - want[0] == h - want[1] && ABS (w - want[0]) <= 16;
}

/* No value of the statistics table still shows the empty mark "—". */
static gboolean
stats_filled (gpointer data)
{
  guint values = 0;
  for (GtkWidget *c = gtk_widget_get_first_child (data); c; c = gtk_widget_get_next_sibling (c))
    if (GTK_IS_LABEL (c) && gtk_widget_has_css_class (c, "pl-stats-value"))
      {
        if (strcmp (gtk_label_get_label (GTK_LABEL (c)), "—") == 0)
          return FALSE;
        values++;
      }
  return values > 0;
}

/* Every page of the side panel is a page of one stack, reachable from its
 * switcher and its action; each scrolls, so a short window reaches all of
 * it; capturing a frame (Ctrl+T) from another page shows teaching mode. */
static void
test_side_panel (void)
{
  pl_ui_wait_for_startup ();
  GtkStack *stack = side_stack ();
  /* The statistics show numbers once the first frame is drawn. */
  GtkWidget *grid = pl_ui_find_widget (GTK_WIDGET (pl_window_get_slot (pl_ui_window (), "stats_slot")), GTK_TYPE_GRID);
  g_assert_nonnull (grid);
  pl_ui_iterate_until (stats_filled, grid, 10, "the statistics of the first frame");
  const struct { const char *page, *slot; } pages[] = {
    { "statistics", "stats_slot" }, { "teaching", "teaching_slot" }, { "editing", NULL },
  };
  for (guint i = 0; i < G_N_ELEMENTS (pages); i++)
    {
      GtkWidget *page = gtk_stack_get_child_by_name (stack, pages[i].page);
      g_assert_nonnull (page);
      g_assert_true (GTK_IS_SCROLLED_WINDOW (page));
      if (pages[i].slot)
        g_assert_true (gtk_widget_is_ancestor (GTK_WIDGET (pl_window_get_slot (pl_ui_window (), pages[i].slot)), page));
      pl_ui_activate ("win.show-page", g_variant_new_string (pages[i].page));
      g_assert_cmpstr (gtk_stack_get_visible_child_name (stack), ==, pages[i].page);
    }
  /* The furniture catalog is on the editing page. */
  GtkWidget *catalog = pl_ui_find_widget (gtk_stack_get_child_by_name (stack, "editing"),
                                          g_type_from_name ("PlCatalogPanel"));
  g_assert_nonnull (catalog);

  /* A short, narrow window: the panel fits in it, its pages scroll. */
  int small[2] = { 1000, 560 };
  gtk_window_set_default_size (GTK_WINDOW (pl_ui_window ()), small[0], small[1]);
  pl_ui_iterate_until (window_is, small, 10, "the window to shrink");
  pl_ui_settle (0.1);
  GtkWidget *panel = gtk_widget_get_parent (GTK_WIDGET (stack));
  int min_height;
  gtk_widget_measure (panel, GTK_ORIENTATION_VERTICAL, -1, &min_height, NULL, NULL, NULL);
  g_test_message ("side panel: %d px high at least, %d px given", min_height, gtk_widget_get_height (panel));
  g_assert_cmpint (min_height, <=, gtk_widget_get_height (panel));
  g_assert_cmpint (gtk_widget_get_height (panel), <, small[1]);
  GtkAdjustment *adj = gtk_scrolled_window_get_vadjustment (GTK_SCROLLED_WINDOW (gtk_stack_get_visible_child (stack)));
  g_assert_cmpfloat (gtk_adjustment_get_upper (adj), >, gtk_adjustment_get_page_size (adj));

  /* Ctrl+T's action from the statistics page shows the teaching page. */
  pl_ui_activate ("win.show-page", g_variant_new_string ("statistics"));
  pl_ui_activate ("win.trace-capture", NULL);
  g_assert_cmpstr (gtk_stack_get_visible_child_name (stack), ==, "teaching");
  pl_ui_activate ("win.trace-release", NULL);
  /* F9 hides the panel; asking for a page shows it again. */
  pl_ui_activate ("win.side-panel", NULL);
  g_assert_false (gtk_widget_get_visible (panel));
  pl_ui_activate ("win.show-page", g_variant_new_string ("statistics"));
  g_assert_true (gtk_widget_get_visible (panel));

  int big[2] = { 1270, 890 };
  gtk_window_set_default_size (GTK_WINDOW (pl_ui_window ()), big[0], big[1]);
  pl_ui_iterate_until (window_is, big, 10, "the window to grow");
}

/* The plan pane is about 700 px wide by default, and its width is kept. */
static void
test_plan_width (void)
{
  g_autoptr (GSettings) settings = pl_settings_new ();
  g_autoptr (GSettingsSchema) schema = NULL;
  g_object_get (settings, "settings-schema", &schema, NULL);
  g_autoptr (GSettingsSchemaKey) key = g_settings_schema_get_key (schema, "plan-position");
  g_autoptr (GVariant) def = g_settings_schema_key_get_default_value (key);
  g_assert_cmpint (g_variant_get_int32 (def), ==, 700);

  GtkWidget *slot = GTK_WIDGET (pl_window_get_slot (pl_ui_window (), "plan_view_slot"));
  GtkPaned *paned = GTK_PANED (gtk_widget_get_parent (slot));
  g_assert_true (GTK_IS_PANED (paned));
  gtk_paned_set_position (paned, 650);
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 650);
  gtk_paned_set_position (paned, 700);
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 700);
}

/* Keys the views handle in their own key controllers (pl-gl-view-input.c,
 * pl-plan-view-input.c) and F10, which opens the primary menu. */
static const char *const view_keys[] = {
  "w", "s", "a", "d", "Up", "Down", "Left", "Right", "Page_Up", "Page_Down", "<Shift>w", "<Shift>Up",
  "plus", "minus", "0", "Escape", "F10",
};

static gboolean
window_has_trigger (guint keyval, GdkModifierType mods)
{
  g_autoptr (GtkShortcutTrigger) want = gtk_keyval_trigger_new (keyval, mods);
  g_autoptr (GListModel) controllers = gtk_widget_observe_controllers (GTK_WIDGET (pl_ui_window ()));
  for (guint i = 0; i < g_list_model_get_n_items (controllers); i++)
    {
      g_autoptr (GObject) c = g_list_model_get_item (controllers, i);
      if (!GTK_IS_SHORTCUT_CONTROLLER (c))
        continue;
      for (guint k = 0; k < g_list_model_get_n_items (G_LIST_MODEL (c)); k++)
        {
          g_autoptr (GObject) s = g_list_model_get_item (G_LIST_MODEL (c), k);
          if (GTK_IS_SHORTCUT (s) && gtk_shortcut_trigger_equal (gtk_shortcut_get_trigger (GTK_SHORTCUT (s)), want))
            return TRUE;
        }
    }
  return FALSE;
}

/* An application accelerator, a binding of the window, or a view's key. */
static gboolean
accel_exists (const char *accel)
{
  g_auto (GStrv) actions = gtk_application_get_actions_for_accel (GTK_APPLICATION (pl_ui_app ()), accel);
  if (actions != NULL && actions[0] != NULL)
    return TRUE;
  guint keyval;
  GdkModifierType mods;
  if (!gtk_accelerator_parse (accel, &keyval, &mods))
    return FALSE;
  if (window_has_trigger (keyval, mods))
    return TRUE;
  for (guint i = 0; i < G_N_ELEMENTS (view_keys); i++)
    if (strcmp (accel, view_keys[i]) == 0)
      return TRUE;
  return FALSE;
}

/* The shortcuts window opens on one page without warnings, and every
 * accelerator it lists is one the application has. */
static void
test_shortcuts_window (void)
{
  guint warnings = pl_ui_gtk_warnings ();
  g_action_group_activate_action (G_ACTION_GROUP (pl_ui_app ()), "shortcuts", NULL);
  GtkWindow *shortcuts = NULL;
  GList *windows = gtk_window_list_toplevels ();
  for (GList *l = windows; l; l = l->next)
    if (GTK_IS_SHORTCUTS_WINDOW (l->data))
      shortcuts = l->data;
  g_list_free (windows);
  g_assert_nonnull (shortcuts);
  gtk_test_widget_wait_for_draw (GTK_WIDGET (shortcuts));
  pl_ui_settle (0.2);
  g_assert_cmpuint (pl_ui_gtk_warnings (), ==, warnings);

  guint n = 0, gestures = 0;
  GList *pending = g_list_prepend (NULL, shortcuts);
  while (pending)
    {
      GtkWidget *w = pending->data;
      pending = g_list_delete_link (pending, pending);
      for (GtkWidget *c = gtk_widget_get_first_child (w); c; c = gtk_widget_get_next_sibling (c))
        pending = g_list_prepend (pending, c);
      if (!GTK_IS_SHORTCUTS_SHORTCUT (w))
        continue;
      GtkShortcutType type;
      g_autofree char *accel = NULL, *title = NULL;
      g_object_get (w, "shortcut-type", &type, "accelerator", &accel, "title", &title, NULL);
      if (type != GTK_SHORTCUT_ACCELERATOR)
        {
          gestures++;
          continue;
        }
      /* Alternatives are separated by spaces, ranges written A...B. */
      g_auto (GStrv) alts = g_strsplit (accel, " ", -1);
      for (guint i = 0; alts[i]; i++)
        {
          g_auto (GStrv) range = g_strsplit (alts[i], "...", 2);
          for (guint k = 0; range[k]; k++)
            {
              if (!accel_exists (range[k]))
                g_error ("the shortcuts window lists %s for “%s”, which nothing handles", range[k], title);
              n++;
            }
        }
    }
  g_test_message ("%u accelerators and %u gestures listed", n, gestures);
  g_assert_cmpuint (n, >=, 30);
  g_assert_cmpuint (gestures, >=, 4);
  /* The keys the issue names are there. */
  const char *required[] = { "<Control>t", "<Alt>Left", "<Alt>Right", "<Control>e", "r", "<Shift>r", "Delete",
                             "<Control>z", "<Control><Shift>z", "<Control>o", "<Control>s", "<Control><Shift>s",
                             "<Control>question", "space" };
  for (guint i = 0; i < G_N_ELEMENTS (required); i++)
    g_assert_true (accel_exists (required[i]));
  gtk_window_destroy (shortcuts);
}

/* ---- preferences ---- */

/* The n-th GtkDropDown under `root`, depth first in widget order. */
static GtkWidget *
nth_dropdown (GtkWidget *root, guint n)
{
  guint seen = 0;
  GList *pending = g_list_prepend (NULL, root);
  GtkWidget *found = NULL;
  while (pending != NULL && found == NULL)
    {
      GtkWidget *w = pending->data;
      pending = g_list_delete_link (pending, pending);
      if (GTK_IS_DROP_DOWN (w) && seen++ == n)
        found = w;
      /* Depth first in order: push the children last-first. */
      for (GtkWidget *c = gtk_widget_get_last_child (w); c; c = gtk_widget_get_prev_sibling (c))
        pending = g_list_prepend (pending, c);
    }
  g_list_free (pending);
  return found;
}

/* The Preferences window opens without warnings; each drop-down writes its
 * setting's value for the row chosen and follows the setting when it
 * changes elsewhere; the window-drawing choice is one of them. */
static void
test_preferences (void)
{
  guint warnings = pl_ui_gtk_warnings ();
  g_action_group_activate_action (G_ACTION_GROUP (pl_ui_app ()), "preferences", NULL);
  GtkWindow *prefs = NULL;
  GList *windows = gtk_window_list_toplevels ();
  for (GList *l = windows; l; l = l->next)
    if (g_strcmp0 (G_OBJECT_TYPE_NAME (l->data), "PlPreferences") == 0)
      prefs = l->data;
  g_list_free (windows);
  g_assert_nonnull (prefs);
  gtk_test_widget_wait_for_draw (GTK_WIDGET (prefs));

  g_autoptr (GSettings) settings = pl_settings_new ();
  struct { const char *key; const char *values[7]; } rows[] = {
    { "method", { "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon", NULL } },
    { "lighting", { "shader", "software", NULL } },
    { "window-drawing", { "automatic", "gl", "software", NULL } },
  };
  for (guint i = 0; i < G_N_ELEMENTS (rows); i++)
    {
      GtkWidget *dd = nth_dropdown (GTK_WIDGET (prefs), i);
      g_assert_nonnull (dd);
      g_autofree char *saved = g_settings_get_string (settings, rows[i].key);
      for (guint r = 0; rows[i].values[r] != NULL; r++)
        {
          gtk_drop_down_set_selected (GTK_DROP_DOWN (dd), r);
          g_autofree char *v = g_settings_get_string (settings, rows[i].key);
          g_assert_cmpstr (v, ==, rows[i].values[r]);
        }
      /* And back: the setting moves the drop-down. */
      g_settings_set_string (settings, rows[i].key, rows[i].values[0]);
      g_assert_cmpuint (gtk_drop_down_get_selected (GTK_DROP_DOWN (dd)), ==, 0);
      g_settings_set_string (settings, rows[i].key, saved);
    }
  g_assert_null (nth_dropdown (GTK_WIDGET (prefs), G_N_ELEMENTS (rows)));
  pl_ui_settle (0.2);
  g_assert_cmpuint (pl_ui_gtk_warnings (), ==, warnings);
  gtk_window_destroy (prefs);
}

/* ---- benchmark mode ---- */

static void
on_exited (GObject *proc, GAsyncResult *res, gpointer data)
{
  g_subprocess_wait_finish (G_SUBPROCESS (proc), res, NULL);
  *(gboolean *) data = TRUE;
}

static gboolean
flag_set (gpointer data)
{
  return *(gboolean *) data;
}

static cJSON *
member (const cJSON *o, const char *path)
{
  g_auto (GStrv) parts = g_strsplit (path, ".", -1);
  const cJSON *item = o;
  for (guint i = 0; parts[i] && item; i++)
    item = cJSON_GetObjectItemCaseSensitive (item, parts[i]);
  if (item == NULL)
    g_error ("the benchmark report has no “%s”", path);
  return (cJSON *) item;
}

/* `portolan --benchmark-tour=REPORT` sizes its 3D view, plays the tour,
 * idles and writes a report with every key; the figures are not judged. */
static void
test_benchmark_mode (void)
{
  g_autofree char *exe = g_build_filename (g_getenv ("G_TEST_BUILDDIR"), "..", "app", "portolan", NULL);
  if (!g_file_test (exe, G_FILE_TEST_IS_EXECUTABLE))
    {
      g_test_skip ("the portolan executable is not built");
      return;
    }
  g_autofree char *report = g_build_filename (pl_ui_tmp_dir (), "bench.json", NULL);
  g_autofree char *opt = g_strdup_printf ("--benchmark-tour=%s", report);
  g_autoptr (GError) error = NULL;
  g_autoptr (GSubprocess) proc = g_subprocess_new (G_SUBPROCESS_FLAGS_STDOUT_PIPE, &error, exe, opt,
                                                   "--benchmark-seconds=2", "--benchmark-speed=8",
                                                   "--benchmark-idle=0.5", "--benchmark-size=480x270", NULL);
  g_assert_no_error (error);
  gboolean exited = FALSE;
  g_subprocess_wait_async (proc, NULL, on_exited, &exited);
  pl_ui_iterate_until (flag_set, &exited, 120, "the benchmark to finish");
  g_assert_true (g_subprocess_get_if_exited (proc));
  /* Its text report, for the test log. */
  char out[4096];
  gsize got = 0;
  g_input_stream_read_all (g_subprocess_get_stdout_pipe (proc), out, sizeof out - 1, &got, NULL, NULL);
  out[got] = '\0';
  g_test_message ("%s", out);
  g_assert_cmpint (g_subprocess_get_exit_status (proc), ==, 0);

  g_autofree char *text = NULL;
  g_assert_true (g_file_get_contents (report, &text, NULL, NULL));
  cJSON *o = cJSON_Parse (text);
  g_assert_nonnull (o);
  g_assert_true (cJSON_IsTrue (member (o, "ok")));
  g_assert_cmpint (member (o, "gl_width")->valueint, ==, 480);
  g_assert_cmpint (member (o, "gl_height")->valueint, ==, 270);
  g_assert_true (cJSON_IsString (member (o, "renderer")));
  g_assert_cmpint (member (o, "tour.frames")->valueint, >, 0);
  const char *spreads[] = { "frame_work_ms", "frame_interval_ms", "main_thread_cpu_ms", "process_cpu_ms",
                            "cull_us", "gl_cpu_ms", "gl_gpu_ms", "view_frame_ms" };
  const char *stats[] = { "median", "p95", "p99", "max", "mean" };
  for (guint i = 0; i < G_N_ELEMENTS (spreads); i++)
    for (guint k = 0; k < G_N_ELEMENTS (stats); k++)
      {
        g_autofree char *path = g_strdup_printf ("tour.%s.%s", spreads[i], stats[k]);
        g_assert_true (cJSON_IsNumber (member (o, path)));
      }
  const char *door[] = { "door.opening", "door.tour_frame", "door.frames_to_effect", "door.latency_ms",
                         "door.cells_before", "door.cells_after", "door.cells_reopened", "door.exclusive_cells" };
  for (guint i = 0; i < G_N_ELEMENTS (door); i++)
    g_assert_true (cJSON_IsNumber (member (o, door[i])));
  g_assert_true (cJSON_IsBool (member (o, "door.measured")));
  g_assert_true (cJSON_IsNumber (member (o, "idle.cpu_percent")));
  g_assert_true (cJSON_IsNumber (member (o, "idle.seconds")));
  /* Idle means nothing drawn. */
  g_assert_cmpint (member (o, "idle.frames")->valueint, ==, 0);
  const char *targets[] = { "targets.view_frame_under_16ms", "targets.frame_under_16ms",
                            "targets.door_within_one_frame", "targets.idle_cpu_near_zero" };
  for (guint i = 0; i < G_N_ELEMENTS (targets); i++)
    g_assert_true (cJSON_IsBool (member (o, targets[i])));
  cJSON_Delete (o);
}

int
main (int argc, char **argv)
{
  if (!pl_ui_harness_init (&argc, &argv, "test-ui-shell"))
    return PL_UI_HARNESS_SKIP;
  pl_ui_harness_start ();

  g_test_add_func ("/ui-shell/side-panel", test_side_panel);
  g_test_add_func ("/ui-shell/plan-width", test_plan_width);
  g_test_add_func ("/ui-shell/shortcuts-window", test_shortcuts_window);
  g_test_add_func ("/ui-shell/preferences", test_preferences);
  g_test_add_func ("/ui-shell/benchmark-mode", test_benchmark_mode);
  return pl_ui_harness_finish (g_test_run ());
}
