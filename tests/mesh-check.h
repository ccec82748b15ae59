/* SPDX-License-Identifier: GPL-3.0-or-later */
/* mesh-check.h: mesh hygiene checks shared by test-mesh and test-catalog.
 *
 * The checks:
 *  - indices in range, no triangle with area <= 1e-10 m², normals of unit length;
 *  - winding agrees with the stored normals: the face normal cross(b−a, c−a) has a
 *    positive dot product with each of its three vertex normals (this covers
 *    smooth-shaded curved parts, whose vertex normals lean at most half a facet
 *    angle away from the face), and for flat-shaded faces (three equal vertex
 *    normals) the unit face normal must match the stored one to within 0.999;
 *  - closed and consistently wound: vertices welded by exact position, every
 *    directed edge a→b is matched by as many b→a (true for any union of closed
 *    outward- or inward-wound solids, even when they share edges);
 *  - outward: every connected piece (welded) encloses a positive signed volume,
 *    which rules out a solid wound inside out. */
#pragma once

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pl-mesh.h"

static inline PlVec3
mc_pos (const PlMesh *m, guint32 i)
{
  const float *p = m->vertices.v[i].position;
  return pl_vec3 (p[0], p[1], p[2]);
}

static inline PlVec3
mc_nrm (const PlMesh *m, guint32 i)
{
  const float *p = m->vertices.v[i].normal;
  return pl_vec3 (p[0], p[1], p[2]);
}

static inline PlVec3
mc_face_cross (const PlMesh *m, guint t)
{
  const guint32 *ix = &m->indices.v[3 * t];
  PlVec3 a = mc_pos (m, ix[0]), b = mc_pos (m, ix[1]), c = mc_pos (m, ix[2]);
  return pl_vec3_cross (pl_vec3_sub (b, a), pl_vec3_sub (c, a));
}

static inline gboolean
mc_flat (const PlMesh *m, guint t)
{
  const guint32 *ix = &m->indices.v[3 * t];
  return memcmp (m->vertices.v[ix[0]].normal, m->vertices.v[ix[1]].normal, sizeof (float[3])) == 0 &&
         memcmp (m->vertices.v[ix[0]].normal, m->vertices.v[ix[2]].normal, sizeof (float[3])) == 0;
}

/* Indices, areas, unit normals and winding against normals. `what` names the mesh in failures. */
static inline void
mc_check_hygiene (const PlMesh *m, const char *what)
{
  g_assert_cmpuint (m->indices.n % 3, ==, 0);
  g_assert_cmpuint (m->indices.n, >, 0);
  for (guint i = 0; i < m->indices.n; i++)
    if (m->indices.v[i] >= m->vertices.n)
      g_error ("%s: index %u = %u out of range (%u vertices)", what, i, m->indices.v[i], m->vertices.n);
  for (guint i = 0; i < m->vertices.n; i++)
    {
      PlVec3 n = mc_nrm (m, i), p = mc_pos (m, i);
      double len = sqrt (pl_vec3_dot (n, n));
      if (!(fabs (len - 1) < 1e-4))
        g_error ("%s: vertex %u normal length %g", what, i, len);
      if (!isfinite (p.x) || !isfinite (p.y) || !isfinite (p.z))
        g_error ("%s: vertex %u not finite", what, i);
    }
  for (guint t = 0; t < pl_mesh_n_triangles (m); t++)
    {
      PlVec3 cr = mc_face_cross (m, t);
      double area = 0.5 * sqrt (pl_vec3_dot (cr, cr));
      if (!(area > 1e-10))
        g_error ("%s: triangle %u is degenerate (area %g)", what, t, area);
      PlVec3 f = pl_vec3_scale (cr, 0.5 / area);
      for (int k = 0; k < 3; k++)
        {
          double d = pl_vec3_dot (f, mc_nrm (m, m->indices.v[3 * t + k]));
          if (!(d > 0))
            g_error ("%s: triangle %u wound against its vertex %d normal (dot %g)", what, t, k, d);
        }
      if (mc_flat (m, t))
        {
          double d = pl_vec3_dot (f, mc_nrm (m, m->indices.v[3 * t]));
          if (!(d > 0.999))
            g_error ("%s: flat triangle %u normal off its face (dot %g)", what, t, d);
        }
    }
}

typedef struct { float p[3]; guint32 v; } McKey;

static inline int
mc_key_cmp (const void *a, const void *b)
{
  const McKey *x = a, *y = b;
  for (int k = 0; k < 3; k++)
    if (x->p[k] != y->p[k])
      return x->p[k] < y->p[k] ? -1 : 1;
  return x->v < y->v ? -1 : x->v > y->v;
}

static inline int
mc_u64_cmp (const void *a, const void *b)
{
  guint64 x = *(const guint64 *) a, y = *(const guint64 *) b;
  return x < y ? -1 : x > y;
}

/* Welds vertices by exact position: returns a new array mapping each vertex to
 * its weld class, and the number of classes in *n_out. */
static inline guint32 *
mc_weld (const PlMesh *m, guint *n_out)
{
  McKey *k = g_new (McKey, m->vertices.n);
  for (guint i = 0; i < m->vertices.n; i++)
    {
      for (int j = 0; j < 3; j++)
        k[i].p[j] = m->vertices.v[i].position[j] + 0.0f; /* −0 and +0 weld */
      k[i].v = i;
    }
  qsort (k, m->vertices.n, sizeof *k, mc_key_cmp);
  guint32 *id = g_new (guint32, m->vertices.n);
  guint n = 0;
  for (guint i = 0; i < m->vertices.n; i++)
    {
      if (i > 0 && memcmp (k[i].p, k[i - 1].p, sizeof k[i].p) != 0)
        n++;
      id[k[i].v] = n;
    }
  *n_out = m->vertices.n ? n + 1 : 0;
  g_free (k);
  return id;
}

/* Directed edge balance after welding. Returns the number of distinct
 * undirected edges; *max_use gets the largest number of triangles sharing one. */
static inline guint
mc_check_closed (const PlMesh *m, const char *what, guint *max_use)
{
  guint nw;
  guint32 *id = mc_weld (m, &nw);
  guint ne = m->indices.n;
  guint64 *e = g_new (guint64, ne);
  for (guint t = 0; t < pl_mesh_n_triangles (m); t++)
    for (int k = 0; k < 3; k++)
      {
        guint64 a = id[m->indices.v[3 * t + k]], b = id[m->indices.v[3 * t + (k + 1) % 3]];
        if (a == b)
          g_error ("%s: triangle %u has two corners at one position", what, t);
        e[3 * t + k] = a << 32 | b;
      }
  qsort (e, ne, sizeof *e, mc_u64_cmp);
  guint undirected = 0, mx = 0;
  for (guint i = 0; i < ne;)
    {
      guint j = i;
      while (j < ne && e[j] == e[i])
        j++;
      guint64 rev = (e[i] & 0xffffffffu) << 32 | e[i] >> 32;
      guint64 *lo = bsearch (&rev, e, ne, sizeof *e, mc_u64_cmp);
      guint nrev = 0;
      if (lo)
        {
          while (lo > e && lo[-1] == rev)
            lo--;
          while (lo < e + ne && *lo == rev)
            lo++, nrev++;
        }
      if (nrev != j - i)
        g_error ("%s: edge %u→%u used %u times, reverse %u times (open or inconsistently wound)",
                 what, (guint) (e[i] >> 32), (guint) (e[i] & 0xffffffffu), j - i, nrev);
      if ((e[i] >> 32) < (e[i] & 0xffffffffu))
        undirected++, mx = MAX (mx, 2 * (j - i));
      i = j;
    }
  if (max_use)
    *max_use = mx;
  g_free (e);
  g_free (id);
  return undirected;
}

static inline guint32
mc_find (guint32 *parent, guint32 x)
{
  while (parent[x] != x)
    x = parent[x] = parent[parent[x]];
  return x;
}

/* Signed volume of every welded connected piece; each must exceed min_volume.
 * Returns the number of pieces; *total gets the sum of the volumes. */
static inline guint
mc_check_outward (const PlMesh *m, const char *what, double min_volume, double *total)
{
  guint nw;
  guint32 *id = mc_weld (m, &nw);
  guint32 *parent = g_new (guint32, nw);
  for (guint i = 0; i < nw; i++)
    parent[i] = i;
  for (guint i = 0; i < m->indices.n; i += 3)
    for (int k = 1; k < 3; k++)
      {
        guint32 a = mc_find (parent, id[m->indices.v[i]]), b = mc_find (parent, id[m->indices.v[i + k]]);
        if (a != b)
          parent[a] = b;
      }
  double *vol = g_new0 (double, nw);
  PlBox3 bb = pl_mesh_bounds (m);
  PlVec3 o = pl_vec3_scale (pl_vec3_add (bb.min, bb.max), 0.5);
  for (guint t = 0; t < pl_mesh_n_triangles (m); t++)
    {
      const guint32 *ix = &m->indices.v[3 * t];
      PlVec3 a = pl_vec3_sub (mc_pos (m, ix[0]), o), b = pl_vec3_sub (mc_pos (m, ix[1]), o);
      PlVec3 c = pl_vec3_sub (mc_pos (m, ix[2]), o);
      vol[mc_find (parent, id[ix[0]])] += pl_vec3_dot (a, pl_vec3_cross (b, c)) / 6.0;
    }
  guint pieces = 0;
  double sum = 0;
  for (guint i = 0; i < nw; i++)
    if (mc_find (parent, i) == i)
      {
        pieces++;
        sum += vol[i];
        if (!(vol[i] > min_volume))
          g_error ("%s: a piece encloses volume %g (inside out or flat)", what, vol[i]);
      }
  if (total)
    *total = sum;
  g_free (vol);
  g_free (parent);
  g_free (id);
  return pieces;
}

/* All three checks. */
static inline void
mc_check_solid (const PlMesh *m, const char *what)
{
  mc_check_hygiene (m, what);
  mc_check_closed (m, what, NULL);
  mc_check_outward (m, what, 0, NULL);
}
