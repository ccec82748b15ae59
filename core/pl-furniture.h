/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-furniture.h: the parametric builders behind the catalog. Internal to core. */
#pragma once

#include "pl-catalog.h"

G_BEGIN_DECLS

typedef struct {
  const char *name;
  const char *label;
  /* Fills t->mesh, half_extent, height, top_height and top_half_extent. */
  void      (*build) (PlFurnitureType *t);
} PlFurnitureSpec;

/* The builders, in catalog order (the order is part of nothing on disk: files use names). */
const PlFurnitureSpec *pl_furniture_specs (guint *n);

G_END_DECLS
