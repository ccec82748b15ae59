/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-id-pass"
#include "config.h"

#include "render-fixture.h"
#include "pl-id-pass.h"

#define W 320
#define H 256

/* The two-room fixture with a renderer and an ID pass on it. */
typedef struct {
  PlScene    *scene;
  PlModel    *model;
  PlRenderer *renderer;
  PlIdPass   *pass;
  PlIdResult  res;
} Rig;

static void
rig_init (Rig *r, gboolean door_open)
{
  g_autoptr (GError) error = NULL;
  r->scene = fixture_two_rooms (door_open, TRUE);
  r->model = pl_model_build (r->scene);
  r->renderer = pl_renderer_new (r->scene, r->model, NULL, &error);
  g_assert_no_error (error);
  r->pass = pl_id_pass_new (r->renderer, &error);
  g_assert_no_error (error);
  pl_id_result_init (&r->res, r->model);
}

static void
rig_clear (Rig *r)
{
  pl_id_result_clear (&r->res);
  pl_id_pass_free (r->pass);
  pl_renderer_free (r->renderer);
  pl_model_free (r->model);
  pl_scene_free (r->scene);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

static void
rig_run (Rig *r, const PlView *v)
{
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_id_pass_run (r->pass, v, W, H, &r->res, &error));
  g_assert_no_error (error);
}

static void
rig_set_door (Rig *r, gboolean open)
{
  g_assert_true (pl_scene_set_door_open (r->scene, 0, open));
  pl_model_update_door (r->model, r->scene, 0);
  pl_renderer_update_door (r->renderer, 0);
}

/* Does any pixel hold a triangle of `range`? Counted straight from the ids,
 * independently of the result's bitsets. */
static guint
pixels_of (const Rig *r, PlRange range)
{
  guint n = 0;
  for (gsize i = 0; i < (gsize) W * H; i++)
    {
      guint32 id = r->res.ids[i];
      n += id != 0 && id - 1 >= range.first && id - 1 < range.first + range.count;
    }
  return n;
}

/* Closed door: from A nothing of B's objects reaches a pixel; the door leaf
 * and A's desk do. Open door: the locker behind it appears. */
static void
test_door_known_visibility (void)
{
  FIXTURE_REQUIRE_EGL ();
  Rig r;
  rig_init (&r, FALSE);
  PlView v = fixture_view (1, 2, 1.6, 0, 0, W, H);
  rig_run (&r, &v);
  g_assert_cmpuint (pixels_of (&r, r.model->object_tris[1]), ==, 0);
  g_assert_false (pl_bitset_get (&r.res.objects, 1));
  g_assert_true (pl_bitset_get (&r.res.objects, 0));
  g_assert_cmpuint (pixels_of (&r, r.model->object_tris[0]), >, 50);
  g_assert_true (pl_bitset_get (&r.res.doors, 0));
  g_assert_true (pl_bitset_get (&r.res.cells, 0));
  g_assert_cmpuint (r.res.n_objects, ==, 1);
  g_assert_cmpuint (r.res.n_triangles, ==, pl_bitset_count (&r.res.triangles));
  g_assert_cmpuint (r.res.n_triangles, <, pl_model_n_triangles (r.model));

  rig_set_door (&r, TRUE);
  rig_run (&r, &v);
  g_assert_cmpuint (pixels_of (&r, r.model->object_tris[1]), >, 50);
  g_assert_true (pl_bitset_get (&r.res.objects, 1));
  g_assert_true (pl_bitset_get (&r.res.cells, 1));
  g_assert_cmpuint (r.res.n_objects, ==, 2);

  /* Closing it again hides the locker again (the door update reached the GPU). */
  rig_set_door (&r, FALSE);
  rig_run (&r, &v);
  g_assert_cmpuint (pixels_of (&r, r.model->object_tris[1]), ==, 0);
  rig_clear (&r);
}

/* Every pixel of an object lies inside the projection of its bounding box
 * computed by the convention of core/pl-wedge.h, for several yaws, pitches
 * and aspects: the renderer's camera is the cullers' camera. */
static void
test_camera_convention (void)
{
  FIXTURE_REQUIRE_EGL ();
  Rig r;
  rig_init (&r, TRUE);
  static const double views[][5] = {
    { 1, 2, 1.6, 0, 0 },
    { 1, 3.5, 1.5, -0.45, -0.2 },
    { 0.4, 0.4, 2.5, 0.6, -0.5 },
    { 7.6, 3.6, 1.2, -2.5, 0.15 },
  };
  static const guint sizes[][2] = { { W, H }, { 200, 300 } };
  for (guint s = 0; s < G_N_ELEMENTS (sizes); s++)
    for (guint k = 0; k < G_N_ELEMENTS (views); k++)
      {
        guint w = sizes[s][0], h = sizes[s][1];
        PlView v = fixture_view (views[k][0], views[k][1], views[k][2], views[k][3], views[k][4], w, h);
        g_autoptr (GError) error = NULL;
        g_assert_true (pl_id_pass_run (r.pass, &v, w, h, &r.res, &error));
        guint seen = 0;
        for (guint o = 0; o < r.model->n_objects; o++)
          {
            const PlBox3 *b = &r.scene->objects.v[o].box;
            double x0 = G_MAXDOUBLE, y0 = G_MAXDOUBLE, x1 = -G_MAXDOUBLE, y1 = -G_MAXDOUBLE;
            gboolean all_front = TRUE;
            for (guint c = 0; c < 8; c++)
              {
                PlVec3 p = pl_vec3 (c & 1 ? b->max.x : b->min.x, c & 2 ? b->max.y : b->min.y, c & 4 ? b->max.z : b->min.z);
                double px, py;
                all_front &= fixture_project (&v, p, w, h, &px, &py);
                x0 = MIN (x0, px); x1 = MAX (x1, px); y0 = MIN (y0, py); y1 = MAX (y1, py);
              }
            if (!all_front)
              continue;
            PlRange tr = r.model->object_tris[o];
            guint n = 0;
            for (guint y = 0; y < h; y++)
              for (guint x = 0; x < w; x++)
                {
                  guint32 id = r.res.ids[y * w + x];
                  if (id == 0 || id - 1 < tr.first || id - 1 >= tr.first + tr.count)
                    continue;
                  /* Pixel centre within the box's projection (+ a rounding pixel). */
                  g_assert_cmpfloat (x + 0.5, >=, x0 - 1);
                  g_assert_cmpfloat (x + 0.5, <=, x1 + 1);
                  g_assert_cmpfloat (y + 0.5, >=, y0 - 1);
                  g_assert_cmpfloat (y + 0.5, <=, y1 + 1);
                  n++;
                }
            seen += n > 0;
          }
        g_assert_cmpuint (seen, >, 0);
      }
  rig_clear (&r);
}

static void
set_cell_a_only (PlVisibleSet *set)
{
  pl_visible_set_reset (set);
  pl_bitset_set (&set->cells, 0);
  pl_bitset_set (&set->objects, 0);
  pl_bitset_set (&set->doors, 0);
}

/* The comparison: a set of room A alone has no false negative behind a
 * closed door and misses the locker and room B once it is open; a
 * polygon-level set is judged per triangle. */
static void
test_compare (void)
{
  FIXTURE_REQUIRE_EGL ();
  Rig r;
  rig_init (&r, FALSE);
  PlView v = fixture_view (1, 2, 1.6, 0, 0, W, H);
  PlVisibleSet set;
  pl_visible_set_init (&set, r.scene);
  PlIdComparison cmp;

  rig_run (&r, &v);
  set_cell_a_only (&set);
  pl_id_compare (r.model, &r.res, &set, &cmp);
  g_assert_cmpuint (cmp.false_negative_triangles, ==, 0);
  g_assert_cmpuint (cmp.first_false_negative, ==, G_MAXUINT);
  g_assert_cmpuint (cmp.visible_triangles, ==, r.res.n_triangles);
  g_assert_cmpuint (cmp.drawn_triangles, ==, pl_renderer_count_triangles (r.model, &set));
  g_assert_cmpuint (cmp.excess_triangles, ==, cmp.drawn_triangles - cmp.visible_triangles);
  g_assert_cmpuint (cmp.drawn_objects, ==, 1);
  g_assert_cmpuint (cmp.excess_objects, ==, 0);

  /* Drawing nothing at all misses everything visible. */
  pl_visible_set_reset (&set);
  pl_id_compare (r.model, &r.res, &set, &cmp);
  g_assert_cmpuint (cmp.false_negative_triangles, ==, r.res.n_triangles);
  g_assert_cmpuint (cmp.false_negative_objects, ==, 1);
  g_assert_cmpuint (cmp.false_negative_cells, ==, 1);
  g_assert_cmpuint (cmp.false_negative_doors, ==, 1);

  rig_set_door (&r, TRUE);
  rig_run (&r, &v);
  set_cell_a_only (&set);
  pl_id_compare (r.model, &r.res, &set, &cmp);
  g_assert_cmpuint (cmp.false_negative_triangles, >, 0);
  g_assert_cmpuint (cmp.false_negative_objects, ==, 1);
  g_assert_cmpuint (cmp.false_negative_cells, ==, 1);
  g_assert_cmpuint (cmp.first_false_negative, >=, r.model->cell_tris[1].first);
  g_assert_false (pl_visible_set_draws_triangle (r.model, &set, cmp.first_false_negative));

  /* Listing exactly the missed triangles as polygons fixes it. */
  set.polygon_level = TRUE;
  guint words = pl_bitset_words_for (r.res.triangles.n_bits);
  for (guint w = 0; w < words; w++)
    for (guint64 bits = r.res.triangles.words[w]; bits != 0; bits &= bits - 1)
      {
        guint t = w * 64 + (guint) __builtin_ctzll (bits);
        if (!pl_visible_set_draws_triangle (r.model, &set, t))
          PL_ARRAY_APPEND (set.polygons, t);
      }
  pl_id_compare (r.model, &r.res, &set, &cmp);
  g_assert_cmpuint (cmp.false_negative_triangles, ==, 0);
  g_assert_cmpuint (cmp.drawn_objects, ==, 2);

  /* NULL draws everything: no false negative, all invisible triangles in excess. */
  pl_id_compare (r.model, &r.res, NULL, &cmp);
  g_assert_cmpuint (cmp.false_negative_triangles, ==, 0);
  g_assert_cmpuint (cmp.excess_triangles, ==, pl_model_n_triangles (r.model) - r.res.n_triangles);
  pl_visible_set_clear (&set);
  rig_clear (&r);
}

/* The oracle set lists exactly the visible triangles: no false negative,
 * no excess, and drawing it covers every pixel the full scene covers. */
static void
test_oracle (void)
{
  FIXTURE_REQUIRE_EGL ();
  Rig r;
  rig_init (&r, TRUE);
  PlView v = fixture_view (1, 2, 1.6, 0.1, -0.05, W, H);
  g_autoptr (GError) error = NULL;
  g_autoptr (PlFramebuffer) fb = pl_framebuffer_new (W, H, PL_FRAMEBUFFER_COLOR, &error);
  g_assert_no_error (error);
  g_autofree guint8 *full = g_malloc (W * H * 4), *oracle = g_malloc (W * H * 4);
  PlVisibleSet set;
  pl_visible_set_init (&set, r.scene);
  /* The truth follows the renderer's back-face option, so with culling on
   * or off the oracle's triangles win exactly the same pixels. */
  for (guint backface = 0; backface < 2; backface++)
    {
      PlRenderOptions opt;
      pl_render_options_init (&opt);
      opt.backface_cull = backface;
      opt.shadow_maps = opt.floor_reflection = FALSE;
      pl_renderer_set_options (r.renderer, &opt);
      rig_run (&r, &v);
      pl_id_result_to_visible_set (&r.res, &set);
      g_assert_true (set.polygon_level);
      g_assert_cmpuint (set.polygons.n, ==, r.res.n_triangles);
      PlIdComparison cmp;
      pl_id_compare (r.model, &r.res, &set, &cmp);
      g_assert_cmpuint (cmp.false_negative_triangles, ==, 0);
      g_assert_cmpuint (cmp.excess_triangles, ==, 0);
      g_assert_cmpuint (cmp.excess_objects, ==, 0);
      g_assert_cmpuint (cmp.drawn_objects, ==, r.res.n_objects);

      /* Rendered, the oracle gives exactly the full render's image. */
      pl_framebuffer_bind (fb);
      pl_renderer_draw (r.renderer, &v, NULL, W, H, NULL);
      pl_framebuffer_read_rgba (fb, full);
      pl_renderer_draw (r.renderer, &v, &set, W, H, NULL);
      pl_framebuffer_read_rgba (fb, oracle);
      g_assert_cmpmem (full, W * H * 4, oracle, W * H * 4);
    }
  glBindFramebuffer (GL_FRAMEBUFFER, 0);
  pl_visible_set_clear (&set);
  rig_clear (&r);
}

/* The pass restores the caller's framebuffer and viewport (GtkGLArea). */
static void
test_restores_state (void)
{
  FIXTURE_REQUIRE_EGL ();
  Rig r;
  rig_init (&r, TRUE);
  g_autoptr (GError) error = NULL;
  g_autoptr (PlFramebuffer) fb = pl_framebuffer_new (64, 48, PL_FRAMEBUFFER_COLOR, &error);
  g_assert_no_error (error);
  pl_framebuffer_bind (fb);
  glViewport (3, 4, 50, 40);
  PlView v = fixture_view (1, 2, 1.6, 0, 0, W, H);
  rig_run (&r, &v);
  GLint draw = 0, read = 0, vp[4];
  glGetIntegerv (GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGetIntegerv (GL_READ_FRAMEBUFFER_BINDING, &read);
  glGetIntegerv (GL_VIEWPORT, vp);
  g_assert_cmpint (draw, ==, (GLint) pl_framebuffer_get_gl_name (fb));
  g_assert_cmpint (read, ==, (GLint) pl_framebuffer_get_gl_name (fb));
  g_assert_cmpint (vp[0], ==, 3);
  g_assert_cmpint (vp[3], ==, 40);
  /* A second run at another size resizes the pass's own target. */
  g_assert_true (pl_id_pass_run (r.pass, &v, 100, 80, &r.res, &error));
  g_assert_cmpuint (r.res.width, ==, 100);
  glBindFramebuffer (GL_FRAMEBUFFER, 0);
  rig_clear (&r);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/id-pass/door/known-visibility", test_door_known_visibility);
  g_test_add_func ("/id-pass/camera/convention", test_camera_convention);
  g_test_add_func ("/id-pass/compare", test_compare);
  g_test_add_func ("/id-pass/oracle", test_oracle);
  g_test_add_func ("/id-pass/restores-state", test_restores_state);
  int ret = g_test_run ();
  pl_egl_context_free (fixture_ctx);
  g_free (fixture_ctx_error);
  return ret;
}
