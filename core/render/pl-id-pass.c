/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <string.h>

#include "pl-egl.h"
#include "pl-id-pass.h"
#include "pl-render-private.h"

struct _PlIdPass {
  PlRenderer    *renderer;
  GLuint         program;
  GLint          u_view_proj, u_base;
  PlFramebuffer *fb;
};

void
pl_id_result_init (PlIdResult *res, const PlModel *model)
{
  memset (res, 0, sizeof *res);
  pl_bitset_init (&res->triangles, pl_model_n_triangles (model));
  pl_bitset_init (&res->cells, model->n_cells);
  pl_bitset_init (&res->doors, model->n_openings);
  pl_bitset_init (&res->objects, model->n_objects);
}

void
pl_id_result_clear (PlIdResult *res)
{
  g_clear_pointer (&res->ids, g_free);
  pl_bitset_clear (&res->triangles);
  pl_bitset_clear (&res->cells);
  pl_bitset_clear (&res->doors);
  pl_bitset_clear (&res->objects);
  res->width = res->height = 0;
}

PlIdPass *
pl_id_pass_new (PlRenderer *renderer, GError **error)
{
  g_return_val_if_fail (renderer != NULL, NULL);
  GLuint prog = pl_gl_program_new ("id.vert.glsl", "id.frag.glsl", error);
  if (prog == 0)
    return NULL;
  PlIdPass *pass = g_new0 (PlIdPass, 1);
  pass->renderer = renderer;
  pass->program = prog;
  pass->u_view_proj = glGetUniformLocation (prog, "u_view_proj");
  pass->u_base = glGetUniformLocation (prog, "u_base");
  return pass;
}

void
pl_id_pass_free (PlIdPass *pass)
{
  if (pass == NULL)
    return;
  g_clear_pointer (&pass->fb, pl_framebuffer_free);
  if (pass->program != 0)
    glDeleteProgram (pass->program);
  g_free (pass);
}

/* Turns the id image into the visible sets of triangles and owners. */
static void
tally (const PlModel *m, PlIdResult *res)
{
  pl_bitset_reset (&res->triangles);
  pl_bitset_reset (&res->cells);
  pl_bitset_reset (&res->doors);
  pl_bitset_reset (&res->objects);
  guint n_tris = pl_model_n_triangles (m);
  guint32 last = 0;
  for (gsize i = 0; i < (gsize) res->width * res->height; i++)
    {
      guint32 id = res->ids[i];
      /* Neighbouring pixels mostly repeat an id: skip the repeat cheaply. */
      if (id == 0 || id == last || id > n_tris)
        continue;
      last = id;
      pl_bitset_set (&res->triangles, id - 1);
    }
  guint words = pl_bitset_words_for (n_tris);
  for (guint w = 0; w < words; w++)
    for (guint64 bits = res->triangles.words[w]; bits != 0; bits &= bits - 1)
      {
        guint t = w * 64 + (guint) __builtin_ctzll (bits);
        const PlTriOwner *o = &m->owners[t];
        PlBitset *b = o->kind == PL_OWNER_CELL ? &res->cells : o->kind == PL_OWNER_DOOR ? &res->doors : &res->objects;
        if (o->index < b->n_bits)
          pl_bitset_set (b, o->index);
      }
  res->n_triangles = pl_bitset_count (&res->triangles);
  res->n_cells = pl_bitset_count (&res->cells);
  res->n_doors = pl_bitset_count (&res->doors);
  res->n_objects = pl_bitset_count (&res->objects);
}

gboolean
pl_id_pass_run (PlIdPass *pass, const PlView *view, guint width, guint height,
                PlIdResult *res, GError **error)
{
  PlRenderer *r = pass->renderer;
  GLint prev_draw = 0, prev_read = 0, prev_viewport[4] = { 0 };
  glGetIntegerv (GL_DRAW_FRAMEBUFFER_BINDING, &prev_draw);
  glGetIntegerv (GL_READ_FRAMEBUFFER_BINDING, &prev_read);
  glGetIntegerv (GL_VIEWPORT, prev_viewport);

  if (pass->fb == NULL)
    pass->fb = pl_framebuffer_new (width, height, PL_FRAMEBUFFER_ID, error);
  else if (!pl_framebuffer_resize (pass->fb, width, height, error))
    g_clear_pointer (&pass->fb, pl_framebuffer_free);
  if (pass->fb == NULL)
    return FALSE;

  float vp[16];
  pl_view_proj_matrix (view, vp);
  pl_framebuffer_bind (pass->fb);
  static const GLuint zero[4] = { 0, 0, 0, 0 };
  static const GLfloat one = 1.0f;
  glDepthMask (GL_TRUE);
  glClearBufferuiv (GL_COLOR, 0, zero);
  glClearBufferfv (GL_DEPTH, 0, &one);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LESS);
  glDisable (GL_BLEND);
  /* Back faces are culled exactly when the renderer culls them: a triangle
   * facing away never reaches a pixel of the frame the user sees, and
   * polygon-level culling may drop it (paper §5). Winding-based, as in the
   * renderer; the model's normals follow the same winding. */
  if (r->opt.backface_cull)
    {
      glEnable (GL_CULL_FACE);
      glFrontFace (GL_CCW);
      glCullFace (GL_BACK);
    }
  else
    glDisable (GL_CULL_FACE);
  glUseProgram (pass->program);
  glUniformMatrix4fv (pass->u_view_proj, 1, GL_FALSE, vp);
  glUniform1ui (pass->u_base, 0);
  glBindVertexArray (r->vao_indexed);
  glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, r->ebo_static);
  if (r->n_triangles > 0)
    glDrawElements (GL_TRIANGLES, (GLsizei) (3 * r->n_triangles), GL_UNSIGNED_INT, NULL);
  glBindVertexArray (0);
  glUseProgram (0);
  glDisable (GL_DEPTH_TEST);
  glDisable (GL_CULL_FACE);

  if (res->width != width || res->height != height || res->ids == NULL)
    {
      g_free (res->ids);
      res->ids = g_new (guint32, (gsize) width * height);
      res->width = width;
      res->height = height;
    }
  pl_framebuffer_read_ids (pass->fb, res->ids);

  glBindFramebuffer (GL_DRAW_FRAMEBUFFER, (GLuint) prev_draw);
  glBindFramebuffer (GL_READ_FRAMEBUFFER, (GLuint) prev_read);
  glViewport (prev_viewport[0], prev_viewport[1], prev_viewport[2], prev_viewport[3]);
  tally (r->model, res);
  return TRUE;
}

gboolean
pl_visible_set_draws_triangle (const PlModel *model, const PlVisibleSet *set, guint tri)
{
  if (set == NULL)
    return TRUE;
  if (tri >= pl_model_n_triangles (model))
    return FALSE;
  if (pl_visible_set_draws_whole (set, &model->owners[tri]))
    return TRUE;
  for (guint i = 0; i < set->polygons.n; i++)
    if (set->polygons.v[i] == tri)
      return TRUE;
  return FALSE;
}

void
pl_id_compare (const PlModel *m, const PlIdResult *truth, const PlVisibleSet *set, PlIdComparison *out)
{
  memset (out, 0, sizeof *out);
  out->first_false_negative = G_MAXUINT;
  out->visible_triangles = truth->n_triangles;
  out->visible_objects = truth->n_objects;
  guint n_tris = pl_model_n_triangles (m);
  if (set == NULL)
    {
      out->drawn_triangles = n_tris;
      out->excess_triangles = n_tris - truth->n_triangles;
      out->drawn_objects = m->n_objects;
      out->excess_objects = m->n_objects - truth->n_objects;
      return;
    }

  PlBitset listed, fn_cells, fn_doors, fn_objects, drawn_objects;
  pl_bitset_init (&listed, n_tris);
  pl_bitset_init (&fn_cells, m->n_cells);
  pl_bitset_init (&fn_doors, m->n_openings);
  pl_bitset_init (&fn_objects, m->n_objects);
  pl_bitset_init (&drawn_objects, m->n_objects);
  for (guint i = 0; i < set->polygons.n; i++)
    {
      guint t = set->polygons.v[i];
      if (t >= n_tris)
        continue;
      pl_bitset_set (&listed, t);
      if (m->owners[t].kind == PL_OWNER_OBJECT && m->owners[t].index < m->n_objects)
        pl_bitset_set (&drawn_objects, m->owners[t].index);
    }
  for (guint o = 0; o < MIN (m->n_objects, set->objects.n_bits); o++)
    if (pl_bitset_get (&set->objects, o))
      pl_bitset_set (&drawn_objects, o);

  guint words = pl_bitset_words_for (n_tris);
  for (guint w = 0; w < words; w++)
    for (guint64 bits = truth->triangles.words[w]; bits != 0; bits &= bits - 1)
      {
        guint t = w * 64 + (guint) __builtin_ctzll (bits);
        const PlTriOwner *o = &m->owners[t];
        if (pl_visible_set_draws_whole (set, o) || pl_bitset_get (&listed, t))
          continue;
        out->false_negative_triangles++;
        out->first_false_negative = MIN (out->first_false_negative, t);
        PlBitset *b = o->kind == PL_OWNER_CELL ? &fn_cells : o->kind == PL_OWNER_DOOR ? &fn_doors : &fn_objects;
        if (o->index < b->n_bits)
          pl_bitset_set (b, o->index);
      }
  out->false_negative_cells = pl_bitset_count (&fn_cells);
  out->false_negative_doors = pl_bitset_count (&fn_doors);
  out->false_negative_objects = pl_bitset_count (&fn_objects);

  out->drawn_triangles = pl_renderer_count_triangles (m, set);
  out->excess_triangles = out->drawn_triangles - (truth->n_triangles - out->false_negative_triangles);
  out->drawn_objects = pl_bitset_count (&drawn_objects);
  for (guint wo = 0; wo < pl_bitset_words_for (m->n_objects); wo++)
    out->excess_objects += (guint) __builtin_popcountll (drawn_objects.words[wo] & ~truth->objects.words[wo]);

  pl_bitset_clear (&listed);
  pl_bitset_clear (&fn_cells);
  pl_bitset_clear (&fn_doors);
  pl_bitset_clear (&fn_objects);
  pl_bitset_clear (&drawn_objects);
}

void
pl_id_result_to_visible_set (const PlIdResult *truth, PlVisibleSet *out)
{
  pl_bitset_reset (&out->cells);
  pl_bitset_reset (&out->objects);
  pl_bitset_reset (&out->doors);
  out->polygons.n = 0;
  memset (&out->stats, 0, sizeof out->stats);
  out->method = PL_CULL_NONE;
  out->polygon_level = TRUE;
  guint words = pl_bitset_words_for (truth->triangles.n_bits);
  for (guint w = 0; w < words; w++)
    for (guint64 bits = truth->triangles.words[w]; bits != 0; bits &= bits - 1)
      PL_ARRAY_APPEND (out->polygons, w * 64 + (guint32) __builtin_ctzll (bits));
  out->stats.triangles_drawn = out->polygons.n;
  out->stats.objects_accepted = truth->n_objects;
}
