/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-mesh.h: indexed triangle meshes with normals and colours, and builders
 * for the primitives that furniture and architecture are made of. */
#pragma once

#include "pl-types.h"
#include "pl-array.h"

G_BEGIN_DECLS

typedef struct {
  float   position[3];
  float   normal[3];
  guint8  color[4];     /* RGBA, diffuse reflectance */
} PlVertex;

typedef struct {
  PL_ARRAY (PlVertex) vertices;
  PL_ARRAY (guint32)  indices;   /* three per triangle, counter-clockwise seen from outside */
} PlMesh;

static inline guint pl_mesh_n_triangles (const PlMesh *m) { return m->indices.n / 3; }
void   pl_mesh_clear        (PlMesh *m);
void   pl_mesh_copy         (PlMesh *dst, const PlMesh *src);
/* Appends src transformed by: scale, then rotation by yaw about +z, then translation. */
void   pl_mesh_append_transformed (PlMesh *dst, const PlMesh *src, PlVec3 scale, double yaw, PlVec3 offset);
PlBox3 pl_mesh_bounds       (const PlMesh *m);

/* Primitive builders append to m with flat per-face normals. `rgba` is the colour. */
void   pl_mesh_add_box      (PlMesh *m, PlVec3 min, PlVec3 max, const guint8 rgba[4]);
/* Vertical cylinder (or cone frustum when r0 != r1) around (cx, cy) from z0 to z1, `segments` sides, capped. */
void   pl_mesh_add_cylinder (PlMesh *m, double cx, double cy, double z0, double z1,
                             double r0, double r1, guint segments, const guint8 rgba[4]);
/* Horizontal cylinder along x or y (axis 0 = x, 1 = y), centre c, length len. */
void   pl_mesh_add_hcylinder (PlMesh *m, PlVec3 c, int axis, double len, double r, guint segments, const guint8 rgba[4]);
/* UV sphere. */
void   pl_mesh_add_sphere   (PlMesh *m, PlVec3 c, double r, guint slices, guint stacks, const guint8 rgba[4]);
/* A planar convex quad (CCW from the side its normal faces). */
void   pl_mesh_add_quad     (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, PlVec3 d, const guint8 rgba[4]);

G_END_DECLS
