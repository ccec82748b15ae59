/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-mesh"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-mesh.h"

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

void
pl_mesh_append_transformed (PlMesh *dst, const PlMesh *src, PlVec3 scale, double yaw, PlVec3 offset)
{
  double c = cos (yaw), s = sin (yaw);
  guint base = dst->vertices.n;
  /* Normals transform by the inverse transpose of the scale. */
  double inv[3] = { 1.0 / scale.x, 1.0 / scale.y, 1.0 / scale.z };
  gboolean flip = scale.x * scale.y * scale.z < 0;

  dst->vertices.v = pl_array_reserve (dst->vertices.v, &dst->vertices.cap, base + src->vertices.n, sizeof (PlVertex));
  for (guint i = 0; i < src->vertices.n; i++)
    {
      const PlVertex *v = &src->vertices.v[i];
      PlVertex *o = &dst->vertices.v[base + i];
      double x = v->position[0] * scale.x, y = v->position[1] * scale.y, z = v->position[2] * scale.z;
      o->position[0] = (float) (offset.x + x * c - y * s);
      o->position[1] = (float) (offset.y + x * s + y * c);
      o->position[2] = (float) (offset.z + z);
      double nx = v->normal[0] * inv[0], ny = v->normal[1] * inv[1], nz = v->normal[2] * inv[2];
      double len = sqrt (nx * nx + ny * ny + nz * nz);
      if (len > 0)
        nx /= len, ny /= len, nz /= len;
      o->normal[0] = (float) (nx * c - ny * s);
      o->normal[1] = (float) (nx * s + ny * c);
      o->normal[2] = (float) nz;
      memcpy (o->color, v->color, 4);
    }
  dst->vertices.n = base + src->vertices.n;

  guint ibase = dst->indices.n;
  dst->indices.v = pl_array_reserve (dst->indices.v, &dst->indices.cap, ibase + src->indices.n, sizeof (guint32));
  for (guint i = 0; i < src->indices.n; i += 3)
    {
      guint32 *o = &dst->indices.v[ibase + i];
      o[0] = base + src->indices.v[i];
      o[1] = base + src->indices.v[i + (flip ? 2 : 1)];
      o[2] = base + src->indices.v[i + (flip ? 1 : 2)];
    }
  dst->indices.n = ibase + src->indices.n;
}

PlBox3
pl_mesh_bounds (const PlMesh *m)
{
  PlBox3 b = pl_box3_empty ();
  for (guint i = 0; i < m->vertices.n; i++)
    pl_box3_add (&b, pl_vec3 (m->vertices.v[i].position[0], m->vertices.v[i].position[1], m->vertices.v[i].position[2]));
  return b;
}

static guint32
add_vertex (PlMesh *m, PlVec3 p, PlVec3 n, const guint8 rgba[4])
{
  PlVertex *v = PL_ARRAY_PUSH (m->vertices);
  v->position[0] = (float) p.x; v->position[1] = (float) p.y; v->position[2] = (float) p.z;
  v->normal[0] = (float) n.x; v->normal[1] = (float) n.y; v->normal[2] = (float) n.z;
  memcpy (v->color, rgba, 4);
  return m->vertices.n - 1;
}

static void
add_tri (PlMesh *m, guint32 a, guint32 b, guint32 c)
{
  PL_ARRAY_APPEND (m->indices, a);
  PL_ARRAY_APPEND (m->indices, b);
  PL_ARRAY_APPEND (m->indices, c);
}

static PlVec3
unit (PlVec3 v)
{
  double l = sqrt (pl_vec3_dot (v, v));
  return l > 0 ? pl_vec3_scale (v, 1.0 / l) : v;
}

void
pl_mesh_add_quad (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, PlVec3 d, const guint8 rgba[4])
{
  PlVec3 n = unit (pl_vec3_cross (pl_vec3_sub (b, a), pl_vec3_sub (c, a)));
  guint32 i0 = add_vertex (m, a, n, rgba), i1 = add_vertex (m, b, n, rgba);
  guint32 i2 = add_vertex (m, c, n, rgba), i3 = add_vertex (m, d, n, rgba);
  add_tri (m, i0, i1, i2);
  add_tri (m, i0, i2, i3);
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

void
pl_mesh_add_cylinder (PlMesh *m, double cx, double cy, double z0, double z1,
                      double r0, double r1, guint segments, const guint8 rgba[4])
{
  segments = MAX (segments, 3u);
  double slope = (r0 - r1) / MAX (z1 - z0, 1e-9);
  /* Side: shared vertices along each ring for smooth shading. */
  guint32 base = m->vertices.n;
  for (guint i = 0; i < segments; i++)
    {
      double a = 2 * G_PI * i / segments, c = cos (a), s = sin (a);
      PlVec3 n = unit (pl_vec3 (c, s, slope));
      add_vertex (m, pl_vec3 (cx + r0 * c, cy + r0 * s, z0), n, rgba);
      add_vertex (m, pl_vec3 (cx + r1 * c, cy + r1 * s, z1), n, rgba);
    }
  for (guint i = 0; i < segments; i++)
    {
      guint32 a0 = base + 2 * i, a1 = a0 + 1;
      guint32 b0 = base + 2 * ((i + 1) % segments), b1 = b0 + 1;
      add_tri (m, a0, b0, b1);
      add_tri (m, a0, b1, a1);
    }
  /* Caps as fans around a centre vertex. */
  for (guint cap = 0; cap < 2; cap++)
    {
      double z = cap ? z1 : z0, r = cap ? r1 : r0;
      if (r <= 0)
        continue;
      PlVec3 n = pl_vec3 (0, 0, cap ? 1 : -1);
      guint32 centre = add_vertex (m, pl_vec3 (cx, cy, z), n, rgba);
      guint32 ring = m->vertices.n;
      for (guint i = 0; i < segments; i++)
        {
          double a = 2 * G_PI * i / segments;
          add_vertex (m, pl_vec3 (cx + r * cos (a), cy + r * sin (a), z), n, rgba);
        }
      for (guint i = 0; i < segments; i++)
        {
          guint32 a = ring + i, b = ring + (i + 1) % segments;
          if (cap)
            add_tri (m, centre, a, b);
          else
            add_tri (m, centre, b, a);
        }
    }
}

void
pl_mesh_add_hcylinder (PlMesh *m, PlVec3 c, int axis, double len, double r, guint segments, const guint8 rgba[4])
{
  /* Build along z at the origin, then swap axes. */
  PlMesh tmp = { 0 };
  pl_mesh_add_cylinder (&tmp, 0, 0, -len / 2, len / 2, r, r, segments, rgba);
  for (guint i = 0; i < tmp.vertices.n; i++)
    {
      PlVertex *v = &tmp.vertices.v[i];
      float p[3] = { v->position[0], v->position[1], v->position[2] };
      float n[3] = { v->normal[0], v->normal[1], v->normal[2] };
      /* (x, y, z) -> axis x: (z, x, y); axis y: (y, z, x); both are rotations, so winding holds. */
      if (axis == 0)
        {
          v->position[0] = p[2]; v->position[1] = p[0]; v->position[2] = p[1];
          v->normal[0] = n[2]; v->normal[1] = n[0]; v->normal[2] = n[1];
        }
      else
        {
          v->position[0] = p[1]; v->position[1] = p[2]; v->position[2] = p[0];
          v->normal[0] = n[1]; v->normal[1] = n[2]; v->normal[2] = n[0];
        }
    }
  pl_mesh_append_transformed (m, &tmp, pl_vec3 (1, 1, 1), 0, c);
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
          PlVec3 n = pl_vec3 (sin (phi) * cos (th), sin (phi) * sin (th), -cos (phi));
          add_vertex (m, pl_vec3_add (c, pl_vec3_scale (n, r)), n, rgba);
        }
    }
  for (guint j = 0; j < stacks; j++)
    for (guint i = 0; i < slices; i++)
      {
        guint32 a = base + j * slices + i, b = base + j * slices + (i + 1) % slices;
        guint32 a2 = a + slices, b2 = b + slices;
        if (j > 0)
          add_tri (m, a, b, b2);
        if (j + 1 < stacks)
          add_tri (m, a, b2, a2);
      }
}
