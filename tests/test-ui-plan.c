/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-ui-plan.c: the plan view, the statistics panel and teaching mode in
 * the running application (Xvfb in build-aux/test), driven through their
 * actions and, where libXtst is there, through real pointer and key events.
 * The tests run in order on one window. Exits 77 (skip) with no display. */
#define G_LOG_DOMAIN "test-ui-plan"
#include "config.h"

#include <math.h>
#include <string.h>
#include <gtk/gtk.h>

#include "ui-harness.h"
#include "test-util.h"
#include "pl-plan-view.h"
#include "pl-stats-panel.h"
#include "pl-teaching-panel.h"
#include "pl-catalog.h"
#include "pl-placement.h"
#include "pl-edit-opening.h"

static PlStatsPanel *stats (void) { return PL_STATS_PANEL (pl_ui_slot_child ("stats_slot")); }
static PlTeachingPanel *teaching (void) { return PL_TEACHING_PANEL (pl_ui_slot_child ("teaching_slot")); }

/* The plan view comes up beside the 3D view and shows the viewer's cell as
 * drawn. */
static void
test_startup (void)
{
  pl_ui_wait_for_plan ();
  pl_ui_next_plan_draw ();
  double us;
  const PlPlanFrame *f = pl_plan_view_get_last_frame (pl_ui_plan_view (), &us);
  g_assert_nonnull (f);
  g_assert_nonnull (f->view);
  g_assert_nonnull (f->set);
  g_assert_nonnull (f->trace);
  guint cells[8];
  guint n = pl_scene_locate (pl_ui_scene (), f->view->storey, pl_vec2 (f->view->eye.x, f->view->eye.y), cells, 8);
  g_assert_cmpuint (n, >, 0);
  g_assert_cmpint (pl_plan_cell_mark (f, cells[0]), ==, PL_PLAN_MARK_VISIBLE);
  g_test_message ("plan of %d×%d drawn in %.0f µs", gtk_widget_get_width (GTK_WIDGET (pl_ui_plan_view ())),
                  gtk_widget_get_height (GTK_WIDGET (pl_ui_plan_view ())), us);
}

/* What the widget shows is the painter's drawing of its last frame: away
 * from the controls, its pixels are those of the same frame painted into
 * an image. */
static void
test_pixels (void)
{
  pl_ui_next_plan_draw ();
  GtkWidget *w = GTK_WIDGET (pl_ui_plan_view ());
  int tw, th;
  g_autofree guchar *px = pl_ui_widget_pixels (w, &tw, &th);

  const PlPlanFrame *f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  cairo_surface_t *img = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, tw, th);
  cairo_t *cr = cairo_create (img);
  g_autoptr (PlPlanPainter) painter = pl_plan_painter_new ();
  pl_plan_painter_draw (painter, cr, pl_plan_view_get_transform (pl_ui_plan_view ()), f);
  cairo_destroy (cr);
  cairo_surface_flush (img);
  const guchar *ref = cairo_image_surface_get_data (img);
  int stride = cairo_image_surface_get_stride (img);
  /* Between the controls (top 60 px) and the legend (bottom 50 px). */
  guint differ = 0, total = 0;
  for (int y = 60; y < th - 50; y += 3)
    for (int x = 0; x < tw; x += 3, total++)
      for (int k = 0; k < 3; k++)
        if (abs (px[(gsize) y * tw * 4 + 4 * x + k] - ref[y * stride + 4 * x + k]) > 8)
          {
            differ++;
            break;
          }
  cairo_surface_destroy (img);
  g_test_message ("%u of %u sampled pixels differ", differ, total);
  g_assert_cmpuint (total, >, 1000);
  g_assert_cmpuint (differ, <=, total / 200);
}

/* Moving the viewer redraws the plan with the new eye. */
static void
test_live (void)
{
  pl_ui_next_plan_draw ();
  guint before = pl_plan_view_get_draw_count (pl_ui_plan_view ());
  g_assert_true (pl_gl_view_walk (pl_ui_gl_view (), 0.3, 0) || pl_gl_view_walk (pl_ui_gl_view (), -0.3, 0));
  pl_ui_wait_plan_draws (before + 1, 10, "the plan to follow the viewer");
  PlView v;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  const PlPlanFrame *f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  g_assert_cmpfloat_with_epsilon (f->view->eye.x, v.eye.x, 1e-9);
  g_assert_cmpfloat_with_epsilon (f->view->eye.y, v.eye.y, 1e-9);
}

/* The PVS overlay (Figure 6) asks for a PVS and, once there, colours cells
 * in the eye's PVS that the frustum culls; back to DV afterwards. */
static gboolean
pvs_ready (gpointer data)
{
  return pl_document_get_pvs (pl_ui_document ()) != NULL && !pl_document_is_computing_pvs (pl_ui_document ());
}

static void
test_overlay (void)
{
  g_assert_true (gtk_widget_activate_action (GTK_WIDGET (pl_ui_plan_view ()), "plan.overlay", "s", "pvs"));
  g_assert_cmpint (pl_plan_view_get_overlay (pl_ui_plan_view ()), ==, PL_PLAN_OVERLAY_PVS);
  pl_ui_iterate_until (pvs_ready, NULL, 120, "the PVS");
  /* Look back down the length of the building so the frustum leaves part of the PVS out. */
  PlView v;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  pl_gl_view_set_camera (pl_ui_gl_view (), v.eye, v.yaw + G_PI, 0);
  pl_ui_next_plan_draw ();
  const PlPlanFrame *f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  g_assert_cmpint (f->overlay, ==, PL_PLAN_OVERLAY_PVS);
  g_assert_cmpint (f->set->method, ==, PL_CULL_PVS_VFC);
  g_assert_nonnull (f->pvs_cells);
  guint marks[4] = { 0 };
  for (guint c = 0; c < pl_ui_scene ()->cells.n; c++)
    marks[pl_plan_cell_mark (f, c)]++;
  g_test_message ("PVS overlay: %u drawn, %u in the PVS only, %u culled", marks[PL_PLAN_MARK_VISIBLE],
                  marks[PL_PLAN_MARK_PVS], marks[PL_PLAN_MARK_CULLED]);
  g_assert_cmpuint (marks[PL_PLAN_MARK_VISIBLE], >, 0);
  g_assert_cmpuint (marks[PL_PLAN_MARK_PVS] + marks[PL_PLAN_MARK_CULLED], >, 0);
  g_assert_true (gtk_widget_activate_action (GTK_WIDGET (pl_ui_plan_view ()), "plan.overlay", "s", "dv"));
  pl_ui_next_plan_draw ();
  f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  g_assert_cmpint (f->overlay, ==, PL_PLAN_OVERLAY_DV);
  g_assert_cmpint (f->set->method, ==, PL_CULL_DV_OBJECT);
}

/* Zoom keeps the point under the pointer; fit brings the whole storey back. */
static void
test_zoom (void)
{
  GtkWidget *w = GTK_WIDGET (pl_ui_plan_view ());
  const PlPlanTransform *t = pl_plan_view_get_transform (pl_ui_plan_view ());
  double fitted = t->scale;
  g_assert_true (gtk_widget_activate_action (w, "plan.zoom-in", NULL));
  g_assert_cmpfloat (t->scale, >, fitted * 1.2);
  g_assert_true (gtk_widget_activate_action (w, "plan.fit", NULL));
  g_assert_cmpfloat_with_epsilon (t->scale, fitted, fitted * 1e-9);
  PlBox2 box, shown;
  pl_plan_storey_bounds (pl_ui_scene (), pl_plan_view_get_storey (pl_ui_plan_view ()), &box);
  pl_plan_transform_world_box (t, &shown);
  g_assert_cmpfloat (shown.min.x, <=, box.min.x);
  g_assert_cmpfloat (shown.max.x, >=, box.max.x);
  g_assert_cmpfloat (shown.min.y, <=, box.min.y);
  g_assert_cmpfloat (shown.max.y, >=, box.max.y);
}

/* ---- real input ---- */

#ifdef PL_HAVE_XTEST
static PlVec2
screen_of (PlVec2 world)
{
  return pl_plan_transform_to_screen (pl_plan_view_get_transform (pl_ui_plan_view ()), world);
}

static gboolean
inside_plan (PlVec2 s)
{
  GtkWidget *w = GTK_WIDGET (pl_ui_plan_view ());
  return s.x > 10 && s.y > 60 && s.x < gtk_widget_get_width (w) - 10 && s.y < gtk_widget_get_height (w) - 50;
}

/* Brings world point p to the middle of the plan by dragging with the middle
 * button, then zooms in (around the middle) until 1 m is at least `px`
 * pixels. */
static void
zoom_on (PlVec2 p, double px)
{
  PlPlanView *pv = pl_ui_plan_view ();
  g_assert_true (gtk_widget_activate_action (GTK_WIDGET (pv), "plan.fit", NULL));
  const PlPlanTransform *t = pl_plan_view_get_transform (pv);
  PlVec2 s = screen_of (p);
  g_assert_true (inside_plan (s));
  double cx = gtk_widget_get_width (GTK_WIDGET (pv)) / 2.0, cy = gtk_widget_get_height (GTK_WIDGET (pv)) / 2.0;
  pl_ui_pointer_to (GTK_WIDGET (pl_ui_plan_view ()), s.x, s.y);
  pl_ui_settle (0.05);
  pl_ui_button (2, TRUE);
  pl_ui_settle (0.05);
  for (int i = 1; i <= 8; i++)
    {
      pl_ui_pointer_to (GTK_WIDGET (pl_ui_plan_view ()), s.x + (cx - s.x) * i / 8, s.y + (cy - s.y) * i / 8);
      pl_ui_settle (0.02);
    }
  pl_ui_button (2, FALSE);
  pl_ui_settle (0.1);
  /* The pan follows the pointer to within the rounding of root coordinates. */
  PlVec2 now = screen_of (p);
  g_assert_cmpfloat (fabs (now.x - cx), <, 8);
  g_assert_cmpfloat (fabs (now.y - cy), <, 8);
  while (t->scale < px)
    g_assert_true (gtk_widget_activate_action (GTK_WIDGET (pv), "plan.zoom-in", NULL));
  g_assert_true (inside_plan (screen_of (p)));
}

/* A click on a door in the plan opens or closes it (one undo step). */
static void
test_click_door (void)
{
  PL_UI_REQUIRE_INPUT ();
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  gint door = -1;
  PlVec2 a, b;
  for (guint o = 0; o < pl_ui_scene ()->openings.n && door < 0; o++)
    if (pl_ui_scene ()->openings.v[o].kind == PL_OPENING_DOOR &&
        pl_ui_scene ()->walls.v[pl_ui_scene ()->openings.v[o].wall].storey == storey)
      door = (gint) o;
  g_assert_cmpint (door, >=, 0);
  pl_scene_opening_segment (pl_ui_scene (), (guint) door, &a, &b);
  PlVec2 mid = pl_vec2_lerp (a, b, 0.5);
  zoom_on (mid, 40);
  PlVec2 s = screen_of (mid);
  g_assert_true (inside_plan (s));
  gboolean was_open = pl_ui_scene ()->openings.v[door].open;
  guint depth = pl_document_can_undo (pl_ui_document ());
  pl_ui_pointer_to (GTK_WIDGET (pl_ui_plan_view ()), s.x, s.y);
  pl_ui_settle (0.05);
  pl_ui_click (1, 1);
  pl_ui_wait_opening ((guint) door, !was_open, 10, "the click to toggle the door");
  g_assert_true (pl_document_can_undo (pl_ui_document ()));
  pl_ui_activate ("win.undo", NULL);
  g_assert_cmpint (pl_ui_scene ()->openings.v[door].open, ==, was_open);
  g_assert_cmpint (pl_document_can_undo (pl_ui_document ()), ==, depth);
  pl_ui_settle (0.3);   /* past the double-click time */
}

/* A piece on the floor with room around it, away from walls. */
static gint
free_standing_object (guint storey)
{
  PlScene *s = pl_ui_scene ();
  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      const PlFurnitureType *t = pl_catalog_get (s->catalog, o->type);
      if (o->storey != storey || o->position.z > pl_scene_floor_z (s, storey) + 0.01 || o->radius > 0.5 ||
          g_strcmp0 (t->name, "staircase") == 0)
        continue;
      PlObjectList deps = { 0 };
      pl_placement_dependents (s, i, &deps);
      guint n_deps = deps.n;
      PL_ARRAY_CLEAR (deps);
      if (n_deps > 0)
        continue;
      /* Half a metre to the east must be free. */
      PlPlacementPiece piece = { o->type, storey, pl_vec2 (o->position.x + 0.5, o->position.y), o->yaw, o->scale };
      PlBitset ignore;
      pl_bitset_init (&ignore, s->objects.n);
      pl_bitset_set (&ignore, i);
      double z = pl_placement_rest_z (s, &piece, &ignore, NULL);
      gboolean hits = pl_placement_collides (s, &piece, z, &ignore, NULL);
      pl_bitset_clear (&ignore);
      /* And it can turn by a press of R (15°) either way. */
      PlPoseArray poses = { 0 };
      gboolean turns = pl_placement_rotate (s, i, G_PI / 12, &poses, NULL) &&
                       pl_placement_rotate (s, i, -G_PI / 12, &poses, NULL);
      PL_ARRAY_CLEAR (poses);
      if (!hits && turns)
        return (gint) i;
    }
  return -1;
}

/* Dragging furniture in the plan moves it through placement, as one undo
 * step; undo puts it back exactly. */
static void
test_drag_object (void)
{
  PL_UI_REQUIRE_INPUT ();
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  gint object = free_standing_object (storey);
  g_assert_cmpint (object, >=, 0);
  PlVec3 start = pl_ui_scene ()->objects.v[object].position;
  PlVec2 c = pl_vec2 (start.x, start.y);
  zoom_on (c, 60);
  gboolean could_undo = pl_document_can_undo (pl_ui_document ());
  PlVec2 s = screen_of (c);
  double step = 0.5 * pl_plan_view_get_transform (pl_ui_plan_view ())->scale / 10;
  pl_ui_pointer_to (GTK_WIDGET (pl_ui_plan_view ()), s.x, s.y);
  pl_ui_settle (0.05);
  pl_ui_button (1, TRUE);
  pl_ui_settle (0.05);
  for (int i = 1; i <= 10; i++)
    {
      pl_ui_pointer_to (GTK_WIDGET (pl_ui_plan_view ()), s.x + step * i, s.y);
      pl_ui_settle (0.03);
    }
  pl_ui_button (1, FALSE);
  pl_ui_settle (0.2);
  PlVec3 end = pl_ui_scene ()->objects.v[object].position;
  g_test_message ("object %d dragged from (%.3f, %.3f) to (%.3f, %.3f)", object, start.x, start.y, end.x, end.y);
  g_assert_cmpfloat (end.x - start.x, >, 0.3);
  g_assert_cmpfloat (fabs (end.y - start.y), <, 0.05);
  g_assert_cmpint (pl_document_get_selected (pl_ui_document ()), ==, object);
  /* One step, whatever the number of motion events. */
  pl_ui_activate ("win.undo", NULL);
  PlVec3 back = pl_ui_scene ()->objects.v[object].position;
  g_assert_cmpfloat (back.x, ==, start.x);
  g_assert_cmpfloat (back.y, ==, start.y);
  g_assert_cmpint (pl_document_can_undo (pl_ui_document ()), ==, could_undo);
}

/* With the door tool a click on a wall cuts a door there (win.cut-opening). */
static void
test_cut_door (void)
{
  PL_UI_REQUIRE_INPUT ();
  PlScene *s = pl_ui_scene ();
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  PlOpeningSpec spec;
  pl_opening_spec_init (&spec, PL_OPENING_DOOR);
  PlVec2 where = { 0, 0 };
  gboolean found = FALSE;
  for (guint w = 0; w < s->walls.n && !found; w++)
    {
      const PlWall *wall = &s->walls.v[w];
      if (wall->storey != storey)
        continue;
      for (double t = 0.25; t < 0.8 && !found; t += 0.25)
        {
          PlOpeningCut cut;
          where = pl_vec2_lerp (wall->a, wall->b, t);
          found = pl_edit_opening_plan (s, storey, where, &spec, 0.05, &cut, NULL) && cut.cells[0] >= 0 &&
                  cut.cells[1] >= 0;
        }
    }
  g_assert_true (found);
  zoom_on (where, 40);
  guint openings = s->openings.n, portals = s->portals.n;
  pl_ui_activate ("win.tool", g_variant_new_string ("door"));
  PlVec2 p = screen_of (where);
  pl_ui_pointer_to (GTK_WIDGET (pl_ui_plan_view ()), p.x, p.y);
  pl_ui_settle (0.05);
  pl_ui_click (1, 1);
  pl_ui_settle (0.3);
  pl_ui_activate ("win.tool", g_variant_new_string ("select"));
  g_assert_cmpuint (pl_ui_scene ()->openings.n, ==, openings + 1);
  g_assert_cmpuint (pl_ui_scene ()->portals.n, ==, portals + 1);
  pl_ui_activate ("win.undo", NULL);
  g_assert_cmpuint (pl_ui_scene ()->openings.n, ==, openings);
  g_assert_true (gtk_widget_activate_action (GTK_WIDGET (pl_ui_plan_view ()), "plan.fit", NULL));
}

/* R turns the selection and Delete deletes it, with the plan focused. */
static void
test_keys (void)
{
  PL_UI_REQUIRE_INPUT ();
  guint storey = pl_plan_view_get_storey (pl_ui_plan_view ());
  gint object = free_standing_object (storey);
  g_assert_cmpint (object, >=, 0);
  guint n = pl_ui_scene ()->objects.n;
  double yaw = pl_ui_scene ()->objects.v[object].yaw;
  pl_document_set_selected (pl_ui_document (), object);
  gtk_widget_grab_focus (GTK_WIDGET (pl_ui_plan_view ()));
  pl_ui_settle (0.05);
  pl_ui_key_tap (GDK_KEY_r);
  pl_ui_settle (0.2);
  g_assert_cmpfloat (fabs (remainder (pl_ui_scene ()->objects.v[object].yaw - yaw, 2 * G_PI)), >, 0.1);
  pl_ui_key_tap (GDK_KEY_Delete);
  pl_ui_settle (0.2);
  g_assert_cmpuint (pl_ui_scene ()->objects.n, ==, n - 1);
  pl_ui_activate ("win.undo", NULL);
  pl_ui_activate ("win.undo", NULL);
  g_assert_cmpuint (pl_ui_scene ()->objects.n, ==, n);
  g_assert_cmpfloat (pl_ui_scene ()->objects.v[object].yaw, ==, yaw);
  g_assert_true (gtk_widget_activate_action (GTK_WIDGET (pl_ui_plan_view ()), "plan.fit", NULL));
}
#endif

/* Teaching mode: capture, step on and back; the plan highlights the step. */
static void
test_teaching (void)
{
  pl_gl_view_reset_camera (pl_ui_gl_view ());
  pl_ui_next_gl_frame ();
  pl_ui_activate ("win.trace-capture", NULL);
  const PlDvTrace *trace = pl_teaching_panel_get_trace (teaching ());
  g_assert_nonnull (trace);
  guint n = pl_dv_trace_n_steps (trace);
  g_test_message ("the captured frame has %u steps", n);
  g_assert_cmpuint (n, >, 2);
  g_assert_cmpint (pl_teaching_panel_get_step (teaching ()), ==, 0);
  pl_ui_activate ("win.trace-next", NULL);
  pl_ui_activate ("win.trace-next", NULL);
  g_assert_cmpint (pl_teaching_panel_get_step (teaching ()), ==, 2);
  pl_ui_next_plan_draw ();
  const PlPlanFrame *f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  g_assert_true (f->trace == trace);
  g_assert_cmpint (f->highlight_step, ==, 2);
  const char *text = pl_teaching_panel_get_description (teaching ());
  g_test_message ("step 3: %s", text);
  const PlDvStep *st = pl_dv_trace_get_step (trace, 2);
  g_assert_nonnull (strstr (text, pl_ui_scene ()->cells.v[st->cell].name));
  pl_ui_activate ("win.trace-prev", NULL);
  g_assert_cmpint (pl_teaching_panel_get_step (teaching ()), ==, 1);
  /* At the last step there is no next. */
  pl_teaching_panel_set_step (teaching (), n - 1);
  g_assert_false (g_action_group_get_action_enabled (G_ACTION_GROUP (pl_ui_window ()), "trace-next"));
  g_assert_true (g_action_group_get_action_enabled (G_ACTION_GROUP (pl_ui_window ()), "trace-prev"));
  /* An edit re-records the same frame. */
  gint door = -1;
  for (guint o = 0; o < pl_ui_scene ()->openings.n && door < 0; o++)
    if (pl_ui_scene ()->openings.v[o].kind == PL_OPENING_DOOR)
      door = (gint) o;
  pl_ui_activate ("win.toggle-door", g_variant_new_uint32 ((guint) door));
  g_assert_nonnull (pl_teaching_panel_get_trace (teaching ()));
  pl_ui_activate ("win.undo", NULL);
  pl_ui_activate ("win.trace-release", NULL);
  g_assert_null (pl_teaching_panel_get_trace (teaching ()));
  pl_ui_next_plan_draw ();
  f = pl_plan_view_get_last_frame (pl_ui_plan_view (), NULL);
  g_assert_cmpint (f->highlight_step, ==, -1);
  g_assert_false (g_action_group_get_action_enabled (G_ACTION_GROUP (pl_ui_window ()), "trace-next"));
}

static gboolean
recorded (gpointer data)
{
  return pl_stats_log_length (pl_stats_panel_get_recording (stats ())) >= GPOINTER_TO_UINT (data);
}

/* Both columns describe the frame the 3D view drew; playing the tour
 * records its frames, which export as CSV. */
static void
test_stats (void)
{
  pl_ui_next_gl_frame ();
  const PlStatsRecord *r = pl_stats_log_last (pl_stats_panel_get_history (stats ()));
  g_assert_nonnull (r);
  const PlGlFrame *frame = pl_gl_view_get_last_frame (pl_ui_gl_view ());
  g_assert_cmpint (r->method, ==, frame->method);
  g_assert_cmpint (r->dv_method, ==, PL_CULL_DV_OBJECT);
  g_assert_cmpuint (r->dv.objects_accepted, ==, frame->cull.objects_accepted);
  g_assert_cmpuint (r->dv.cells_visited, ==, frame->cull.cells_visited);
  /* The PVS column is PVS + VFC on the same view. */
  PlView v;
  pl_gl_view_get_view (pl_ui_gl_view (), &v);
  PlVisibleSet set;
  pl_visible_set_init (&set, pl_ui_scene ());
  pl_culler_run (pl_document_get_culler (pl_ui_document ()), PL_CULL_PVS_VFC, &v, &set, NULL);
  g_assert_cmpuint (r->pvs.objects_accepted, ==, set.stats.objects_accepted);
  g_assert_cmpuint (r->pvs.triangles_drawn, ==, set.stats.triangles_drawn);
  pl_visible_set_clear (&set);
  g_assert_cmpint (r->pvs_state, ==,
                   pl_document_pvs_is_stale (pl_ui_document ()) ? PL_STATS_PVS_STALE : PL_STATS_PVS_CURRENT);
  g_assert_false (g_action_group_get_action_enabled (G_ACTION_GROUP (pl_ui_window ()), "export-stats"));

  pl_ui_activate ("win.play", NULL);   /* toggles: play */
  g_assert_true (pl_gl_view_get_playing (pl_ui_gl_view ()));
  pl_ui_iterate_until (recorded, GUINT_TO_POINTER (20), 60, "20 tour frames");
  pl_ui_activate ("win.play", NULL);   /* pause */
  g_assert_false (pl_gl_view_get_playing (pl_ui_gl_view ()));
  const PlStatsLog *rec = pl_stats_panel_get_recording (stats ());
  guint n = pl_stats_log_length (rec);
  g_assert_cmpint (pl_stats_log_get (rec, 0)->tour_frame, >=, 0);
  g_assert_cmpint (pl_stats_log_last (rec)->tour_frame, >=, pl_stats_log_get (rec, 0)->tour_frame);
  pl_ui_settle (0.3);
  g_assert_true (g_action_group_get_action_enabled (G_ACTION_GROUP (pl_ui_window ()), "export-stats"));

  g_autofree char *path = g_build_filename (pl_ui_tmp_dir (), "tour-stats.csv", NULL);
  g_autoptr (GFile) file = g_file_new_for_path (path);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_stats_panel_export (stats (), file, &error));
  g_assert_no_error (error);
  g_autofree char *csv = NULL;
  g_assert_true (g_file_get_contents (path, &csv, NULL, NULL));
  g_assert_true (g_str_has_prefix (csv, pl_stats_log_csv_header ()));
  g_assert_cmpuint (test_util_count_lines (csv), ==, n + 1);
  pl_gl_view_reset_camera (pl_ui_gl_view ());
}

/* The plan as a test artifact beside the window's screenshot. */
static void
test_screenshot (void)
{
  pl_ui_next_plan_draw ();
  g_autofree char *path = pl_ui_save_screenshot (GTK_WIDGET (pl_ui_plan_view ()), "portolan-plan.png");
  g_test_message ("plan screenshot: %s", path);
}

int
main (int argc, char **argv)
{
  if (!pl_ui_harness_init (&argc, &argv, "test-ui-plan"))
    return PL_UI_HARNESS_SKIP;
  pl_ui_harness_start ();

  g_test_add_func ("/ui-plan/startup", test_startup);
  g_test_add_func ("/ui-plan/pixels", test_pixels);
  g_test_add_func ("/ui-plan/live", test_live);
  g_test_add_func ("/ui-plan/overlay", test_overlay);
  g_test_add_func ("/ui-plan/zoom", test_zoom);
#ifdef PL_HAVE_XTEST
  g_test_add_func ("/ui-plan/click-door", test_click_door);
  g_test_add_func ("/ui-plan/drag-object", test_drag_object);
  g_test_add_func ("/ui-plan/cut-door", test_cut_door);
  g_test_add_func ("/ui-plan/keys", test_keys);
#endif
  g_test_add_func ("/ui-plan/teaching", test_teaching);
  g_test_add_func ("/ui-plan/stats", test_stats);
  g_test_add_func ("/ui-plan/screenshot", test_screenshot);
  return pl_ui_harness_finish (g_test_run ());
}
