/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-model.h: the 3D model built from a scene.
 *
 * All geometry is in world space in one shared-vertex indexed mesh. Triangles
 * are grouped: first the architecture of every cell (walls with their
 * openings cut, floor, ceiling; contiguous per cell, in cell order), then the
 * door leaves (per opening), then the objects (per object, in object order).
 * A triangle's index in this buffer is its stable polygon id, valid until the
 * scene's topology changes (cells, walls or openings added or removed).
 * Vertices are grouped the same way, so moving an object or swinging a door
 * rewrites only its own vertex block. */
#pragma once

#include "pl-types.h"
#include "pl-mesh.h"
#include "pl-scene.h"

G_BEGIN_DECLS

typedef enum {
  PL_OWNER_CELL,        /* architecture of a cell */
  PL_OWNER_DOOR,        /* door leaf of an opening */
  PL_OWNER_OBJECT,      /* furniture */
} PlOwnerKind;

typedef struct {
  guint8  kind;         /* PlOwnerKind */
  guint32 index;        /* cell, opening or object index */
} PlTriOwner;

struct _PlModel {
  PlMesh      mesh;             /* vertices and indices, world space */
  PlTriOwner *owners;           /* per triangle */
  float      *tri_normals;      /* per triangle: unit face normal, 3 floats */
  guint       n_cells, n_openings, n_objects;
  PlRange    *cell_tris;        /* per cell: its architecture triangles */
  PlRange    *door_tris;        /* per opening: its door leaf (count 0 for windows) */
  PlRange    *object_tris;      /* per object */
  PlRange    *cell_verts, *door_verts, *object_verts;  /* vertex blocks, same grouping */
  PlBox3     *cell_blocks;      /* per cell: 3D bounding block of the cell (polygon × floor..ceiling) */
  guint       n_arch_triangles, n_door_triangles, n_object_triangles;
};

/* Builds the model of a finished scene (pl_scene_finish() called). Never fails
 * on a validated scene; the result is owned by the caller. */
PlModel *pl_model_build         (const PlScene *scene);
void     pl_model_free          (PlModel *model);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlModel, pl_model_free)

static inline guint pl_model_n_triangles (const PlModel *m) { return m->mesh.indices.n / 3; }

/* Rewrites object i's vertices from its current transform (same type). */
void     pl_model_update_object (PlModel *model, const PlScene *scene, guint object);
/* Rewrites the door leaf of opening i for its current open state. */
void     pl_model_update_door   (PlModel *model, const PlScene *scene, guint opening);

G_END_DECLS
