/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-mesh-private.h: vertex and triangle emitters shared by the mesh builders
 * (pl-mesh.c, pl-mesh-sweep.c). Internal to core. */
#pragma once

#include <math.h>
#include <string.h>

#include "pl-mesh.h"

/* Appends one vertex; returns its index. The normal is stored as given. */
static inline guint32
pl_mesh_emit_vertex (PlMesh *m, PlVec3 p, PlVec3 n, const guint8 rgba[4])
{
  PlVertex *v = PL_ARRAY_PUSH (m->vertices);
  v->position[0] = (float) p.x; v->position[1] = (float) p.y; v->position[2] = (float) p.z;
  v->normal[0] = (float) n.x; v->normal[1] = (float) n.y; v->normal[2] = (float) n.z;
  memcpy (v->color, rgba, 4);
  return m->vertices.n - 1;
}

/* Appends the triangle a, b, c (indices of existing vertices). */
static inline void
pl_mesh_emit_triangle (PlMesh *m, guint32 a, guint32 b, guint32 c)
{
  PL_ARRAY_APPEND (m->indices, a);
  PL_ARRAY_APPEND (m->indices, b);
  PL_ARRAY_APPEND (m->indices, c);
}

/* v scaled to unit length; the zero vector stays zero. */
static inline PlVec3
pl_mesh_unit (PlVec3 v)
{
  double l = sqrt (pl_vec3_dot (v, v));
  return l > 0 ? pl_vec3_scale (v, 1.0 / l) : v;
}
