/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-renderer.h: the one OpenGL 3.3 core renderer (libepoxy), used by the
 * GTK view (GtkGLArea makes the context current) and by headless runs
 * (pl-egl.h). Same code, same figures.
 *
 * The renderer uploads the PlModel once into static buffers and per frame
 * draws exactly one PlVisibleSet: the whole objects of set->objects and, for
 * object-level sets, the architecture ranges of set->cells and the door
 * leaves of set->doors; for polygon-level sets, instead of cells and doors,
 * the triangles listed in set->polygons (the cell and door bits of such a
 * set record what was visited: the rules of pl_reference_check()). It never
 * culls by itself beyond optional back-face culling, so what a culler
 * decided is what reaches the GPU.
 *
 * Camera convention (shared with pl_wedge_from_view() in core/pl-wedge.h and
 * with the pixel reference): eye at view->eye, looking along
 * (cos pitch cos yaw, cos pitch sin yaw, sin pitch), z up, yaw counter-
 * clockwise from +x; view->fov is the HORIZONTAL field of view, the vertical
 * one is 2 atan (tan (fov / 2) / view->aspect); near and far from the view.
 * The projection uses view->aspect, so callers set it to width / height.
 *
 * Threading and GL state: every function except the options helpers needs
 * the renderer's GL context current on the calling thread. Drawing leaves
 * the framebuffer binding alone (draws into whatever is bound: the
 * GtkGLArea's FBO, a PlFramebuffer, ...), sets the viewport and restores the
 * default state it changed (blend, depth, cull, program, VAO). The scene and
 * the model are borrowed and must outlive the renderer; after a change of the
 * scene's topology (new model), free the renderer and create a new one. */
#pragma once

#include <glib.h>
#include "pl-scene.h"
#include "pl-model.h"
#include "pl-cull.h"

G_BEGIN_DECLS

#define PL_RENDER_ERROR (pl_render_error_quark ())
GQuark pl_render_error_quark (void);

typedef enum {
  PL_RENDER_ERROR_GL_VERSION,  /* no current context, or older than OpenGL 3.3 core */
  PL_RENDER_ERROR_SHADER,      /* compile or link failure; message holds the driver's info log */
  PL_RENDER_ERROR_RESOURCE,    /* a shader missing from the GResource */
  PL_RENDER_ERROR_FRAMEBUFFER, /* an offscreen target could not be completed */
} PlRenderError;

/* Paper §5: who computes vertex colours. */
typedef enum {
  PL_LIGHTING_HW,   /* shader lighting, diffuse + specular, at most 8 lights (headlight included), per vertex */
  PL_LIGHTING_SW,   /* CPU: diffuse only, once per shared vertex per frame, any number of lights + headlight */
} PlLightingPath;

/* Paper Figure 7 ("quad primitives"): vertex sharing. */
typedef enum {
  PL_GEOMETRY_INDEXED,   /* shared-vertex indexed mesh */
  PL_GEOMETRY_SEPARATE,  /* de-indexed copy: three vertices per triangle, nothing shared */
} PlGeometryMode;

/* How the visible set reaches the GPU. */
typedef enum {
  PL_SUBMIT_AUTO,        /* multi-draw when runs average >= 32 triangles, else stream
                          * (measured on llvmpipe: pl-renderer-draw.c) */
  PL_SUBMIT_STREAM,      /* one index buffer built and uploaded per frame, one draw */
  PL_SUBMIT_MULTI_DRAW,  /* coalesced runs of the static index buffer, glMultiDrawElements */
} PlSubmitMode;

typedef struct {
  PlLightingPath lighting;
  PlGeometryMode geometry;
  PlSubmitMode   submit;
  gboolean backface_cull;     /* sw: skipped on the CPU from the view dot product; hw: glCullFace */
  gboolean headlight;         /* a light at the eye (counts as one of hw's 8) */
  gboolean shadow_maps;       /* hyperbolic soft-shadow textures on walls under ceiling lights (§3.1):
                               * one baked atlas applied by the scene pass (pl-lightmap.c) */
  gboolean floor_reflection;  /* reflection map on a floating quad that moves with the eye (§3.1) */
  float    ambient;           /* ambient term, 0..1 */
  float    headlight_intensity;
  float    specular;          /* hw only: Blinn-Phong strength (0 = diffuse only) */
  float    light_range;       /* metres: a light's windowed falloff reaches zero here */
  float    clear_color[4];    /* RGBA, 0..1 */
} PlRenderOptions;

/* Fills the defaults: hw lighting, indexed, auto submission, back-face
 * culling, headlight, both illumination textures, ambient 0.2, headlight
 * 0.3, specular 0.25, range 12 m, clear colour a dark blue-grey. */
void pl_render_options_init (PlRenderOptions *options);

typedef struct {
  guint   triangles;      /* triangles submitted (after CPU back-face culling in sw) */
  guint   draw_calls;
  guint   vertices_lit;   /* sw: vertex colours computed on the CPU this frame */
  guint   lights;         /* lights that contributed (hw: uploaded; sw: considered) */
  guint   decal_triangles;/* triangles drawn that carry the shadow atlas (shaded wall faces) */
  guint   reflections;    /* floor reflection quads drawn */
  guint64 cpu_ns;         /* CPU preparation of this draw: run building, back-face culling,
                           * software lighting, index streams and their upload; not the
                           * draw calls (on llvmpipe those do the rasteriser's work) */
} PlRenderStats;

typedef struct _PlRenderer PlRenderer;

/* Creates the renderer in the current GL context: checks for OpenGL 3.3
 * core, compiles the shaders from the GResource, uploads the model and, when
 * the scene has lights and the options ask for them, generates the
 * illumination textures. `options` NULL means defaults. On failure returns
 * NULL with PL_RENDER_ERROR (shader messages carry the driver's info log)
 * and leaves no GL object behind. Creatable and destroyable repeatedly. */
PlRenderer *pl_renderer_new          (const PlScene *scene, const PlModel *model,
                                      const PlRenderOptions *options, GError **error);
/* Deletes every GL object; the same context must be current. NULL is a no-op. */
void        pl_renderer_free         (PlRenderer *renderer);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlRenderer, pl_renderer_free)

/* Switches options between frames. Changing the geometry mode builds the
 * de-indexed buffers on first use; turning illumination textures on
 * generates them then. Cheap otherwise. */
void        pl_renderer_set_options  (PlRenderer *renderer, const PlRenderOptions *options);
const PlRenderOptions *pl_renderer_get_options (const PlRenderer *renderer);

/* Re-uploads object i's (door i's) vertex block with glBufferSubData after
 * pl_model_update_object() (pl_model_update_door()) rewrote it. */
void        pl_renderer_update_object (PlRenderer *renderer, guint object);
void        pl_renderer_update_door   (PlRenderer *renderer, guint opening);
/* Re-reads the scene's lights (moved, added, removed, dimmed): rebakes the
 * wall shadow atlas (whole: it is cheap, see docs/benchmarks.md), creates or
 * drops the illumination textures. Walls change only with a new model, hence
 * a new renderer, which bakes its own atlas. */
void        pl_renderer_update_lights (PlRenderer *renderer);

/* Clears and draws one frame of `view` into the currently bound framebuffer
 * with viewport 0,0,width,height. `set` NULL draws everything (method none);
 * otherwise exactly the set (see the file comment). `stats` may be NULL.
 * Does not wait for the GPU: call pl_renderer_finish() to bound a timing. */
void        pl_renderer_draw         (PlRenderer *renderer, const PlView *view,
                                      const PlVisibleSet *set, guint width, guint height,
                                      PlRenderStats *stats);
/* glFinish(): returns when the GPU has finished every command issued so far. */
void        pl_renderer_finish       (PlRenderer *renderer);

/* The number of triangles pl_renderer_draw() submits for `set` before any
 * back-face culling (NULL: the whole model). Pure CPU, no GL. */
guint       pl_renderer_count_triangles (const PlModel *model, const PlVisibleSet *set);

/* Column-major 4×4 matrices of the camera convention above, for callers that
 * draw overlays in the same space (GL clip space, depth -1..1). */
void        pl_view_matrix           (const PlView *view, float out[16]);
void        pl_projection_matrix     (const PlView *view, float out[16]);

/* The view of frame `frame` of `path` for a width × height image: exactly
 * pl_reference_path_view() (eye, yaw, pitch, path->fov, near 0.05 m, far
 * 1000 m, its storey rule), with aspect width / height, so the renderer,
 * `verify --pixel`, the benchmark and the tests agree on every frame. */
void        pl_view_from_path        (PlView *view, const PlScene *scene, const PlPath *path,
                                      guint frame, guint width, guint height);

/* The GL_RENDERER and GL_VERSION strings of the current context (static strings from GL). */
const char *pl_renderer_gl_renderer  (PlRenderer *renderer);
const char *pl_renderer_gl_version   (PlRenderer *renderer);

G_END_DECLS
