/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-generate.h: deterministic building generators.
 *
 * The same preset, seed and size always give the same scene, byte for byte
 * once saved, on every machine (a private PRNG, no libc rand, no hash order). */
#pragma once

#include "pl-scene.h"

G_BEGIN_DECLS

#define PL_GENERATE_ERROR (pl_generate_error_quark ())
GQuark pl_generate_error_quark (void);
typedef enum { PL_GENERATE_ERROR_PRESET, PL_GENERATE_ERROR_SIZE } PlGenerateError;

typedef struct {
  const char *preset;   /* "department" or "grid" */
  guint64     seed;     /* default 1 */
  guint       cells;    /* grid: approximate number of cells (0: preset default) */
  guint       objects;  /* grid: approximate number of objects (0: about 10 per room) */
  guint       storeys;  /* grid: number of storeys joined by stairs (0: 1) */
} PlGenerateOptions;

PlScene *pl_generate      (const PlGenerateOptions *options, PlCatalog *catalog, GError **error);
/* The department's tour: 1409 frames through both storeys. Returns NULL
 * when the scene is not a department (the cells the route visits by name,
 * its stairwells and staircase are missing). */
PlPath  *pl_generate_tour (const PlScene *department);

G_END_DECLS
