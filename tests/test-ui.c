/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-ui.c: the application under a display (Xvfb in build-aux/test),
 * driven through its actions as a user would drive it through the menus
 * and keys. The tests run in order on one window. Exits 77 (skip) with no
 * display. */
#define G_LOG_DOMAIN "test-ui"
#include "config.h"

#include <math.h>
#include <string.h>
#include <gtk/gtk.h>

#include "ui-harness.h"
#include "pl-scene-io.h"
#include "pl-walk.h"
#include "pl-catalog.h"
#include "pl-placement.h"

static char *initial_bytes;   /* the department as loaded */

static char *
scene_bytes (void)
{
  gsize len;
  return pl_scene_to_data (pl_ui_scene (), &len);
}

/* The share of the GL view's pixels that differ from its clear colour. */
static double
drawn_fraction (void)
{
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  return pl_ui_drawn_fraction (GTK_WIDGET (pl_ui_gl_view ()), opt.clear_color, 12);
}

/* The application starts on the bundled department and draws it. */
static void
test_startup (void)
{
  pl_ui_wait_for_startup ();
  g_assert_cmpuint (pl_ui_scene ()->cells.n, ==, 47);
  pl_ui_assert_same_text (pl_document_get_title (pl_ui_document ()), "department.json");
  g_assert_false (pl_document_get_dirty (pl_ui_document ()));
  pl_ui_next_gl_frame ();
  double f = drawn_fraction ();
  g_test_message ("%.1f%% of the 3D view is drawn", f * 100);
  g_assert_cmpfloat (f, >, 0.2);
  initial_bytes = scene_bytes ();
}

/* A camera 1 m in front of a door of a room, looking at it; the door. */
static guint
face_a_door (void)
{
  PlScene *s = pl_ui_scene ();
  for (guint p = 0; p < s->portals.n; p++)
    {
      const PlPortal *po = &s->portals.v[p];
      if (po->kind != PL_PORTAL_DOOR)
        continue;
      PlVec2 m = pl_vec2_lerp (po->a, po->b, 0.5);
      PlVec2 d = pl_vec2_sub (po->b, po->a);
      double len = hypot (d.x, d.y);
      PlVec2 n = pl_vec2 (-d.y / len, d.x / len);
      const PlCell *c0 = &s->cells.v[po->cell[0]];
      for (int side = -1; side <= 1; side += 2)
        {
          PlVec2 e = pl_vec2_add (m, pl_vec2_scale (n, side * 1.0));
          guint cell;
          if (pl_scene_locate (s, c0->storey, e, &cell, 1) == 0 || cell != po->cell[0])
            continue;
          PlVec3 eye = pl_vec3 (e.x, e.y, pl_scene_floor_z (s, c0->storey) + PL_WALK_EYE_HEIGHT);
          if (pl_gl_view_set_camera (pl_ui_gl_view (), eye, atan2 (m.y - e.y, m.x - e.x), 0))
            return (guint) po->opening;
        }
    }
  g_assert_not_reached ();
}

/* Toggling a door through its action changes what dynamic visibility finds. */
static void
test_door_changes_dv (void)
{
  pl_ui_activate ("win.method", g_variant_new_string ("dv-object"));
  guint door = face_a_door ();
  pl_ui_next_gl_frame ();
  PlCullStats before = pl_gl_view_get_last_frame (pl_ui_gl_view ())->cull;
  gboolean was_open = pl_ui_scene ()->openings.v[door].open;

  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (door));
  g_assert_cmpint (pl_ui_scene ()->openings.v[door].open, !=, was_open);
  g_assert_true (pl_document_get_dirty (pl_ui_document ()));
  pl_ui_next_gl_frame ();
  PlCullStats after = pl_gl_view_get_last_frame (pl_ui_gl_view ())->cull;
  g_test_message ("door %u %s: cells %u -> %u, objects %u -> %u", door, was_open ? "closed" : "opened",
                  before.cells_visited, after.cells_visited, before.objects_accepted, after.objects_accepted);
  if (was_open)
    g_assert_cmpuint (after.cells_visited, <, before.cells_visited);
  else
    g_assert_cmpuint (after.cells_visited, >, before.cells_visited);

  /* The PVS does not know: it is stale by one edit once computed. */
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (door));
  pl_ui_next_gl_frame ();
  g_assert_cmpuint (pl_gl_view_get_last_frame (pl_ui_gl_view ())->cull.cells_visited, ==, before.cells_visited);
}

/* The eye's cell, from the camera. */
static guint
camera_cell (void)
{
  PlView v;
  guint cell;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  g_assert_cmpuint (pl_scene_locate (pl_ui_scene (), v.storey, pl_vec2 (v.eye.x, v.eye.y), &cell, 1), ==, 1);
  return cell;
}

/* Moving an object through its action: it changes cells and becomes visible. */
static void
test_move_object (void)
{
  face_a_door ();
  pl_ui_next_gl_frame ();
  const PlVisibleSet *set = pl_gl_view_get_visible_set (pl_ui_gl_view ());
  guint here = camera_cell ();
  PlView v;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  /* A small piece somewhere out of sight, with nothing resting on it. */
  PlScene *s = pl_ui_scene ();
  gint object = -1;
  PlObjectList deps = { 0 };
  for (guint i = 0; i < s->objects.n && object < 0; i++)
    {
      const PlObject *o = &s->objects.v[i];
      pl_placement_dependents (s, i, &deps);
      if (o->radius < 0.5 && deps.n == 0 && !pl_bitset_get (&set->objects, i) && o->cells.v[0] != here &&
          o->storey == v.storey)
        object = (gint) i;
    }
  PL_ARRAY_CLEAR (deps);
  g_assert_cmpint (object, >=, 0);
  guint from_cell = s->objects.v[object].cells.v[0];

  /* Half a metre ahead of the eye, in its room. */
  PlVec2 target = pl_vec2 (v.eye.x + 0.5 * cos (v.yaw), v.eye.y + 0.5 * sin (v.yaw));
  pl_ui_activate ("win.move-object", g_variant_new ("(udd)", (guint32) object, target.x, target.y));
  const PlObject *o = &pl_ui_scene ()->objects.v[object];
  g_assert_cmpuint (o->cells.n, >=, 1);
  g_assert_cmpuint (o->cells.v[0], !=, from_cell);
  g_test_message ("object %d: cell %u -> %u", object, from_cell, o->cells.v[0]);
  pl_ui_next_gl_frame ();
  set = pl_gl_view_get_visible_set (pl_ui_gl_view ());
  g_assert_true (pl_bitset_get (&set->objects, (guint) object));
  g_assert_cmpint (pl_document_get_selected (pl_ui_document ()), ==, object);
}

/* The ray through the middle of the view meets the door the camera faces. */
static void
test_pick_door (void)
{
  guint door = face_a_door ();
  pl_ui_next_gl_frame ();
  PlVec3 eye, dir;
  PlRayHit hit;
  pl_gl_view_ray (pl_ui_gl_view (), gtk_widget_get_width (GTK_WIDGET (pl_ui_gl_view ())) / 2.0,
                  gtk_widget_get_height (GTK_WIDGET (pl_ui_gl_view ())) / 2.0, &eye, &dir);
  pl_walk_trace (pl_ui_scene (), camera_cell (), eye, dir, &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_DOOR);
  g_assert_cmpint (hit.opening, ==, (gint) door);
}

#ifdef PL_HAVE_XTEST
/* A real double click on the door in the middle of the view, through the X
 * server, reaches the gesture and toggles the door; undo puts it back. */
static void
test_double_click_door (void)
{
  PL_UI_REQUIRE_INPUT ();
  guint door = face_a_door ();
  pl_ui_next_gl_frame ();
  gboolean was_open = pl_ui_scene ()->openings.v[door].open;
  GtkWidget *v = GTK_WIDGET (pl_ui_gl_view ());
  pl_ui_pointer_to (v, gtk_widget_get_width (v) / 2.0, gtk_widget_get_height (v) / 2.0);
  pl_ui_click (1, 2);
  pl_ui_wait_opening ((guint) door, !was_open, 10, "the double click to toggle the door");
  pl_ui_activate ("win.undo", NULL);
  g_assert_cmpint (pl_ui_scene ()->openings.v[door].open, ==, was_open);
}
#endif

/* Undo takes the scene back to the loaded bytes exactly; redo forward again. */
static void
test_undo_exact (void)
{
  g_autofree char *edited = scene_bytes ();
  pl_ui_assert_other_text (edited, initial_bytes);
  guint steps = 0;
  for (; pl_document_can_undo (pl_ui_document ()); steps++)
    pl_ui_activate ("win.undo", NULL);
  g_autofree char *undone = scene_bytes ();
  pl_ui_assert_same_text (undone, initial_bytes);
  g_assert_false (pl_document_get_dirty (pl_ui_document ()));
  for (guint i = 0; i < steps; i++)
    pl_ui_activate ("win.redo", NULL);
  g_autofree char *redone = scene_bytes ();
  pl_ui_assert_same_text (redone, edited);
  pl_ui_next_gl_frame ();
  while (pl_document_can_undo (pl_ui_document ()))
    pl_ui_activate ("win.undo", NULL);
}

static gboolean
title_is (gpointer data)
{
  return g_strcmp0 (pl_document_get_title (pl_ui_document ()), data) == 0;
}

/* Save, then open what was saved: the same scene, byte for byte. */
static void
test_save_open (void)
{
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  g_autofree char *bytes = scene_bytes ();
  g_autofree char *path = g_build_filename (pl_ui_tmp_dir (), "saved.json", NULL);
  pl_ui_activate ("win.save-file", g_variant_new_string (path));
  g_assert_false (pl_document_get_dirty (pl_ui_document ()));
  pl_ui_assert_same_text (pl_document_get_title (pl_ui_document ()), "saved.json");
  g_autofree char *on_disk = NULL;
  g_assert_true (g_file_get_contents (path, &on_disk, NULL, NULL));
  pl_ui_assert_same_text (on_disk, bytes);

  PlScene *old = pl_ui_scene ();
  pl_ui_activate ("win.open-file", g_variant_new_string (path));
  pl_ui_iterate_until (title_is, "saved.json", 10, "the saved file to open");
  g_assert_true (pl_ui_scene () != old);
  g_autofree char *reopened = scene_bytes ();
  pl_ui_assert_same_text (reopened, bytes);
  g_assert_false (pl_document_can_undo (pl_ui_document ()));
  pl_ui_next_gl_frame ();
  g_assert_cmpfloat (drawn_fraction (), >, 0.2);
}

/* A file that fails to load: its message is shown, the scene stays. */
static void
test_load_error (void)
{
  PlScene *before = pl_ui_scene ();
  g_autofree char *bytes = scene_bytes ();
  g_autofree char *path = g_build_filename (pl_ui_tmp_dir (), "broken.json", NULL);
  /* Valid JSON with a storey that is not an object. */
  g_assert_true (g_file_set_contents (path, "{\n  \"format\": \"portolan-scene\",\n  \"version\": 1,\n"
                                      "  \"name\": \"broken\",\n  \"storeys\": [ 3 ]\n}\n", -1, NULL));
  pl_ui_activate ("win.open-file", g_variant_new_string (path));
  g_assert_true (pl_ui_scene () == before);
  g_autofree char *after = scene_bytes ();
  pl_ui_assert_same_text (after, bytes);
  const char *msg = pl_window_get_last_error (pl_ui_window ());
  g_assert_nonnull (msg);
  g_test_message ("load error shown: %s", msg);
  g_assert_nonnull (strstr (msg, "broken.json:"));
  g_assert_nonnull (strstr (msg, "storeys[0]"));
  g_assert_nonnull (pl_window_get_dialog (pl_ui_window ()));
  pl_window_respond (pl_ui_window (), "close");
  g_assert_null (pl_window_get_dialog (pl_ui_window ()));
}

/* Cutting a door into a wall the camera faces, then undoing it. */
static void
test_cut_opening (void)
{
  face_a_door ();
  pl_ui_next_gl_frame ();
  PlView v;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  guint n_openings = pl_ui_scene ()->openings.n, n_portals = pl_ui_scene ()->portals.n;
  g_autofree char *before = scene_bytes ();
  /* The wall beside the door the camera faces: trace a ray turned aside. */
  PlRayHit hit = { 0 };
  for (double turn = 0.6; turn < 1.5 && hit.kind != PL_RAY_WALL; turn += 0.1)
    {
      PlVec3 dir = pl_vec3 (cos (v.yaw + turn), sin (v.yaw + turn), 0);
      pl_walk_trace (pl_ui_scene (), camera_cell (), v.eye, dir, &hit);
    }
  g_assert_cmpint (hit.kind, ==, PL_RAY_WALL);
  pl_ui_activate ("win.cut-opening", g_variant_new ("(sudd)", "door", (guint32) v.storey, hit.point.x, hit.point.y));
  if (pl_ui_scene ()->openings.n == n_openings)
    g_test_message ("no room to cut at (%.2f, %.2f)", hit.point.x, hit.point.y);
  g_assert_cmpuint (pl_ui_scene ()->openings.n, ==, n_openings + 1);
  g_assert_cmpuint (pl_ui_scene ()->portals.n, ==, n_portals + 1);
  GError *error = NULL;
  g_assert_true (pl_scene_validate (pl_ui_scene (), &error));
  g_assert_no_error (error);
  pl_ui_next_gl_frame ();
  pl_ui_activate ("win.undo", NULL);
  g_autofree char *after = scene_bytes ();
  pl_ui_assert_same_text (after, before);
  pl_ui_next_gl_frame ();
}

/* Adding a piece in front of the viewer and deleting it again. */
static void
test_add_delete (void)
{
  guint n = pl_ui_scene ()->objects.n;
  g_autofree char *before = scene_bytes ();
  pl_ui_activate ("win.add-in-front", g_variant_new_string ("plant"));
  g_assert_cmpuint (pl_ui_scene ()->objects.n, ==, n + 1);
  g_assert_cmpint (pl_document_get_selected (pl_ui_document ()), ==, (gint) n);
  pl_ui_next_gl_frame ();
  g_assert_true (pl_bitset_get (&pl_gl_view_get_visible_set (pl_ui_gl_view ())->objects, n));
  pl_ui_activate ("win.rotate-selected", g_variant_new_double (G_PI / 12));
  pl_ui_activate ("win.delete-selected", NULL);
  g_assert_cmpuint (pl_ui_scene ()->objects.n, ==, n);
  while (pl_document_can_undo (pl_ui_document ()))
    pl_ui_activate ("win.undo", NULL);
  g_autofree char *after = scene_bytes ();
  pl_ui_assert_same_text (after, before);
}

/* Walking: forward moves the eye; the walls stop it. */
static void
test_walk (void)
{
  face_a_door ();
  PlView a, b;
  pl_gl_view_get_view (pl_ui_gl_view (), &a);
  guint cell = camera_cell ();
  g_assert_true (pl_gl_view_walk (pl_ui_gl_view (), -0.3, 0));
  pl_gl_view_get_view (pl_ui_gl_view (), &b);
  g_assert_cmpfloat (hypot (b.eye.x - a.eye.x, b.eye.y - a.eye.y), >, 0.25);
  /* Walking sideways for 100 m keeps the viewer in its room. */
  for (int i = 0; i < 100; i++)
    pl_gl_view_walk (pl_ui_gl_view (), 0, 1.0);
  g_assert_cmpuint (camera_cell (), ==, cell);
}

static gboolean
tour_advanced (gpointer data)
{
  const PlGlFrame *f = pl_gl_view_get_last_frame (pl_ui_gl_view ());
  return f != NULL && f->tour_frame > GPOINTER_TO_INT (data);
}

/* The tour plays from the frame clock, and once stopped nothing is drawn. */
static void
test_tour (void)
{
  g_assert_nonnull (pl_document_get_tour (pl_ui_document ()));
  pl_ui_activate ("win.play", NULL);
  g_assert_true (pl_gl_view_get_playing (pl_ui_gl_view ()));
  pl_ui_iterate_until (tour_advanced, GINT_TO_POINTER (3), 20, "the tour to advance");
  PlView v;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  pl_ui_activate ("win.play", NULL);
  g_assert_false (pl_gl_view_get_playing (pl_ui_gl_view ()));
  pl_ui_next_gl_frame ();
  /* Idle: no frame is drawn while nothing changes. */
  guint frames = pl_gl_view_get_frame_count (pl_ui_gl_view ());
  pl_ui_settle (0.5);
  g_assert_cmpuint (pl_gl_view_get_frame_count (pl_ui_gl_view ()), ==, frames);
  /* The viewer stays where the tour left it. */
  PlView w;
  pl_gl_view_get_view (pl_ui_gl_view (), &w);
  g_assert_cmpfloat (hypot (w.eye.x - v.eye.x, w.eye.y - v.eye.y), <, 1.0);
}

/* Unsaved changes are asked about before another scene replaces them. */
static void
test_unsaved_question (void)
{
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  g_assert_true (pl_document_get_dirty (pl_ui_document ()));
  PlScene *before = pl_ui_scene ();
  g_autofree char *bytes = scene_bytes ();
  g_autofree char *path = g_build_filename (pl_ui_tmp_dir (), "saved.json", NULL);
  pl_ui_activate ("win.open-file", g_variant_new_string (path));
  g_assert_nonnull (pl_window_get_dialog (pl_ui_window ()));
  g_assert_true (pl_ui_scene () == before);
  pl_window_respond (pl_ui_window (), "cancel");
  g_assert_true (pl_ui_scene () == before);
  g_assert_true (pl_document_get_dirty (pl_ui_document ()));
  /* Closing asks too; cancelling keeps the window. */
  gtk_window_close (GTK_WINDOW (pl_ui_window ()));
  g_assert_nonnull (pl_window_get_dialog (pl_ui_window ()));
  pl_window_respond (pl_ui_window (), "cancel");
  g_assert_true (gtk_widget_get_visible (GTK_WIDGET (pl_ui_window ())));
  /* Discarding opens the other scene. */
  pl_ui_activate ("win.open-file", g_variant_new_string (path));
  pl_window_respond (pl_ui_window (), "discard");
  g_assert_true (pl_ui_scene () != before);
  g_assert_false (pl_document_get_dirty (pl_ui_document ()));
  g_autofree char *after = scene_bytes ();
  pl_ui_assert_other_text (after, bytes);
}

static gboolean
pvs_done (gpointer data)
{
  return !pl_document_is_computing_pvs (pl_ui_document ());
}

/* The PVS is computed on a worker thread and goes stale with an edit. */
static void
test_pvs (void)
{
  pl_ui_activate ("win.recompute-pvs", NULL);
  g_assert_true (pl_document_is_computing_pvs (pl_ui_document ()));
  pl_ui_activate ("win.cancel-pvs", NULL);
  g_assert_false (pl_document_is_computing_pvs (pl_ui_document ()));
  g_assert_null (pl_document_get_pvs (pl_ui_document ()));

  pl_ui_activate ("win.recompute-pvs", NULL);
  pl_ui_iterate_until (pvs_done, NULL, 240, "the PVS");
  g_assert_nonnull (pl_document_get_pvs (pl_ui_document ()));
  g_assert_false (pl_document_pvs_is_stale (pl_ui_document ()));
  pl_ui_activate ("win.method", g_variant_new_string ("pvs+vfc"));
  pl_ui_next_gl_frame ();
  g_assert_cmpint (pl_gl_view_get_last_frame (pl_ui_gl_view ())->method, ==, PL_CULL_PVS_VFC);
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  g_assert_true (pl_document_pvs_is_stale (pl_ui_document ()));
  g_assert_cmpuint (pl_document_get_edits_since_pvs (pl_ui_document ()), ==, 1);
  pl_ui_activate ("win.undo", NULL);
  g_assert_cmpuint (pl_document_get_edits_since_pvs (pl_ui_document ()), ==, 2);
  pl_ui_activate ("win.method", g_variant_new_string ("dv-object"));
}

/* Autosave writes the scene to the recovery file, which the next start finds. */
static void
test_recovery (void)
{
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  GError *error = NULL;
  g_assert_true (pl_document_autosave_now (pl_ui_document (), &error));
  g_assert_no_error (error);
  char *data = NULL;
  gsize len;
  GFile *original = NULL;
  gint64 when;
  g_assert_true (pl_document_find_recovery (&data, &len, &original, &when));
  g_autofree char *bytes = scene_bytes ();
  pl_ui_assert_same_text (data, bytes);
  g_assert_nonnull (original);
  g_assert_cmpint (when, >, 0);
  g_autofree char *path = pl_document_recovery_path ();
  g_assert_true (g_str_has_prefix (path, pl_ui_tmp_dir ()));

  /* Offered back: recovering gives the same scene, unsaved. */
  pl_ui_activate ("win.undo", NULL);
  pl_window_offer_recovery (pl_ui_window ());
  g_assert_nonnull (pl_window_get_dialog (pl_ui_window ()));
  pl_window_respond (pl_ui_window (), "recover");
  g_autofree char *recovered = scene_bytes ();
  pl_ui_assert_same_text (recovered, bytes);
  g_assert_true (pl_document_get_dirty (pl_ui_document ()));
  pl_document_discard_recovery ();
  g_assert_false (pl_document_find_recovery (&data, &len, &original, &when));
  g_free (data);
  g_clear_object (&original);
}

/* A picture of the whole window, kept as a test artifact. */
static void
test_screenshot (void)
{
  pl_ui_activate ("win.reset-view", NULL);
  pl_ui_next_gl_frame ();
  g_autofree char *path = pl_ui_save_screenshot (GTK_WIDGET (pl_ui_window ()), "portolan-window.png");
  g_test_message ("window screenshot: %s", path);
}

int
main (int argc, char **argv)
{
  if (!pl_ui_harness_init (&argc, &argv, "test-ui"))
    return PL_UI_HARNESS_SKIP;
  pl_ui_harness_start ();

  g_test_add_func ("/ui/startup", test_startup);
  g_test_add_func ("/ui/door-changes-dv", test_door_changes_dv);
  g_test_add_func ("/ui/move-object", test_move_object);
  g_test_add_func ("/ui/pick-door", test_pick_door);
#ifdef PL_HAVE_XTEST
  g_test_add_func ("/ui/double-click-door", test_double_click_door);
#endif
  g_test_add_func ("/ui/undo-exact", test_undo_exact);
  g_test_add_func ("/ui/cut-opening", test_cut_opening);
  g_test_add_func ("/ui/add-delete", test_add_delete);
  g_test_add_func ("/ui/walk", test_walk);
  g_test_add_func ("/ui/tour", test_tour);
  g_test_add_func ("/ui/save-open", test_save_open);
  g_test_add_func ("/ui/load-error", test_load_error);
  g_test_add_func ("/ui/unsaved-question", test_unsaved_question);
  g_test_add_func ("/ui/pvs", test_pvs);
  g_test_add_func ("/ui/recovery", test_recovery);
  g_test_add_func ("/ui/screenshot", test_screenshot);
  int status = g_test_run ();
  g_free (initial_bytes);
  return pl_ui_harness_finish (status);
}
