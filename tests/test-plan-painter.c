/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-plan-painter: the plan painter drawn headless into cairo image
 * surfaces, checked pixel by pixel; the view transform; picking. */
#define G_LOG_DOMAIN "test-plan-painter"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-plan-painter.h"
#include "pl-catalog.h"
#include "pl-scene-io.h"
#include "pl-wedge.h"

#define W 640
#define H 440

/* Three rooms in a row, A | B | C, and D north of A:
 *   A–B: an open door (offset 1.5, width 1, hinged at its south jamb, swinging into A);
 *   B–C: a closed door; A–D: a solid wall. A plant in B and one in D. */
typedef struct {
  PlScene *scene;
  PlModel *model;
  guint    a, b, c, d;
  guint    door_ab, door_bc;
  guint    plant_b, plant_d;
} Fixture;

static guint
rect (PlScene *s, const char *name, double x0, double y0, double x1, double y1)
{
  const PlVec2 p[4] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  return pl_scene_add_cell (s, name, PL_CELL_ROOM, 0, p, 4);
}

static guint
door (PlScene *s, PlVec2 a, PlVec2 b, gboolean open, guint c0, guint c1)
{
  guint wall = pl_scene_add_wall (s, 0, a, b, 0.1, 3);
  PlOpening op = { PL_OPENING_DOOR, wall, 1.5, 1.0, 0, 2.1, open, PL_HINGE_START, 1 };
  guint o = pl_scene_add_opening (s, &op);
  PlVec2 pa, pb;
  pl_scene_opening_segment (s, o, &pa, &pb);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, c0, c1, pa, pb, (gint) o);
  return o;
}

static void
fixture_init (Fixture *f)
{
  PlScene *s = f->scene = pl_scene_new (NULL);
  pl_scene_add_storey (s, "ground", 0, 3);
  f->a = rect (s, "A", 0, 0, 4, 4);
  f->b = rect (s, "B", 4, 0, 8, 4);
  f->c = rect (s, "C", 8, 0, 12, 4);
  f->d = rect (s, "D", 0, 4, 4, 8);
  f->door_ab = door (s, pl_vec2 (4, 0), pl_vec2 (4, 4), TRUE, f->a, f->b);
  f->door_bc = door (s, pl_vec2 (8, 0), pl_vec2 (8, 4), FALSE, f->b, f->c);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 4), pl_vec2 (4, 4), 0.1, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 0), pl_vec2 (12, 0), 0.2, 3);
  guint plant;
  g_assert_true (pl_catalog_lookup (s->catalog, "plant", &plant));
  f->plant_b = pl_scene_add_object (s, plant, 0, pl_vec3 (6, 2, 0), 0, pl_vec3 (1, 1, 1));
  f->plant_d = pl_scene_add_object (s, plant, 0, pl_vec3 (2, 6, 0), 0, pl_vec3 (1, 1, 1));
  pl_scene_finish (s);
  f->model = pl_model_build (s);
}

static void
fixture_clear (Fixture *f)
{
  pl_model_free (f->model);
  pl_scene_free (f->scene);
}

/* The eye in A at (1, 2) looking east with a 60° field of view. */
static PlView
east_view (void)
{
  PlView v = { pl_vec3 (1, 2, 1.6), 0, 0, G_PI / 3, 1.5, 0.05, 100, 0 };
  return v;
}

typedef struct {
  cairo_surface_t *surface;
  PlPlanTransform  t;
} Canvas;

/* 40 px per metre: the world x 0..16, y -2.5..8.5 on a 640 × 440 image. */
static void
canvas_init (Canvas *cv)
{
  cv->surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, W, H);
  pl_plan_transform_init (&cv->t, W, H);
  cv->t.scale = 40;
  cv->t.center = pl_vec2 (8, 3);
}

static void
canvas_draw (Canvas *cv, PlPlanPainter *p, const PlPlanFrame *frame)
{
  cairo_t *cr = cairo_create (cv->surface);
  pl_plan_painter_draw (p, cr, &cv->t, frame);
  g_assert_cmpint (cairo_status (cr), ==, CAIRO_STATUS_SUCCESS);
  cairo_destroy (cr);
  cairo_surface_flush (cv->surface);
}

/* The colour at world point q, as 0..255 components. */
static void
pixel_at (Canvas *cv, PlVec2 q, int rgb[3])
{
  PlVec2 s = pl_plan_transform_to_screen (&cv->t, q);
  int x = (int) floor (s.x), y = (int) floor (s.y);
  g_assert_true (x >= 0 && x < W && y >= 0 && y < H);
  const guint8 *data = cairo_image_surface_get_data (cv->surface);
  guint32 px = *(const guint32 *) (data + y * cairo_image_surface_get_stride (cv->surface) + 4 * x);
  rgb[0] = (px >> 16) & 0xff;
  rgb[1] = (px >> 8) & 0xff;
  rgb[2] = px & 0xff;
}

static void
assert_color (Canvas *cv, PlVec2 q, const PlRgba *c)
{
  int rgb[3];
  pixel_at (cv, q, rgb);
  const double want[3] = { c->r * 255, c->g * 255, c->b * 255 };
  for (int k = 0; k < 3; k++)
    if (fabs (rgb[k] - want[k]) > 2)
      g_error ("pixel at (%g, %g) is #%02x%02x%02x, expected #%02x%02x%02x", q.x, q.y, rgb[0], rgb[1], rgb[2],
               (int) round (want[0]), (int) round (want[1]), (int) round (want[2]));
}

static PlRgba
over (const PlRgba *top, const PlRgba *under)
{
  PlRgba c = { top->r * top->a + under->r * (1 - top->a), top->g * top->a + under->g * (1 - top->a),
               top->b * top->a + under->b * (1 - top->a), 1 };
  return c;
}

static void
run_dv (Fixture *f, const PlView *view, PlVisibleSet *set, PlDvTrace *trace)
{
  g_autoptr (PlCuller) culler = pl_culler_new (f->scene, f->model);
  pl_visible_set_init (set, f->scene);
  g_assert_true (pl_culler_run (culler, PL_CULL_DV_OBJECT, view, set, trace));
}

/* A visited cell has the visible colour at its centre, a culled one the
 * culled colour, one in the PVS only the PVS colour; furniture likewise. */
static void
test_cell_colors (void)
{
  Fixture f;
  fixture_init (&f);
  PlView view = east_view ();
  PlVisibleSet set;
  run_dv (&f, &view, &set, NULL);
  g_assert_true (pl_bitset_get (&set.cells, f.b));
  g_assert_false (pl_bitset_get (&set.cells, f.c));

  PlBitset pvs_cells, pvs_objects;
  pl_bitset_init (&pvs_cells, f.scene->cells.n);
  pl_bitset_init (&pvs_objects, f.scene->objects.n);
  pl_bitset_set (&pvs_cells, f.d);
  pl_bitset_set (&pvs_objects, f.plant_d);

  g_autoptr (PlPlanPainter) p = pl_plan_painter_new ();
  const PlPlanStyle *st = pl_plan_painter_get_style (p);
  Canvas cv;
  canvas_init (&cv);
  PlPlanFrame frame;
  pl_plan_frame_init (&frame, f.scene, 0);
  frame.set = &set;
  frame.show = 0;

  const struct { const PlBitset *cells, *objects; PlPlanMark d_mark; } cases[] = {
    { NULL, NULL, PL_PLAN_MARK_CULLED },
    { &pvs_cells, &pvs_objects, PL_PLAN_MARK_PVS },
  };
  for (guint k = 0; k < G_N_ELEMENTS (cases); k++)
    {
      frame.pvs_cells = cases[k].cells;
      frame.pvs_objects = cases[k].objects;
      canvas_draw (&cv, p, &frame);
      g_assert_cmpint (pl_plan_cell_mark (&frame, f.a), ==, PL_PLAN_MARK_VISIBLE);
      g_assert_cmpint (pl_plan_cell_mark (&frame, f.c), ==, PL_PLAN_MARK_CULLED);
      g_assert_cmpint (pl_plan_cell_mark (&frame, f.d), ==, cases[k].d_mark);
      assert_color (&cv, pl_vec2 (2, 1), &st->cell_visible);
      assert_color (&cv, pl_vec2 (7, 3), &st->cell_visible);
      assert_color (&cv, pl_vec2 (10, 2), &st->cell_culled);
      assert_color (&cv, pl_vec2 (1, 7), k == 0 ? &st->cell_culled : &st->cell_pvs);
      /* Furniture: the plant in B is seen through the open door. */
      g_assert_cmpint (pl_plan_object_mark (&frame, f.plant_b), ==, PL_PLAN_MARK_VISIBLE);
      assert_color (&cv, pl_vec2 (6, 2), &st->object_visible);
      assert_color (&cv, pl_vec2 (2, 6), k == 0 ? &st->object_culled : &st->object_pvs);
      /* Outside every cell. */
      assert_color (&cv, pl_vec2 (14, 2), &st->background);
    }

  /* Without a culling result everything is neutral. */
  frame.set = NULL;
  canvas_draw (&cv, p, &frame);
  assert_color (&cv, pl_vec2 (10, 2), &st->cell_neutral);
  g_assert_cmpint (pl_plan_object_mark (&frame, f.plant_b), ==, PL_PLAN_MARK_NEUTRAL);

  pl_bitset_clear (&pvs_cells);
  pl_bitset_clear (&pvs_objects);
  cairo_surface_destroy (cv.surface);
  pl_visible_set_clear (&set);
  fixture_clear (&f);
}

/* The DV sectors tint what lies inside the narrowed wedges and nothing
 * else; the PVS overlay tints the whole frustum instead. */
static void
test_wedge_tint (void)
{
  Fixture f;
  fixture_init (&f);
  PlView view = east_view ();
  PlVisibleSet set;
  g_autoptr (PlDvTrace) trace = pl_dv_trace_new ();
  run_dv (&f, &view, &set, trace);
  g_assert_cmpuint (pl_dv_trace_n_steps (trace), >=, 2);

  g_autoptr (PlPlanPainter) p = pl_plan_painter_new ();
  const PlPlanStyle *st = pl_plan_painter_get_style (p);
  Canvas cv;
  canvas_init (&cv);
  PlPlanFrame frame;
  pl_plan_frame_init (&frame, f.scene, 0);
  frame.set = &set;
  frame.trace = trace;
  frame.show = PL_PLAN_SHOW_WEDGES;
  canvas_draw (&cv, p, &frame);

  PlRgba tinted = over (&st->wedge, &st->cell_visible);
  assert_color (&cv, pl_vec2 (2.5, 2.1), &tinted);        /* in A, in the view wedge */
  assert_color (&cv, pl_vec2 (1.2, 3.6), &st->cell_visible);   /* in A, behind the wedge's left bound */
  assert_color (&cv, pl_vec2 (5.0, 2.05), &tinted);       /* in B, through the door */
  assert_color (&cv, pl_vec2 (7.5, 3.8), &st->cell_visible);   /* in B, outside the narrowed wedge */

  /* Figure 6: the frustum over everything in view, the culled cell C too. */
  frame.overlay = PL_PLAN_OVERLAY_PVS;
  frame.view = &view;
  canvas_draw (&cv, p, &frame);
  PlRgba fr = over (&st->frustum, &st->cell_culled);
  assert_color (&cv, pl_vec2 (10, 2), &fr);
  PlRgba fr_b = over (&st->frustum, &st->cell_visible);
  assert_color (&cv, pl_vec2 (7.5, 3.8), &fr_b);             /* in B, outside DV's wedge but in the frustum */
  assert_color (&cv, pl_vec2 (1.2, 3.6), &st->cell_visible); /* outside the frustum */

  cairo_surface_destroy (cv.surface);
  pl_visible_set_clear (&set);
  fixture_clear (&f);
}

/* The darkest of the 3 × 3 pixels around world point q (sum of components). */
static int
darkest_near (Canvas *cv, PlVec2 q)
{
  int best = 3 * 255;
  for (int dy = -1; dy <= 1; dy++)
    for (int dx = -1; dx <= 1; dx++)
      {
        int rgb[3];
        pixel_at (cv, pl_vec2 (q.x + dx / cv->t.scale, q.y + dy / cv->t.scale), rgb);
        best = MIN (best, rgb[0] + rgb[1] + rgb[2]);
      }
  return best;
}

/* An open door's swing arc is drawn; closing the door removes the arc and
 * puts the leaf in the wall line. */
static void
test_door_arc (void)
{
  Fixture f;
  fixture_init (&f);
  g_autoptr (PlPlanPainter) p = pl_plan_painter_new ();
  const PlPlanStyle *st = pl_plan_painter_get_style (p);
  Canvas cv;
  canvas_init (&cv);
  PlPlanFrame frame;
  pl_plan_frame_init (&frame, f.scene, 0);
  frame.show = 0;

  PlVec2 h, free_end, closed_end;
  g_assert_true (pl_plan_door_leaf (f.scene, f.door_ab, &h, &free_end, &closed_end));
  g_assert_cmpfloat_with_epsilon (h.x, 3.95, 1e-9);
  g_assert_cmpfloat_with_epsilon (h.y, 1.5, 1e-9);
  g_assert_cmpfloat_with_epsilon (free_end.x, 2.95, 1e-9);   /* swung 90° into A */
  g_assert_cmpfloat_with_epsilon (closed_end.y, 2.5, 1e-9);
  PlVec2 on_arc = pl_vec2 (h.x - cos (G_PI / 4), h.y + sin (G_PI / 4));
  PlVec2 mid_leaf_open = pl_vec2_lerp (h, free_end, 0.5);
  PlVec2 mid_leaf_closed = pl_vec2_lerp (h, closed_end, 0.5);
  int neutral = (int) round ((st->cell_neutral.r + st->cell_neutral.g + st->cell_neutral.b) * 255);

  canvas_draw (&cv, p, &frame);
  g_assert_cmpint (darkest_near (&cv, on_arc), <, neutral - 60);
  g_assert_cmpint (darkest_near (&cv, mid_leaf_open), <, neutral - 200);
  /* The doorway itself is clear of wall. */
  g_assert_cmpint (darkest_near (&cv, pl_vec2 (4.06, 2.3)), >, neutral - 60);

  g_assert_true (pl_scene_set_door_open (f.scene, f.door_ab, FALSE));
  canvas_draw (&cv, p, &frame);
  g_assert_cmpint (darkest_near (&cv, on_arc), >=, neutral - 3);
  g_assert_cmpint (darkest_near (&cv, mid_leaf_open), >=, neutral - 3);
  /* The closed leaf is in the closed-door colour. */
  int rgb[3];
  pixel_at (&cv, mid_leaf_closed, rgb);
  g_assert_cmpint (abs (rgb[0] - (int) round (st->door_closed.r * 255)), <=, 40);
  g_assert_cmpint (rgb[1], <, 120);

  cairo_surface_destroy (cv.surface);
  fixture_clear (&f);
}

/* A highlighted step draws its portal sequence thick in the highlight colour. */
static void
test_highlight (void)
{
  Fixture f;
  fixture_init (&f);
  PlView view = east_view ();
  PlVisibleSet set;
  g_autoptr (PlDvTrace) trace = pl_dv_trace_new ();
  run_dv (&f, &view, &set, trace);
  gint step_b = -1;
  for (guint i = 0; i < pl_dv_trace_n_steps (trace); i++)
    if (pl_dv_trace_get_step (trace, i)->cell == f.b)
      step_b = (gint) i;
  g_assert_cmpint (step_b, >=, 0);

  g_autoptr (PlPlanPainter) p = pl_plan_painter_new ();
  const PlPlanStyle *st = pl_plan_painter_get_style (p);
  Canvas cv;
  canvas_init (&cv);
  PlPlanFrame frame;
  pl_plan_frame_init (&frame, f.scene, 0);
  frame.set = &set;
  frame.trace = trace;
  frame.show = 0;
  canvas_draw (&cv, p, &frame);
  int before[3];
  pixel_at (&cv, pl_vec2 (4, 2.2), before);
  frame.highlight_step = step_b;
  canvas_draw (&cv, p, &frame);
  assert_color (&cv, pl_vec2 (4, 2.2), &st->highlight);
  g_assert_false (before[0] == (int) round (st->highlight.r * 255) && before[1] == (int) round (st->highlight.g * 255));

  cairo_surface_destroy (cv.surface);
  pl_visible_set_clear (&set);
  fixture_clear (&f);
}

/* Screen → world → screen and world → screen → world are the identity;
 * zooming keeps the anchor; fitting puts the box inside the viewport. */
static void
test_transform (void)
{
  const struct { double cx, cy, scale, w, h; } cases[] = {
    { 0, 0, 20, 800, 600 }, { 1e6, -1e6, 333.3, 1024, 768 }, { -12.5, 7.25, 0.5, 10, 10 }, { 3, 4, 2000, 1, 1 },
  };
  const PlVec2 pts[] = { { 0, 0 }, { 13.5, -2.25 }, { 800, 600 }, { -40, 1e3 } };
  for (guint c = 0; c < G_N_ELEMENTS (cases); c++)
    {
      PlPlanTransform t;
      pl_plan_transform_init (&t, cases[c].w, cases[c].h);
      t.center = pl_vec2 (cases[c].cx, cases[c].cy);
      t.scale = cases[c].scale;
      for (guint k = 0; k < G_N_ELEMENTS (pts); k++)
        {
          PlVec2 w = pl_plan_transform_to_world (&t, pts[k]);
          PlVec2 s = pl_plan_transform_to_screen (&t, w);
          g_assert_cmpfloat_with_epsilon (s.x, pts[k].x, 1e-6);
          g_assert_cmpfloat_with_epsilon (s.y, pts[k].y, 1e-6);
          PlVec2 wp = pl_vec2 (cases[c].cx + pts[k].x, cases[c].cy + pts[k].y);
          PlVec2 back = pl_plan_transform_to_world (&t, pl_plan_transform_to_screen (&t, wp));
          g_assert_cmpfloat_with_epsilon (back.x, wp.x, 1e-6 * MAX (1, fabs (wp.x)));
          g_assert_cmpfloat_with_epsilon (back.y, wp.y, 1e-6 * MAX (1, fabs (wp.y)));
        }
      /* North is up. */
      PlVec2 lo = pl_plan_transform_to_screen (&t, pl_vec2 (cases[c].cx, cases[c].cy));
      PlVec2 hi = pl_plan_transform_to_screen (&t, pl_vec2 (cases[c].cx, cases[c].cy + 1));
      g_assert_cmpfloat (hi.y, <, lo.y);

      PlVec2 anchor = pl_vec2 (cases[c].w * 0.3, cases[c].h * 0.8);
      PlVec2 under = pl_plan_transform_to_world (&t, anchor);
      pl_plan_transform_zoom_at (&t, anchor, 1.7);
      PlVec2 still = pl_plan_transform_to_screen (&t, under);
      g_assert_cmpfloat_with_epsilon (still.x, anchor.x, 1e-6);
      g_assert_cmpfloat_with_epsilon (still.y, anchor.y, 1e-6);
      g_assert_cmpfloat (t.scale, <=, PL_PLAN_MAX_SCALE);
    }

  PlPlanTransform t;
  pl_plan_transform_init (&t, 800, 400);
  PlBox2 box = { { -10, 0 }, { 30, 10 } };
  pl_plan_transform_fit (&t, &box, 20);
  g_assert_cmpfloat_with_epsilon (t.scale, 760.0 / 40, 1e-9);
  PlVec2 a = pl_plan_transform_to_screen (&t, box.min), b = pl_plan_transform_to_screen (&t, box.max);
  g_assert_cmpfloat (a.x, >=, 20 - 1e-9);
  g_assert_cmpfloat (b.x, <=, 780 + 1e-9);
  g_assert_cmpfloat (b.y, >=, 0);
  g_assert_cmpfloat (a.y, <=, 400);
  PlBox2 shown;
  pl_plan_transform_world_box (&t, &shown);
  g_assert_cmpfloat (shown.min.x, <=, box.min.x);
  g_assert_cmpfloat (shown.max.y, >=, box.max.y);
  pl_plan_transform_pan (&t, 19, 0);
  g_assert_cmpfloat_with_epsilon (t.center.x, 10 - 1, 1e-9);
}

static void
test_pick (void)
{
  Fixture f;
  fixture_init (&f);
  const struct { PlVec2 q; gint object; } objects[] = {
    { { 6, 2 }, 1 }, { { 2, 6 }, 2 }, { { 6.5, 3.5 }, -1 }, { { 10, 2 }, -1 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (objects); i++)
    {
      gint want = objects[i].object == 1 ? (gint) f.plant_b : objects[i].object == 2 ? (gint) f.plant_d : -1;
      g_assert_cmpint (pl_plan_pick_object (f.scene, 0, objects[i].q), ==, want);
    }
  g_assert_cmpint (pl_plan_pick_object (f.scene, 1, pl_vec2 (6, 2)), ==, -1);

  const struct { PlVec2 q; double radius; gint door; } doors[] = {
    { { 4, 2 }, 0.1, 0 },         /* in the doorway */
    { { 3.4, 1.52 }, 0.1, 0 },    /* on the open leaf */
    { { 8.02, 2.2 }, 0.1, 1 },    /* the closed door, in the wall's thickness */
    { { 6, 2 }, 0.3, -1 },
    { { 4, 3.5 }, 0.1, -1 },      /* on the wall, away from the door */
  };
  for (guint i = 0; i < G_N_ELEMENTS (doors); i++)
    {
      gint want = doors[i].door == 0 ? (gint) f.door_ab : doors[i].door == 1 ? (gint) f.door_bc : -1;
      g_assert_cmpint (pl_plan_pick_door (f.scene, 0, doors[i].q, doors[i].radius), ==, want);
    }
  fixture_clear (&f);
}

/* The department: a frame drawn clipped to a rectangle equals the full
 * frame inside it (what the painter skips outside the clip never shows),
 * and the plan uses every culling colour. */
static void
test_department (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *path = g_build_filename (src ? src : PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  if (!g_file_test (path, G_FILE_TEST_EXISTS))
    {
      g_test_skip ("no department scene");
      return;
    }
  g_autoptr (PlCatalog) catalog = pl_catalog_new ();
  g_autoptr (GError) error = NULL;
  g_autoptr (PlScene) s = pl_scene_load (path, catalog, &error);
  g_assert_no_error (error);
  g_autoptr (PlModel) m = pl_model_build (s);
  g_autoptr (PlCuller) culler = pl_culler_new (s, m);
  g_autoptr (PlDvTrace) trace = pl_dv_trace_new ();
  PlView view = { pl_vec3 (0, 0, 1.6), 0.3, 0, G_PI / 2.5, 1.6, 0.05, 500, 0 };
  /* The middle of the lobby, cell 0. */
  const PlCell *lobby = &s->cells.v[0];
  view.eye.x = (lobby->bounds.min.x + lobby->bounds.max.x) / 2;
  view.eye.y = (lobby->bounds.min.y + lobby->bounds.max.y) / 2;
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  g_assert_true (pl_culler_run (culler, PL_CULL_DV_POLYGON, &view, &set, trace));

  g_autoptr (PlPlanPainter) p = pl_plan_painter_new ();
  PlPlanFrame frame;
  pl_plan_frame_init (&frame, s, 0);
  frame.model = m;
  frame.set = &set;
  frame.trace = trace;
  frame.view = &view;
  frame.highlight_step = (gint) pl_dv_trace_n_steps (trace) - 1;

  PlPlanTransform t;
  pl_plan_transform_init (&t, 900, 500);
  PlBox2 box;
  pl_plan_storey_bounds (s, 0, &box);
  pl_plan_transform_fit (&t, &box, 10);

  cairo_surface_t *full = cairo_image_surface_create (CAIRO_FORMAT_RGB24, 900, 500);
  cairo_surface_t *part = cairo_image_surface_create (CAIRO_FORMAT_RGB24, 900, 500);
  cairo_t *cr = cairo_create (full);
  pl_plan_painter_draw (p, cr, &t, &frame);
  cairo_destroy (cr);
  cairo_surface_flush (full);
  const int stride = cairo_image_surface_get_stride (full);
  const guint8 *a = cairo_image_surface_get_data (full);
  /* Clip rectangles that cut walls, doors and cells at different places. */
  const int rects[][4] = { { 300, 120, 200, 160 }, { 0, 0, 450, 250 }, { 451, 251, 449, 249 }, { 37, 300, 91, 13 },
                           { 610, 20, 23, 400 } };
  for (guint r = 0; r < G_N_ELEMENTS (rects); r++)
    {
      const int rx = rects[r][0], ry = rects[r][1], rw = rects[r][2], rh = rects[r][3];
      cr = cairo_create (part);
      cairo_set_source_rgb (cr, 1, 0, 1);
      cairo_paint (cr);
      cairo_rectangle (cr, rx, ry, rw, rh);
      cairo_clip (cr);
      pl_plan_painter_draw (p, cr, &t, &frame);
      cairo_destroy (cr);
      cairo_surface_flush (part);
      const guint8 *b = cairo_image_surface_get_data (part);
      /* Cairo cuts paths at the clip before rasterising, which moves the
       * antialiasing of an edge by a few levels; anything missing or extra
       * changes a pixel far more than that. */
      guint differ = 0;
      for (int y = ry; y < ry + rh; y++)
        for (int x = rx; x < rx + rw; x++)
          for (int k = 0; k < 3; k++)
            differ += abs (a[y * stride + 4 * x + k] - b[y * stride + 4 * x + k]) > 24;
      if (differ != 0 && g_getenv ("PL_TEST_OUTPUT_DIR"))
        {
          g_autofree char *fa = g_build_filename (g_getenv ("PL_TEST_OUTPUT_DIR"), "plan-full.png", NULL);
          g_autofree char *fb = g_build_filename (g_getenv ("PL_TEST_OUTPUT_DIR"), "plan-clipped.png", NULL);
          cairo_surface_write_to_png (full, fa);
          cairo_surface_write_to_png (part, fb);
        }
      g_assert_cmpuint (differ, ==, 0);
    }

  /* Close to an open door: a clip around its leaf's free end, far from the
   * wall it hangs on, still shows the leaf. */
  gint open_door = -1;
  for (guint o = 0; o < s->openings.n && open_door < 0; o++)
    if (s->openings.v[o].kind == PL_OPENING_DOOR && s->openings.v[o].open &&
        s->walls.v[s->openings.v[o].wall].storey == 0)
      open_door = (gint) o;
  g_assert_cmpint (open_door, >=, 0);
  PlVec2 hinge, free_end;
  g_assert_true (pl_plan_door_leaf (s, (guint) open_door, &hinge, &free_end, NULL));
  PlPlanTransform zt = t;
  zt.scale = 100;
  zt.center = free_end;
  PlVec2 fe = pl_plan_transform_to_screen (&zt, pl_vec2_lerp (hinge, free_end, 0.97));
  cr = cairo_create (full);
  pl_plan_painter_draw (p, cr, &zt, &frame);
  cairo_destroy (cr);
  cr = cairo_create (part);
  cairo_rectangle (cr, floor (fe.x) - 5, floor (fe.y) - 5, 10, 10);
  cairo_clip (cr);
  pl_plan_painter_draw (p, cr, &zt, &frame);
  cairo_destroy (cr);
  cairo_surface_flush (full);
  cairo_surface_flush (part);
  const guint8 *b = cairo_image_surface_get_data (part);
  guint differ = 0;
  for (int y = (int) floor (fe.y) - 5; y < (int) floor (fe.y) + 5; y++)
    for (int x = (int) floor (fe.x) - 5; x < (int) floor (fe.x) + 5; x++)
      for (int k = 0; k < 3; k++)
        differ += abs (a[y * stride + 4 * x + k] - b[y * stride + 4 * x + k]) > 24;
  g_assert_cmpuint (differ, ==, 0);
  cr = cairo_create (full);
  pl_plan_painter_draw (p, cr, &t, &frame);
  cairo_destroy (cr);
  cairo_surface_flush (full);

  /* Every state appears: visible cells, culled cells, visible and culled furniture. */
  const PlPlanStyle *st = pl_plan_painter_get_style (p);
  const PlRgba *want[] = { &st->cell_visible, &st->cell_culled, &st->object_visible, &st->object_culled, &st->wall };
  for (guint k = 0; k < G_N_ELEMENTS (want); k++)
    {
      guint32 px = 0xff000000u | ((guint32) round (want[k]->r * 255) << 16) | ((guint32) round (want[k]->g * 255) << 8) |
                   (guint32) round (want[k]->b * 255);
      guint found = 0;
      for (int y = 0; y < 500; y++)
        for (int x = 0; x < 900; x++)
          found += ((*(const guint32 *) (a + y * stride + 4 * x)) | 0xff000000u) == px;
      if (found == 0)
        g_error ("colour %u never appears in the department's plan", k);
    }
  cairo_surface_destroy (full);
  cairo_surface_destroy (part);
  pl_visible_set_clear (&set);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/plan-painter/cell-colors", test_cell_colors);
  g_test_add_func ("/plan-painter/wedge-tint", test_wedge_tint);
  g_test_add_func ("/plan-painter/door-arc", test_door_arc);
  g_test_add_func ("/plan-painter/highlight", test_highlight);
  g_test_add_func ("/plan-painter/transform", test_transform);
  g_test_add_func ("/plan-painter/pick", test_pick);
  g_test_add_func ("/plan-painter/department", test_department);
  return g_test_run ();
}
