/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-render"
#include "config.h"

#include <stdlib.h>

#include "render-fixture.h"
#include "pl-render-private.h"

#define W 320
#define H 256

typedef struct {
  PlScene       *scene;
  PlModel       *model;
  PlRenderer    *renderer;
  PlFramebuffer *fb;
  guint8        *rgba;
} Frame;

static void
frame_init (Frame *f, gboolean lights, const PlRenderOptions *opt)
{
  g_autoptr (GError) error = NULL;
  f->scene = fixture_two_rooms (TRUE, lights);
  f->model = pl_model_build (f->scene);
  f->renderer = pl_renderer_new (f->scene, f->model, opt, &error);
  g_assert_no_error (error);
  f->fb = pl_framebuffer_new (W, H, PL_FRAMEBUFFER_COLOR, &error);
  g_assert_no_error (error);
  f->rgba = g_malloc (W * H * 4);
}

static void
frame_clear (Frame *f)
{
  pl_framebuffer_free (f->fb);
  pl_renderer_free (f->renderer);
  pl_model_free (f->model);
  pl_scene_free (f->scene);
  g_free (f->rgba);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

static void
frame_draw (Frame *f, const PlView *v, const PlVisibleSet *set, PlRenderStats *stats)
{
  pl_framebuffer_bind (f->fb);
  pl_renderer_draw (f->renderer, v, set, W, H, stats);
  g_assert_true (pl_framebuffer_read_rgba (f->fb, f->rgba));
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

static const guint8 *
pixel (const Frame *f, double x, double y)
{
  guint ix = (guint) CLAMP (x, 0, W - 1), iy = (guint) CLAMP (y, 0, H - 1);
  return &f->rgba[(iy * W + ix) * 4];
}

/* The clear colour and the id background survive a round trip through the
 * FBO, and the readback is top row first. */
static void
test_framebuffer_readback (void)
{
  FIXTURE_REQUIRE_EGL ();
  g_autoptr (GError) error = NULL;
  g_autoptr (PlFramebuffer) fb = pl_framebuffer_new (7, 5, PL_FRAMEBUFFER_COLOR | PL_FRAMEBUFFER_ID, &error);
  g_assert_no_error (error);
  pl_framebuffer_bind (fb);
  glEnable (GL_SCISSOR_TEST);
  const GLfloat red[4] = { 1, 0, 0, 1 }, blue[4] = { 0, 0, 1, 1 };
  const GLuint id_a[4] = { 17, 0, 0, 0 }, id_b[4] = { 42, 0, 0, 0 };
  glScissor (0, 0, 7, 5);
  glClearBufferfv (GL_COLOR, 0, red);
  glClearBufferuiv (GL_COLOR, 1, id_a);
  /* GL's bottom row only: it must come back as the image's last row. */
  glScissor (0, 0, 7, 1);
  glClearBufferfv (GL_COLOR, 0, blue);
  glClearBufferuiv (GL_COLOR, 1, id_b);
  glDisable (GL_SCISSOR_TEST);
  guint8 rgba[7 * 5 * 4];
  guint32 ids[7 * 5];
  g_assert_true (pl_framebuffer_read_rgba (fb, rgba));
  g_assert_true (pl_framebuffer_read_ids (fb, ids));
  g_assert_cmpuint (rgba[0], ==, 255);
  g_assert_cmpuint (rgba[2], ==, 0);
  g_assert_cmpuint (rgba[(4 * 7) * 4 + 2], ==, 255);
  g_assert_cmpuint (rgba[(4 * 7) * 4 + 0], ==, 0);
  g_assert_cmpuint (ids[0], ==, 17);
  g_assert_cmpuint (ids[4 * 7 + 6], ==, 42);
  g_assert_true (pl_framebuffer_resize (fb, 9, 3, &error));
  g_assert_cmpuint (pl_framebuffer_get_width (fb), ==, 9);
  g_assert_false (pl_framebuffer_resize (fb, 0, 3, &error));
  g_assert_error (error, PL_EGL_ERROR, PL_EGL_ERROR_FRAMEBUFFER);
  glBindFramebuffer (GL_FRAMEBUFFER, 0);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

/* Seen from above, the rooms cover the projection of their floor and
 * nothing is drawn outside the projection of their bounding box. Checked
 * for every lighting path and geometry mode. */
static void
test_smoke_pixels (void)
{
  FIXTURE_REQUIRE_EGL ();
  static const struct { PlLightingPath l; PlGeometryMode g; gboolean backface; } cases[] = {
    { PL_LIGHTING_HW, PL_GEOMETRY_INDEXED, TRUE },
    { PL_LIGHTING_SW, PL_GEOMETRY_INDEXED, TRUE },
    { PL_LIGHTING_HW, PL_GEOMETRY_SEPARATE, FALSE },
    { PL_LIGHTING_SW, PL_GEOMETRY_SEPARATE, FALSE },
  };
  for (guint c = 0; c < G_N_ELEMENTS (cases); c++)
    {
      PlRenderOptions opt;
      pl_render_options_init (&opt);
      opt.lighting = cases[c].l;
      opt.geometry = cases[c].g;
      opt.backface_cull = cases[c].backface;
      Frame f;
      frame_init (&f, TRUE, &opt);
      PlView v = fixture_view (4, -3.5, 11, G_PI / 2, -1.1, W, H);
      PlRenderStats st;
      frame_draw (&f, &v, NULL, &st);
      g_assert_cmpuint (st.triangles, >, 0);

      /* Inside: floor points away from the walls. */
      guint inside = 0;
      for (double x = 0.4; x <= 7.6; x += 0.4)
        for (double y = 0.4; y <= 3.6; y += 0.4)
          {
            double px, py;
            g_assert_true (fixture_project (&v, pl_vec3 (x, y, 0), W, H, &px, &py));
            g_assert_true (px > 0 && px < W && py > 0 && py < H);
            g_assert_false (fixture_is_clear (pixel (&f, px, py), &opt));
            inside++;
          }
      g_assert_cmpuint (inside, >, 100);

      /* Outside: the projected bounding box (walls reach 0.1 beyond the cells). */
      double x0 = G_MAXDOUBLE, y0 = G_MAXDOUBLE, x1 = -G_MAXDOUBLE, y1 = -G_MAXDOUBLE;
      for (guint k = 0; k < 8; k++)
        {
          PlVec3 p = pl_vec3 (k & 1 ? 8.1 : -0.1, k & 2 ? 4.1 : -0.1, k & 4 ? 3 : 0);
          double px, py;
          g_assert_true (fixture_project (&v, p, W, H, &px, &py));
          x0 = MIN (x0, px); x1 = MAX (x1, px); y0 = MIN (y0, py); y1 = MAX (y1, py);
        }
      guint outside = 0;
      for (guint y = 0; y < H; y++)
        for (guint x = 0; x < W; x++)
          if (x + 1.5 < x0 || x > x1 + 1.5 || y + 1.5 < y0 || y > y1 + 1.5)
            {
              g_assert_true (fixture_is_clear (&f.rgba[(y * W + x) * 4], &opt));
              outside++;
            }
      g_assert_cmpuint (outside, >, W * H / 10);
      frame_clear (&f);
    }
}

/* Only what the set names is drawn: cell B alone, then B's floor as listed
 * polygons, then everything. */
static void
test_draws_exactly_the_set (void)
{
  FIXTURE_REQUIRE_EGL ();
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  Frame f;
  frame_init (&f, TRUE, &opt);
  PlView v = fixture_view (4, -3.5, 11, G_PI / 2, -1.1, W, H);
  PlVisibleSet set;
  pl_visible_set_init (&set, f.scene);

  /* Sample floor points well inside each room, away from furniture. */
  const PlVec3 in_a = pl_vec3 (1, 3, 0), in_b = pl_vec3 (5, 0.7, 0);
  double ax, ay, bx, by;
  g_assert_true (fixture_project (&v, in_a, W, H, &ax, &ay));
  g_assert_true (fixture_project (&v, in_b, W, H, &bx, &by));

  pl_bitset_set (&set.cells, 1);
  frame_draw (&f, &v, &set, NULL);
  g_assert_true (fixture_is_clear (pixel (&f, ax, ay), &opt));
  g_assert_false (fixture_is_clear (pixel (&f, bx, by), &opt));

  pl_visible_set_reset (&set);
  set.polygon_level = TRUE;
  PlRange r = f.model->cell_tris[1];
  for (guint t = r.first; t < r.first + r.count; t++)
    if (f.model->tri_normals[3 * t + 2] > 0.9f)   /* B's floor */
      PL_ARRAY_APPEND (set.polygons, t);
  g_assert_cmpuint (set.polygons.n, >, 0);
  PlRenderStats st;
  frame_draw (&f, &v, &set, &st);
  g_assert_cmpuint (st.triangles, <=, set.polygons.n);
  g_assert_cmpuint (pl_renderer_count_triangles (f.model, &set), ==, set.polygons.n);
  g_assert_true (fixture_is_clear (pixel (&f, ax, ay), &opt));
  g_assert_false (fixture_is_clear (pixel (&f, bx, by), &opt));

  frame_draw (&f, &v, NULL, NULL);
  g_assert_false (fixture_is_clear (pixel (&f, ax, ay), &opt));
  g_assert_false (fixture_is_clear (pixel (&f, bx, by), &opt));
  pl_visible_set_clear (&set);
  frame_clear (&f);
}

/* Streamed index lists and multi-draw ranges draw the same pixels, for a
 * fragmented polygon-level set, in both geometry modes. */
static void
test_submit_modes_agree (void)
{
  FIXTURE_REQUIRE_EGL ();
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  Frame f;
  frame_init (&f, TRUE, &opt);
  PlView v = fixture_view (1, 2, 1.6, 0.2, -0.15, W, H);
  PlVisibleSet set;
  pl_visible_set_init (&set, f.scene);
  set.polygon_level = TRUE;
  for (guint t = 0; t < pl_model_n_triangles (f.model); t += 2)
    PL_ARRAY_APPEND (set.polygons, t);
  pl_bitset_set (&set.objects, 0);
  g_autofree guint8 *ref = g_malloc (W * H * 4);
  for (guint g = 0; g < 2; g++)
    {
      opt.geometry = g ? PL_GEOMETRY_SEPARATE : PL_GEOMETRY_INDEXED;
      opt.submit = PL_SUBMIT_STREAM;
      pl_renderer_set_options (f.renderer, &opt);
      frame_draw (&f, &v, &set, NULL);
      memcpy (ref, f.rgba, W * H * 4);
      opt.submit = PL_SUBMIT_MULTI_DRAW;
      pl_renderer_set_options (f.renderer, &opt);
      frame_draw (&f, &v, &set, NULL);
      g_assert_cmpmem (ref, W * H * 4, f.rgba, W * H * 4);
    }
  pl_visible_set_clear (&set);
  frame_clear (&f);
}

/* Mean absolute error per channel (of 255) over the pixels `a` covers
 * (not the clear colour; all pixels when `opt` is NULL), and the maximum. */
static double
mean_abs_error (const guint8 *a, const guint8 *b, const PlRenderOptions *opt, guint *max_err)
{
  guint64 sum = 0, n = 0;
  *max_err = 0;
  for (gsize i = 0; i < (gsize) W * H; i++)
    {
      if (opt != NULL && fixture_is_clear (&a[i * 4], opt))
        continue;
      n++;
      for (int c = 0; c < 3; c++)
        {
          guint e = (guint) abs ((int) a[i * 4 + c] - (int) b[i * 4 + c]);
          sum += e;
          *max_err = MAX (*max_err, e);
        }
    }
  return n > 0 ? (double) sum / (n * 3.0) : 0.0;
}

/* Paper §5: on a diffuse-only scene the CPU's vertex colours and the
 * shader's agree (same light model, same Gouraud interpolation); the only
 * differences are 8-bit rounding of the colour stream. A different ambient
 * term must be detected, so the tolerance is not vacuous. */
static void
test_sw_matches_hw (void)
{
  FIXTURE_REQUIRE_EGL ();
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  opt.specular = 0;
  opt.shadow_maps = opt.floor_reflection = FALSE;
  Frame f;
  frame_init (&f, TRUE, &opt);
  g_autofree guint8 *hw = g_malloc (W * H * 4);
  static const double views[][5] = {
    { 1, 2, 1.6, 0.0, 0.0 },
    { 7, 3.5, 1.7, -2.6, -0.2 },
    { 4, -3.5, 11, G_PI / 2, -1.1 },
  };
  for (guint k = 0; k < G_N_ELEMENTS (views); k++)
    {
      PlView v = fixture_view (views[k][0], views[k][1], views[k][2], views[k][3], views[k][4], W, H);
      opt.lighting = PL_LIGHTING_HW;
      pl_renderer_set_options (f.renderer, &opt);
      frame_draw (&f, &v, NULL, NULL);
      memcpy (hw, f.rgba, W * H * 4);
      guint lit = 0;
      for (gsize i = 0; i < (gsize) W * H; i++)
        lit += !fixture_is_clear (&hw[i * 4], &opt);
      g_assert_cmpuint (lit, >, W * H / 10);

      opt.lighting = PL_LIGHTING_SW;
      pl_renderer_set_options (f.renderer, &opt);
      PlRenderStats st;
      frame_draw (&f, &v, NULL, &st);
      g_assert_cmpuint (st.vertices_lit, >, 0);
      g_assert_cmpuint (st.vertices_lit, <=, f.model->mesh.vertices.n);
      guint max_err;
      double mae = mean_abs_error (hw, f.rgba, &opt, &max_err);
      g_test_message ("view %u: mean abs error %.3f, max %u (of 255)", k, mae, max_err);
      g_assert_cmpfloat (mae, <, 1.0);

      /* The same comparison catches a real lighting difference. */
      opt.ambient += 0.1f;
      pl_renderer_set_options (f.renderer, &opt);
      frame_draw (&f, &v, NULL, NULL);
      opt.ambient -= 0.1f;
      g_assert_cmpfloat (mean_abs_error (hw, f.rgba, &opt, &max_err), >, 5.0);
    }
  frame_clear (&f);
}

/* A scene without lights creates no illumination texture and draws no
 * extra pass; with lights, the shadow atlas and a floor reflection are drawn and
 * change the image, and each can be turned off. */
static void
test_illumination_textures (void)
{
  FIXTURE_REQUIRE_EGL ();
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  PlView v = fixture_view (0.5, 0.5, 1.6, G_PI / 4, -0.35, W, H);
  PlRenderStats st;

  Frame dark;
  frame_init (&dark, FALSE, &opt);
  g_assert_null (dark.renderer->illum);
  frame_draw (&dark, &v, NULL, &st);
  g_assert_cmpuint (st.decal_triangles, ==, 0);
  g_assert_cmpuint (st.reflections, ==, 0);
  g_assert_cmpuint (st.draw_calls, ==, 1);
  frame_clear (&dark);

  Frame f;
  frame_init (&f, TRUE, &opt);
  g_assert_nonnull (f.renderer->illum);
  frame_draw (&f, &v, NULL, &st);
  g_assert_cmpuint (st.decal_triangles, >, 0);
  g_assert_cmpuint (st.reflections, >, 0);
  g_autofree guint8 *both = g_memdup2 (f.rgba, W * H * 4);

  opt.shadow_maps = FALSE;
  pl_renderer_set_options (f.renderer, &opt);
  frame_draw (&f, &v, NULL, &st);
  g_assert_cmpuint (st.decal_triangles, ==, 0);
  g_assert_cmpuint (st.reflections, >, 0);
  guint max_err;
  g_assert_cmpfloat (mean_abs_error (both, f.rgba, NULL, &max_err), >, 0.2);
  g_autofree guint8 *no_shadow = g_memdup2 (f.rgba, W * H * 4);

  opt.floor_reflection = FALSE;
  pl_renderer_set_options (f.renderer, &opt);
  g_assert_null (f.renderer->illum);
  frame_draw (&f, &v, NULL, &st);
  g_assert_cmpuint (st.reflections, ==, 0);
  g_assert_cmpuint (st.draw_calls, ==, 1);
  g_assert_cmpfloat (mean_abs_error (no_shadow, f.rgba, NULL, &max_err), >, 0.05);
  /* The reflection only ever brightens; the shadows only ever darken. */
  for (gsize i = 0; i < (gsize) W * H * 4; i++)
    {
      g_assert_cmpuint (no_shadow[i], >=, f.rgba[i]);
      g_assert_cmpuint (both[i], <=, no_shadow[i]);
    }
  frame_clear (&f);
}

/* Creating and destroying renderers repeatedly in one context leaves no GL
 * error and keeps drawing right. */
static void
test_lifecycle (void)
{
  FIXTURE_REQUIRE_EGL ();
  for (guint i = 0; i < 4; i++)
    {
      PlRenderOptions opt;
      pl_render_options_init (&opt);
      opt.lighting = i & 1 ? PL_LIGHTING_SW : PL_LIGHTING_HW;
      opt.geometry = i & 2 ? PL_GEOMETRY_SEPARATE : PL_GEOMETRY_INDEXED;
      Frame f;
      frame_init (&f, TRUE, &opt);
      PlView v = fixture_view (1, 2, 1.6, 0, 0, W, H);
      frame_draw (&f, &v, NULL, NULL);
      g_assert_false (fixture_is_clear (pixel (&f, W / 2, H / 2), &opt));
      frame_clear (&f);
    }
}

/* Moving an object re-uploads its vertex block only; the image follows. */
static void
test_update_object (void)
{
  FIXTURE_REQUIRE_EGL ();
  PlRenderOptions opt;
  pl_render_options_init (&opt);
  opt.shadow_maps = opt.floor_reflection = FALSE;
  for (guint l = 0; l < 2; l++)
    {
      opt.lighting = l ? PL_LIGHTING_SW : PL_LIGHTING_HW;
      Frame f;
      frame_init (&f, TRUE, &opt);
      PlView v = fixture_view (4, -3.5, 11, G_PI / 2, -1.1, W, H);
      frame_draw (&f, &v, NULL, NULL);
      g_autofree guint8 *before = g_memdup2 (f.rgba, W * H * 4);

      /* Move the desk (object 0) 2 m north: its old spot shows the floor. */
      f.scene->objects.v[0].position.y += 2;
      pl_scene_update_object (f.scene, 0);
      pl_model_update_object (f.model, f.scene, 0);
      pl_renderer_update_object (f.renderer, 0);
      frame_draw (&f, &v, NULL, NULL);
      double px, py;
      g_assert_true (fixture_project (&v, pl_vec3 (3, 1, 0.76), W, H, &px, &py));
      const guint8 *a = &before[((guint) py * W + (guint) px) * 4], *b = pixel (&f, px, py);
      g_assert_true (memcmp (a, b, 3) != 0);

      /* Moving it back restores the first image exactly. */
      f.scene->objects.v[0].position.y -= 2;
      pl_scene_update_object (f.scene, 0);
      pl_model_update_object (f.model, f.scene, 0);
      pl_renderer_update_object (f.renderer, 0);
      frame_draw (&f, &v, NULL, NULL);
      g_assert_cmpmem (before, W * H * 4, f.rgba, W * H * 4);
      frame_clear (&f);
    }
}

/* Errors are GErrors, never crashes. */
static void
test_errors (void)
{
  FIXTURE_REQUIRE_EGL ();
  g_autoptr (GError) error = NULL;
  GLuint p = pl_gl_program_new ("no-such.vert.glsl", "scene.frag.glsl", &error);
  g_assert_cmpuint (p, ==, 0);
  g_assert_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_RESOURCE);
  g_clear_error (&error);

  /* A compile error carries the driver's log; a link error too. */
  static const char *good_vs = "#version 330 core\nvoid main () { gl_Position = vec4 (0.0); }\n";
  static const char *good_fs = "#version 330 core\nout vec4 c;\nvoid main () { c = vec4 (1.0); }\n";
  static const char *bad_fs = "#version 330 core\nout vec4 c;\nvoid main () { c = undeclared_thing; }\n";
  static const char *unlinkable_fs = "#version 330 core\nout vec4 c;\nvec4 f ();\nvoid main () { c = f (); }\n";
  p = pl_gl_program_from_source ("good.vert", good_vs, "bad.frag", bad_fs, &error);
  g_assert_cmpuint (p, ==, 0);
  g_assert_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_SHADER);
  g_assert_nonnull (strstr (error->message, "bad.frag"));
  g_assert_nonnull (strstr (error->message, "undeclared_thing"));
  g_clear_error (&error);
  p = pl_gl_program_from_source ("good.vert", good_vs, "unlinkable.frag", unlinkable_fs, &error);
  g_assert_cmpuint (p, ==, 0);
  g_assert_error (error, PL_RENDER_ERROR, PL_RENDER_ERROR_SHADER);
  g_assert_nonnull (strstr (error->message, "Linking"));
  g_clear_error (&error);
  p = pl_gl_program_from_source ("good.vert", good_vs, "good.frag", good_fs, &error);
  g_assert_no_error (error);
  g_assert_cmpuint (p, !=, 0);
  glDeleteProgram (p);

  g_assert_null (pl_framebuffer_new (1u << 20, 4, PL_FRAMEBUFFER_COLOR, &error));
  g_assert_error (error, PL_EGL_ERROR, PL_EGL_ERROR_FRAMEBUFFER);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/render/framebuffer/readback", test_framebuffer_readback);
  g_test_add_func ("/render/smoke/pixels", test_smoke_pixels);
  g_test_add_func ("/render/set/exact", test_draws_exactly_the_set);
  g_test_add_func ("/render/submit/agree", test_submit_modes_agree);
  g_test_add_func ("/render/lighting/sw-matches-hw", test_sw_matches_hw);
  g_test_add_func ("/render/illumination/textures", test_illumination_textures);
  g_test_add_func ("/render/lifecycle", test_lifecycle);
  g_test_add_func ("/render/update/object", test_update_object);
  g_test_add_func ("/render/errors", test_errors);
  int ret = g_test_run ();
  pl_egl_context_free (fixture_ctx);
  g_free (fixture_ctx_error);
  return ret;
}
