/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-render-private.h: the renderer's internals, shared by the files of
 * core/render (programs, lighting, illumination textures, ID pass). */
#pragma once

#include <epoxy/gl.h>
#include "pl-renderer.h"
#include "pl-bitset.h"

G_BEGIN_DECLS

/* Attribute locations, fixed in every vertex shader with layout(location). */
enum {
  PL_ATTR_POSITION = 0,
  PL_ATTR_NORMAL   = 1,
  PL_ATTR_COLOR    = 2,   /* material colour (hw) */
  PL_ATTR_LIT      = 3,   /* CPU-lit colour stream (sw) */
  PL_ATTR_TEXCOORD = 4,
  PL_ATTR_WEIGHT   = 5,
  PL_ATTR_LIGHTMAP = 6,   /* wall shadow atlas coordinates (pl-lightmap.c) */
  PL_ATTR_LAMP     = 7,   /* sw with the atlas: the lamps' share of the colour stream */
};

/* hw lighting: fixed-function GL's limit, headlight included. */
#define PL_HW_MAX_LIGHTS 8

/* The light model both paths evaluate (per vertex, Gouraud):
 *   L = ambient + headlight * max (0, n·v̂) + Σ intensity · colour · max (0, n·l̂) · att (d)
 *   att (d) = (1 - (d / range)²)² / (1 + (d / PL_LIGHT_D0)²) for d < range, else 0
 *   colour = clamp (albedo · L, 0, 1)
 * The window makes a light's reach finite and exact, so the CPU path may skip
 * lights out of range without changing a single value. A light only reaches
 * vertices whose z lies within its storey (floor - PL_LIGHT_Z_SLACK ..
 * ceiling + PL_LIGHT_Z_SLACK): there are no shadows, and a lamp must not
 * shine through a slab onto the storey above. */
#define PL_LIGHT_D0      2.5
#define PL_LIGHT_Z_SLACK 0.05

typedef struct {
  float pos[3];
  float color[3];         /* colour × intensity */
  float zmin, zmax;       /* storey slab the light reaches */
} PlGpuLight;

typedef struct {
  GLuint program;
  GLint  u_view_proj;
  GLint  u_eye;
  GLint  u_ambient, u_headlight, u_specular, u_range;
  GLint  u_n_lights, u_light_pos, u_light_color, u_light_z;
  GLint  u_lightmap;      /* -1 in the variants without the shadow atlas */
} PlSceneProgram;

typedef struct _PlIllumination PlIllumination;
typedef struct _PlSwLighting   PlSwLighting;

/* A sorted, coalesced list of triangle runs [first, first + count). */
typedef PL_ARRAY (PlRange) PlRunList;

struct _PlRenderer {
  const PlScene *scene;
  const PlModel *model;
  PlRenderOptions opt;
  guint n_vertices, n_triangles;

  PlSceneProgram hw, sw;
  /* The same with the wall shadow atlas fetched in the fragment shader
   * (compiled when an atlas first exists). */
  PlSceneProgram hw_lm, sw_lm;

  /* Indexed geometry: the model's vertices (PlVertex layout) and indices,
   * plus the CPU-lit colour stream and a per-frame index stream. */
  GLuint vao_indexed;
  GLuint vbo_vertices, vbo_lit, ebo_static, ebo_stream;
  /* Separate triangles: a de-indexed copy (vertex 3t + k is corner k of
   * triangle t), built on first use. */
  GLuint vao_separate;
  GLuint vbo_sep_vertices, vbo_sep_lit, ebo_sep_stream;
  gboolean separate_built;
  /* Wall shadow atlas coordinates (indexed: per vertex; separate: per
   * corner) and, for sw, the lamps' share of the colour stream; created with
   * the first atlas, rewritten whenever it is rebaked. */
  GLuint vbo_lightmap, vbo_sep_lightmap, vbo_lamp, vbo_sep_lamp;

  /* Per-frame scratch, kept so a warm frame allocates nothing. */
  PlBitset   tri_mark;            /* triangles selected by the visible set */
  PlRunList  runs;                /* selected triangles as runs */
  PlRunList  front_runs;          /* runs after CPU back-face culling */
  PlRunList  shaded_runs, plain_runs;  /* the drawn runs split for the shadow atlas */
  PL_ARRAY (guint32) stream;      /* index stream */
  PL_ARRAY (GLsizei) md_counts;
  PL_ARRAY (void *)  md_offsets;
  PL_ARRAY (GLint)   md_firsts;

  PlSwLighting   *swl;
  PlIllumination *illum;
  guint hw_lights[PL_HW_MAX_LIGHTS];   /* scene lights uploaded by the last hw frame */
  guint n_hw_lights;
};

/* pl-gl-program.c */
gboolean pl_gl_check_context     (GError **error);
GLuint   pl_gl_program_new       (const char *vertex, const char *fragment, GError **error);
GLuint   pl_gl_program_from_source (const char *vertex_name, const char *vertex_src,
                                    const char *fragment_name, const char *fragment_src, GError **error);
/* The source with `defines` (lines of "#define ...", may be NULL) inserted
 * after its #version line. */
GLuint   pl_gl_program_new_with_defines (const char *vertex, const char *fragment, const char *defines,
                                         GError **error);
/* A scene program from `vertex` and scene.frag.glsl; `lightmap` compiles the
 * variant that applies the wall shadow atlas (PL_LIGHTMAP defined). */
gboolean pl_scene_program_init   (PlSceneProgram *p, const char *vertex, gboolean lightmap, GError **error);
void     pl_scene_program_clear  (PlSceneProgram *p);
/* view-projection of `view` into a column-major float[16] */
void     pl_view_proj_matrix     (const PlView *view, float out[16]);

/* pl-lighting-sw.c */
/* Windowed attenuation, shared by the CPU path and (in GLSL) the shader. */
double   pl_light_attenuation    (double d, double range);
void     pl_gpu_light_from_scene (const PlScene *scene, guint light, PlGpuLight *out);
/* Picks the at most `max` lights that matter most at the eye (hw path). Returns the count. */
guint    pl_select_hw_lights     (const PlScene *scene, const PlView *view, double range,
                                  PlGpuLight *out, guint *indices, guint max);
PlSwLighting *pl_sw_lighting_new (const PlScene *scene, const PlModel *model, double range);
void     pl_sw_lighting_free     (PlSwLighting *swl);
/* Rebuilds the per-owner candidate light lists (lights or range changed). */
void     pl_sw_lighting_update_lights (PlSwLighting *swl, double range);
void     pl_sw_lighting_update_object (PlSwLighting *swl, guint object);
void     pl_sw_lighting_update_door   (PlSwLighting *swl, guint opening);
/* Colours of every vertex used by `runs` (indexed: once per shared vertex)
 * into `colors` (RGBA8 per vertex; separate: per triangle corner). With
 * `lamps`, also the lamps' share of each colour (albedo × the lights' sum,
 * headlight and ambient excluded, at most the colour) for the shadow atlas.
 * Returns the number of vertices lit and the touched vertex span [*lo, *hi). */
guint    pl_sw_lighting_compute  (PlSwLighting *swl, const PlRenderOptions *opt, const PlView *view,
                                  const PlRunList *runs, gboolean separate, gboolean lamps,
                                  guint *lo, guint *hi);
const guint8 *pl_sw_lighting_colors (PlSwLighting *swl, gboolean separate);
const guint8 *pl_sw_lighting_lamp_colors (PlSwLighting *swl, gboolean separate);
guint    pl_sw_lighting_n_lights (PlSwLighting *swl);

/* A cell counts as drawn when any of its architecture triangles is (`drawn`
 * marks the frame's triangles; NULL: everything): a polygon-level set lists
 * them one by one instead of setting the cell. */
static inline gboolean
pl_model_cell_drawn (const PlModel *model, const PlBitset *drawn, guint cell)
{
  if (drawn == NULL)
    return TRUE;
  if (cell >= model->n_cells)
    return FALSE;
  PlRange r = model->cell_tris[cell];
  for (guint t = r.first; t < r.first + r.count; t++)
    if (pl_bitset_get (drawn, t))
      return TRUE;
  return FALSE;
}

/* pl-lightmap.c: the wall shadow atlas, baked on the CPU (the contract is
 * that file's comment). The shade: */
#define PL_SHADE_THETA     (58.0 * G_PI / 180.0)   /* lamp cone half-angle */
#define PL_SHADE_PENUMBRA  (14.0 * G_PI / 180.0)   /* half-width of the soft edge */
#define PL_SHADE_STRENGTH  0.85                     /* share of a lamp's light its shade blocks */
#define PL_LIGHTMAP_TEXEL  0.08                     /* metres per texel, before clamping */
#define PL_LIGHTMAP_MAX_CHART 128                   /* texels per chart side at most */

typedef struct {
  guint   width, height;      /* atlas texels */
  guint8 *texels;             /* RGBA8, row 0 at texture coordinate t = 0; rgb = m per channel */
  float  *uv;                 /* per model vertex: atlas coordinates (0..1) */
  guint8 *tri_shaded;         /* per model triangle: 1 when it needs the atlas (a
                               * shade reaches it); the others take the plain programs */
  PlRunList shaded_runs;      /* the same as sorted coalesced runs */
  guint   n_charts, n_shaded_triangles;
  double  texel_size;         /* metres per texel at most, after any coarsening */
} PlLightmap;

/* Bakes the atlas of every wall face a ceiling lamp shades, for the light
 * model with `range`. Returns FALSE, leaving `lm` zeroed, when no face is
 * shaded (no lights, no ceiling lamp, no wall in reach): then there is no
 * texture and no fetch. Free with pl_lightmap_clear(). */
gboolean pl_lightmap_bake        (PlLightmap *lm, const PlScene *scene, const PlModel *model, double range);
void     pl_lightmap_clear       (PlLightmap *lm);
/* The lit fraction (0 full shade .. 1) of lamp `light`'s cone at point p of
 * a wall of unit normal n whose plane lies `plane` metres (> 0) from the lamp. */
double   pl_lightmap_lit         (const PlScene *scene, guint light, const float n[3], double plane,
                                  const double p[3]);
/* Splits sorted coalesced `runs` into the triangles that need the atlas
 * (`shaded`) and the rest (`plain`), both sorted and coalesced; returns the
 * number of shaded triangles. */
guint    pl_lightmap_split_runs  (const PlLightmap *lm, const PlRunList *runs, PlRunList *shaded,
                                  PlRunList *plain);

/* pl-illumination.c: the GL side of the illumination textures */
GLuint   pl_illumination_texture_new (const guint8 *texels, guint size);
/* `opt` says which of the two to make; NULL with `error` set only on a GL
 * failure (shader of the reflection). */
PlIllumination *pl_illumination_new  (const PlScene *scene, const PlModel *model,
                                      const PlRenderOptions *opt, GError **error);
void     pl_illumination_free        (PlIllumination *il);
/* The baked atlas and its texture, NULL when no wall is shaded or the shadow
 * maps are off (il NULL too). */
const PlLightmap *pl_illumination_lightmap (const PlIllumination *il, GLuint *texture);
/* Draws the floor reflection quads of the view (the shadows are drawn by the
 * scene pass); depth test on, depth writes off. `drawn` marks the triangles
 * the frame draws (NULL: all of them). */
void     pl_illumination_draw        (PlIllumination *il, const PlRenderOptions *opt, const PlView *view,
                                      const float view_proj[16], const PlBitset *drawn, PlRenderStats *stats);

/* pl-reflection.c: the floor reflection map */
typedef struct _PlReflection PlReflection;
PlReflection *pl_reflection_new      (const PlScene *scene, const PlModel *model, double range, GError **error);
void     pl_reflection_free          (PlReflection *rf);
/* Blending and depth state set by the caller (additive func chosen here). */
void     pl_reflection_draw          (PlReflection *rf, const PlView *view, const float view_proj[16],
                                      const PlBitset *drawn, PlRenderStats *stats);

/* pl-renderer-draw.c: appends [first, first + count) to sorted runs,
 * extending the last run when they touch; count 0 appends nothing. */
void     pl_run_list_push            (PlRunList *runs, guint first, guint count);
/* The runs a visible set selects (sorted, coalesced);
 * also leaves the selection in r->tri_mark when set != NULL. */
void     pl_renderer_collect_runs    (PlRenderer *r, const PlVisibleSet *set, PlRunList *out);
/* pl-renderer.c */
void     pl_renderer_ensure_separate (PlRenderer *r);

G_END_DECLS
