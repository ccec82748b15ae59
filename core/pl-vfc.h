/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-vfc.h: 2D view frustum culling tests (paper §4.3) on scene entities.
 *
 * These are the per-entity tests that the vfc-box, vfc-circle and pvs+vfc
 * methods of pl_culler_run() apply; they are exported so that other modules
 * (references, verification) test things exactly the same way. All are
 * conservative: TRUE whenever the entity may be inside the wedge. */
#pragma once

#include "pl-scene.h"
#include "pl-wedge.h"

G_BEGIN_DECLS

/* The rectangular-box test: the object's rotated footprint rectangle
 * (PlObject.footprint, which contains its mesh's plan projection) against
 * the wedge, up to four point tests. Exact. */
gboolean pl_vfc_object_box    (const PlWedge *wedge, const PlObject *object);

/* The circular-bound test of paper Figure 4: one point test of the bounding
 * circle's centre against the wedge's bounds moved out by its radius.
 * Conservative (accepts a little more than the circle itself). */
gboolean pl_vfc_object_circle (const PlWedge *wedge, const PlObject *object);

/* The world axis-aligned box's plan footprint (PlObject.box) against the
 * wedge. Exact. Looser than pl_vfc_object_box() for rotated objects. */
gboolean pl_vfc_object_aabb   (const PlWedge *wedge, const PlObject *object);

/* A cell's architecture is drawn when its polygon meets the wedge: all of a
 * cell's polygons lie inside its 3D block (paper §3). Exact. */
gboolean pl_vfc_cell          (const PlWedge *wedge, const PlCell *cell);

G_END_DECLS
