/* SPDX-License-Identifier: GPL-3.0-or-later */
/* render-fixture.h: shared by the render tests — one headless EGL context
 * per test program, a hand-built two-room scene whose visibility is known by
 * construction, and the camera convention recomputed independently of the
 * renderer (from the comment in core/pl-wedge.h) so the tests check it.
 *
 * Plan (metres), one storey (floor 0, height 3), walls 0.2 thick:
 *   cell 0 "A" [0,4]x[0,4], cell 1 "B" [4,8]x[0,4]
 *   the wall x = 4 between them has door 0 at y in [1.5, 2.5], head 2.1
 *   object 0: a desk in A at (3, 1); object 1: a locker in B at (6.5, 2),
 *   straight behind the door as seen from A's eye point (1, 2, 1.6). */
#pragma once

#include <math.h>
#include <string.h>
#include <epoxy/gl.h>

#include "pl-scene.h"
#include "pl-catalog.h"
#include "pl-model.h"
#include "pl-egl.h"
#include "pl-renderer.h"

/* The test program's context: created on first use, kept for the whole
 * process (never eglTerminate: see PLATFORM.md). NULL when headless EGL is
 * unavailable; `why` then says so, for g_test_skip(). */
static PlEglContext *fixture_ctx;
static char *fixture_ctx_error;

static inline PlEglContext *
fixture_egl (const char **why)
{
  if (fixture_ctx == NULL && fixture_ctx_error == NULL)
    {
      GError *error = NULL;
      fixture_ctx = pl_egl_context_new (&error);
      if (fixture_ctx == NULL)
        {
          fixture_ctx_error = g_strdup_printf ("no headless EGL: %s", error->message);
          g_error_free (error);
        }
    }
  if (why != NULL)
    *why = fixture_ctx_error;
  return fixture_ctx;
}

/* Skips the current test when there is no EGL; use as the first statement. */
#define FIXTURE_REQUIRE_EGL()                                  \
  G_STMT_START {                                               \
    const char *why_ = NULL;                                   \
    if (fixture_egl (&why_) == NULL)                           \
      {                                                        \
        g_test_skip (why_);                                    \
        return;                                                \
      }                                                        \
  } G_STMT_END

static inline void
fixture_wall (PlScene *s, double ax, double ay, double bx, double by)
{
  pl_scene_add_wall (s, 0, pl_vec2 (ax, ay), pl_vec2 (bx, by), 0.2, 3);
}

static inline PlScene *
fixture_two_rooms (gboolean door_open, gboolean lights)
{
  PlScene *s = pl_scene_new (NULL);
  guint desk, locker;
  g_assert_true (pl_catalog_lookup (s->catalog, "desk", &desk));
  g_assert_true (pl_catalog_lookup (s->catalog, "locker", &locker));
  pl_scene_add_storey (s, "ground", 0, 3);
  fixture_wall (s, 4, 0, 4, 4);                 /* wall 0: A | B, carries the door */
  fixture_wall (s, 0, 0, 4, 0);
  fixture_wall (s, 4, 0, 8, 0);
  fixture_wall (s, 8, 0, 8, 4);
  fixture_wall (s, 8, 4, 4, 4);
  fixture_wall (s, 4, 4, 0, 4);
  fixture_wall (s, 0, 4, 0, 0);
  PlOpening door = { PL_OPENING_DOOR, 0, 1.5, 1.0, 0, 2.1, door_open, PL_HINGE_START, 1 };
  pl_scene_add_opening (s, &door);
  const PlVec2 a[4] = { { 0, 0 }, { 4, 0 }, { 4, 4 }, { 0, 4 } };
  const PlVec2 b[4] = { { 4, 0 }, { 8, 0 }, { 8, 4 }, { 4, 4 } };
  pl_scene_add_cell (s, "A", PL_CELL_ROOM, 0, a, 4);
  pl_scene_add_cell (s, "B", PL_CELL_ROOM, 0, b, 4);
  PlVec2 pa, pb;
  pl_scene_opening_segment (s, 0, &pa, &pb);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, 0, 1, pa, pb, 0);
  pl_scene_add_object (s, desk, 0, pl_vec3 (3, 1, 0), 0, pl_vec3 (1, 1, 1));
  pl_scene_add_object (s, locker, 0, pl_vec3 (6.5, 2, 0), G_PI / 2, pl_vec3 (1, 1, 1));
  if (lights)
    {
      pl_scene_add_light (s, 0, pl_vec3 (2, 2, 2.95), 1.0);
      pl_scene_add_light (s, 0, pl_vec3 (6, 2, 2.95), 1.0);
    }
  pl_scene_finish (s);
  GError *error = NULL;
  if (!pl_scene_validate (s, &error))
    g_error ("fixture scene invalid: %s", error->message);
  return s;
}

static inline PlView
fixture_view (double x, double y, double z, double yaw, double pitch, guint width, guint height)
{
  PlView v = { 0 };
  v.eye = pl_vec3 (x, y, z);
  v.yaw = yaw;
  v.pitch = pitch;
  v.fov = G_PI / 2;
  v.aspect = (double) width / height;
  v.near = 0.05;
  v.far = 200;
  v.storey = 0;
  return v;
}

/* The convention of core/pl-wedge.h, recomputed here: FALSE when p is
 * behind the eye; else its pixel position (x right, y down, pixel centres at
 * +0.5) in a width × height image. */
static inline gboolean
fixture_project (const PlView *v, PlVec3 p, guint width, guint height, double *px, double *py)
{
  *px = *py = -1;
  double cy = cos (v->yaw), sy = sin (v->yaw), cp = cos (v->pitch), sp = sin (v->pitch);
  PlVec3 f = pl_vec3 (cp * cy, cp * sy, sp), r = pl_vec3 (sy, -cy, 0), u = pl_vec3 (-sp * cy, -sp * sy, cp);
  PlVec3 d = pl_vec3_sub (p, v->eye);
  double depth = pl_vec3_dot (d, f);
  if (depth <= 1e-9)
    return FALSE;
  double th = tan (v->fov / 2), tv = th / v->aspect;
  double xn = pl_vec3_dot (d, r) / depth / th, yn = pl_vec3_dot (d, u) / depth / tv;
  *px = (xn + 1) / 2 * width;
  *py = (1 - yn) / 2 * height;
  return TRUE;
}

static inline gboolean
fixture_is_clear (const guint8 *px, const PlRenderOptions *o)
{
  for (int c = 0; c < 3; c++)
    if (abs ((int) px[c] - (int) lround (o->clear_color[c] * 255)) > 1)
      return FALSE;
  return TRUE;
}
