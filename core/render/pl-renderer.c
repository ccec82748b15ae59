/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "pl-render-private.h"

/* Buffers, options and the model's static upload. Per-frame drawing is in
 * pl-renderer-draw.c. */

void
pl_render_options_init (PlRenderOptions *o)
{
  memset (o, 0, sizeof *o);
  o->lighting = PL_LIGHTING_HW;
  o->geometry = PL_GEOMETRY_INDEXED;
  o->submit = PL_SUBMIT_AUTO;
  o->backface_cull = TRUE;
  o->headlight = TRUE;
  o->shadow_maps = TRUE;
  o->floor_reflection = TRUE;
  o->ambient = 0.2f;
  o->headlight_intensity = 0.3f;
  o->specular = 0.25f;
  o->light_range = 12.0f;
  o->clear_color[0] = 0.11f;
  o->clear_color[1] = 0.13f;
  o->clear_color[2] = 0.17f;
  o->clear_color[3] = 1.0f;
}

/* Attribute layout of a PlVertex buffer: position, normal, material colour. */
static void
setup_vertex_attribs (GLuint vbo)
{
  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  glEnableVertexAttribArray (PL_ATTR_POSITION);
  glVertexAttribPointer (PL_ATTR_POSITION, 3, GL_FLOAT, GL_FALSE, sizeof (PlVertex),
                         (void *) G_STRUCT_OFFSET (PlVertex, position));
  glEnableVertexAttribArray (PL_ATTR_NORMAL);
  glVertexAttribPointer (PL_ATTR_NORMAL, 3, GL_FLOAT, GL_FALSE, sizeof (PlVertex),
                         (void *) G_STRUCT_OFFSET (PlVertex, normal));
  glEnableVertexAttribArray (PL_ATTR_COLOR);
  glVertexAttribPointer (PL_ATTR_COLOR, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof (PlVertex),
                         (void *) G_STRUCT_OFFSET (PlVertex, color));
}

static void
setup_lit_attrib (GLuint vbo, gsize n)
{
  glBindBuffer (GL_ARRAY_BUFFER, vbo);
  glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) MAX (n, 1u) * 4, NULL, GL_STREAM_DRAW);
  glEnableVertexAttribArray (PL_ATTR_LIT);
  glVertexAttribPointer (PL_ATTR_LIT, 4, GL_UNSIGNED_BYTE, GL_TRUE, 4, NULL);
}

static void
upload_indexed (PlRenderer *r)
{
  const PlMesh *mesh = &r->model->mesh;
  glGenVertexArrays (1, &r->vao_indexed);
  glBindVertexArray (r->vao_indexed);
  glGenBuffers (1, &r->vbo_vertices);
  glBindBuffer (GL_ARRAY_BUFFER, r->vbo_vertices);
  glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) MAX (mesh->vertices.n, 1u) * sizeof (PlVertex),
                mesh->vertices.v, GL_STATIC_DRAW);
  setup_vertex_attribs (r->vbo_vertices);
  glGenBuffers (1, &r->vbo_lit);
  setup_lit_attrib (r->vbo_lit, mesh->vertices.n);
  glGenBuffers (1, &r->ebo_static);
  glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, r->ebo_static);
  glBufferData (GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr) MAX (mesh->indices.n, 1u) * sizeof (guint32),
                mesh->indices.v, GL_STATIC_DRAW);
  glGenBuffers (1, &r->ebo_stream);
  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

/* Writes the de-indexed vertices of triangles [first, first + count) into
 * the separate buffer (bound to GL_ARRAY_BUFFER). */
static void
upload_separate_range (PlRenderer *r, guint first, guint count)
{
  if (count == 0)
    return;
  const PlMesh *mesh = &r->model->mesh;
  g_autofree PlVertex *tmp = g_new (PlVertex, (gsize) count * 3);
  for (guint t = 0; t < count; t++)
    for (guint k = 0; k < 3; k++)
      tmp[3 * t + k] = mesh->vertices.v[mesh->indices.v[3 * (first + t) + k]];
  glBindBuffer (GL_ARRAY_BUFFER, r->vbo_sep_vertices);
  glBufferSubData (GL_ARRAY_BUFFER, (GLintptr) first * 3 * sizeof (PlVertex),
                   (GLsizeiptr) count * 3 * sizeof (PlVertex), tmp);
}

/* Creates, in `vao`, the atlas coordinate buffer (per vertex, filled by
 * upload_lightmap()) and the sw lamp stream (n vertices, streamed per frame). */
static void
create_lightmap_attribs (GLuint vao, GLuint *uv, GLuint *lamp, gsize n)
{
  glBindVertexArray (vao);
  glGenBuffers (1, uv);
  glBindBuffer (GL_ARRAY_BUFFER, *uv);
  glEnableVertexAttribArray (PL_ATTR_LIGHTMAP);
  glVertexAttribPointer (PL_ATTR_LIGHTMAP, 2, GL_FLOAT, GL_FALSE, 0, NULL);
  glGenBuffers (1, lamp);
  glBindBuffer (GL_ARRAY_BUFFER, *lamp);
  glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) MAX (n, 1u) * 4, NULL, GL_STREAM_DRAW);
  glEnableVertexAttribArray (PL_ATTR_LAMP);
  glVertexAttribPointer (PL_ATTR_LAMP, 4, GL_UNSIGNED_BYTE, GL_TRUE, 4, NULL);
  glBindVertexArray (0);
}

/* Fills the atlas coordinate buffers (and creates them, with the sw lamp
 * streams, on first use) from the current atlas: per vertex for the indexed
 * VAO, per corner for the separate one when it is built. No atlas: the
 * attributes stay disabled, the plain programs do not read them. */
static void
upload_lightmap (PlRenderer *r)
{
  const PlLightmap *lm = pl_illumination_lightmap (r->illum, NULL);
  if (lm == NULL)
    return;
  const PlMesh *mesh = &r->model->mesh;
  if (r->vbo_lightmap == 0)
    create_lightmap_attribs (r->vao_indexed, &r->vbo_lightmap, &r->vbo_lamp, mesh->vertices.n);
  glBindBuffer (GL_ARRAY_BUFFER, r->vbo_lightmap);
  glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) MAX (mesh->vertices.n, 1u) * 2 * sizeof (float), lm->uv,
                GL_STATIC_DRAW);
  if (r->separate_built)
    {
      gsize n = (gsize) r->n_triangles * 3;
      if (r->vbo_sep_lightmap == 0)
        create_lightmap_attribs (r->vao_separate, &r->vbo_sep_lightmap, &r->vbo_sep_lamp, n);
      g_autofree float *corner = g_new (float, MAX (n, 1u) * 2);
      for (gsize i = 0; i < n; i++)
        memcpy (&corner[2 * i], &lm->uv[2 * (gsize) mesh->indices.v[i]], 2 * sizeof (float));
      glBindBuffer (GL_ARRAY_BUFFER, r->vbo_sep_lightmap);
      glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) MAX (n, 1u) * 2 * sizeof (float), corner, GL_STATIC_DRAW);
    }
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

/* The separate-triangles copy is only built when that mode is first used:
 * it triples the vertex memory for a comparison the app rarely needs. */
void
pl_renderer_ensure_separate (PlRenderer *r)
{
  if (r->separate_built)
    return;
  gsize n = (gsize) r->n_triangles * 3;
  glGenVertexArrays (1, &r->vao_separate);
  glBindVertexArray (r->vao_separate);
  glGenBuffers (1, &r->vbo_sep_vertices);
  glBindBuffer (GL_ARRAY_BUFFER, r->vbo_sep_vertices);
  glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) MAX (n, 1u) * sizeof (PlVertex), NULL, GL_STATIC_DRAW);
  upload_separate_range (r, 0, r->n_triangles);
  setup_vertex_attribs (r->vbo_sep_vertices);
  glGenBuffers (1, &r->vbo_sep_lit);
  setup_lit_attrib (r->vbo_sep_lit, n);
  glGenBuffers (1, &r->ebo_sep_stream);
  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
  r->separate_built = TRUE;
  upload_lightmap (r);
}

static void
release_gl (PlRenderer *r)
{
  GLuint vaos[2] = { r->vao_indexed, r->vao_separate };
  GLuint bufs[11] = { r->vbo_vertices, r->vbo_lit, r->ebo_static, r->ebo_stream,
                      r->vbo_sep_vertices, r->vbo_sep_lit, r->ebo_sep_stream,
                      r->vbo_lightmap, r->vbo_sep_lightmap, r->vbo_lamp, r->vbo_sep_lamp };
  for (guint i = 0; i < G_N_ELEMENTS (vaos); i++)
    if (vaos[i] != 0)
      glDeleteVertexArrays (1, &vaos[i]);
  for (guint i = 0; i < G_N_ELEMENTS (bufs); i++)
    if (bufs[i] != 0)
      glDeleteBuffers (1, &bufs[i]);
  pl_scene_program_clear (&r->hw);
  pl_scene_program_clear (&r->sw);
  pl_scene_program_clear (&r->hw_lm);
  pl_scene_program_clear (&r->sw_lm);
  g_clear_pointer (&r->illum, pl_illumination_free);
}

static gboolean
wants_illumination (const PlRenderer *r)
{
  return r->scene->lights.n > 0 && (r->opt.shadow_maps || r->opt.floor_reflection);
}

/* Creates or drops the illumination textures to match the options and the
 * scene's lights. A scene with no lights gets no texture, no atlas fetch
 * and no extra pass. A new atlas gets its per-vertex coordinates uploaded
 * and, the first time, the shader variants that read it compiled. */
static gboolean
sync_illumination (PlRenderer *r, GError **error)
{
  if (!wants_illumination (r))
    {
      g_clear_pointer (&r->illum, pl_illumination_free);
      return TRUE;
    }
  if (r->illum != NULL)
    return TRUE;
  r->illum = pl_illumination_new (r->scene, r->model, &r->opt, error);
  if (r->illum == NULL)
    return FALSE;
  if (pl_illumination_lightmap (r->illum, NULL) == NULL)
    return TRUE;
  if (r->hw_lm.program == 0 &&
      (!pl_scene_program_init (&r->hw_lm, "scene-hw.vert.glsl", TRUE, error) ||
       !pl_scene_program_init (&r->sw_lm, "scene-sw.vert.glsl", TRUE, error)))
    {
      pl_scene_program_clear (&r->hw_lm);
      g_clear_pointer (&r->illum, pl_illumination_free);
      return FALSE;
    }
  upload_lightmap (r);
  return TRUE;
}

PlRenderer *
pl_renderer_new (const PlScene *scene, const PlModel *model, const PlRenderOptions *options,
                 GError **error)
{
  g_return_val_if_fail (scene != NULL && model != NULL, NULL);
  if (!pl_gl_check_context (error))
    return NULL;
  PlRenderer *r = g_new0 (PlRenderer, 1);
  r->scene = scene;
  r->model = model;
  if (options != NULL)
    r->opt = *options;
  else
    pl_render_options_init (&r->opt);
  r->n_vertices = model->mesh.vertices.n;
  r->n_triangles = pl_model_n_triangles (model);
  pl_bitset_init (&r->tri_mark, r->n_triangles);

  if (!pl_scene_program_init (&r->hw, "scene-hw.vert.glsl", FALSE, error) ||
      !pl_scene_program_init (&r->sw, "scene-sw.vert.glsl", FALSE, error))
    {
      pl_renderer_free (r);
      return NULL;
    }
  upload_indexed (r);
  if (r->opt.geometry == PL_GEOMETRY_SEPARATE)
    pl_renderer_ensure_separate (r);
  if (!sync_illumination (r, error))
    {
      pl_renderer_free (r);
      return NULL;
    }
  return r;
}

void
pl_renderer_free (PlRenderer *r)
{
  if (r == NULL)
    return;
  release_gl (r);
  g_clear_pointer (&r->swl, pl_sw_lighting_free);
  pl_bitset_clear (&r->tri_mark);
  PL_ARRAY_CLEAR (r->runs);
  PL_ARRAY_CLEAR (r->front_runs);
  PL_ARRAY_CLEAR (r->shaded_runs);
  PL_ARRAY_CLEAR (r->plain_runs);
  PL_ARRAY_CLEAR (r->stream);
  PL_ARRAY_CLEAR (r->md_counts);
  PL_ARRAY_CLEAR (r->md_offsets);
  PL_ARRAY_CLEAR (r->md_firsts);
  g_free (r);
}

void
pl_renderer_set_options (PlRenderer *r, const PlRenderOptions *options)
{
  gboolean range_changed = options->light_range != r->opt.light_range;
  gboolean illum_changed = options->shadow_maps != r->opt.shadow_maps ||
                           options->floor_reflection != r->opt.floor_reflection || range_changed;
  r->opt = *options;
  if (r->opt.geometry == PL_GEOMETRY_SEPARATE)
    pl_renderer_ensure_separate (r);
  if (range_changed && r->swl != NULL)
    pl_sw_lighting_update_lights (r->swl, r->opt.light_range);
  if (illum_changed)
    {
      /* The atlas depends on the range and on which effects are on: rebake. */
      g_clear_pointer (&r->illum, pl_illumination_free);
      g_autoptr (GError) error = NULL;
      if (!sync_illumination (r, &error))
        {
          g_warning ("Illumination textures disabled: %s", error->message);
          r->opt.shadow_maps = r->opt.floor_reflection = FALSE;
        }
    }
}

const PlRenderOptions *
pl_renderer_get_options (const PlRenderer *r)
{
  return &r->opt;
}

/* Re-uploads one owner block: its vertices, its indices (a mirrored scale
 * reverses the winding, so pl-model rewrites them too) and, when built, its
 * de-indexed copy. */
static void
update_block (PlRenderer *r, PlRange tris, PlRange verts)
{
  const PlMesh *mesh = &r->model->mesh;
  if (verts.count > 0)
    {
      glBindBuffer (GL_ARRAY_BUFFER, r->vbo_vertices);
      glBufferSubData (GL_ARRAY_BUFFER, (GLintptr) verts.first * sizeof (PlVertex),
                       (GLsizeiptr) verts.count * sizeof (PlVertex), &mesh->vertices.v[verts.first]);
    }
  if (tris.count > 0)
    {
      /* The element binding is VAO state: bind the VAO before touching it. */
      glBindVertexArray (r->vao_indexed);
      glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, r->ebo_static);
      glBufferSubData (GL_ELEMENT_ARRAY_BUFFER, (GLintptr) tris.first * 3 * sizeof (guint32),
                       (GLsizeiptr) tris.count * 3 * sizeof (guint32), &mesh->indices.v[3 * tris.first]);
      glBindVertexArray (0);
      if (r->separate_built)
        upload_separate_range (r, tris.first, tris.count);
    }
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

void
pl_renderer_update_object (PlRenderer *r, guint object)
{
  g_return_if_fail (object < r->model->n_objects);
  update_block (r, r->model->object_tris[object], r->model->object_verts[object]);
  if (r->swl != NULL)
    pl_sw_lighting_update_object (r->swl, object);
}

void
pl_renderer_update_door (PlRenderer *r, guint opening)
{
  g_return_if_fail (opening < r->model->n_openings);
  update_block (r, r->model->door_tris[opening], r->model->door_verts[opening]);
  if (r->swl != NULL)
    pl_sw_lighting_update_door (r->swl, opening);
}

void
pl_renderer_update_lights (PlRenderer *r)
{
  if (r->swl != NULL)
    pl_sw_lighting_update_lights (r->swl, r->opt.light_range);
  g_clear_pointer (&r->illum, pl_illumination_free);
  g_autoptr (GError) error = NULL;
  if (!sync_illumination (r, &error))
    {
      g_warning ("Illumination textures disabled: %s", error->message);
      r->opt.shadow_maps = r->opt.floor_reflection = FALSE;
    }
}

void
pl_renderer_finish (PlRenderer *r)
{
  glFinish ();
}

const char *
pl_renderer_gl_renderer (PlRenderer *r)
{
  return (const char *) glGetString (GL_RENDERER);
}

const char *
pl_renderer_gl_version (PlRenderer *r)
{
  return (const char *) glGetString (GL_VERSION);
}
