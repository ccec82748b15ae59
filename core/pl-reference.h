/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-reference.h: the exact 2D visibility reference, the judge of every culler.
 *
 * For a view, the reference computes the visibility region of the eye inside
 * the plan wedge of the view (pl_wedge_from_view) by an angular sweep over
 * the occluders of the eye's storey, and through stair footprints over those
 * of the storeys they join. From that region it derives what is truly
 * visible in 2D: cells, objects (the convex hull of the object's projected
 * mesh meets the region), door leaves and triangles (the plan projection
 * meets the region and the eye is not strictly behind the triangle's plane).
 *
 * Occluders. Each wall is a solid rectangle (centre line ± half thickness),
 * cut across by its openings: open doors and windows leave a gap; a closed
 * door fills its gap with a slab as thick as the door leaf (4 cm, centred),
 * so the near jambs and the leaf stay visible and the far side does not.
 * Walls occlude at full height whatever their height or the openings' sills
 * and heads (the plan is 2D). A solid occludes through its edges that face
 * the eye (eye strictly outside the edge's line); an eye inside a wall's
 * thickness therefore sees through that wall, as a camera inside it would
 * once back faces are culled; a solid of another storey that stands where
 * the eye is in plan stays opaque (the eye is not inside it). Furniture and
 * open door leaves never occlude.
 *
 * Stairs. A ray that enters the footprint of a stair cell (its polygon) goes
 * on, from the point where it enters, over the occluders of the storey on
 * the other side of the stair portal, and keeps going on its own storey too.
 * Stair portals are followed transitively, never back through the portal a
 * ray came up or down.
 *
 * Ties and tolerance. The sweep orders directions exactly (pl_orient2d) and
 * ignores sight lines of zero angular width (a ray that passes exactly
 * through a corner where two solids touch sees nothing). "Meets the region"
 * is decided with one tolerance, eps = 1e-9 of the scene's scale M (largest
 * coordinate) for the scene's double data, plus 2^-22 M where the model's
 * float faces meet the double walls. Areal shapes (cells, object hulls,
 * door leaves, floors and other non-vertical triangles) meet the region when
 * their interiors overlap it by eps: touching along an edge or at a point
 * shows no pixel. Vertical faces (a segment in plan) meet it when they come
 * within eps of it (towards visible: a face seen along the region's
 * boundary counts), after losing 4 eps at each end so that a face hidden
 * inside a solid does not count for touching the region at one end. The
 * bounds of the wedge and the directions between pieces are exact rays, so
 * only the scene's 1e-9 M applies there. "Not strictly behind" accepts a
 * triangle whose plane (through its float vertices, the geometry as drawn,
 * computed in double) passes within 1e-9 M of the eye.
 *
 * Independence: nothing here uses the cullers' code; only pl-geom's exact
 * orientation and the shared wedge of a view. */
#pragma once

#include "pl-types.h"
#include "pl-array.h"
#include "pl-bitset.h"
#include "pl-scene.h"
#include "pl-model.h"
#include "pl-cull.h"

G_BEGIN_DECLS

typedef struct _PlReference PlReference;

/* What one view truly sees in 2D. */
typedef struct {
  PlBitset cells;               /* cells whose polygon meets the region */
  PlBitset objects;             /* objects whose projected hull meets it */
  PlBitset doors;               /* openings whose door leaf meets it */
  PlBitset triangle_bits;       /* visible triangles, by polygon id ... */
  PL_ARRAY (guint32) triangles; /* ... and the same ids as a list, ascending within each part */
  guint    n_objects;           /* popcount of objects */
  guint    n_pieces;            /* convex pieces of the visibility region */
} PlReferenceResult;

/* The reference for a finished scene and its model (both borrowed; they must
 * outlive it). Occluders are derived lazily and again whenever the scene's
 * revision moves (a door opened or closed). The model must match the scene
 * (pl_model_build of it, kept up to date for doors and moved objects). */
PlReference *pl_reference_new   (const PlScene *scene, const PlModel *model);
void         pl_reference_free  (PlReference *ref);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlReference, pl_reference_free)

void pl_reference_result_init  (PlReferenceResult *r, const PlScene *scene, const PlModel *model);
void pl_reference_result_clear (PlReferenceResult *r);

/* Computes what `view` sees (view->storey is the eye's storey) into `out`
 * (initialised for the same scene and model; overwritten). Never fails; a
 * view whose eye lies outside every cell still gets its region. */
void pl_reference_run (PlReference *ref, const PlView *view, PlReferenceResult *out);

/* The region of the last run as convex pieces, for drawing and tests:
 * piece i has n (3 or 4) vertices written to v (room for 4), counter-clockwise,
 * on storey *storey. Returns FALSE past the last piece. */
gboolean pl_reference_piece (const PlReference *ref, guint i, PlVec2 *v, guint *n, guint *storey);

/* Scene tolerance (the eps above, for the scene's double data). */
double pl_reference_eps (const PlReference *ref);

/* How a culler's visible set compares with the truth of the same view. */
typedef struct {
  guint visible_objects, visible_triangles;   /* truth */
  guint drawn_objects, drawn_triangles;       /* what the set draws */
  guint fn_objects, fn_triangles;             /* visible but not drawn: must be 0 */
  gint  first_fn_object, first_fn_triangle;   /* an example of each, or -1 */
} PlReferenceCheck;

/* Compares `set` with `truth`. Drawing rules: an object is drawn when its bit
 * is set or, for a polygon-level set, when any of its triangles is listed; a
 * triangle is drawn when it is listed (polygon level), or when its part —
 * object, or (object level only) cell architecture or door leaf — is drawn
 * whole. A visible object not drawn is a false negative, except for a
 * polygon-level set when none of the object's triangles is visible (then
 * there is nothing of it to draw). Uses scratch memory inside `ref` (one
 * thread at a time). */
void pl_reference_check (PlReference *ref, const PlReferenceResult *truth, const PlVisibleSet *set,
                         PlReferenceCheck *out);

/* TRUE when `set` draws object o under the rules above (after a
 * pl_reference_check of that same set). */
gboolean pl_reference_set_draws_object (const PlReference *ref, const PlVisibleSet *set, guint o);

/* The views of `portolan-tool verify` and of the property tests: a cell
 * chosen uniformly, the eye uniformly inside its polygon at 1.6 m above its
 * storey's floor, yaw uniform in [0, 2 pi), pitch 0, horizontal fov 60
 * degrees, aspect 1.25, near 0.05 m, far 1000 m. The scene needs a cell. */
void  pl_reference_random_view (const PlScene *scene, GRand *rand, PlView *out);

/* The view at frame `frame` of `path`: its eye, yaw, pitch and fov, aspect
 * 1.25; the storey is the highest whose floor is at most 0.5 m above the eye
 * (the lowest when none). */
void  pl_reference_path_view   (const PlScene *scene, const PlPath *path, guint frame, PlView *out);

G_END_DECLS
