/* SPDX-License-Identifier: GPL-3.0-or-later */
/* ui-harness.h: what every UI test program needs to run the application
 * under a display (Xvfb in build-aux/test) and drive it as a user would:
 * private XDG folders, start-up and tear-down of one application and its
 * window, waiting on the main loop and on the plan view's frames,
 * activating actions, snapshots of a widget as pixels, and real pointer and
 * key input through XTest.
 *
 * Link it with `ui_harness_dep` (tests/meson.build); that dependency
 * carries the UI library, libXtst and PL_HAVE_XTEST when they are found.
 * A new UI test is one line there:
 *   test('ui-foo', executable('test-ui-foo', 'test-ui-foo.c', dependencies: [ui_harness_dep]),
 *        env: ui_env, protocol: 'exitcode', suite: 'ui', timeout: 600, is_parallel: false)
 *
 * A test program's main() looks like:
 *
 *   if (!pl_ui_harness_init (&argc, &argv, "test-ui-foo"))
 *     return PL_UI_HARNESS_SKIP;
 *   pl_ui_harness_start ();
 *   g_test_add_func ("/ui-foo/...", test_...);
 *   return pl_ui_harness_finish (g_test_run ());
 *
 * The harness holds one application and one window per process (a test
 * program is one process); the functions below act on them. Failures are
 * test failures (g_assert / g_error), never return codes, except where a
 * function says otherwise. */
#pragma once

#include <gtk/gtk.h>

#include "pl-application.h"
#include "pl-window.h"
#include "pl-gl-view.h"
#include "pl-document.h"
#include "pl-plan-view.h"

G_BEGIN_DECLS

/* The exit status meson reads as "skipped". */
#define PL_UI_HARNESS_SKIP 77

/* ---- set-up and tear-down ---- */

/* Sets the C locale (GTK is told not to change it), points XDG_STATE_HOME,
 * XDG_DATA_HOME, XDG_CONFIG_HOME and XDG_CACHE_HOME at fresh folders under
 * a private temporary folder (so the recovery file, recent files and
 * settings of one run never meet another's), counts GTK's warnings and
 * criticals (pl_ui_gtk_warnings()), calls g_test_init() and opens the
 * display. `name` (e.g. "test-ui") names the temporary folder and the skip
 * message. Returns FALSE when there is no display: the message is printed
 * and the folder removed; main() should then return PL_UI_HARNESS_SKIP.
 * Call it once, first thing in main(). It installs the process's log
 * writer (GLib allows one), so a test must not set its own. */
gboolean        pl_ui_harness_init        (int *argc, char ***argv, const char *name);

/* Creates the application (non-unique, so parallel runs do not meet on the
 * bus), registers and activates it, and returns its window, which opens
 * the bundled department. The window is not yet drawn: wait with
 * pl_ui_iterate_until() on what the test needs. Call once after
 * pl_ui_harness_init() succeeded. Owned by the harness. */
PlWindow       *pl_ui_harness_start       (void);

/* Destroys the window, drops the application, removes the temporary
 * folder and returns `status` (g_test_run()'s) for main() to return. */
int             pl_ui_harness_finish      (int status);

PlApplication  *pl_ui_app                 (void);
PlWindow       *pl_ui_window              (void);
PlDocument     *pl_ui_document            (void);
PlGlView       *pl_ui_gl_view             (void);
/* The document's scene; NULL before the first scene has loaded. */
PlScene        *pl_ui_scene               (void);
/* The private temporary folder made by pl_ui_harness_init(); it is removed
 * by pl_ui_harness_finish(), so files written there need no clean-up. */
const char     *pl_ui_tmp_dir             (void);
/* Warnings and criticals logged by GTK (log domains starting with "Gtk")
 * since pl_ui_harness_init(); compare two readings around a step. */
guint           pl_ui_gtk_warnings        (void);

/* ---- the main loop ---- */

typedef gboolean (*PlUiCondition) (gpointer data);

/* Runs the default main context until cond(data) holds, polling every
 * millisecond; after `seconds` the test fails with "timed out waiting for
 * <what>". cond is checked before the first iteration. */
void            pl_ui_iterate_until       (PlUiCondition cond, gpointer data, double seconds, const char *what);

/* Runs the default main context for `seconds`, to let input events arrive
 * and their effects happen where there is nothing specific to wait on. */
void            pl_ui_settle              (double seconds);

/* Waits (60 s at most) until the window's document has its scene and the
 * GL view has drawn at least one frame: the state every test starts from. */
void            pl_ui_wait_for_startup    (void);

/* Asks the GL view for a new frame and waits (20 s at most) until its frame
 * count has passed the count at the call. */
void            pl_ui_next_gl_frame       (void);

/* Waits (`seconds` at most) until opening `opening` of the document's
 * scene is open (`open` TRUE) or closed: the effect of a click or key that
 * reaches the application through the X server some iterations later. */
void            pl_ui_wait_opening        (guint opening, gboolean open, double seconds, const char *what);

/* Activates `action` ("win.undo", "app.quit", ...) from the window with
 * `param` (floating references are sunk; NULL for none); the test fails if
 * no such action is reachable from the window. */
void            pl_ui_activate            (const char *action, GVariant *param);

/* ---- the plan view ----
 * The plan view (slot "plan_view_slot") counts the frames it draws
 * (pl_plan_view_get_draw_count()); these wait on that count, so a test sees
 * the plan as drawn after its last change, not a frame still queued. */

/* The plan view of the window; the test fails if its slot is empty. */
PlPlanView     *pl_ui_plan_view           (void);

/* Waits (60 s at most) for what pl_ui_wait_for_startup() waits for and
 * also until the plan view has drawn a frame and is wider than 100 px: the
 * state a test of the plan starts from. */
void            pl_ui_wait_for_plan       (void);

/* Waits (`seconds` at most) until the plan view's draw count is at least
 * `count`: the effect of a change that redraws the plan by itself (the
 * viewer moving). On time-out the test fails with "timed out waiting for
 * <what>". */
void            pl_ui_wait_plan_draws     (guint count, double seconds, const char *what);

/* Queues a redraw of the plan view and waits (20 s at most) until its draw
 * count has passed the count at the call. */
void            pl_ui_next_plan_draw      (void);

/* ---- widgets ---- */

/* The first child of the window's slot `slot` (pl_window_get_slot()), the
 * widget put there; the test fails if the slot is empty. */
GtkWidget      *pl_ui_slot_child          (const char *slot);

/* The first widget of `type` under `root` (root included), depth first;
 * NULL when there is none. */
GtkWidget      *pl_ui_find_widget         (GtkWidget *root, GType type);

/* ---- pixels ---- */

/* Renders `widget` at its allocated size with its window's renderer into a
 * new texture, as the compositor would see it (GL areas included). The
 * widget must be mapped and allocated. Free with g_object_unref(). */
GdkTexture     *pl_ui_snapshot_widget     (GtkWidget *widget);

/* `widget`'s pixels as pl_ui_snapshot_widget() renders them, downloaded
 * tightly packed (stride 4 × width) in gdk_texture_download()'s format:
 * native-endian premultiplied ARGB32, i.e. B, G, R, A bytes on the
 * little-endian machines we run on. Sets *width and *height (neither may
 * be NULL) to the picture's size. Free with g_free(). */
guchar         *pl_ui_widget_pixels       (GtkWidget *widget, int *width, int *height);

/* The share (0..1) of `widget`'s pixels whose colour differs from
 * `background` (RGB, 0..1) by more than `tolerance` (the sum of the three
 * channel differences, in 0..255 steps). Fails the test on an empty
 * widget. */
double          pl_ui_drawn_fraction      (GtkWidget *widget, const float background[3], int tolerance);

/* Snapshots `widget` and writes it as PNG `file_name` into G_TEST_BUILDDIR
 * (the current folder when unset), as a test artifact; the test fails if it
 * cannot be written or the picture is not as wide as the widget. Returns
 * the path written (free it). */
char           *pl_ui_save_screenshot     (GtkWidget *widget, const char *file_name);

/* ---- scene texts ---- */

/* Scene texts are long: on a mismatch these fail showing where the two
 * texts part, not all of them. NULL is allowed on either side. */
#define pl_ui_assert_same_text(a, b)  pl_ui_assert_text_cmp ((a), (b), TRUE, #a " == " #b)
#define pl_ui_assert_other_text(a, b) pl_ui_assert_text_cmp ((a), (b), FALSE, #a " != " #b)
void            pl_ui_assert_text_cmp     (const char *a, const char *b, gboolean same, const char *what);

/* ---- real input (XTest) ---- */

/* TRUE when the harness was built with XTest (PL_HAVE_XTEST) and the
 * display is an X11 one, so the functions below can send events. A test
 * that needs them should g_test_skip() ("not an X11 display") when FALSE;
 * calling them then fails the test. */
gboolean        pl_ui_have_input          (void);

/* Skips the current test ("not an X11 display") and returns from it when
 * pl_ui_have_input() is FALSE. */
#define PL_UI_REQUIRE_INPUT()                                \
  G_STMT_START {                                             \
    if (!pl_ui_have_input ())                                \
      {                                                      \
        g_test_skip ("not an X11 display");                  \
        return;                                              \
      }                                                      \
  } G_STMT_END

/* Moves the X pointer to point (x, y) of `widget` (widget coordinates),
 * rounded to the nearest root pixel. The window sits at the root's origin
 * (no window manager); its surface's shadow offset is accounted for. */
void            pl_ui_pointer_to          (GtkWidget *widget, double x, double y);

/* Presses (TRUE) or releases (FALSE) pointer button `button` (1 left,
 * 2 middle, 3 right) where the pointer is, and flushes. */
void            pl_ui_button              (guint button, gboolean press);

/* `n` clicks (press and release) of `button`, sent at once so the server
 * sees an n-fold click. */
void            pl_ui_click               (guint button, guint n);

/* Presses and releases the key of `keyval` (a GDK key value such as
 * GDK_KEY_r or GDK_KEY_Delete; they equal X keysyms), and flushes. The key
 * goes to the focused widget. */
void            pl_ui_key_tap             (guint keyval);

G_END_DECLS
