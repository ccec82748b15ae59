/* SPDX-License-Identifier: GPL-3.0-or-later */
/* ui-harness.c: the shared harness of the UI test programs (see
 * ui-harness.h for the contracts). One application and one window per
 * process, kept in file-scope state: a test program is one process and its
 * tests run in order on that window. */
#define G_LOG_DOMAIN "ui-harness"
#include "config.h"

#include "ui-harness.h"

#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <glib/gstdio.h>
#ifdef PL_HAVE_XTEST
#include <gdk/x11/gdkx.h>
#include <X11/extensions/XTest.h>
#endif

static struct
{
  PlApplication *app;
  PlWindow *window;
  char *tmp_dir;
  guint gtk_warnings;
} harness;

/* ---- set-up and tear-down ---- */

/* Counts GTK's warnings and criticals, then logs as usual. */
static GLogWriterOutput
count_gtk_warnings (GLogLevelFlags level, const GLogField *fields, gsize n_fields, gpointer data)
{
  for (gsize i = 0; i < n_fields; i++)
    if (g_strcmp0 (fields[i].key, "GLIB_DOMAIN") == 0 && fields[i].length < 0 &&
        g_str_has_prefix (fields[i].value, "Gtk") && (level & (G_LOG_LEVEL_WARNING | G_LOG_LEVEL_CRITICAL)))
      harness.gtk_warnings++;
  return g_log_writer_default (level, fields, n_fields, data);
}

static void
remove_tree (const char *path)
{
  GDir *dir = g_dir_open (path, 0, NULL);
  if (dir != NULL)
    {
      const char *name;
      while ((name = g_dir_read_name (dir)) != NULL)
        {
          g_autofree char *child = g_build_filename (path, name, NULL);
          remove_tree (child);
        }
      g_dir_close (dir);
    }
  g_remove (path);
}

gboolean
pl_ui_harness_init (int *argc, char ***argv, const char *name)
{
  g_return_val_if_fail (harness.tmp_dir == NULL, FALSE);
  setlocale (LC_ALL, "C");
  gtk_disable_setlocale ();
  g_log_set_writer_func (count_gtk_warnings, NULL, NULL);
  g_autofree char *templ = g_strdup_printf ("portolan-%s-XXXXXX", name);
  harness.tmp_dir = g_dir_make_tmp (templ, NULL);
  g_assert_nonnull (harness.tmp_dir);
  const char *vars[] = { "XDG_STATE_HOME", "XDG_DATA_HOME", "XDG_CONFIG_HOME", "XDG_CACHE_HOME" };
  for (guint i = 0; i < G_N_ELEMENTS (vars); i++)
    {
      g_autofree char *dir = g_build_filename (harness.tmp_dir, vars[i], NULL);
      g_mkdir_with_parents (dir, 0700);
      g_setenv (vars[i], dir, TRUE);
    }
  g_test_init (argc, argv, NULL);
  if (!gtk_init_check ())
    {
      g_printerr ("%s: no display, skipping\n", name);
      remove_tree (harness.tmp_dir);
      g_clear_pointer (&harness.tmp_dir, g_free);
      return FALSE;
    }
  return TRUE;
}

PlWindow *
pl_ui_harness_start (void)
{
  g_assert_null (harness.app);
  harness.app = pl_application_new ();
  g_application_set_flags (G_APPLICATION (harness.app), G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE);
  g_assert_true (g_application_register (G_APPLICATION (harness.app), NULL, NULL));
  g_application_activate (G_APPLICATION (harness.app));
  GtkWindow *active = gtk_application_get_active_window (GTK_APPLICATION (harness.app));
  g_assert_true (PL_IS_WINDOW (active));
  harness.window = PL_WINDOW (active);
  return harness.window;
}

int
pl_ui_harness_finish (int status)
{
  if (harness.window != NULL)
    gtk_window_destroy (GTK_WINDOW (harness.window));
  harness.window = NULL;
  g_clear_object (&harness.app);
  if (harness.tmp_dir != NULL)
    remove_tree (harness.tmp_dir);
  g_clear_pointer (&harness.tmp_dir, g_free);
  return status;
}

PlApplication *pl_ui_app (void) { return harness.app; }
PlWindow *pl_ui_window (void) { return harness.window; }
PlDocument *pl_ui_document (void) { return pl_window_get_document (harness.window); }
PlGlView *pl_ui_gl_view (void) { return pl_window_get_gl_view (harness.window); }
PlScene *pl_ui_scene (void) { return pl_document_get_scene (pl_ui_document ()); }
const char *pl_ui_tmp_dir (void) { return harness.tmp_dir; }
guint pl_ui_gtk_warnings (void) { return harness.gtk_warnings; }

/* ---- the main loop ---- */

void
pl_ui_iterate_until (PlUiCondition cond, gpointer data, double seconds, const char *what)
{
  gint64 end = g_get_monotonic_time () + (gint64) (seconds * G_USEC_PER_SEC);
  while (!cond (data))
    {
      if (g_get_monotonic_time () > end)
        g_error ("timed out waiting for %s", what);
      g_main_context_iteration (NULL, FALSE);
      g_usleep (1000);
    }
}

void
pl_ui_settle (double seconds)
{
  gint64 end = g_get_monotonic_time () + (gint64) (seconds * G_USEC_PER_SEC);
  while (g_get_monotonic_time () < end)
    {
      g_main_context_iteration (NULL, FALSE);
      g_usleep (1000);
    }
}

static gboolean
started (gpointer data)
{
  (void) data;
  return pl_ui_scene () != NULL && pl_gl_view_get_frame_count (pl_ui_gl_view ()) > 0;
}

void
pl_ui_wait_for_startup (void)
{
  pl_ui_iterate_until (started, NULL, 60, "the department to load and render");
}

static gboolean
gl_frames_reach (gpointer data)
{
  return pl_gl_view_get_frame_count (pl_ui_gl_view ()) >= GPOINTER_TO_UINT (data);
}

void
pl_ui_next_gl_frame (void)
{
  guint target = pl_gl_view_get_frame_count (pl_ui_gl_view ()) + 1;
  gtk_gl_area_queue_render (GTK_GL_AREA (pl_ui_gl_view ()));
  pl_ui_iterate_until (gl_frames_reach, GUINT_TO_POINTER (target), 20, "a 3D frame");
}

typedef struct
{
  guint opening;
  gboolean open;
} OpeningState;

static gboolean
opening_is (gpointer data)
{
  const OpeningState *want = data;
  return pl_ui_scene ()->openings.v[want->opening].open == want->open;
}

void
pl_ui_wait_opening (guint opening, gboolean open, double seconds, const char *what)
{
  g_assert_cmpuint (opening, <, pl_ui_scene ()->openings.n);
  OpeningState want = { opening, open != FALSE };
  pl_ui_iterate_until (opening_is, &want, seconds, what);
}

void
pl_ui_activate (const char *action, GVariant *param)
{
  g_assert_true (gtk_widget_activate_action_variant (GTK_WIDGET (harness.window), action, param));
}

/* ---- the plan view ---- */

PlPlanView *
pl_ui_plan_view (void)
{
  return PL_PLAN_VIEW (pl_ui_slot_child ("plan_view_slot"));
}

static gboolean
plan_ready (gpointer data)
{
  (void) data;
  return started (NULL) && pl_plan_view_get_draw_count (pl_ui_plan_view ()) > 0 &&
         gtk_widget_get_width (GTK_WIDGET (pl_ui_plan_view ())) > 100;
}

void
pl_ui_wait_for_plan (void)
{
  pl_ui_iterate_until (plan_ready, NULL, 60, "the department and its plan");
}

static gboolean
plan_draws_reach (gpointer data)
{
  return pl_plan_view_get_draw_count (pl_ui_plan_view ()) >= GPOINTER_TO_UINT (data);
}

void
pl_ui_wait_plan_draws (guint count, double seconds, const char *what)
{
  pl_ui_iterate_until (plan_draws_reach, GUINT_TO_POINTER (count), seconds, what);
}

void
pl_ui_next_plan_draw (void)
{
  guint target = pl_plan_view_get_draw_count (pl_ui_plan_view ()) + 1;
  gtk_widget_queue_draw (GTK_WIDGET (pl_ui_plan_view ()));
  pl_ui_wait_plan_draws (target, 20, "the plan to draw");
}

/* ---- widgets ---- */

GtkWidget *
pl_ui_slot_child (const char *slot)
{
  GtkWidget *w = gtk_widget_get_first_child (GTK_WIDGET (pl_window_get_slot (harness.window, slot)));
  g_assert_nonnull (w);
  return w;
}

GtkWidget *
pl_ui_find_widget (GtkWidget *root, GType type)
{
  if (G_TYPE_CHECK_INSTANCE_TYPE (root, type))
    return root;
  for (GtkWidget *c = gtk_widget_get_first_child (root); c != NULL; c = gtk_widget_get_next_sibling (c))
    {
      GtkWidget *found = pl_ui_find_widget (c, type);
      if (found)
        return found;
    }
  return NULL;
}

/* ---- pixels ---- */

GdkTexture *
pl_ui_snapshot_widget (GtkWidget *widget)
{
  GdkPaintable *paintable = gtk_widget_paintable_new (widget);
  int w = gtk_widget_get_width (widget), h = gtk_widget_get_height (widget);
  GtkSnapshot *snapshot = gtk_snapshot_new ();
  gdk_paintable_snapshot (paintable, GDK_SNAPSHOT (snapshot), w, h);
  GskRenderNode *node = gtk_snapshot_free_to_node (snapshot);
  g_assert_nonnull (node);
  GskRenderer *renderer = gtk_native_get_renderer (gtk_widget_get_native (widget));
  GdkTexture *texture = gsk_renderer_render_texture (renderer, node, &GRAPHENE_RECT_INIT (0, 0, w, h));
  gsk_render_node_unref (node);
  g_object_unref (paintable);
  return texture;
}

guchar *
pl_ui_widget_pixels (GtkWidget *widget, int *width, int *height)
{
  g_autoptr (GdkTexture) tex = pl_ui_snapshot_widget (widget);
  *width = gdk_texture_get_width (tex);
  *height = gdk_texture_get_height (tex);
  guchar *px = g_malloc ((gsize) *width * *height * 4);
  gdk_texture_download (tex, px, (gsize) *width * 4);
  return px;
}

double
pl_ui_drawn_fraction (GtkWidget *widget, const float background[3], int tolerance)
{
  int w, h;
  g_autofree guchar *px = pl_ui_widget_pixels (widget, &w, &h);
  g_assert_cmpint (w, >, 0);
  g_assert_cmpint (h, >, 0);
  /* Pixels are B, G, R, A bytes (pl_ui_widget_pixels()). */
  int bg[3] = { (int) lround (background[2] * 255), (int) lround (background[1] * 255),
                (int) lround (background[0] * 255) };
  guint64 drawn = 0;
  for (gsize i = 0; i < (gsize) w * h; i++)
    {
      const guchar *p = px + 4 * i;
      if (abs (p[0] - bg[0]) + abs (p[1] - bg[1]) + abs (p[2] - bg[2]) > tolerance)
        drawn++;
    }
  return (double) drawn / ((double) w * h);
}

char *
pl_ui_save_screenshot (GtkWidget *widget, const char *file_name)
{
  g_autoptr (GdkTexture) tex = pl_ui_snapshot_widget (widget);
  const char *dir = g_getenv ("G_TEST_BUILDDIR");
  char *path = g_build_filename (dir ? dir : ".", file_name, NULL);
  g_assert_true (gdk_texture_save_to_png (tex, path));
  g_assert_cmpint (gdk_texture_get_width (tex), ==, gtk_widget_get_width (widget));
  return path;
}

/* ---- scene texts ---- */

void
pl_ui_assert_text_cmp (const char *a, const char *b, gboolean same, const char *what)
{
  gboolean equal = g_strcmp0 (a, b) == 0;
  if (equal == same)
    return;
  gsize i = 0;
  while (a && b && a[i] && a[i] == b[i])
    i++;
  gsize from = i > 60 ? i - 60 : 0;
  g_error ("%s failed at byte %" G_GSIZE_FORMAT ": …%.120s… vs …%.120s…", what, i, a ? a + from : "(null)",
           b ? b + from : "(null)");
}

/* ---- real input (XTest) ---- */

#ifdef PL_HAVE_XTEST
static Display *
xdisplay (void)
{
  GdkDisplay *display = gtk_widget_get_display (GTK_WIDGET (harness.window));
  return GDK_IS_X11_DISPLAY (display) ? gdk_x11_display_get_xdisplay (display) : NULL;
}

/* The X display, or a test failure where there is none. */
static Display *
input_display (void)
{
  Display *xd = xdisplay ();
  if (xd == NULL)
    g_error ("real input needs an X11 display (check pl_ui_have_input() first)");
  return xd;
}
#endif

gboolean
pl_ui_have_input (void)
{
#ifdef PL_HAVE_XTEST
  return xdisplay () != NULL;
#else
  return FALSE;
#endif
}

#ifdef PL_HAVE_XTEST
void
pl_ui_pointer_to (GtkWidget *widget, double x, double y)
{
  Display *xd = input_display ();
  double sx, sy;
  gtk_native_get_surface_transform (GTK_NATIVE (harness.window), &sx, &sy);
  graphene_point_t p;
  g_assert_true (gtk_widget_compute_point (widget, GTK_WIDGET (harness.window),
                                           &GRAPHENE_POINT_INIT ((float) x, (float) y), &p));
  Window child;
  int rx, ry;
  XTranslateCoordinates (xd, gdk_x11_surface_get_xid (gtk_native_get_surface (GTK_NATIVE (harness.window))),
                         DefaultRootWindow (xd), (int) lround (p.x + sx), (int) lround (p.y + sy), &rx, &ry, &child);
  XTestFakeMotionEvent (xd, -1, rx, ry, CurrentTime);
  XFlush (xd);
}

void
pl_ui_button (guint button, gboolean press)
{
  Display *xd = input_display ();
  XTestFakeButtonEvent (xd, button, press, CurrentTime);
  XFlush (xd);
}

void
pl_ui_click (guint button, guint n)
{
  Display *xd = input_display ();
  for (guint i = 0; i < n; i++)
    {
      XTestFakeButtonEvent (xd, button, True, CurrentTime);
      XTestFakeButtonEvent (xd, button, False, CurrentTime);
    }
  XFlush (xd);
}

void
pl_ui_key_tap (guint keyval)
{
  Display *xd = input_display ();
  KeyCode code = XKeysymToKeycode (xd, keyval);
  g_assert_cmpuint (code, !=, 0);
  XTestFakeKeyEvent (xd, code, True, CurrentTime);
  XTestFakeKeyEvent (xd, code, False, CurrentTime);
  XFlush (xd);
}
#else
/* Built without XTest: pl_ui_have_input() is FALSE and these fail. */
void
pl_ui_pointer_to (GtkWidget *widget, double x, double y)
{
  (void) widget, (void) x, (void) y;
  g_error ("built without XTest: no real input");
}

void
pl_ui_button (guint button, gboolean press)
{
  (void) button, (void) press;
  g_error ("built without XTest: no real input");
}

void
pl_ui_click (guint button, guint n)
{
  (void) button, (void) n;
  g_error ("built without XTest: no real input");
}

void
pl_ui_key_tap (guint keyval)
{
  (void) keyval;
  g_error ("built without XTest: no real input");
}
#endif
