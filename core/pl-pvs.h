/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-pvs.h: the potential visible set, precomputed in the manner of Teller and Séquin.
 *
 * Cell-to-cell: cell B is in A's set when some line stabs a portal sequence
 * from A to B (a 2D linear feasibility problem per sequence). Cell-to-object:
 * an object is in A's set when such a line reaches its bounds. The result
 * reflects the door states it was computed with: pl_pvs_is_stale() compares
 * against the scene's revision. */
#pragma once

#include <gio/gio.h>
#include "pl-cull.h"

G_BEGIN_DECLS

typedef void (*PlPvsProgress) (double fraction, gpointer user_data);

/* Computes the PVS of every cell. `progress` (may be NULL) is called from the
 * computing thread; `cancellable` stops it early (returns NULL with
 * G_IO_ERROR_CANCELLED). Safe to call on a worker thread as long as the
 * scene is not mutated meanwhile (work on a pl_scene_copy()). */
PlPvs    *pl_pvs_compute        (const PlScene *scene, PlPvsProgress progress, gpointer user_data,
                                 GCancellable *cancellable, GError **error);
void      pl_pvs_free           (PlPvs *pvs);
const PlBitset *pl_pvs_cells    (const PlPvs *pvs, guint cell);
const PlBitset *pl_pvs_objects  (const PlPvs *pvs, guint cell);
gsize     pl_pvs_memory_bytes   (const PlPvs *pvs);
guint64   pl_pvs_compute_ns     (const PlPvs *pvs);
/* Scene revision the PVS was computed at; stale when the scene has moved on. */
guint64   pl_pvs_revision       (const PlPvs *pvs);
gboolean  pl_pvs_is_stale       (const PlPvs *pvs, const PlScene *scene);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlPvs, pl_pvs_free)

G_END_DECLS
