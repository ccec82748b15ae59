/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-ui-perf.c: what the window does for its frame time, checked as
 * behaviour, never as timing, in the running application (Xvfb in
 * build-aux/test). The plan view's cached layers: the plan shown from the
 * cache is the plan painted whole (the widget's pixels with caching on
 * against the same frame with caching off), a redraw with nothing changed
 * repaints no cached layer, and every change they show — a door, a piece
 * of furniture, the storey, the selection, the zoom — repaints them before
 * the next frame. The window: the plan's width setting survives a window
 * too narrow for it, an idle window draws nothing, and the 3D view shows
 * the same picture whether it hands GTK its GL texture or its frame read
 * back (for a window GTK draws with cairo). The tests run in order on one
 * window. Exits 77 (skip) with no display. */
#define G_LOG_DOMAIN "test-ui-perf"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <gtk/gtk.h>

#include "ui-harness.h"
#include "pl-plan-view.h"
#include "pl-placement.h"

/* The plan as shown now (from the cache) equals the same frame painted
 * whole: every pixel within `tolerance` on every channel (the layers are
 * composited in 8 bits, so a translucent edge may round differently). The
 * controls over the plan are widgets drawn the same way in both. */
static void
assert_cache_matches_full_paint (const char *what)
{
  pl_ui_next_plan_draw ();
  int w, h, w2, h2;
  g_autofree guchar *cached = pl_ui_widget_pixels (GTK_WIDGET (pl_ui_plan_view ()), &w, &h);
  pl_plan_view_set_caching (pl_ui_plan_view (), FALSE);
  pl_ui_next_plan_draw ();
  g_autofree guchar *full = pl_ui_widget_pixels (GTK_WIDGET (pl_ui_plan_view ()), &w2, &h2);
  pl_plan_view_set_caching (pl_ui_plan_view (), TRUE);
  pl_ui_next_plan_draw ();
  g_assert_cmpint (w, ==, w2);
  g_assert_cmpint (h, ==, h2);
  const int tolerance = 6;
  guint differ = 0, worst = 0;
  for (gsize i = 0; i < (gsize) w * h * 4; i++)
    {
      guint d = (guint) abs (cached[i] - full[i]);
      worst = MAX (worst, d);
      differ += d > (guint) tolerance;
    }
  g_test_message ("%s: %d×%d, largest channel difference %u", what, w, h, worst);
  g_assert_cmpuint (differ, ==, 0);
}

/* A door of the storey shown that the viewer does not see through: the
 * cell behind it is not visited, so toggling it changes no culling mark and
 * only the scene itself tells the cached layer that the door moved. */
static guint
a_hidden_door (void)
{
  const PlScene *s = pl_ui_scene ();
  const PlPlanFrame *f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  g_assert_nonnull (f);
  for (guint i = 0; i < s->portals.n; i++)
    {
      const PlPortal *po = &s->portals.v[i];
      if (po->opening < 0 || s->openings.v[po->opening].kind != PL_OPENING_DOOR ||
          s->cells.v[po->cell[0]].storey != f->storey ||
          (pl_plan_cell_mark (f, po->cell[0]) == PL_PLAN_MARK_VISIBLE &&
           pl_plan_cell_mark (f, po->cell[1]) == PL_PLAN_MARK_VISIBLE))
        continue;
      return (guint) po->opening;
    }
  g_assert_not_reached ();
  return 0;
}

static void
test_plan_startup (void)
{
  pl_ui_wait_for_plan ();
  pl_ui_next_plan_draw ();
  guint lower, upper;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower, &upper);
  g_assert_cmpuint (lower, >=, 1);
  g_assert_cmpuint (upper, >=, 1);
}

/* A redraw that changes nothing the layers show keeps both. */
static void
test_redraw_keeps_layers (void)
{
  pl_ui_next_plan_draw ();
  guint lower, upper, lower2, upper2;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower, &upper);
  for (int k = 0; k < 3; k++)
    pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower2, &upper2);
  g_assert_cmpuint (lower2, ==, lower);
  g_assert_cmpuint (upper2, ==, upper);
}

static void
test_same_as_full_paint (void)
{
  assert_cache_matches_full_paint ("start");
}

/* Toggling a door repaints the upper layer (the door's leaf swings, its
 * portal turns blocked or passable) by the next frame; undo does again. */
static void
test_door_toggle (void)
{
  pl_ui_next_plan_draw ();
  guint door = a_hidden_door ();
  gboolean was_open = pl_ui_scene ()->openings.v[door].open;
  guint upper, upper2;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper);
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (door));
  g_assert_true (pl_ui_scene ()->openings.v[door].open != was_open);
  pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper2);
  g_assert_cmpuint (upper2, >, upper);
  assert_cache_matches_full_paint ("door toggled");
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper);
  pl_ui_activate ("win.undo", NULL);
  g_assert_true (pl_ui_scene ()->openings.v[door].open == was_open);
  pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper2);
  g_assert_cmpuint (upper2, >, upper);
  assert_cache_matches_full_paint ("door back");
}

/* Moving a piece of furniture repaints the upper layer; the plan then shows
 * it where it went. */
static void
test_move_object (void)
{
  const PlScene *s = pl_ui_scene ();
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  gint object = -1;
  PlObjectList deps = { 0 };
  for (guint i = 0; i < s->objects.n && object < 0; i++)
    {
      pl_placement_dependents (s, i, &deps);
      if (s->objects.v[i].storey == storey && s->objects.v[i].radius < 0.5 && deps.n == 0)
        object = (gint) i;
    }
  PL_ARRAY_CLEAR (deps);
  g_assert_cmpint (object, >=, 0);
  pl_ui_next_plan_draw ();
  guint upper, upper2;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper);
  PlVec3 from = s->objects.v[object].position;
  /* A short step within its room, tried in the four directions. */
  const double step[4][2] = { { 0.3, 0 }, { -0.3, 0 }, { 0, 0.3 }, { 0, -0.3 } };
  gboolean moved = FALSE;
  for (guint k = 0; k < 4 && !moved; k++)
    {
      pl_ui_activate ("win.move-object",
                      g_variant_new ("(udd)", (guint32) object, from.x + step[k][0], from.y + step[k][1]));
      const PlVec3 *at = &pl_ui_scene ()->objects.v[object].position;
      moved = fabs (at->x - from.x) > 1e-6 || fabs (at->y - from.y) > 1e-6;
    }
  g_assert_true (moved);
  pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper2);
  g_assert_cmpuint (upper2, >, upper);
  assert_cache_matches_full_paint ("furniture moved");
  pl_ui_activate ("win.undo", NULL);
  pl_ui_next_plan_draw ();
}

/* Another storey repaints both layers. */
static void
test_storey (void)
{
  const PlScene *s = pl_ui_scene ();
  if (s->storeys.n < 2)
    {
      g_test_skip ("the scene has one storey");
      return;
    }
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  pl_ui_next_plan_draw ();
  guint lower, upper, lower2, upper2;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower, &upper);
  pl_plan_view_set_storey (pl_ui_plan_view (), storey == 0 ? 1 : 0);
  pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower2, &upper2);
  g_assert_cmpuint (lower2, >, lower);
  g_assert_cmpuint (upper2, >, upper);
  assert_cache_matches_full_paint ("other storey");
  pl_plan_view_set_storey (pl_ui_plan_view (), storey);
  pl_ui_next_plan_draw ();
}

/* Selecting furniture repaints the upper layer (the selection is drawn in
 * it) and the plan shows the selection. */
static void
test_selection (void)
{
  const PlScene *s = pl_ui_scene ();
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  gint object = -1;
  for (guint i = 0; i < s->objects.n && object < 0; i++)
    if (s->objects.v[i].storey == storey && (gint) i != pl_document_get_selected (pl_ui_document ()))
      object = (gint) i;
  g_assert_cmpint (object, >=, 0);
  pl_ui_next_plan_draw ();
  guint upper, upper2;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper);
  pl_document_set_selected (pl_ui_document (), object);
  pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), NULL, &upper2);
  g_assert_cmpuint (upper2, >, upper);
  assert_cache_matches_full_paint ("selection");
  pl_document_set_selected (pl_ui_document (), -1);
  pl_ui_next_plan_draw ();
}

/* Zooming repaints both layers at the new scale. */
static void
test_zoom (void)
{
  pl_ui_next_plan_draw ();
  guint lower, upper, lower2, upper2;
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower, &upper);
  gtk_widget_activate_action (GTK_WIDGET (pl_ui_plan_view ()), "plan.zoom-in", NULL);
  pl_ui_next_plan_draw ();
  pl_plan_view_get_cache_builds (pl_ui_plan_view (), &lower2, &upper2);
  g_assert_cmpuint (lower2, >, lower);
  g_assert_cmpuint (upper2, >, upper);
  assert_cache_matches_full_paint ("zoomed in");
  gtk_widget_activate_action (GTK_WIDGET (pl_ui_plan_view ()), "plan.fit", NULL);
  pl_ui_next_plan_draw ();
}

static GtkPaned *
main_paned (void)
{
  GtkWidget *slot = GTK_WIDGET (pl_window_get_slot (pl_ui_window (), "plan_view_slot"));
  GtkPaned *paned = GTK_PANED (gtk_widget_get_parent (slot));
  g_assert_true (GTK_IS_PANED (paned));
  return paned;
}

typedef struct {
  int width;
} WindowWidth;

static gboolean
window_width_at_most (gpointer data)
{
  const WindowWidth *w = data;
  return gtk_widget_get_width (GTK_WIDGET (pl_ui_window ())) <= w->width;
}

static gboolean
plan_width_is (gpointer data)
{
  return gtk_paned_get_position (main_paned ()) == GPOINTER_TO_INT (data);
}

static gboolean
window_width_at_least (gpointer data)
{
  const WindowWidth *w = data;
  return gtk_widget_get_width (GTK_WIDGET (pl_ui_window ())) >= w->width;
}

/* A window too narrow for the plan's width makes the divider move, but
 * the setting keeps the user's width, and the plan takes it again when the
 * window is wide enough; a width the user sets is stored at once. */
static void
test_plan_width_kept_when_clamped (void)
{
  g_autoptr (GSettings) settings = pl_settings_new ();
  GtkWindow *window = GTK_WINDOW (pl_ui_window ());
  GtkPaned *paned = main_paned ();
  int wide_w, wide_h;
  gtk_window_get_default_size (window, &wide_w, &wide_h);

  /* A window that fits a 1280 px screen has room for a 450 px plan beside
   * the 3D view (320 px at least) and the side panel (340 px). */
  WindowWidth wide = { 1200 };
  gtk_window_set_default_size (window, 1250, wide_h);
  pl_ui_iterate_until (window_width_at_least, &wide, 10, "the window to be 1200 px wide");
  gtk_paned_set_position (paned, 450);
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 450);
  pl_ui_iterate_until (plan_width_is, GINT_TO_POINTER (450), 10, "the plan to be 450 px wide");

  /* Narrow: the plan cannot stay 450 px wide. The window may not go quite
   * as narrow as asked (its header bar has a least width). */
  WindowWidth narrow = { 1000 };
  gtk_window_set_default_size (window, 800, wide_h);
  pl_ui_iterate_until (window_width_at_most, &narrow, 10, "the window to narrow");
  pl_ui_settle (0.2);
  g_test_message ("plan %d px in a %d px window", gtk_paned_get_position (paned),
                  gtk_widget_get_width (GTK_WIDGET (window)));
  g_assert_cmpint (gtk_paned_get_position (paned), <, 450);
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 450);

  /* With room again, the plan has its stored width back. */
  gtk_window_set_default_size (window, 1250, wide_h);
  pl_ui_iterate_until (window_width_at_least, &wide, 10, "the window to widen again");
  pl_ui_iterate_until (plan_width_is, GINT_TO_POINTER (450), 10, "the plan to be 450 px wide again");
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 450);

  /* A width the user sets is stored at once. */
  gtk_paned_set_position (paned, 500);
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 500);
  gtk_paned_set_position (paned, 700);
  g_assert_cmpint (g_settings_get_int (settings, "plan-position"), ==, 700);
  gtk_window_set_default_size (window, wide_w, wide_h);
}

/* With nothing moving, the window draws no frame and the 3D view renders
 * none: the statistics timeouts run out and stop. */
static void
test_idle_draws_nothing (void)
{
  pl_ui_next_gl_frame ();
  pl_ui_settle (1.0);
  guint frames = pl_gl_view_get_frame_count (pl_ui_gl_view ());
  guint plans = pl_plan_view_get_draw_count (pl_ui_plan_view ());
  pl_ui_settle (1.0);
  g_assert_cmpuint (pl_gl_view_get_frame_count (pl_ui_gl_view ()), ==, frames);
  g_assert_cmpuint (pl_plan_view_get_draw_count (pl_ui_plan_view ()), ==, plans);
}

/* The frame read back for a window drawn with cairo is the frame the GL
 * area's own texture holds: same size, same rows in the same order (a
 * read-back upside down or shifted by a row would differ), and a drawn
 * scene, not the clear colour alone. */
static void
test_view_read_back (void)
{
  PlGlView *view = pl_ui_gl_view ();
  pl_ui_next_gl_frame ();
  int w, h, w2, h2;
  g_autofree guchar *shown = pl_ui_widget_pixels (GTK_WIDGET (view), &w, &h);
  pl_gl_view_set_read_back (view, FALSE);
  pl_ui_next_gl_frame ();
  g_autofree guchar *own = pl_ui_widget_pixels (GTK_WIDGET (view), &w2, &h2);
  pl_gl_view_set_read_back (view, TRUE);
  pl_ui_next_gl_frame ();
  g_assert_cmpint (w, ==, w2);
  g_assert_cmpint (h, ==, h2);
  guint differ = 0;
  g_autoptr (GHashTable) colours = g_hash_table_new (NULL, NULL);
  for (int y = 0; y < h; y++)
    for (int x = 0; x < w; x++)
      {
        const guchar *a = shown + ((gsize) y * w + x) * 4, *b = own + ((gsize) y * w + x) * 4;
        for (int k = 0; k < 3; k++)
          if (abs (a[k] - b[k]) > 2)
            {
              differ++;
              break;
            }
        if (x % 8 == 0 && y % 8 == 0)
          g_hash_table_add (colours, GUINT_TO_POINTER ((guint) a[0] | (guint) a[1] << 8 | (guint) a[2] << 16));
      }
  g_test_message ("3D view %d×%d: %u pixels differ, %u colours sampled", w, h, differ, g_hash_table_size (colours));
  g_assert_cmpuint (differ, ==, 0);
  g_assert_cmpuint (g_hash_table_size (colours), >, 20);
}

int
main (int argc, char **argv)
{
  if (!pl_ui_harness_init (&argc, &argv, "test-ui-perf"))
    return PL_UI_HARNESS_SKIP;
  pl_ui_harness_start ();
  g_test_add_func ("/ui-perf/plan-cache/startup", test_plan_startup);
  g_test_add_func ("/ui-perf/plan-cache/redraw-keeps-layers", test_redraw_keeps_layers);
  g_test_add_func ("/ui-perf/plan-cache/same-as-full-paint", test_same_as_full_paint);
  g_test_add_func ("/ui-perf/plan-cache/door-toggle", test_door_toggle);
  g_test_add_func ("/ui-perf/plan-cache/move-object", test_move_object);
  g_test_add_func ("/ui-perf/plan-cache/storey", test_storey);
  g_test_add_func ("/ui-perf/plan-cache/selection", test_selection);
  g_test_add_func ("/ui-perf/plan-cache/zoom", test_zoom);
  g_test_add_func ("/ui-perf/plan-width-kept-when-clamped", test_plan_width_kept_when_clamped);
  g_test_add_func ("/ui-perf/idle-draws-nothing", test_idle_draws_nothing);
  g_test_add_func ("/ui-perf/view-read-back", test_view_read_back);
  return pl_ui_harness_finish (g_test_run ());
}
