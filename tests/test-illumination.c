/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-illumination"
#include "config.h"

#include <stdlib.h>

#include "render-fixture.h"
#include "pl-render-private.h"

/* The wall shadow atlas (core/render/pl-lightmap.c), rendered headless on a
 * room with one ceiling lamp by a wall: the image shows the cone's
 * hyperbola where the formula puts it, off means unshadowed, both lighting
 * paths and both geometry modes agree, no lights means no atlas, moving a
 * lamp rebakes, and the hw path's light limit never darkens a wall below
 * its unlit colour. */

#define W 320
#define H 256

/* Room [0,4]², height 3, walls 0.2 thick (the wall y = 0 has its inner face
 * at y = 0.1); lamps at (x, 0.8, z) for the given x. */
static PlScene *
one_room (const double *lamp_x, guint n_lamps, double lamp_z)
{
  PlScene *s = pl_scene_new (NULL);
  pl_scene_add_storey (s, "ground", 0, 3);
  fixture_wall (s, 0, 0, 4, 0);
  fixture_wall (s, 4, 0, 4, 4);
  fixture_wall (s, 4, 4, 0, 4);
  fixture_wall (s, 0, 4, 0, 0);
  const PlVec2 a[4] = { { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 } };
  pl_scene_add_cell (s, "room", PL_CELL_ROOM, 0, a, 4);
  for (guint i = 0; i < n_lamps; i++)
    pl_scene_add_light (s, 0, pl_vec3 (lamp_x[i], 0.8, lamp_z), 1.0);
  pl_scene_finish (s);
  GError *error = NULL;
  if (!pl_scene_validate (s, &error))
    g_error ("test scene invalid: %s", error->message);
  return s;
}

/* Diffuse only, no headlight, no reflection: a wall pixel is then
 * albedo · (ambient + lamps), which the checks below invert. */
static void
plain_options (PlRenderOptions *o)
{
  pl_render_options_init (o);
  o->specular = 0;
  o->headlight = FALSE;
  o->floor_reflection = FALSE;
}

typedef struct {
  PlScene       *scene;
  PlModel       *model;
  PlRenderer    *renderer;
  PlFramebuffer *fb;
  PlView         view;
} Room;

static void
room_init (Room *r, PlScene *scene, const PlRenderOptions *opt)
{
  g_autoptr (GError) error = NULL;
  r->scene = scene;
  r->model = pl_model_build (scene);
  r->renderer = pl_renderer_new (scene, r->model, opt, &error);
  g_assert_no_error (error);
  r->fb = pl_framebuffer_new (W, H, PL_FRAMEBUFFER_COLOR, &error);
  g_assert_no_error (error);
  /* From the far side of the room, looking at the wall y = 0. */
  r->view = fixture_view (2, 3.6, 1.5, -G_PI / 2, 0, W, H);
}

static void
room_clear (Room *r)
{
  pl_framebuffer_free (r->fb);
  pl_renderer_free (r->renderer);
  pl_model_free (r->model);
  pl_scene_free (r->scene);
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
}

static guint8 *
room_draw (Room *r, const PlRenderOptions *opt, PlRenderStats *stats)
{
  pl_renderer_set_options (r->renderer, opt);
  pl_framebuffer_bind (r->fb);
  pl_renderer_draw (r->renderer, &r->view, NULL, W, H, stats);
  guint8 *rgba = g_malloc (W * H * 4);
  g_assert_true (pl_framebuffer_read_rgba (r->fb, rgba));
  g_assert_cmpint (glGetError (), ==, GL_NO_ERROR);
  return rgba;
}

/* Where pixel (px, py)'s centre ray meets the plane y = 0.1 (the camera
 * convention of render-fixture.h, inverted). */
static PlVec3
wall_point (const PlView *v, guint px, guint py)
{
  double cy = cos (v->yaw), sy = sin (v->yaw), cp = cos (v->pitch), sp = sin (v->pitch);
  PlVec3 f = pl_vec3 (cp * cy, cp * sy, sp), r = pl_vec3 (sy, -cy, 0), u = pl_vec3 (-sp * cy, -sp * sy, cp);
  double th = tan (v->fov / 2), tv = th / v->aspect;
  double xn = (px + 0.5) / W * 2 - 1, yn = 1 - (py + 0.5) / H * 2;
  PlVec3 d = pl_vec3_add (f, pl_vec3_add (pl_vec3_scale (r, xn * th), pl_vec3_scale (u, yn * tv)));
  double k = (0.1 - v->eye.y) / d.y;
  return pl_vec3_add (v->eye, pl_vec3_scale (d, k));
}

/* Pixel (px, py) shows the wall y = 0.1 at *p, at least `margin` metres
 * from its edges (the room's corners, floor and ceiling). */
static gboolean
wall_sample (const PlView *v, guint px, guint py, double margin, PlVec3 *p)
{
  *p = wall_point (v, px, py);
  return p->x >= margin && p->x <= 4 - margin && p->z >= margin && p->z <= 3 - margin;
}

/* The shade's formula, written out from its contract (pl-lightmap.c): the
 * lit fraction of a lamp at l on the wall plane y = 0.1, seen from inside. */
static double
expected_lit (PlVec3 l, PlVec3 p)
{
  double d = l.y - 0.1;
  double s = (p.x - l.x) / d, t = (l.z - p.z) / d;
  double phi = atan2 (sqrt (1 + s * s), t);
  double e0 = PL_SHADE_THETA + PL_SHADE_PENUMBRA, e1 = PL_SHADE_THETA - PL_SHADE_PENUMBRA;
  double x = CLAMP ((phi - e0) / (e1 - e0), 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

/* The albedo (0..255) of the wall face y = 0.1 seen from the room. */
static double
wall_albedo (const PlModel *m)
{
  for (guint t = 0; t < pl_model_n_triangles (m); t++)
    if (m->tri_normals[3 * t + 1] > 0.99f && m->owners[t].kind == PL_OWNER_CELL)
      return m->mesh.vertices.v[m->mesh.indices.v[3 * t]].color[0];
  g_assert_not_reached ();
}

/* The blocked share (off - on) / (off - base) of the lamp's light at
 * sampled wall pixels equals STRENGTH · (1 - lit) of the formula, for one
 * lamp: the atlas stores exactly that. Both a fully lit and a fully shaded
 * region must be among the samples, so the hyperbola is really there; and
 * at the height z = 2 the middle of the wall is lit while its ends are in
 * shade (the hyperbola opens downwards). */
static void
test_hyperbola (void)
{
  FIXTURE_REQUIRE_EGL ();
  static const PlLightingPath paths[] = { PL_LIGHTING_HW, PL_LIGHTING_SW };
  const double lx[1] = { 2 };
  PlVec3 lamp = pl_vec3 (2, 0.8, 2.9);
  for (guint k = 0; k < G_N_ELEMENTS (paths); k++)
    {
      PlRenderOptions opt;
      plain_options (&opt);
      opt.lighting = paths[k];
      Room r;
      room_init (&r, one_room (lx, 1, lamp.z), &opt);
      PlRenderStats st;
      g_autofree guint8 *on = room_draw (&r, &opt, &st);
      g_assert_cmpuint (st.decal_triangles, >, 0);
      opt.shadow_maps = FALSE;
      g_autofree guint8 *off = room_draw (&r, &opt, NULL);
      double base = wall_albedo (r.model) * opt.ambient;

      guint n = 0, lit_samples = 0, dark_samples = 0;
      double sum_err = 0, max_err = 0;
      for (guint py = 2; py < H; py += 4)
        for (guint px = 2; px < W; px += 4)
          {
            PlVec3 p;
            if (!wall_sample (&r.view, px, py, 0.25, &p))
              continue;
            const guint8 *a = &on[(py * W + px) * 4], *b = &off[(py * W + px) * 4];
            double lamp_light = b[0] - base;
            if (lamp_light < 25)
              continue;   /* too little of the lamp's light for an 8-bit ratio */
            double blocked = (b[0] - a[0]) / lamp_light;
            double want = PL_SHADE_STRENGTH * (1 - expected_lit (lamp, p));
            double err = fabs (blocked - want);
            sum_err += err;
            max_err = MAX (max_err, err);
            n++;
            lit_samples += want < 0.02;
            dark_samples += want > PL_SHADE_STRENGTH - 0.02;
          }
      g_test_message ("%s: %u samples, %u lit, %u in full shade, mean error %.4f, max %.4f",
                      paths[k] == PL_LIGHTING_HW ? "hw" : "sw", n, lit_samples, dark_samples, sum_err / MAX (n, 1u),
                      max_err);
      g_assert_cmpuint (n, >, 300);
      g_assert_cmpuint (lit_samples, >, 20);
      g_assert_cmpuint (dark_samples, >, 20);
      g_assert_cmpfloat (sum_err / n, <, 0.02);
      g_assert_cmpfloat (max_err, <, 0.08);

      /* The shape, on the image alone: at z = 2, x = 2 is bright, x = 0.5 and
       * x = 3.5 are darker than without shadows by a clear margin. */
      double px, py;
      g_assert_true (fixture_project (&r.view, pl_vec3 (2, 0.1, 2), W, H, &px, &py));
      const guint8 *mid_on = &on[((guint) py * W + (guint) px) * 4], *mid_off = &off[((guint) py * W + (guint) px) * 4];
      g_assert_cmpint (abs ((int) mid_on[0] - (int) mid_off[0]), <=, 2);
      for (int side = 0; side < 2; side++)
        {
          g_assert_true (fixture_project (&r.view, pl_vec3 (side ? 3.5 : 0.5, 0.1, 2), W, H, &px, &py));
          const guint8 *e_on = &on[((guint) py * W + (guint) px) * 4], *e_off = &off[((guint) py * W + (guint) px) * 4];
          g_assert_cmpint ((int) e_off[0] - (int) e_on[0], >, 10);
        }
      room_clear (&r);
    }
}

/* Off is the unshadowed image and no atlas is used: no fetch, one draw;
 * on again gives the shadowed image back, bit for bit. */
static void
test_off_is_unshadowed (void)
{
  FIXTURE_REQUIRE_EGL ();
  const double lx[1] = { 2 };
  PlRenderOptions opt;
  plain_options (&opt);
  Room r;
  room_init (&r, one_room (lx, 1, 2.9), &opt);
  PlRenderStats st;
  g_autofree guint8 *on = room_draw (&r, &opt, &st);
  g_assert_cmpuint (st.draw_calls, ==, 2);   /* plain triangles, then the shaded walls */
  opt.shadow_maps = FALSE;
  g_autofree guint8 *off = room_draw (&r, &opt, &st);
  g_assert_null (pl_illumination_lightmap (r.renderer->illum, NULL));
  g_assert_cmpuint (st.decal_triangles, ==, 0);
  g_assert_cmpuint (st.draw_calls, ==, 1);
  /* Shadows only darken, and they do darken. */
  guint darker = 0;
  for (gsize i = 0; i < (gsize) W * H * 4; i++)
    {
      g_assert_cmpuint (on[i], <=, off[i]);
      darker += on[i] + 8 < off[i];
    }
  g_assert_cmpuint (darker, >, W * H / 20);
  opt.shadow_maps = TRUE;
  g_autofree guint8 *again = room_draw (&r, &opt, NULL);
  g_assert_cmpmem (again, W * H * 4, on, W * H * 4);
  room_clear (&r);
}

static double
mean_abs_diff (const guint8 *a, const guint8 *b, guint *max)
{
  guint64 sum = 0;
  *max = 0;
  for (gsize i = 0; i < (gsize) W * H; i++)
    for (int c = 0; c < 3; c++)
      {
        guint d = (guint) abs ((int) a[i * 4 + c] - (int) b[i * 4 + c]);
        sum += d;
        *max = MAX (*max, d);
      }
  return (double) sum / (W * H * 3.0);
}

/* hw and sw, indexed and separate triangles, all with the atlas: the same
 * image up to 8-bit rounding of the colour streams (the lamp's share is
 * rounded once more in sw). The same measure sees the shadows. */
static void
test_paths_agree (void)
{
  FIXTURE_REQUIRE_EGL ();
  const double lx[2] = { 1.2, 3.0 };
  PlRenderOptions opt;
  plain_options (&opt);
  opt.headlight = TRUE;
  Room r;
  room_init (&r, one_room (lx, 2, 2.9), &opt);
  g_autofree guint8 *ref = room_draw (&r, &opt, NULL);
  static const struct { PlLightingPath l; PlGeometryMode g; } cases[] = {
    { PL_LIGHTING_SW, PL_GEOMETRY_INDEXED },
    { PL_LIGHTING_HW, PL_GEOMETRY_SEPARATE },
    { PL_LIGHTING_SW, PL_GEOMETRY_SEPARATE },
  };
  for (guint k = 0; k < G_N_ELEMENTS (cases); k++)
    {
      opt.lighting = cases[k].l;
      opt.geometry = cases[k].g;
      PlRenderStats st;
      g_autofree guint8 *img = room_draw (&r, &opt, &st);
      g_assert_cmpuint (st.decal_triangles, >, 0);
      guint max;
      double mae = mean_abs_diff (ref, img, &max);
      g_test_message ("case %u: mean abs difference %.3f, max %u", k, mae, max);
      g_assert_cmpfloat (mae, <, 0.6);
      g_assert_cmpuint (max, <=, 3);
    }
  opt.shadow_maps = FALSE;
  g_autofree guint8 *flat = room_draw (&r, &opt, NULL);
  guint max;
  g_assert_cmpfloat (mean_abs_diff (ref, flat, &max), >, 2.0);
  room_clear (&r);
}

/* No lights: no illumination at all. Lights but none under the ceiling (a
 * floor lamp): no atlas, the plain programs, one draw. */
static void
test_no_atlas (void)
{
  FIXTURE_REQUIRE_EGL ();
  PlRenderOptions opt;
  plain_options (&opt);
  PlRenderStats st;
  Room dark;
  room_init (&dark, one_room (NULL, 0, 0), &opt);
  g_autofree guint8 *a = room_draw (&dark, &opt, &st);
  g_assert_null (dark.renderer->illum);
  g_assert_cmpuint (st.decal_triangles, ==, 0);
  g_assert_cmpuint (st.draw_calls, ==, 1);
  room_clear (&dark);

  const double lx[1] = { 2 };
  Room low;
  room_init (&low, one_room (lx, 1, 1.2), &opt);
  g_autofree guint8 *b = room_draw (&low, &opt, &st);
  g_assert_nonnull (low.renderer->illum);
  g_assert_null (pl_illumination_lightmap (low.renderer->illum, NULL));
  g_assert_cmpuint (st.decal_triangles, ==, 0);
  g_assert_cmpuint (st.draw_calls, ==, 1);
  room_clear (&low);
}

/* Moving a lamp and telling the renderer rebakes the atlas: the image is
 * that of a renderer made for the moved lamp, and not the old one. */
static void
test_update_lights (void)
{
  FIXTURE_REQUIRE_EGL ();
  const double lx[1] = { 1.0 }, moved[1] = { 3.0 };
  PlRenderOptions opt;
  plain_options (&opt);
  Room r;
  room_init (&r, one_room (lx, 1, 2.9), &opt);
  g_autofree guint8 *before = room_draw (&r, &opt, NULL);
  r.scene->lights.v[0].position.x = moved[0];
  pl_renderer_update_lights (r.renderer);
  g_autofree guint8 *after = room_draw (&r, &opt, NULL);
  Room fresh;
  room_init (&fresh, one_room (moved, 1, 2.9), &opt);
  g_autofree guint8 *want = room_draw (&fresh, &opt, NULL);
  g_assert_cmpmem (after, W * H * 4, want, W * H * 4);
  guint max;
  g_assert_cmpfloat (mean_abs_diff (before, after, &max), >, 2.0);
  room_clear (&fresh);
  room_clear (&r);
}

/* More ceiling lamps than the hw path uploads: the shadows never take off
 * light the frame did not add, so no wall pixel falls below its ambient
 * colour (no headlight here), and the lamps that were uploaded still shade. */
static void
test_hw_light_limit (void)
{
  FIXTURE_REQUIRE_EGL ();
  double lx[12];
  for (guint i = 0; i < G_N_ELEMENTS (lx); i++)
    lx[i] = 0.25 + i * (3.5 / (G_N_ELEMENTS (lx) - 1));
  PlRenderOptions opt;
  plain_options (&opt);
  Room r;
  room_init (&r, one_room (lx, G_N_ELEMENTS (lx), 2.9), &opt);
  PlRenderStats st;
  g_autofree guint8 *on = room_draw (&r, &opt, &st);
  g_assert_cmpuint (st.lights, ==, PL_HW_MAX_LIGHTS);
  opt.shadow_maps = FALSE;
  g_autofree guint8 *off = room_draw (&r, &opt, NULL);
  double base = wall_albedo (r.model) * opt.ambient;
  guint wall = 0, shaded = 0;
  for (guint py = 0; py < H; py += 2)
    for (guint px = 0; px < W; px += 2)
      {
        PlVec3 p;
        if (!wall_sample (&r.view, px, py, 0.05, &p))
          continue;
        const guint8 *a = &on[(py * W + px) * 4];
        g_assert_cmpfloat (a[0], >=, base - 1.0);
        wall++;
        shaded += a[0] + 8 < off[(py * W + px) * 4];
      }
  g_assert_cmpuint (wall, >, 1000);
  g_assert_cmpuint (shaded, >, wall / 10);
  room_clear (&r);
}

/* Splitting drawn runs at the shaded runs: every triangle lands in exactly
 * one list, in order, coalesced. */
static void
test_split_runs (void)
{
  PlLightmap lm = { 0 };
  const PlRange shaded[] = { { 2, 3 }, { 10, 1 }, { 20, 5 } };
  for (guint i = 0; i < G_N_ELEMENTS (shaded); i++)
    PL_ARRAY_APPEND (lm.shaded_runs, shaded[i]);
  static const struct { PlRange in[3]; guint n_in; PlRange sh[3]; guint n_sh; PlRange pl[4]; guint n_pl; } cases[] = {
    { { { 0, 30 } }, 1, { { 2, 3 }, { 10, 1 }, { 20, 5 } }, 3, { { 0, 2 }, { 5, 5 }, { 11, 9 }, { 25, 5 } }, 4 },
    { { { 3, 1 }, { 9, 3 } }, 2, { { 3, 1 }, { 10, 1 } }, 2, { { 9, 1 }, { 11, 1 } }, 2 },
    { { { 5, 5 }, { 26, 2 } }, 2, { { 0, 0 } }, 0, { { 5, 5 }, { 26, 2 } }, 2 },
    { { { 22, 10 } }, 1, { { 22, 3 } }, 1, { { 25, 7 } }, 1 },
  };
  for (guint k = 0; k < G_N_ELEMENTS (cases); k++)
    {
      PlRunList in = { 0 }, sh = { 0 }, pl = { 0 };
      for (guint i = 0; i < cases[k].n_in; i++)
        PL_ARRAY_APPEND (in, cases[k].in[i]);
      guint n = pl_lightmap_split_runs (&lm, &in, &sh, &pl);
      guint want = 0;
      g_assert_cmpuint (sh.n, ==, cases[k].n_sh);
      for (guint i = 0; i < sh.n; i++)
        {
          g_assert_cmpuint (sh.v[i].first, ==, cases[k].sh[i].first);
          g_assert_cmpuint (sh.v[i].count, ==, cases[k].sh[i].count);
          want += sh.v[i].count;
        }
      g_assert_cmpuint (n, ==, want);
      g_assert_cmpuint (pl.n, ==, cases[k].n_pl);
      for (guint i = 0; i < pl.n; i++)
        {
          g_assert_cmpuint (pl.v[i].first, ==, cases[k].pl[i].first);
          g_assert_cmpuint (pl.v[i].count, ==, cases[k].pl[i].count);
        }
      PL_ARRAY_CLEAR (in);
      PL_ARRAY_CLEAR (sh);
      PL_ARRAY_CLEAR (pl);
    }
  PL_ARRAY_CLEAR (lm.shaded_runs);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/illumination/split-runs", test_split_runs);
  g_test_add_func ("/illumination/hyperbola", test_hyperbola);
  g_test_add_func ("/illumination/off-is-unshadowed", test_off_is_unshadowed);
  g_test_add_func ("/illumination/paths-agree", test_paths_agree);
  g_test_add_func ("/illumination/no-atlas", test_no_atlas);
  g_test_add_func ("/illumination/update-lights", test_update_lights);
  g_test_add_func ("/illumination/hw-light-limit", test_hw_light_limit);
  return g_test_run ();
}
