/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-catalog.h: the furniture catalog — parametric meshes generated in code.
 *
 * Each type's mesh is in local coordinates: the footprint is centred on the
 * origin, the base rests at z = 0, +y is the front. The catalog is immutable
 * once built and reference-counted so scenes and copies can share it. */
#pragma once

#include "pl-types.h"
#include "pl-mesh.h"

G_BEGIN_DECLS

typedef struct {
  const char *name;           /* stable identifier used in scene files: "desk" */
  const char *label;          /* English display name: "Desk" */
  PlMesh      mesh;
  PlVec2      half_extent;    /* footprint half sizes along local x and y */
  double      height;         /* overall height */
  double      top_height;     /* height of the supporting top surface; 0 when nothing can rest on it */
  PlVec2      top_half_extent;/* supporting surface half sizes, centred */
} PlFurnitureType;

PlCatalog             *pl_catalog_new      (void);
PlCatalog             *pl_catalog_ref      (PlCatalog *catalog);
void                   pl_catalog_unref    (PlCatalog *catalog);
guint                  pl_catalog_n_types  (const PlCatalog *catalog);
const PlFurnitureType *pl_catalog_get      (const PlCatalog *catalog, guint type);
/* Looks a type up by name; returns FALSE when there is none. */
gboolean               pl_catalog_lookup   (const PlCatalog *catalog, const char *name, guint *type);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlCatalog, pl_catalog_unref)

G_END_DECLS
