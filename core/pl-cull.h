/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-cull.h: the culling interface shared by every method.
 *
 * A PlCuller reads a finished scene and its model (never modifies them) and,
 * for a PlView, fills a PlVisibleSet: the cells, objects and — for polygon
 * level methods — the triangle ids to draw, plus PlCullStats. Every method is
 * conservative: it never culls anything that contributes a pixel. The culler
 * keeps scratch memory between calls, so a frame allocates nothing once warm;
 * a culler is used from one thread at a time. */
#pragma once

#include "pl-types.h"
#include "pl-array.h"
#include "pl-bitset.h"
#include "pl-scene.h"
#include "pl-model.h"

G_BEGIN_DECLS

typedef enum {
  PL_CULL_NONE,
  PL_CULL_VFC_BOX,
  PL_CULL_VFC_CIRCLE,
  PL_CULL_PVS_VFC,
  PL_CULL_DV_OBJECT,
  PL_CULL_DV_POLYGON,
  PL_CULL_N_METHODS
} PlCullMethod;

/* "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon". */
const char *pl_cull_method_name       (PlCullMethod method);
gboolean    pl_cull_method_from_name  (const char *name, PlCullMethod *method);

typedef struct {
  PlVec3 eye;
  double yaw;           /* radians, counter-clockwise from +x */
  double pitch;         /* radians, up positive */
  double fov;           /* horizontal field of view, radians, in (0, pi) */
  double aspect;        /* width / height */
  double near, far;
  guint  storey;        /* the storey whose cells contain the eye */
} PlView;

typedef struct {
  guint   cells_visited;
  guint   portals_tested;
  guint   objects_tested;
  guint   objects_accepted;
  guint   polygons_tested;
  guint   polygons_accepted;
  guint   triangles_drawn;  /* what the renderer will draw for this set */
  guint64 ns;               /* wall time of the cull, nanoseconds */
} PlCullStats;

typedef struct {
  PlCullMethod method;
  PlBitset     cells;       /* cells whose architecture is drawn */
  PlBitset     objects;     /* objects drawn */
  PlBitset     doors;       /* door leaves (per opening) drawn */
  gboolean     polygon_level;
  /* Polygon level only: the triangle ids to draw (architecture, doors and the
   * objects that were tested per triangle). Objects wholly inside a wedge skip
   * the wedge test but are back-face culled, so they too appear here triangle
   * by triangle. Cell and door bits of a polygon-level set only say what was
   * visited; objects still set in `objects` are drawn whole. */
  PL_ARRAY (guint32) polygons;
  PlCullStats  stats;
} PlVisibleSet;

void pl_visible_set_init  (PlVisibleSet *set, const PlScene *scene);
void pl_visible_set_clear (PlVisibleSet *set);
void pl_visible_set_reset (PlVisibleSet *set);

typedef struct _PlCuller PlCuller;
typedef struct _PlPvs    PlPvs;
typedef struct _PlDvTrace PlDvTrace;

PlCuller *pl_culler_new      (const PlScene *scene, const PlModel *model);
void      pl_culler_free     (PlCuller *culler);
/* The PVS used by PL_CULL_PVS_VFC (borrowed; NULL means none: pvs+vfc then
 * falls back to VFC and says so in its stats). */
void      pl_culler_set_pvs  (PlCuller *culler, const PlPvs *pvs);
/* Runs one method. `trace` may be NULL; DV methods fill it when given.
 * Returns FALSE only when the eye is in no cell; the set then holds what VFC
 * alone accepts (conservative). */
gboolean  pl_culler_run      (PlCuller *culler, PlCullMethod method, const PlView *view,
                              PlVisibleSet *out, PlDvTrace *trace);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlCuller, pl_culler_free)

G_END_DECLS
