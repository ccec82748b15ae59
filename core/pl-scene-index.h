/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene-index.h: a uniform grid over the cells of a scene, for finding the
 * cells near a box or point without scanning every cell.
 *
 * pl_scene_finish() uses it to find each object's cells in expected constant
 * time, so finishing a scene of thousands of cells and a million objects is
 * linear in its size. */
#pragma once

#include "pl-scene.h"

G_BEGIN_DECLS

typedef struct _PlCellIndex PlCellIndex;

/* Builds the index of `s`'s cells from their derived bounds (call after the
 * cell part of pl_scene_finish()). The index refers to `s` and is invalid
 * once cells are added, removed or moved. */
PlCellIndex *pl_cell_index_new   (const PlScene *s);
void         pl_cell_index_free  (PlCellIndex *index);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlCellIndex, pl_cell_index_free)

/* The cells of `storey` whose bounds overlap `box` (closed boxes), ascending
 * and each once. Returns the count; *cells points into the index's scratch
 * space and stays valid until the next query (one thread at a time). */
guint        pl_cell_index_query (PlCellIndex *index, guint storey, const PlBox2 *box, const guint **cells);

G_END_DECLS
