/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-lightmap-private.h: shared by the two halves of the wall shadow atlas
 * bake: faces and packing (pl-lightmap.c), texels (pl-lightmap-texels.c).
 * The contract is pl-lightmap.c's file comment. */
#pragma once

#include <math.h>
#include "pl-render-private.h"

G_BEGIN_DECLS

#define MAX_LIGHT_CELLS 4   /* cells a lamp's position is located in, at most */

typedef struct {
  guint cell;
  float n[3];
  double offset;              /* n · p on the plane */
  PL_ARRAY (guint) tris;
  PL_ARRAY (guint) lamps;     /* scene lights shading the face */
  PL_ARRAY (double) plane;    /* per lamp: its distance to the plane */
  double amin, amax, bmin, bmax;
  guint nu, nv;               /* interior texels */
  guint x0, y0;               /* atlas position of the chart's border */
} Face;

typedef struct {
  const PlScene *scene;
  const PlModel *model;
  double range;
  PlGpuLight *lights;         /* every scene light */
  guint8 *lamp_cells_n;
  guint  *lamp_cells;
  PL_ARRAY (Face) faces;
} Baker;

/* The face's in-plane axes: e horizontal along the wall, f = n × e (up for a
 * vertical wall). */
static inline void
pl_lightmap_face_axes (const float n[3], double e[3], double f[3])
{
  double el = sqrt ((double) n[0] * n[0] + (double) n[1] * n[1]);
  e[0] = el > 0 ? -n[1] / el : 1;
  e[1] = el > 0 ? n[0] / el : 0;
  e[2] = 0;
  f[0] = n[1] * e[2] - n[2] * e[1];
  f[1] = n[2] * e[0] - n[0] * e[2];
  f[2] = n[0] * e[1] - n[1] * e[0];
  double fl = sqrt (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (int a = 0; a < 3; a++)
    f[a] /= fl > 0 ? fl : 1;
}

static inline const float *
pl_lightmap_tri_pos (const PlModel *m, guint t, guint c)
{
  return m->mesh.vertices.v[m->mesh.indices.v[3 * t + c]].position;
}

/* Evaluates every texel of `face`'s chart (border included) into lm->texels,
 * writes its vertices' atlas coordinates into lm->uv and marks in
 * lm->tri_shaded its triangles whose footprint is not all white. */
void _pl_lightmap_bake_face (const Baker *b, const Face *face, PlLightmap *lm);

G_END_DECLS
