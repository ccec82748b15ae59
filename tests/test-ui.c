/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-ui.c: the application under a display (Xvfb in build-aux/test),
 * driven through its actions as a user would drive it through the menus
 * and keys. The tests run in order on one window. Exits 77 (skip) with no
 * display. */
#define G_LOG_DOMAIN "test-ui"
#include "config.h"

#include <locale.h>
#include <math.h>
#include <string.h>
#include <glib/gstdio.h>
#include <gtk/gtk.h>
#ifdef PL_HAVE_XTEST
#include <gdk/x11/gdkx.h>
#include <X11/extensions/XTest.h>
#endif

#include "pl-application.h"
#include "pl-window.h"
#include "pl-gl-view.h"
#include "pl-document.h"
#include "pl-scene-io.h"
#include "pl-walk.h"
#include "pl-catalog.h"
#include "pl-placement.h"

static PlApplication *app;
static PlWindow *window;
static char *tmp_dir;
static char *initial_bytes;   /* the department as loaded */

static PlDocument *doc (void) { return pl_window_get_document (window); }
static PlGlView *view (void) { return pl_window_get_gl_view (window); }
static PlScene *scene (void) { return pl_document_get_scene (doc ()); }

static char *
scene_bytes (void)
{
  gsize len;
  return pl_scene_to_data (scene (), &len);
}

/* Scene texts are long: on a mismatch show where they part, not all of them. */
#define assert_same_text(a, b) assert_text_cmp ((a), (b), TRUE, #a " == " #b)
#define assert_other_text(a, b) assert_text_cmp ((a), (b), FALSE, #a " != " #b)

static void
assert_text_cmp (const char *a, const char *b, gboolean same, const char *what)
{
  gboolean equal = g_strcmp0 (a, b) == 0;
  if (equal == same)
    return;
  gsize i = 0;
  while (a && b && a[i] && a[i] == b[i])
    i++;
  gsize from = i > 60 ? i - 60 : 0;
  g_error ("%s failed at byte %" G_GSIZE_FORMAT ": …%.120s… vs …%.120s…", what, i,
           a ? a + from : "(null)", b ? b + from : "(null)");
}

/* Runs the main loop until cond() holds; fails the test after `seconds`. */
static void
iterate_until (gboolean (*cond) (gpointer), gpointer data, double seconds, const char *what)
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

static gboolean
frames_reached (gpointer data)
{
  return pl_gl_view_get_frame_count (view ()) >= GPOINTER_TO_UINT (data);
}

/* Asks for a new frame and waits until it has been rendered. */
static void
next_frame (void)
{
  guint target = pl_gl_view_get_frame_count (view ()) + 1;
  gtk_gl_area_queue_render (GTK_GL_AREA (view ()));
  iterate_until (frames_reached, GUINT_TO_POINTER (target), 20, "a frame");
}

static void
activate (const char *action, GVariant *param)
{
  g_assert_true (gtk_widget_activate_action_variant (GTK_WIDGET (window), action, param));
}

/* Renders `widget` into a texture, as the compositor would see it. */
static GdkTexture *
snapshot_widget (GtkWidget *widget)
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

/* The share of the GL view's pixels that differ from its clear colour. */
static double
drawn_fraction (void)
{
  g_autoptr (GdkTexture) tex = snapshot_widget (GTK_WIDGET (view ()));
  int w = gdk_texture_get_width (tex), h = gdk_texture_get_height (tex);
  g_assert_cmpint (w, >, 0);
  g_autofree guchar *px = g_malloc ((gsize) w * h * 4);
  gdk_texture_download (tex, px, (gsize) w * 4);
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  /* gdk_texture_download() gives native-endian ARGB32: B, G, R, A bytes here. */
  int bg[3] = { (int) lround (opt.clear_color[2] * 255), (int) lround (opt.clear_color[1] * 255),
                (int) lround (opt.clear_color[0] * 255) };
  guint64 drawn = 0;
  for (gsize i = 0; i < (gsize) w * h; i++)
    {
      const guchar *p = px + 4 * i;
      if (abs (p[0] - bg[0]) + abs (p[1] - bg[1]) + abs (p[2] - bg[2]) > 12)
        drawn++;
    }
  return (double) drawn / ((double) w * h);
}

static gboolean
window_ready (gpointer data)
{
  return scene () != NULL && pl_gl_view_get_frame_count (view ()) > 0;
}

/* The application starts on the bundled department and draws it. */
static void
test_startup (void)
{
  iterate_until (window_ready, NULL, 60, "the department to load and render");
  g_assert_cmpuint (scene ()->cells.n, ==, 47);
  assert_same_text (pl_document_get_title (doc ()), "department.json");
  g_assert_false (pl_document_get_dirty (doc ()));
  next_frame ();
  double f = drawn_fraction ();
  g_test_message ("%.1f%% of the 3D view is drawn", f * 100);
  g_assert_cmpfloat (f, >, 0.2);
  initial_bytes = scene_bytes ();
}

/* A camera 1 m in front of a door of a room, looking at it; the door. */
static guint
face_a_door (void)
{
  PlScene *s = scene ();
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
          if (pl_gl_view_set_camera (view (), eye, atan2 (m.y - e.y, m.x - e.x), 0))
            return (guint) po->opening;
        }
    }
  g_assert_not_reached ();
}

/* Toggling a door through its action changes what dynamic visibility finds. */
static void
test_door_changes_dv (void)
{
  activate ("win.method", g_variant_new_string ("dv-object"));
  guint door = face_a_door ();
  next_frame ();
  PlCullStats before = pl_gl_view_get_last_frame (view ())->cull;
  gboolean was_open = scene ()->openings.v[door].open;

  activate ("win.toggle-door", g_variant_new_uint32 (door));
  g_assert_cmpint (scene ()->openings.v[door].open, !=, was_open);
  g_assert_true (pl_document_get_dirty (doc ()));
  next_frame ();
  PlCullStats after = pl_gl_view_get_last_frame (view ())->cull;
  g_test_message ("door %u %s: cells %u -> %u, objects %u -> %u", door, was_open ? "closed" : "opened",
                  before.cells_visited, after.cells_visited, before.objects_accepted, after.objects_accepted);
  if (was_open)
    g_assert_cmpuint (after.cells_visited, <, before.cells_visited);
  else
    g_assert_cmpuint (after.cells_visited, >, before.cells_visited);

  /* The PVS does not know: it is stale by one edit once computed. */
  activate ("win.toggle-door", g_variant_new_uint32 (door));
  next_frame ();
  g_assert_cmpuint (pl_gl_view_get_last_frame (view ())->cull.cells_visited, ==, before.cells_visited);
}

/* The eye's cell, from the camera. */
static guint
camera_cell (void)
{
  PlView v;
  guint cell;
  pl_gl_view_get_view (view (), &v);
  g_assert_cmpuint (pl_scene_locate (scene (), v.storey, pl_vec2 (v.eye.x, v.eye.y), &cell, 1), ==, 1);
  return cell;
}

/* Moving an object through its action: it changes cells and becomes visible. */
static void
test_move_object (void)
{
  face_a_door ();
  next_frame ();
  const PlVisibleSet *set = pl_gl_view_get_visible_set (view ());
  guint here = camera_cell ();
  PlView v;
  pl_gl_view_get_view (view (), &v);
  /* A small piece somewhere out of sight, with nothing resting on it. */
  PlScene *s = scene ();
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
  activate ("win.move-object", g_variant_new ("(udd)", (guint32) object, target.x, target.y));
  const PlObject *o = &scene ()->objects.v[object];
  g_assert_cmpuint (o->cells.n, >=, 1);
  g_assert_cmpuint (o->cells.v[0], !=, from_cell);
  g_test_message ("object %d: cell %u -> %u", object, from_cell, o->cells.v[0]);
  next_frame ();
  set = pl_gl_view_get_visible_set (view ());
  g_assert_true (pl_bitset_get (&set->objects, (guint) object));
  g_assert_cmpint (pl_document_get_selected (doc ()), ==, object);
}

/* The ray through the middle of the view meets the door the camera faces. */
static void
test_pick_door (void)
{
  guint door = face_a_door ();
  next_frame ();
  PlVec3 eye, dir;
  PlRayHit hit;
  pl_gl_view_ray (view (), gtk_widget_get_width (GTK_WIDGET (view ())) / 2.0,
                  gtk_widget_get_height (GTK_WIDGET (view ())) / 2.0, &eye, &dir);
  pl_walk_trace (scene (), camera_cell (), eye, dir, &hit);
  g_assert_cmpint (hit.kind, ==, PL_RAY_DOOR);
  g_assert_cmpint (hit.opening, ==, (gint) door);
}

#ifdef PL_HAVE_XTEST
static gboolean
door_is (gpointer data)
{
  const gboolean *want = data;
  return scene ()->openings.v[want[1]].open == want[0];
}

/* A real double click on the door in the middle of the view, through the X
 * server, reaches the gesture and toggles the door; undo puts it back. */
static void
test_double_click_door (void)
{
  GdkDisplay *display = gtk_widget_get_display (GTK_WIDGET (window));
  if (!GDK_IS_X11_DISPLAY (display))
    {
      g_test_skip ("not an X11 display");
      return;
    }
  guint door = face_a_door ();
  next_frame ();
  gboolean was_open = scene ()->openings.v[door].open;
  /* Root coordinates of the view's middle: the window sits at the origin (no
   * window manager), its content offset by the surface's shadow. */
  double sx, sy;
  gtk_native_get_surface_transform (GTK_NATIVE (window), &sx, &sy);
  graphene_point_t p;
  g_assert_true (gtk_widget_compute_point (GTK_WIDGET (view ()), GTK_WIDGET (window),
                                           &GRAPHENE_POINT_INIT (gtk_widget_get_width (GTK_WIDGET (view ())) / 2.0f,
                                                                 gtk_widget_get_height (GTK_WIDGET (view ())) / 2.0f),
                                           &p));
  Display *x = gdk_x11_display_get_xdisplay (display);
  Window child;
  int rx, ry;
  XTranslateCoordinates (x, gdk_x11_surface_get_xid (gtk_native_get_surface (GTK_NATIVE (window))),
                         DefaultRootWindow (x), (int) (p.x + sx), (int) (p.y + sy), &rx, &ry, &child);
  XTestFakeMotionEvent (x, -1, rx, ry, CurrentTime);
  for (int i = 0; i < 2; i++)
    {
      XTestFakeButtonEvent (x, 1, True, CurrentTime);
      XTestFakeButtonEvent (x, 1, False, CurrentTime);
    }
  XFlush (x);
  gboolean want[2] = { !was_open, (gboolean) door };
  iterate_until (door_is, want, 10, "the double click to toggle the door");
  activate ("win.undo", NULL);
  g_assert_cmpint (scene ()->openings.v[door].open, ==, was_open);
}
#endif

/* Undo takes the scene back to the loaded bytes exactly; redo forward again. */
static void
test_undo_exact (void)
{
  g_autofree char *edited = scene_bytes ();
  assert_other_text (edited, initial_bytes);
  guint steps = 0;
  for (; pl_document_can_undo (doc ()); steps++)
    activate ("win.undo", NULL);
  g_autofree char *undone = scene_bytes ();
  assert_same_text (undone, initial_bytes);
  g_assert_false (pl_document_get_dirty (doc ()));
  for (guint i = 0; i < steps; i++)
    activate ("win.redo", NULL);
  g_autofree char *redone = scene_bytes ();
  assert_same_text (redone, edited);
  next_frame ();
  while (pl_document_can_undo (doc ()))
    activate ("win.undo", NULL);
}

static gboolean
title_is (gpointer data)
{
  return g_strcmp0 (pl_document_get_title (doc ()), data) == 0;
}

/* Save, then open what was saved: the same scene, byte for byte. */
static void
test_save_open (void)
{
  activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  g_autofree char *bytes = scene_bytes ();
  g_autofree char *path = g_build_filename (tmp_dir, "saved.json", NULL);
  activate ("win.save-file", g_variant_new_string (path));
  g_assert_false (pl_document_get_dirty (doc ()));
  assert_same_text (pl_document_get_title (doc ()), "saved.json");
  g_autofree char *on_disk = NULL;
  g_assert_true (g_file_get_contents (path, &on_disk, NULL, NULL));
  assert_same_text (on_disk, bytes);

  PlScene *old = scene ();
  activate ("win.open-file", g_variant_new_string (path));
  iterate_until (title_is, "saved.json", 10, "the saved file to open");
  g_assert_true (scene () != old);
  g_autofree char *reopened = scene_bytes ();
  assert_same_text (reopened, bytes);
  g_assert_false (pl_document_can_undo (doc ()));
  next_frame ();
  g_assert_cmpfloat (drawn_fraction (), >, 0.2);
}

/* A file that fails to load: its message is shown, the scene stays. */
static void
test_load_error (void)
{
  PlScene *before = scene ();
  g_autofree char *bytes = scene_bytes ();
  g_autofree char *path = g_build_filename (tmp_dir, "broken.json", NULL);
  /* Valid JSON with a storey that is not an object. */
  g_assert_true (g_file_set_contents (path, "{\n  \"format\": \"portolan-scene\",\n  \"version\": 1,\n"
                                      "  \"name\": \"broken\",\n  \"storeys\": [ 3 ]\n}\n", -1, NULL));
  activate ("win.open-file", g_variant_new_string (path));
  g_assert_true (scene () == before);
  g_autofree char *after = scene_bytes ();
  assert_same_text (after, bytes);
  const char *msg = pl_window_get_last_error (window);
  g_assert_nonnull (msg);
  g_test_message ("load error shown: %s", msg);
  g_assert_nonnull (strstr (msg, "broken.json:"));
  g_assert_nonnull (strstr (msg, "storeys[0]"));
  g_assert_nonnull (pl_window_get_dialog (window));
  pl_window_respond (window, "close");
  g_assert_null (pl_window_get_dialog (window));
}

/* Cutting a door into a wall the camera faces, then undoing it. */
static void
test_cut_opening (void)
{
  face_a_door ();
  next_frame ();
  PlView v;
  pl_gl_view_get_view (view (), &v);
  guint n_openings = scene ()->openings.n, n_portals = scene ()->portals.n;
  g_autofree char *before = scene_bytes ();
  /* The wall beside the door the camera faces: trace a ray turned aside. */
  PlRayHit hit = { 0 };
  for (double turn = 0.6; turn < 1.5 && hit.kind != PL_RAY_WALL; turn += 0.1)
    {
      PlVec3 dir = pl_vec3 (cos (v.yaw + turn), sin (v.yaw + turn), 0);
      pl_walk_trace (scene (), camera_cell (), v.eye, dir, &hit);
    }
  g_assert_cmpint (hit.kind, ==, PL_RAY_WALL);
  activate ("win.cut-opening", g_variant_new ("(sudd)", "door", (guint32) v.storey, hit.point.x, hit.point.y));
  if (scene ()->openings.n == n_openings)
    g_test_message ("no room to cut at (%.2f, %.2f)", hit.point.x, hit.point.y);
  g_assert_cmpuint (scene ()->openings.n, ==, n_openings + 1);
  g_assert_cmpuint (scene ()->portals.n, ==, n_portals + 1);
  GError *error = NULL;
  g_assert_true (pl_scene_validate (scene (), &error));
  g_assert_no_error (error);
  next_frame ();
  activate ("win.undo", NULL);
  g_autofree char *after = scene_bytes ();
  assert_same_text (after, before);
  next_frame ();
}

/* Adding a piece in front of the viewer and deleting it again. */
static void
test_add_delete (void)
{
  guint n = scene ()->objects.n;
  g_autofree char *before = scene_bytes ();
  activate ("win.add-in-front", g_variant_new_string ("plant"));
  g_assert_cmpuint (scene ()->objects.n, ==, n + 1);
  g_assert_cmpint (pl_document_get_selected (doc ()), ==, (gint) n);
  next_frame ();
  g_assert_true (pl_bitset_get (&pl_gl_view_get_visible_set (view ())->objects, n));
  activate ("win.rotate-selected", g_variant_new_double (G_PI / 12));
  activate ("win.delete-selected", NULL);
  g_assert_cmpuint (scene ()->objects.n, ==, n);
  while (pl_document_can_undo (doc ()))
    activate ("win.undo", NULL);
  g_autofree char *after = scene_bytes ();
  assert_same_text (after, before);
}

/* Walking: forward moves the eye; the walls stop it. */
static void
test_walk (void)
{
  face_a_door ();
  PlView a, b;
  pl_gl_view_get_view (view (), &a);
  guint cell = camera_cell ();
  g_assert_true (pl_gl_view_walk (view (), -0.3, 0));
  pl_gl_view_get_view (view (), &b);
  g_assert_cmpfloat (hypot (b.eye.x - a.eye.x, b.eye.y - a.eye.y), >, 0.25);
  /* Walking sideways for 100 m keeps the viewer in its room. */
  for (int i = 0; i < 100; i++)
    pl_gl_view_walk (view (), 0, 1.0);
  g_assert_cmpuint (camera_cell (), ==, cell);
}

static gboolean
tour_advanced (gpointer data)
{
  const PlGlFrame *f = pl_gl_view_get_last_frame (view ());
  return f != NULL && f->tour_frame > GPOINTER_TO_INT (data);
}

/* The tour plays from the frame clock, and once stopped nothing is drawn. */
static void
test_tour (void)
{
  g_assert_nonnull (pl_document_get_tour (doc ()));
  activate ("win.play", NULL);
  g_assert_true (pl_gl_view_get_playing (view ()));
  iterate_until (tour_advanced, GINT_TO_POINTER (3), 20, "the tour to advance");
  PlView v;
  pl_gl_view_get_view (view (), &v);
  activate ("win.play", NULL);
  g_assert_false (pl_gl_view_get_playing (view ()));
  next_frame ();
  /* Idle: no frame is drawn while nothing changes. */
  guint frames = pl_gl_view_get_frame_count (view ());
  gint64 end = g_get_monotonic_time () + G_USEC_PER_SEC / 2;
  while (g_get_monotonic_time () < end)
    {
      g_main_context_iteration (NULL, FALSE);
      g_usleep (2000);
    }
  g_assert_cmpuint (pl_gl_view_get_frame_count (view ()), ==, frames);
  /* The viewer stays where the tour left it. */
  PlView w;
  pl_gl_view_get_view (view (), &w);
  g_assert_cmpfloat (hypot (w.eye.x - v.eye.x, w.eye.y - v.eye.y), <, 1.0);
}

/* Unsaved changes are asked about before another scene replaces them. */
static void
test_unsaved_question (void)
{
  activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  g_assert_true (pl_document_get_dirty (doc ()));
  PlScene *before = scene ();
  g_autofree char *bytes = scene_bytes ();
  g_autofree char *path = g_build_filename (tmp_dir, "saved.json", NULL);
  activate ("win.open-file", g_variant_new_string (path));
  g_assert_nonnull (pl_window_get_dialog (window));
  g_assert_true (scene () == before);
  pl_window_respond (window, "cancel");
  g_assert_true (scene () == before);
  g_assert_true (pl_document_get_dirty (doc ()));
  /* Closing asks too; cancelling keeps the window. */
  gtk_window_close (GTK_WINDOW (window));
  g_assert_nonnull (pl_window_get_dialog (window));
  pl_window_respond (window, "cancel");
  g_assert_true (gtk_widget_get_visible (GTK_WIDGET (window)));
  /* Discarding opens the other scene. */
  activate ("win.open-file", g_variant_new_string (path));
  pl_window_respond (window, "discard");
  g_assert_true (scene () != before);
  g_assert_false (pl_document_get_dirty (doc ()));
  g_autofree char *after = scene_bytes ();
  assert_other_text (after, bytes);
}

static gboolean
pvs_done (gpointer data)
{
  return !pl_document_is_computing_pvs (doc ());
}

/* The PVS is computed on a worker thread and goes stale with an edit. */
static void
test_pvs (void)
{
  activate ("win.recompute-pvs", NULL);
  g_assert_true (pl_document_is_computing_pvs (doc ()));
  activate ("win.cancel-pvs", NULL);
  g_assert_false (pl_document_is_computing_pvs (doc ()));
  g_assert_null (pl_document_get_pvs (doc ()));

  activate ("win.recompute-pvs", NULL);
  iterate_until (pvs_done, NULL, 240, "the PVS");
  g_assert_nonnull (pl_document_get_pvs (doc ()));
  g_assert_false (pl_document_pvs_is_stale (doc ()));
  activate ("win.method", g_variant_new_string ("pvs+vfc"));
  next_frame ();
  g_assert_cmpint (pl_gl_view_get_last_frame (view ())->method, ==, PL_CULL_PVS_VFC);
  activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  g_assert_true (pl_document_pvs_is_stale (doc ()));
  g_assert_cmpuint (pl_document_get_edits_since_pvs (doc ()), ==, 1);
  activate ("win.undo", NULL);
  g_assert_cmpuint (pl_document_get_edits_since_pvs (doc ()), ==, 2);
  activate ("win.method", g_variant_new_string ("dv-object"));
}

/* Autosave writes the scene to the recovery file, which the next start finds. */
static void
test_recovery (void)
{
  activate ("win.toggle-door", g_variant_new_uint32 (face_a_door ()));
  GError *error = NULL;
  g_assert_true (pl_document_autosave_now (doc (), &error));
  g_assert_no_error (error);
  char *data = NULL;
  gsize len;
  GFile *original = NULL;
  gint64 when;
  g_assert_true (pl_document_find_recovery (&data, &len, &original, &when));
  g_autofree char *bytes = scene_bytes ();
  assert_same_text (data, bytes);
  g_assert_nonnull (original);
  g_assert_cmpint (when, >, 0);
  g_autofree char *path = pl_document_recovery_path ();
  g_assert_true (g_str_has_prefix (path, tmp_dir));

  /* Offered back: recovering gives the same scene, unsaved. */
  activate ("win.undo", NULL);
  pl_window_offer_recovery (window);
  g_assert_nonnull (pl_window_get_dialog (window));
  pl_window_respond (window, "recover");
  g_autofree char *recovered = scene_bytes ();
  assert_same_text (recovered, bytes);
  g_assert_true (pl_document_get_dirty (doc ()));
  pl_document_discard_recovery ();
  g_assert_false (pl_document_find_recovery (&data, &len, &original, &when));
  g_free (data);
  g_clear_object (&original);
}

/* A picture of the whole window, kept as a test artifact. */
static void
test_screenshot (void)
{
  activate ("win.reset-view", NULL);
  next_frame ();
  g_autoptr (GdkTexture) tex = snapshot_widget (GTK_WIDGET (window));
  g_autofree char *path = g_build_filename (g_getenv ("G_TEST_BUILDDIR") ? g_getenv ("G_TEST_BUILDDIR") : ".",
                                            "portolan-window.png", NULL);
  g_assert_true (gdk_texture_save_to_png (tex, path));
  g_test_message ("window screenshot: %s", path);
  g_assert_cmpint (gdk_texture_get_width (tex), ==, gtk_widget_get_width (GTK_WIDGET (window)));
}

static void
make_private_dirs (void)
{
  tmp_dir = g_dir_make_tmp ("portolan-test-ui-XXXXXX", NULL);
  g_assert_nonnull (tmp_dir);
  const char *vars[] = { "XDG_STATE_HOME", "XDG_DATA_HOME", "XDG_CONFIG_HOME", "XDG_CACHE_HOME" };
  for (guint i = 0; i < G_N_ELEMENTS (vars); i++)
    {
      g_autofree char *dir = g_build_filename (tmp_dir, vars[i], NULL);
      g_mkdir_with_parents (dir, 0700);
      g_setenv (vars[i], dir, TRUE);
    }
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

int
main (int argc, char **argv)
{
  setlocale (LC_ALL, "C");
  gtk_disable_setlocale ();
  make_private_dirs ();
  g_test_init (&argc, &argv, NULL);
  if (!gtk_init_check ())
    {
      g_printerr ("test-ui: no display, skipping\n");
      remove_tree (tmp_dir);
      return 77;
    }

  app = pl_application_new ();
  g_application_set_flags (G_APPLICATION (app), G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE);
  g_assert_true (g_application_register (G_APPLICATION (app), NULL, NULL));
  g_application_activate (G_APPLICATION (app));
  GtkWindow *active = gtk_application_get_active_window (GTK_APPLICATION (app));
  g_assert_true (PL_IS_WINDOW (active));
  window = PL_WINDOW (active);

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

  gtk_window_destroy (GTK_WINDOW (window));
  g_free (initial_bytes);
  g_object_unref (app);
  remove_tree (tmp_dir);
  g_free (tmp_dir);
  return status;
}
