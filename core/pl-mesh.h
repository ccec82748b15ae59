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
/* Appends src mapped by the affine map p' = A·p + t, with a[r] = { A[r][0], A[r][1], A[r][2], t[r] }.
 * Normals map by the inverse transpose and are renormalised; when det A < 0 (a mirror) the
 * triangles' order is swapped so they stay counter-clockwise from outside. A must be invertible
 * (a critical is raised and nothing appended otherwise). src may be dst. */
void   pl_mesh_append_affine (PlMesh *dst, const PlMesh *src, const double a[3][4]);
PlBox3 pl_mesh_bounds       (const PlMesh *m);

/* Primitive builders append to m; `rgba` is the colour of every vertex. Boxes, quads and caps
 * are flat-shaded, the curved sides of cylinders and spheres smooth-shaded. Box, cylinder,
 * hcylinder and sphere are closed solids (see below). */
void   pl_mesh_add_box      (PlMesh *m, PlVec3 min, PlVec3 max, const guint8 rgba[4]);
/* Vertical cylinder (or cone frustum when r0 != r1) around (cx, cy) from z0 to z1, `segments` sides, capped.
 * z1 > z0; one radius may be 0 (a cone). 4·segments triangles (2·segments for a cone). */
void   pl_mesh_add_cylinder (PlMesh *m, double cx, double cy, double z0, double z1,
                             double r0, double r1, guint segments, const guint8 rgba[4]);
/* Horizontal cylinder along x or y (axis 0 = x, 1 = y), centre c, length len: 4·segments triangles. */
void   pl_mesh_add_hcylinder (PlMesh *m, PlVec3 c, int axis, double len, double r, guint segments, const guint8 rgba[4]);
/* UV sphere, poles on the z axis: 2·slices·(stacks − 1) triangles. */
void   pl_mesh_add_sphere   (PlMesh *m, PlVec3 c, double r, guint slices, guint stacks, const guint8 rgba[4]);
/* A planar convex quad (CCW from the side its normal faces). */
void   pl_mesh_add_quad     (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, PlVec3 d, const guint8 rgba[4]);

/* A flat triangle, counter-clockwise from the side its normal faces (an open piece: build
 * closed solids from several). */
void   pl_mesh_add_triangle (PlMesh *m, PlVec3 a, PlVec3 b, PlVec3 c, const guint8 rgba[4]);

/* Every builder below makes a closed solid wound counter-clockwise from outside and never
 * emits a zero-area triangle. Triangle counts are given so callers can budget meshes. */

/* Axis-aligned box whose 12 edges are bevelled by `bevel` (clamped to 0.45 of the smallest
 * half size): 6 faces, 12 strips, 8 corner triangles = 44 triangles, flat-shaded. bevel <= 0
 * gives a plain box (12 triangles). */
void   pl_mesh_add_chamfer_box (PlMesh *m, PlVec3 min, PlVec3 max, double bevel, const guint8 rgba[4]);
/* Cylinder of radius r from a to b (any direction), `segments` sides, capped: 4·segments
 * triangles. Smooth sides, flat caps. */
void   pl_mesh_add_strut    (PlMesh *m, PlVec3 a, PlVec3 b, double r, guint segments, const guint8 rgba[4]);
/* Surface of revolution about the vertical axis through c. profile[i] = (r, z − c.z).
 * Open profile (loop FALSE): a side from profile[0] to profile[n−1], closed with flat discs at
 * ends whose r > 0; the solid is the region between the profile and the axis. Loop TRUE: the
 * profile is a closed ring section (all r > 0), e.g. a hollow shade. Either winding is accepted.
 * Bends under 40° between profile segments are smooth-shaded, sharper ones are creases.
 * 2·segments triangles per profile segment off the axis, segments per segment touching it. */
void   pl_mesh_add_lathe    (PlMesh *m, PlVec3 c, const PlVec2 *profile, guint n, gboolean loop,
                             guint segments, const guint8 rgba[4]);
/* Extrusion of a simple polygon (either winding; no repeated or collinear consecutive
 * corners) along axis 0 = x, 1 = y, 2 = z from w0 to w1. The profile's coordinates are
 * (y, z) for axis x, (x, z) for axis y, (x, y) for axis z. Flat-shaded, ear-clipped caps:
 * 2·n + 2·(n − 2) triangles. A polygon that is not simple raises a critical. */
void   pl_mesh_add_prism    (PlMesh *m, const PlVec2 *profile, guint n, int axis, double w0, double w1,
                             const guint8 rgba[4]);

G_END_DECLS
