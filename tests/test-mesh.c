/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Mesh builders and transforms: closed, outward, exact counts and volumes. */
#include "config.h"

#include <math.h>

#include "pl-mesh.h"
#include "mesh-check.h"

static const guint8 grey[4] = { 128, 128, 128, 255 };
static const guint8 red[4] = { 200, 30, 30, 255 };

static double
mesh_volume (const PlMesh *m)
{
  double v;
  mc_check_outward (m, "volume", 0, &v);
  return v;
}

/* Area of the regular n-gon inscribed in a circle of radius r. */
static double
ngon_area (guint n, double r)
{
  return 0.5 * n * r * r * sin (2 * G_PI / n);
}

static void
test_box_closed (void)
{
  PlMesh m = { 0 };
  pl_mesh_add_box (&m, pl_vec3 (-1, -0.5, 0), pl_vec3 (2, 0.25, 0.75), red);
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 12);
  mc_check_hygiene (&m, "box");
  guint max_use = 0;
  /* 12 box edges and 6 face diagonals, each shared by exactly two triangles. */
  g_assert_cmpuint (mc_check_closed (&m, "box", &max_use), ==, 18);
  g_assert_cmpuint (max_use, ==, 2);
  guint nw;
  g_free (mc_weld (&m, &nw));
  g_assert_cmpuint (nw, ==, 8);
  g_assert_cmpuint (mc_check_outward (&m, "box", 0, NULL), ==, 1);
  g_assert_cmpfloat_with_epsilon (mesh_volume (&m), 3 * 0.75 * 0.75, 1e-6);
  PlBox3 b = pl_mesh_bounds (&m);
  g_assert_cmpfloat (b.min.x, ==, -1);
  g_assert_cmpfloat (b.max.y, ==, 0.25);
  g_assert_cmpfloat (b.max.z, ==, 0.75);
  /* Every vertex carries the colour it was given. */
  for (guint i = 0; i < m.vertices.n; i++)
    g_assert_cmpmem (m.vertices.v[i].color, 4, red, 4);
  pl_mesh_clear (&m);
  g_assert_cmpuint (m.vertices.n, ==, 0);
  g_assert_null (m.indices.v);
}

/* Removing one triangle must be caught: the checks can fail. */
static void
test_check_detects_hole (void)
{
  if (g_test_subprocess ())
    {
      PlMesh m = { 0 };
      pl_mesh_add_box (&m, pl_vec3 (0, 0, 0), pl_vec3 (1, 1, 1), grey);
      m.indices.n -= 3;
      mc_check_closed (&m, "holed box", NULL);
      return;
    }
  g_test_trap_subprocess (NULL, 0, G_TEST_SUBPROCESS_DEFAULT);
  g_test_trap_assert_failed ();
  g_test_trap_assert_stderr ("*holed box: edge*");
}

static void
test_check_detects_inside_out (void)
{
  if (g_test_subprocess ())
    {
      PlMesh m = { 0 };
      pl_mesh_add_box (&m, pl_vec3 (0, 0, 0), pl_vec3 (1, 1, 1), grey);
      /* Mirror the winding but keep the normals: both checks must object. */
      for (guint i = 0; i < m.indices.n; i += 3)
        {
          guint32 t = m.indices.v[i + 1];
          m.indices.v[i + 1] = m.indices.v[i + 2];
          m.indices.v[i + 2] = t;
        }
      mc_check_closed (&m, "reversed box", NULL); /* still closed */
      mc_check_hygiene (&m, "reversed box");
      return;
    }
  g_test_trap_subprocess (NULL, 0, G_TEST_SUBPROCESS_DEFAULT);
  g_test_trap_assert_failed ();
  g_test_trap_assert_stderr ("*reversed box: triangle 0 wound against*");
}

typedef struct { double r0, r1; guint segments; guint tris; } CylCase;

static void
test_cylinder_caps (void)
{
  const CylCase cases[] = {
    { 0.5, 0.5, 12, 48 },
    { 0.3, 0.1, 7, 28 },   /* frustum */
    { 0.4, 0.0, 9, 18 },   /* cone: no top cap, no collapsed triangles */
    { 0.0, 0.2, 5, 10 },   /* inverted cone */
    { 0.2, 0.2, 2, 12 },   /* segments clamp to 3 */
  };
  for (guint c = 0; c < G_N_ELEMENTS (cases); c++)
    {
      const CylCase *k = &cases[c];
      PlMesh m = { 0 };
      double z0 = 0.1, z1 = 0.9, h = z1 - z0;
      guint n = MAX (k->segments, 3u);
      pl_mesh_add_cylinder (&m, 1.0, -2.0, z0, z1, k->r0, k->r1, k->segments, grey);
      g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, k->tris);
      mc_check_solid (&m, "cylinder");
      /* Cap triangles: flat, facing straight down at z0 and straight up at z1. */
      guint down = 0, up = 0;
      for (guint t = 0; t < pl_mesh_n_triangles (&m); t++)
        {
          PlVec3 f = mc_face_cross (&m, t);
          double z = mc_pos (&m, m.indices.v[3 * t]).z;
          gboolean flat_z = fabs (f.x) < 1e-9 && fabs (f.y) < 1e-9;
          if (flat_z && f.z < 0)
            {
              g_assert_cmpfloat_with_epsilon (z, z0, 1e-6);
              down++;
            }
          else if (flat_z && f.z > 0)
            {
              g_assert_cmpfloat_with_epsilon (z, z1, 1e-6);
              up++;
            }
        }
      g_assert_cmpuint (down, ==, k->r0 > 0 ? n : 0);
      g_assert_cmpuint (up, ==, k->r1 > 0 ? n : 0);
      /* Polygonal frustum volume from the inscribed n-gons. */
      double a0 = ngon_area (n, k->r0), a1 = ngon_area (n, k->r1);
      g_assert_cmpfloat_with_epsilon (mesh_volume (&m), h / 3 * (a0 + a1 + sqrt (a0 * a1)), 1e-5);
      /* Side vertices lie on the circle around (1, −2). */
      PlBox3 b = pl_mesh_bounds (&m);
      double rmax = MAX (k->r0, k->r1);
      g_assert_cmpfloat_with_epsilon (b.max.x, 1.0 + rmax, 1e-6);
      g_assert_cmpfloat_with_epsilon (b.min.z, z0, 1e-6);
      g_assert_cmpfloat_with_epsilon (b.max.z, z1, 1e-6);
      pl_mesh_clear (&m);
    }
}

static void
test_sphere (void)
{
  const guint sizes[][2] = { { 12, 8 }, { 5, 3 }, { 3, 2 }, { 24, 16 } };
  for (guint s = 0; s < G_N_ELEMENTS (sizes); s++)
    {
      guint slices = sizes[s][0], stacks = sizes[s][1];
      PlVec3 c = pl_vec3 (0.5, 0.25, 1.5);
      double r = 0.3;
      PlMesh m = { 0 };
      pl_mesh_add_sphere (&m, c, r, slices, stacks, grey);
      g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 2 * slices * (stacks - 1));
      mc_check_solid (&m, "sphere");
      for (guint i = 0; i < m.vertices.n; i++)
        {
          PlVec3 d = pl_vec3_sub (mc_pos (&m, i), c);
          g_assert_cmpfloat_with_epsilon (sqrt (pl_vec3_dot (d, d)), r, 1e-6);
          /* Smooth shading: the normal is the radial direction. */
          g_assert_cmpfloat (pl_vec3_dot (d, mc_nrm (&m, i)) / r, >, 0.9999);
        }
      /* Each face faces away from the centre. */
      for (guint t = 0; t < pl_mesh_n_triangles (&m); t++)
        {
          const guint32 *ix = &m.indices.v[3 * t];
          PlVec3 g = pl_vec3_scale (pl_vec3_add (pl_vec3_add (mc_pos (&m, ix[0]), mc_pos (&m, ix[1])),
                                                 mc_pos (&m, ix[2])), 1.0 / 3);
          g_assert_cmpfloat (pl_vec3_dot (mc_face_cross (&m, t), pl_vec3_sub (g, c)), >, 0);
        }
      double v = mesh_volume (&m);
      g_assert_cmpfloat (v, <, 4.0 / 3 * G_PI * r * r * r);
      if (slices >= 12)
        g_assert_cmpfloat (v, >, 0.8 * 4.0 / 3 * G_PI * r * r * r);
      pl_mesh_clear (&m);
    }
}

static void
test_hcylinder_axes (void)
{
  for (int axis = 0; axis < 2; axis++)
    {
      PlMesh m = { 0 };
      PlVec3 c = pl_vec3 (1, 2, 3);
      pl_mesh_add_hcylinder (&m, c, axis, 0.8, 0.1, 10, grey);
      g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 40);
      mc_check_solid (&m, "hcylinder");
      PlBox3 b = pl_mesh_bounds (&m);
      double lo[3] = { b.min.x, b.min.y, b.min.z }, hi[3] = { b.max.x, b.max.y, b.max.z };
      double cc[3] = { c.x, c.y, c.z };
      for (int k = 0; k < 3; k++)
        {
          double half = k == axis ? 0.4 : 0.1;
          g_assert_cmpfloat (hi[k] - cc[k], <=, half + 1e-6);
          g_assert_cmpfloat (cc[k] - lo[k], <=, half + 1e-6);
          if (k == axis)
            g_assert_cmpfloat_with_epsilon (hi[k] - lo[k], 0.8, 1e-6);
        }
      g_assert_cmpfloat_with_epsilon (mesh_volume (&m), ngon_area (10, 0.1) * 0.8, 1e-6);
      pl_mesh_clear (&m);
    }
}

static void
test_strut (void)
{
  const PlVec3 ends[][2] = {
    { { 0, 0, 0 }, { 1, 2, 3 } },
    { { 0, 0, 0 }, { 0, 0, -1 } },       /* straight down */
    { { 0.3, 0.1, 0.2 }, { 0.3, 0.1, 1.2 } },
    { { -1, 0, 1 }, { 1, 0, 1 } },       /* horizontal */
  };
  for (guint i = 0; i < G_N_ELEMENTS (ends); i++)
    {
      PlVec3 a = ends[i][0], b = ends[i][1], d = pl_vec3_sub (b, a);
      double len = sqrt (pl_vec3_dot (d, d)), r = 0.05;
      PlMesh m = { 0 };
      pl_mesh_add_strut (&m, a, b, r, 8, grey);
      g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 32);
      mc_check_solid (&m, "strut");
      g_assert_cmpfloat_with_epsilon (mesh_volume (&m), ngon_area (8, r) * len, 1e-6);
      for (guint v = 0; v < m.vertices.n; v++)
        {
          PlVec3 q = pl_vec3_sub (mc_pos (&m, v), a);
          double t = pl_vec3_dot (q, d) / (len * len);
          PlVec3 off = pl_vec3_sub (q, pl_vec3_scale (d, t));
          g_assert_cmpfloat (t, >=, -1e-6);
          g_assert_cmpfloat (t, <=, 1 + 1e-6);
          g_assert_cmpfloat (sqrt (pl_vec3_dot (off, off)), <=, r + 1e-6);
        }
      pl_mesh_clear (&m);
    }
}

static void
test_chamfer_box (void)
{
  PlVec3 lo = pl_vec3 (-0.5, -0.3, 0.1), hi = pl_vec3 (0.5, 0.3, 0.4);
  PlMesh m = { 0 };
  pl_mesh_add_chamfer_box (&m, lo, hi, 0.04, grey);
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 44);
  mc_check_solid (&m, "chamfer box");
  g_assert_cmpuint (mc_check_outward (&m, "chamfer box", 0, NULL), ==, 1);
  PlBox3 b = pl_mesh_bounds (&m);
  g_assert_cmpfloat_with_epsilon (b.min.x, lo.x, 1e-6);
  g_assert_cmpfloat_with_epsilon (b.max.z, hi.z, 1e-6);
  /* Convex: every vertex lies on or behind the plane of every face. */
  for (guint t = 0; t < pl_mesh_n_triangles (&m); t++)
    {
      PlVec3 f = mc_face_cross (&m, t), a = mc_pos (&m, m.indices.v[3 * t]);
      for (guint v = 0; v < m.vertices.n; v++)
        g_assert_cmpfloat (pl_vec3_dot (f, pl_vec3_sub (mc_pos (&m, v), a)), <=, 1e-9);
    }
  /* Each of the 12 bevels cuts a prism of section bevel²/2 along its edge;
   * the 8 corners trim a little more, never more than a bevel³ each. */
  double e = 0.04, full = 1.0 * 0.6 * 0.3;
  double edges = 4 * (1.0 + 0.6 + 0.3 - 6 * e) * e * e / 2;
  double v = mesh_volume (&m);
  g_assert_cmpfloat (v, <, full - edges + 1e-9);
  g_assert_cmpfloat (v, >, full - edges - 8 * e * e * e);
  pl_mesh_clear (&m);
  /* No bevel: a plain box. */
  pl_mesh_add_chamfer_box (&m, lo, hi, 0, grey);
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 12);
  pl_mesh_clear (&m);
  /* An oversized bevel is clamped and still gives a closed convex solid. */
  pl_mesh_add_chamfer_box (&m, lo, hi, 10, grey);
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 44);
  mc_check_solid (&m, "clamped chamfer box");
  pl_mesh_clear (&m);
}

static void
test_lathe (void)
{
  /* A rectangular ring section: exact volume (r2² − r1²)·h·ngon/πr². */
  const PlVec2 ring[4] = { { 0.2, 0 }, { 0.3, 0 }, { 0.3, 0.5 }, { 0.2, 0.5 } };
  const PlVec2 ring_cw[4] = { { 0.2, 0 }, { 0.2, 0.5 }, { 0.3, 0.5 }, { 0.3, 0 } };
  for (int w = 0; w < 2; w++)
    {
      PlMesh m = { 0 };
      pl_mesh_add_lathe (&m, pl_vec3 (1, 1, 1), w ? ring_cw : ring, 4, TRUE, 16, grey);
      g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 4 * 2 * 16);
      mc_check_solid (&m, "lathe ring");
      double exact = (ngon_area (16, 0.3) - ngon_area (16, 0.2)) * 0.5;
      g_assert_cmpfloat_with_epsilon (mesh_volume (&m), exact, 1e-6);
      pl_mesh_clear (&m);
    }
  /* An open pot profile: discs close both ends; a smooth belly. */
  const PlVec2 pot[] = { { 0.10, 0 }, { 0.14, 0.08 }, { 0.16, 0.18 }, { 0.15, 0.30 }, { 0.17, 0.32 } };
  PlMesh m = { 0 };
  pl_mesh_add_lathe (&m, pl_vec3 (0, 0, 0), pot, G_N_ELEMENTS (pot), FALSE, 12, grey);
  /* 4 side segments × 24 plus two discs × 12. */
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 4 * 24 + 2 * 12);
  mc_check_solid (&m, "lathe pot");
  /* Sides are smooth-shaded around the axis (no two vertex normals of a face equal); the discs are flat. */
  guint smooth = 0;
  for (guint t = 0; t < pl_mesh_n_triangles (&m); t++)
    smooth += !mc_flat (&m, t);
  g_assert_cmpuint (smooth, ==, pl_mesh_n_triangles (&m) - 2 * 12);
  PlBox3 b = pl_mesh_bounds (&m);
  g_assert_cmpfloat_with_epsilon (b.max.z, 0.32, 1e-6);
  g_assert_cmpfloat_with_epsilon (b.max.x, 0.17, 1e-6);
  pl_mesh_clear (&m);
  /* A profile that starts on the axis needs no disc there. */
  const PlVec2 dome[] = { { 0, 0 }, { 0.2, 0.05 }, { 0.2, 0.2 } };
  pl_mesh_add_lathe (&m, pl_vec3 (0, 0, 0), dome, 3, FALSE, 8, grey);
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 8 + 16 + 8);
  mc_check_solid (&m, "lathe dome");
  pl_mesh_clear (&m);
}

static void
test_prism (void)
{
  /* An L-shaped (non-convex) profile, both windings, along each axis. */
  const PlVec2 ell[6] = { { 0, 0 }, { 0.6, 0 }, { 0.6, 0.2 }, { 0.2, 0.2 }, { 0.2, 0.5 }, { 0, 0.5 } };
  PlVec2 ell_cw[6];
  for (int i = 0; i < 6; i++)
    ell_cw[i] = ell[5 - i];
  double area = 0.6 * 0.2 + 0.2 * 0.3;
  for (int axis = 0; axis < 3; axis++)
    for (int w = 0; w < 2; w++)
      {
        PlMesh m = { 0 };
        pl_mesh_add_prism (&m, w ? ell_cw : ell, 6, axis, w ? 0.9 : -0.1, w ? -0.1 : 0.9, grey);
        g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 2 * 6 + 2 * 4);
        mc_check_solid (&m, "prism");
        g_assert_cmpfloat_with_epsilon (mesh_volume (&m), area * 1.0, 1e-6);
        /* The profile lands on the documented plane coordinates. */
        PlBox3 b = pl_mesh_bounds (&m);
        double lo[3] = { b.min.x, b.min.y, b.min.z }, hi[3] = { b.max.x, b.max.y, b.max.z };
        int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
        g_assert_cmpfloat_with_epsilon (hi[u] - lo[u], 0.6, 1e-6);
        g_assert_cmpfloat_with_epsilon (hi[v] - lo[v], 0.5, 1e-6);
        g_assert_cmpfloat_with_epsilon (lo[axis], -0.1, 1e-6);
        g_assert_cmpfloat_with_epsilon (hi[axis], 0.9, 1e-6);
        pl_mesh_clear (&m);
      }
  /* A sawtooth of 10 steps: deeply non-convex, many reflex corners. */
  PlVec2 saw[2 * 10 + 2];
  guint n = 0;
  saw[n++] = pl_vec2 (0, 0);
  for (int i = 0; i < 10; i++)
    {
      saw[n++] = pl_vec2 (i * 0.25, (i + 1) * 0.18);
      saw[n++] = pl_vec2 ((i + 1) * 0.25, (i + 1) * 0.18);
    }
  saw[n++] = pl_vec2 (2.5, 1.5);
  PlMesh m = { 0 };
  pl_mesh_add_prism (&m, saw, n, 0, 0, 1.2, grey);
  mc_check_solid (&m, "sawtooth prism");
  g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 2 * n + 2 * (n - 2));
  pl_mesh_clear (&m);
}

/* Stair flights of 3..40 steps: step corners collinear along the pitch in
 * decimal but not in binary, the case where a careless ear clipper cuts
 * zero-area triangles or pinches the polygon. */
static void
test_prism_stair_profiles (void)
{
  for (int steps = 3; steps <= 40; steps++)
    {
      double rise = 3.5 / steps, going = 4.5 / steps, hy = 2.25, slope = rise / going;
      double drop = 0.15 * sqrt (1 + slope * slope);
      PlVec2 p[2 * 40 + 3];
      guint n = 0;
      p[n++] = pl_vec2 (hy - drop / slope, 0);
      p[n++] = pl_vec2 (hy, 0);
      for (int k = 1; k <= steps; k++)
        {
          p[n++] = pl_vec2 (hy - (k - 1) * going, k * rise);
          p[n++] = pl_vec2 (k == steps ? -hy : hy - k * going, k * rise);
        }
      p[n++] = pl_vec2 (-hy, 3.5 - drop);
      PlMesh m = { 0 };
      pl_mesh_add_prism (&m, p, n, 0, -0.55, 0.55, grey);
      g_assert_cmpuint (pl_mesh_n_triangles (&m), ==, 2 * n + 2 * (n - 2));
      mc_check_solid (&m, "stair prism");
      /* Volume: the profile's area times the width. */
      double area = 0;
      for (guint i = 0; i < n; i++)
        area += pl_vec2_cross (p[i], p[(i + 1) % n]) / 2;
      g_assert_cmpfloat_with_epsilon (mesh_volume (&m), fabs (area) * 1.1, 1e-6);
      pl_mesh_clear (&m);
    }
}

static void
test_prism_refuses_self_intersecting (void)
{
  if (g_test_subprocess ())
    {
      const PlVec2 bow[4] = { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } };
      PlMesh m = { 0 };
      pl_mesh_add_prism (&m, bow, 4, 2, 0, 1, grey);
      return;
    }
  g_test_trap_subprocess (NULL, 0, G_TEST_SUBPROCESS_DEFAULT);
  g_test_trap_assert_failed ();
  g_test_trap_assert_stderr ("*not a simple polygon*");
}

/* A composite of every builder, the input for the transform tests. */
static void
build_sampler (PlMesh *m)
{
  const PlVec2 ell[6] = { { 0, 0 }, { 0.6, 0 }, { 0.6, 0.2 }, { 0.2, 0.2 }, { 0.2, 0.5 }, { 0, 0.5 } };
  const PlVec2 ring[4] = { { 0.2, 0 }, { 0.3, 0 }, { 0.3, 0.5 }, { 0.2, 0.5 } };
  pl_mesh_add_box (m, pl_vec3 (-1, -1, 0), pl_vec3 (-0.5, -0.2, 0.4), red);
  pl_mesh_add_chamfer_box (m, pl_vec3 (0, 0, 0), pl_vec3 (0.5, 0.4, 0.2), 0.03, grey);
  pl_mesh_add_cylinder (m, 1, 0, 0, 1, 0.2, 0.1, 10, grey);
  pl_mesh_add_sphere (m, pl_vec3 (0, 1, 0.5), 0.3, 10, 6, red);
  pl_mesh_add_hcylinder (m, pl_vec3 (0, -1, 1), 0, 0.5, 0.05, 6, grey);
  pl_mesh_add_strut (m, pl_vec3 (0.3, 0.2, 0.3), pl_vec3 (1, 1, 1.5), 0.04, 6, grey);
  pl_mesh_add_lathe (m, pl_vec3 (-1, 1, 0), ring, 4, TRUE, 12, red);
  pl_mesh_add_prism (m, ell, 6, 1, 1.5, 1.8, grey);
}

typedef struct { const char *what; PlVec3 scale; double yaw; PlVec3 offset; } XfCase;

static void
test_append_transformed (void)
{
  const XfCase cases[] = {
    { "identity", { 1, 1, 1 }, 0, { 0, 0, 0 } },
    { "rotation", { 1, 1, 1 }, 0.7, { 3, -2, 0.5 } },
    { "scale", { 2, 0.5, 1.5 }, -1.1, { 0, 0, 0 } },
    { "mirror x", { -1, 1, 1 }, 0.3, { 1, 1, 0 } },
    { "mirror y", { 1, -0.8, 1.2 }, 2.0, { 0, 0, 0 } },
    { "mirror z", { 1, 1, -1 }, 0, { 0, 0, 2 } },
    { "mirror xy", { -1, -1, 1 }, 0, { 0, 0, 0 } },
    { "mirror all", { -1.5, -0.5, -2 }, 4.0, { -5, 5, 1 } },
  };
  PlMesh src = { 0 };
  build_sampler (&src);
  mc_check_solid (&src, "sampler");
  double v0 = mesh_volume (&src);
  for (guint c = 0; c < G_N_ELEMENTS (cases); c++)
    {
      const XfCase *k = &cases[c];
      PlMesh dst = { 0 };
      /* Something already in dst: indices of the appended part must be offset. */
      pl_mesh_add_box (&dst, pl_vec3 (10, 10, 0), pl_vec3 (11, 11, 1), grey);
      guint nv0 = dst.vertices.n, ni0 = dst.indices.n;
      pl_mesh_append_transformed (&dst, &src, k->scale, k->yaw, k->offset);
      g_assert_cmpuint (dst.vertices.n, ==, nv0 + src.vertices.n);
      g_assert_cmpuint (dst.indices.n, ==, ni0 + src.indices.n);
      mc_check_solid (&dst, k->what);
      double det = fabs (k->scale.x * k->scale.y * k->scale.z);
      g_assert_cmpfloat_with_epsilon (mesh_volume (&dst), 1.0 + det * v0, 1e-4 * (1 + det * v0));
      /* Positions follow scale, then yaw, then offset. */
      double cy = cos (k->yaw), sy = sin (k->yaw);
      for (guint i = 0; i < src.vertices.n; i += 37)
        {
          PlVec3 p = mc_pos (&src, i), q = mc_pos (&dst, nv0 + i);
          double x = p.x * k->scale.x, y = p.y * k->scale.y;
          g_assert_cmpfloat_with_epsilon (q.x, k->offset.x + x * cy - y * sy, 1e-5);
          g_assert_cmpfloat_with_epsilon (q.y, k->offset.y + x * sy + y * cy, 1e-5);
          g_assert_cmpfloat_with_epsilon (q.z, k->offset.z + p.z * k->scale.z, 1e-5);
          g_assert_cmpmem (dst.vertices.v[nv0 + i].color, 4, src.vertices.v[i].color, 4);
        }
      pl_mesh_clear (&dst);
    }
  /* Appending a mesh to itself doubles it and stays valid. */
  PlMesh self = { 0 };
  pl_mesh_copy (&self, &src);
  pl_mesh_append_transformed (&self, &self, pl_vec3 (-1, 1, 1), 0, pl_vec3 (5, 0, 0));
  g_assert_cmpuint (self.indices.n, ==, 2 * src.indices.n);
  mc_check_solid (&self, "self append");
  g_assert_cmpfloat_with_epsilon (mesh_volume (&self), 2 * v0, 1e-4);
  pl_mesh_clear (&self);
  pl_mesh_clear (&src);
}

static void
test_append_affine_shear (void)
{
  PlMesh src = { 0 }, dst = { 0 };
  build_sampler (&src);
  double v0 = mesh_volume (&src);
  /* A shear and a general mirror (det = −1.3): normals by the inverse transpose. */
  const double mats[][3][4] = {
    { { 1, 0.5, 0, 0 }, { 0, 1, 0, 0 }, { 0.3, 0, 1, 0 } },
    { { 0, 1.3, 0, 1 }, { 1, 0, 0, 2 }, { 0, 0, 1, 3 } },
  };
  for (guint k = 0; k < G_N_ELEMENTS (mats); k++)
    {
      const double (*a)[4] = mats[k];
      double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                   a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                   a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
      pl_mesh_append_affine (&dst, &src, a);
      mc_check_solid (&dst, "affine");
      g_assert_cmpfloat_with_epsilon (mesh_volume (&dst), fabs (det) * v0, 1e-4);
      pl_mesh_clear (&dst);
    }
  pl_mesh_clear (&src);
}

static void
test_copy (void)
{
  PlMesh a = { 0 }, b = { 0 };
  build_sampler (&a);
  pl_mesh_add_box (&b, pl_vec3 (0, 0, 0), pl_vec3 (1, 1, 1), grey); /* overwritten */
  pl_mesh_copy (&b, &a);
  g_assert_cmpuint (b.vertices.n, ==, a.vertices.n);
  g_assert_cmpmem (b.vertices.v, b.vertices.n * sizeof (PlVertex), a.vertices.v, a.vertices.n * sizeof (PlVertex));
  g_assert_cmpmem (b.indices.v, b.indices.n * sizeof (guint32), a.indices.v, a.indices.n * sizeof (guint32));
  pl_mesh_clear (&a);
  pl_mesh_copy (&b, &a); /* copying an empty mesh */
  g_assert_cmpuint (b.vertices.n, ==, 0);
  g_assert_cmpuint (b.indices.n, ==, 0);
  pl_mesh_clear (&b);
  PlBox3 e = pl_mesh_bounds (&b);
  g_assert_cmpfloat (e.min.x, >, e.max.x);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/mesh/box/closed", test_box_closed);
  g_test_add_func ("/mesh/check/detects-hole", test_check_detects_hole);
  g_test_add_func ("/mesh/check/detects-inside-out", test_check_detects_inside_out);
  g_test_add_func ("/mesh/cylinder/caps", test_cylinder_caps);
  g_test_add_func ("/mesh/sphere", test_sphere);
  g_test_add_func ("/mesh/hcylinder/axes", test_hcylinder_axes);
  g_test_add_func ("/mesh/strut", test_strut);
  g_test_add_func ("/mesh/chamfer-box", test_chamfer_box);
  g_test_add_func ("/mesh/lathe", test_lathe);
  g_test_add_func ("/mesh/prism", test_prism);
  g_test_add_func ("/mesh/prism/stair-profiles", test_prism_stair_profiles);
  g_test_add_func ("/mesh/prism/refuses-self-intersecting", test_prism_refuses_self_intersecting);
  g_test_add_func ("/mesh/append/transformed", test_append_transformed);
  g_test_add_func ("/mesh/append/affine", test_append_affine_shear);
  g_test_add_func ("/mesh/copy", test_copy);
  return g_test_run ();
}
