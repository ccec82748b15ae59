/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-id-pass.h: the pixel reference — what the GPU actually shows.
 *
 * The ID pass renders the WHOLE model with no visibility culling (no view
 * frustum, no portal) into an R32UI attachment at the frame's resolution,
 * with the same camera as pl_renderer_draw(). Back faces are culled exactly
 * when the renderer's options cull them (the default): a triangle facing
 * away from the eye never reaches a pixel of the frame the user sees, so
 * polygon-level culling may drop it. Each pixel holds
 * 1 + the id of the nearest triangle (its index in the model, the stable
 * polygon id of pl-model.h) or 0 for background. Read back, the ids give the
 * truly visible triangles, and through the model's owners the truly visible
 * cells, doors and objects.
 *
 * A PlVisibleSet is then compared with it, with the drawing rules of the
 * renderer and of pl_reference_check(): a triangle is drawn when it is
 * listed in set->polygons (polygon level), or when its part is drawn whole —
 * its object, or, for object-level sets only, its cell's architecture or its
 * door leaf (a polygon-level set lists those triangles; its cell and door
 * bits only record what was visited). A visible triangle not drawn is a
 * false negative (always a culling bug); drawn but not visible is excess.
 * The comparison is exact, with no tolerance: it counts pixels, and one pixel
 * makes a triangle visible. */
#pragma once

#include <glib.h>
#include "pl-bitset.h"
#include "pl-model.h"
#include "pl-cull.h"
#include "pl-renderer.h"
#include "pl-reference.h"

G_BEGIN_DECLS

typedef struct {
  guint     width, height;
  guint32  *ids;          /* width × height, top row first: 0 background, else triangle + 1 */
  PlBitset  triangles;    /* over model triangles: covers at least one pixel */
  PlBitset  cells;        /* cells with a visible architecture triangle */
  PlBitset  doors;        /* openings whose door leaf has a visible triangle */
  PlBitset  objects;      /* objects with a visible triangle */
  guint     n_triangles, n_cells, n_doors, n_objects;   /* counts of the bitsets */
} PlIdResult;

/* Sizes the bitsets for `model` (ids are allocated by the first run). */
void      pl_id_result_init    (PlIdResult *result, const PlModel *model);
void      pl_id_result_clear   (PlIdResult *result);

typedef struct _PlIdPass PlIdPass;

/* An ID pass drawing from `renderer`'s static buffers (borrowed: it must
 * outlive the pass; its object and door updates are seen by the pass).
 * Needs the renderer's context current. NULL with an error on shader or
 * framebuffer failure. */
PlIdPass *pl_id_pass_new       (PlRenderer *renderer, GError **error);
void      pl_id_pass_free      (PlIdPass *pass);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlIdPass, pl_id_pass_free)

/* Renders everything for `view` at width × height into the pass's own FBO
 * (resized as needed), reads the ids back and fills `result`. Restores the
 * caller's framebuffer binding and viewport, so it can run between two
 * frames of a GtkGLArea or a benchmark. */
gboolean  pl_id_pass_run       (PlIdPass *pass, const PlView *view, guint width, guint height,
                                PlIdResult *result, GError **error);

typedef struct {
  guint false_negative_triangles;  /* visible, not drawn */
  guint false_negative_objects;    /* objects with a visible triangle the set does not draw */
  guint false_negative_doors;
  guint false_negative_cells;
  guint first_false_negative;      /* lowest missed triangle id, G_MAXUINT when none */
  guint drawn_triangles, visible_triangles, excess_triangles;  /* excess = drawn - drawn ∩ visible */
  guint drawn_objects, visible_objects, excess_objects;        /* objects drawn whole or in part */
} PlIdComparison;

/* Compares `set` (NULL: everything drawn) with `truth`. Exact. */
void      pl_id_compare        (const PlModel *model, const PlIdResult *truth,
                                const PlVisibleSet *set, PlIdComparison *out);

/* TRUE when `set` draws triangle `tri` (rules above). `set` NULL draws
 * everything. Linear in set->polygons: for bulk use pl_id_compare(). */
gboolean  pl_visible_set_draws_triangle (const PlModel *model, const PlVisibleSet *set, guint tri);

/* TRUE when `set` draws the part owning a triangle whole (rules above). */
gboolean  pl_visible_set_draws_whole (const PlVisibleSet *set, const PlTriOwner *owner);

/* The oracle of the benchmark: a polygon-level set (method PL_CULL_NONE,
 * polygon_level TRUE) listing exactly the visible triangles in
 * set->polygons, with cells, doors and objects empty, so the renderer draws
 * nothing else. `out` must have been initialised with pl_visible_set_init().
 * stats.triangles_drawn and stats.objects_accepted are filled. */
void      pl_id_result_to_visible_set (const PlIdResult *truth, PlVisibleSet *out);

/* Everything `portolan-tool verify --pixel` needs in one object: a headless
 * EGL context (pl-egl.h), a renderer with default options (back faces
 * culled, no illumination textures: only ids are drawn) and an ID pass at a
 * fixed width × height, allocated at once so that a bad size fails here.
 * The scene and model are borrowed. The context stays current on the
 * calling thread; free on that thread. */
typedef struct _PlPixelReference PlPixelReference;

PlPixelReference *pl_pixel_reference_new  (const PlScene *scene, const PlModel *model,
                                           guint width, guint height, GError **error);
void              pl_pixel_reference_free (PlPixelReference *pr);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlPixelReference, pl_pixel_reference_free)
/* The truth of `view` (borrowed until the next run or free), or NULL with an error. */
const PlIdResult *pl_pixel_reference_run  (PlPixelReference *pr, const PlView *view, GError **error);
/* The renderer inside, e.g. to mirror door and object updates. */
PlRenderer       *pl_pixel_reference_get_renderer (PlPixelReference *pr);

/* Writes the pixel truth into the 2D reference's result type
 * (pl-reference.h: `out` initialised by pl_reference_result_init() for the
 * same scene and model), so pl_reference_check() judges culled sets against
 * what the GPU shows. n_pieces is 0: the pixels have no region. */
void      pl_id_result_to_reference (const PlIdResult *truth, PlReferenceResult *out);

G_END_DECLS
