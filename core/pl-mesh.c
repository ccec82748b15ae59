/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-mesh"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-mesh-private.h"

/* Every builder here emits closed, outward-wound solids: when the vertices
 * are welded by position, every directed edge a→b is matched by one b→a.
 * Builders never emit zero-area triangles (collapsed rings at poles and cone
 * tips are skipped), so the catalog's hygiene tests can hold them to it. */

void
pl_mesh_clear (PlMesh *m)
{
  PL_ARRAY_CLEAR (m->vertices);
  PL_ARRAY_CLEAR (m->indices);
}

void
pl_mesh_copy (PlMesh *dst, const PlMesh *src)
{
  pl_mesh_clear (dst);
  dst->vertices.v = pl_array_reserve (NULL, &dst->vertices.cap, MAX (src->vertices.n, 1u), sizeof (PlVertex));
  memcpy (dst->vertices.v, src->vertices.v, src->vertices.n * sizeof (PlVertex));
  dst->vertices.n = src->vertices.n;
  dst->indices.v = pl_array_reserve (NULL, &dst->indices.cap, MAX (src->indices.n, 1u), sizeof (guint32));
  memcpy (dst->indices.v, src->indices.v, src->indices.n * sizeof (guint32));
  dst->indices.n = src->indices.n;
}

/* The general affine append. Positions map by p' = A p + t. Normals map by
 * the inverse transpose of A, which is the cofactor matrix divided by det A;
 * only the direction matters, so cofactor × sign(det) is used and then
 * normalised. A mirroring A (det < 0) turns counter-clockwise triangles
 * clockwise as seen from outside, so their index order is swapped back.
 * A singular A (|det| below 1e-300) is refused: normals would be undefined.
 * src may equal dst. */
void
pl_mesh_append_affine (PlMesh *dst, const PlMesh *src, const double a[3][4])
{
  double cof[3][3];
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++)
      {
        int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        cof[r][c] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
      }
  double det = a[0][0] * cof[0][0] + a[0][1] * cof[0][1] + a[0][2] * cof[0][2];
  g_return_if_fail (isfinite (det) && fabs (det) > 1e-300);
  double sgn = det < 0 ? -1.0 : 1.0;
  gboolean flip = det < 0;
  guint n_src_v = src->vertices.n, n_src_i = src->indices.n;
  guint base = dst->vertices.n, ibase = dst->indices.n;

  dst->vertices.v = pl_array_reserve (dst->vertices.v, &dst->vertices.cap, base + n_src_v, sizeof (PlVertex));
  dst->indices.v = pl_array_reserve (dst->indices.v, &dst->indices.cap, ibase + n_src_i, sizeof (guint32));
  /* Re-read src after the reserves: when src == dst the blocks may have moved. */
  for (guint i = 0; i < n_src_v; i++)
    {
      PlVertex v = src->vertices.v[i];
      PlVertex *o = &dst->vertices.v[base + i];
      double n[3];
      for (int r = 0; r < 3; r++)
        {
          o->position[r] = (float) (a[r][0] * v.position[0] + a[r][1] * v.position[1] +
                                    a[r][2] * v.position[2] + a[r][3]);
          /* (A^-T)[r][c] = cof[r][c] / det. */
          n[r] = sgn * (cof[r][0] * v.normal[0] + cof[r][1] * v.normal[1] + cof[r][2] * v.normal[2]);
        }
      double len = sqrt (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int r = 0; r < 3; r++)
        o->normal[r] = (float) (len > 0 ? n[r] / len : 0.0);
      memcpy (o->color, v.color, 4);
    }
  for (guint i = 0; i < n_src_i; i += 3)
    {
      guint32 t0 = src->indices.v[i], t1 = src->indices.v[i + 1], t2 = src->indices.v[i + 2];
      guint32 *o = &dst->indices.v[ibase + i];
      o[0] = base + t0;
      o[1] = base + (flip ? t2 : t1);
      o[2] = base + (flip ? t1 : t2);
    }
  dst->vertices.n = base + n_src_v;
  dst->indices.n = ibase + n_src_i;
}

void
pl_mesh_append_transformed (PlMesh *dst, const PlMesh *src, PlVec3 scale, double yaw, PlVec3 offset)
{
  double c = cos (yaw), s = sin (yaw);
  /* Rz(yaw) · diag(scale), then the offset. */
  const double a[3][4] = {
    { c * scale.x, -s * scale.y, 0, offset.x },
    { s * scale.x, c * scale.y, 0, offset.y },
    { 0, 0, scale.z, offset.z },
  };
  pl_mesh_append_affine (dst, src, a);
}

PlBox3
pl_mesh_bounds (const PlMesh *m)
{
  PlBox3 b = pl_box3_empty ();
  for (guint i = 0; i < m->vertices.n; i++)
    {
      const float *p = m->vertices.v[i].position;
      pl_box3_add (&b, pl_vec3 (p[0], p[1], p[2]));
    }
  return b;
}

void
pl_mesh_add_quad (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, PlVec3 d, const guint8 rgba[4])
{
  PlVec3 n = pl_mesh_unit (pl_vec3_cross (pl_vec3_sub (b, a), pl_vec3_sub (c, a)));
  guint32 i0 = pl_mesh_emit_vertex (m, a, n, rgba), i1 = pl_mesh_emit_vertex (m, b, n, rgba);
  guint32 i2 = pl_mesh_emit_vertex (m, c, n, rgba), i3 = pl_mesh_emit_vertex (m, d, n, rgba);
  pl_mesh_emit_triangle (m, i0, i1, i2);
  pl_mesh_emit_triangle (m, i0, i2, i3);
}

void
pl_mesh_add_triangle (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, const guint8 rgba[4])
{
  PlVec3 n = pl_mesh_unit (pl_vec3_cross (pl_vec3_sub (b, a), pl_vec3_sub (c, a)));
  guint32 i0 = pl_mesh_emit_vertex (m, a, n, rgba), i1 = pl_mesh_emit_vertex (m, b, n, rgba);
  pl_mesh_emit_triangle (m, i0, i1, pl_mesh_emit_vertex (m, c, n, rgba));
}

/* A flat convex polygon (3 or more corners in cyclic order, either
 * direction) whose front must face along `outward`: the order is reversed
 * when the corners run clockwise seen from that side. Fan-triangulated. */
static void
add_polygon_facing (PlMesh *m, const PlVec3 *p, guint n, PlVec3 outward, const guint8 rgba[4])
{
  /* Newell's normal: robust for any planar polygon, whatever the fan's first corner. */
  PlVec3 nn = { 0, 0, 0 };
  for (guint i = 0; i < n; i++)
    nn = pl_vec3_add (nn, pl_vec3_cross (p[i], p[(i + 1) % n]));
  gboolean rev = pl_vec3_dot (nn, outward) < 0;
  PlVec3 nrm = pl_mesh_unit (rev ? pl_vec3_scale (nn, -1) : nn);
  guint32 first = m->vertices.n;
  for (guint i = 0; i < n; i++)
    pl_mesh_emit_vertex (m, p[rev ? n - 1 - i : i], nrm, rgba);
  for (guint i = 1; i + 1 < n; i++)
    pl_mesh_emit_triangle (m, first, first + i, first + i + 1);
}

void
pl_mesh_add_box (PlMesh *m, PlVec3 lo, PlVec3 hi, const guint8 rgba[4])
{
  PlVec3 p[8];
  for (guint i = 0; i < 8; i++)
    p[i] = pl_vec3 (i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  pl_mesh_add_quad (m, p[0], p[2], p[3], p[1], rgba); /* bottom, -z */
  pl_mesh_add_quad (m, p[4], p[5], p[7], p[6], rgba); /* top, +z */
  pl_mesh_add_quad (m, p[0], p[1], p[5], p[4], rgba); /* -y */
  pl_mesh_add_quad (m, p[2], p[6], p[7], p[3], rgba); /* +y */
  pl_mesh_add_quad (m, p[0], p[4], p[6], p[2], rgba); /* -x */
  pl_mesh_add_quad (m, p[1], p[3], p[7], p[5], rgba); /* +x */
}

/* Corner of a chamfered box: signs s[] pick the octant, `axis` the face the
 * point lies on (that coordinate at full extent, the other two inset). */
static PlVec3
chamfer_corner (PlVec3 c, PlVec3 h, double bevel, const int s[3], int axis)
{
  double q[3] = { h.x, h.y, h.z };
  double o[3];
  for (int k = 0; k < 3; k++)
    o[k] = s[k] * (k == axis ? q[k] : q[k] - bevel);
  return pl_vec3 (c.x + o[0], c.y + o[1], c.z + o[2]);
}

void
pl_mesh_add_chamfer_box (PlMesh *m, PlVec3 lo, PlVec3 hi, double bevel, const guint8 rgba[4])
{
  PlVec3 c = pl_vec3_scale (pl_vec3_add (lo, hi), 0.5);
  PlVec3 h = pl_vec3_scale (pl_vec3_sub (hi, lo), 0.5);
  double hmin = MIN (h.x, MIN (h.y, h.z));
  /* A bevel of half the thinnest size or more would fold faces onto each other. */
  bevel = MIN (bevel, 0.45 * hmin);
  if (!(bevel > 1e-6))
    {
      pl_mesh_add_box (m, lo, hi, rgba);
      return;
    }
  static const int cyc[4][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  for (int axis = 0; axis < 3; axis++)
    {
      int b = (axis + 1) % 3, d = (axis + 2) % 3;
      for (int sa = -1; sa <= 1; sa += 2)
        {
          /* The face on the plane coordinate[axis] = sa·h. */
          PlVec3 p[4];
          for (int k = 0; k < 4; k++)
            {
              int s[3];
              s[axis] = sa; s[b] = cyc[k][0]; s[d] = cyc[k][1];
              p[k] = chamfer_corner (c, h, bevel, s, axis);
            }
          double o[3] = { 0, 0, 0 };
          o[axis] = sa;
          add_polygon_facing (m, p, 4, pl_vec3 (o[0], o[1], o[2]), rgba);
        }
      /* The four bevel strips parallel to `axis`, between the faces of b and d. */
      for (int k = 0; k < 4; k++)
        {
          int s[3];
          s[b] = cyc[k][0]; s[d] = cyc[k][1];
          PlVec3 q[4];
          s[axis] = -1; q[0] = chamfer_corner (c, h, bevel, s, b);
          s[axis] = 1;  q[1] = chamfer_corner (c, h, bevel, s, b);
          q[2] = chamfer_corner (c, h, bevel, s, d);
          s[axis] = -1; q[3] = chamfer_corner (c, h, bevel, s, d);
          double w[3] = { 0, 0, 0 };
          w[b] = s[b]; w[d] = s[d];
          add_polygon_facing (m, q, 4, pl_vec3 (w[0], w[1], w[2]), rgba);
        }
    }
  /* Corner triangles. */
  for (int i = 0; i < 8; i++)
    {
      int s[3] = { i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1 };
      PlVec3 t[3] = { chamfer_corner (c, h, bevel, s, 0), chamfer_corner (c, h, bevel, s, 1),
                      chamfer_corner (c, h, bevel, s, 2) };
      add_polygon_facing (m, t, 3, pl_vec3 (s[0], s[1], s[2]), rgba);
    }
}

void
pl_mesh_add_cylinder (PlMesh *m, double cx, double cy, double z0, double z1,
                      double r0, double r1, guint segments, const guint8 rgba[4])
{
  /* (r0, z0) → (r1, z1) closed through the axis: the lathe caps the ends and
   * drops the collapsed triangles when a radius is zero (a cone). */
  const PlVec2 profile[2] = { { r0, 0 }, { r1, z1 - z0 } };
  g_return_if_fail (z1 > z0 && r0 >= 0 && r1 >= 0 && (r0 > 0 || r1 > 0));
  pl_mesh_add_lathe (m, pl_vec3 (cx, cy, z0), profile, 2, FALSE, segments, rgba);
}

/* Appends src moved into the frame whose columns are u, v, w (orthonormal,
 * right-handed) with origin o. */
static void
append_in_frame (PlMesh *dst, const PlMesh *src, PlVec3 u, PlVec3 v, PlVec3 w, PlVec3 o)
{
  const double a[3][4] = {
    { u.x, v.x, w.x, o.x },
    { u.y, v.y, w.y, o.y },
    { u.z, v.z, w.z, o.z },
  };
  pl_mesh_append_affine (dst, src, a);
}

void
pl_mesh_add_hcylinder (PlMesh *m, PlVec3 c, int axis, double len, double r, guint segments, const guint8 rgba[4])
{
  /* Build along z at the origin, then turn z onto the axis with a rotation
   * (a cyclic permutation of the coordinates), so the winding holds. */
  PlMesh tmp = { 0 };
  pl_mesh_add_cylinder (&tmp, 0, 0, -len / 2, len / 2, r, r, segments, rgba);
  if (axis == 0)
    append_in_frame (m, &tmp, pl_vec3 (0, 1, 0), pl_vec3 (0, 0, 1), pl_vec3 (1, 0, 0), c);
  else
    append_in_frame (m, &tmp, pl_vec3 (0, 0, 1), pl_vec3 (1, 0, 0), pl_vec3 (0, 1, 0), c);
  pl_mesh_clear (&tmp);
}

void
pl_mesh_add_strut (PlMesh *m, PlVec3 a, PlVec3 b, double r, guint segments, const guint8 rgba[4])
{
  PlVec3 d = pl_vec3_sub (b, a);
  double len = sqrt (pl_vec3_dot (d, d));
  g_return_if_fail (len > 1e-9 && r > 0);
  PlVec3 w = pl_vec3_scale (d, 1.0 / len);
  /* Any unit u perpendicular to w; v = w × u makes (u, v, w) right-handed. */
  PlVec3 helper = fabs (w.z) < 0.9 ? pl_vec3 (0, 0, 1) : pl_vec3 (1, 0, 0);
  PlVec3 u = pl_mesh_unit (pl_vec3_cross (helper, w));
  PlVec3 v = pl_vec3_cross (w, u);
  PlMesh tmp = { 0 };
  pl_mesh_add_cylinder (&tmp, 0, 0, 0, len, r, r, segments, rgba);
  append_in_frame (m, &tmp, u, v, w, a);
  pl_mesh_clear (&tmp);
}

void
pl_mesh_add_sphere (PlMesh *m, PlVec3 c, double r, guint slices, guint stacks, const guint8 rgba[4])
{
  slices = MAX (slices, 3u);
  stacks = MAX (stacks, 2u);
  guint32 base = m->vertices.n;
  for (guint j = 0; j <= stacks; j++)
    {
      double phi = G_PI * j / stacks;
      for (guint i = 0; i < slices; i++)
        {
          double th = 2 * G_PI * i / slices;
          /* The poles are exactly on the axis, so all their copies weld together. */
          double sp = (j == 0 || j == stacks) ? 0.0 : sin (phi);
          double cp = j == 0 ? 1.0 : j == stacks ? -1.0 : cos (phi);
          PlVec3 n = pl_vec3 (sp * cos (th), sp * sin (th), -cp);
          pl_mesh_emit_vertex (m, pl_vec3_add (c, pl_vec3_scale (n, r)), n, rgba);
        }
    }
  for (guint j = 0; j < stacks; j++)
    for (guint i = 0; i < slices; i++)
      {
        guint32 a = base + j * slices + i, b = base + j * slices + (i + 1) % slices;
        guint32 a2 = a + slices, b2 = b + slices;
        if (j > 0)
          pl_mesh_emit_triangle (m, a, b, b2);
        if (j + 1 < stacks)
          pl_mesh_emit_triangle (m, a, b2, a2);
      }
}
