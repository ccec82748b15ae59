/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>
#include <time.h>

#include "pl-id-pass.h"
#include "pl-render-private.h"

/* Per-frame drawing: from a PlVisibleSet to triangle runs, optional CPU
 * back-face culling and software lighting, then one of two submissions
 * (streamed index list or multi-draw ranges; see choose_submit()). */

static guint64
now_ns (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (guint64) ts.tv_sec * G_GUINT64_CONSTANT (1000000000) + (guint64) ts.tv_nsec;
}

/* Sets bits [first, first + count) a word at a time. */
static void
mark_range (PlBitset *b, guint first, guint count)
{
  guint end = first + count;
  while (first < end && (first & 63) != 0)
    pl_bitset_set (b, first++);
  while (first + 64 <= end)
    {
      b->words[first >> 6] = G_MAXUINT64;
      first += 64;
    }
  while (first < end)
    pl_bitset_set (b, first++);
}

static void
mark_owners (PlBitset *mark, const PlBitset *which, const PlRange *ranges, guint n)
{
  guint words = pl_bitset_words_for (MIN (which->n_bits, n));
  for (guint w = 0; w < words; w++)
    for (guint64 bits = which->words[w]; bits != 0; bits &= bits - 1)
      {
        guint i = w * 64 + (guint) __builtin_ctzll (bits);
        if (i < n)
          mark_range (mark, ranges[i].first, ranges[i].count);
      }
}

void
pl_run_list_push (PlRunList *runs, guint first, guint count)
{
  if (count == 0)
    return;
  if (runs->n > 0 && runs->v[runs->n - 1].first + runs->v[runs->n - 1].count == first)
    runs->v[runs->n - 1].count += count;
  else
    {
      PlRange *r = PL_ARRAY_PUSH (*runs);
      r->first = first;
      r->count = count;
    }
}

/* The triangles a set draws, as sorted coalesced runs: owners drawn whole
 * plus listed polygons, each triangle once. Marking a bitset and scanning it
 * costs n_triangles / 64 words, far below the cost of drawing them. */
void
pl_renderer_collect_runs (PlRenderer *r, const PlVisibleSet *set, PlRunList *out)
{
  const PlModel *m = r->model;
  out->n = 0;
  if (set == NULL)
    {
      pl_run_list_push (out, 0, r->n_triangles);
      return;
    }
  PlBitset *mark = &r->tri_mark;
  pl_bitset_reset (mark);
  /* A polygon-level set lists its architecture and door triangles; its cell
   * and door bits only say what was visited (pl-cull.h, pl-reference.h). */
  if (!set->polygon_level)
    {
      mark_owners (mark, &set->cells, m->cell_tris, m->n_cells);
      mark_owners (mark, &set->doors, m->door_tris, m->n_openings);
    }
  mark_owners (mark, &set->objects, m->object_tris, m->n_objects);
  for (guint i = 0; i < set->polygons.n; i++)
    if (set->polygons.v[i] < r->n_triangles)
      pl_bitset_set (mark, set->polygons.v[i]);

  guint words = pl_bitset_words_for (r->n_triangles);
  guint start = 0, len = 0;
  for (guint w = 0; w < words; w++)
    {
      guint64 bits = mark->words[w];
      if (bits == G_MAXUINT64 && len > 0 && start + len == w * 64)
        {
          len += 64;
          continue;
        }
      for (; bits != 0; bits &= bits - 1)
        {
          guint t = w * 64 + (guint) __builtin_ctzll (bits);
          if (len > 0 && start + len == t)
            len++;
          else
            {
              pl_run_list_push (out, start, len);
              start = t;
              len = 1;
            }
        }
    }
  pl_run_list_push (out, start, len);
}

gboolean
pl_visible_set_draws_whole (const PlVisibleSet *set, const PlTriOwner *o)
{
  const PlBitset *b;
  if (o->kind == PL_OWNER_OBJECT)
    b = &set->objects;
  else if (set->polygon_level)
    return FALSE;
  else
    b = o->kind == PL_OWNER_CELL ? &set->cells : &set->doors;
  return o->index < b->n_bits && pl_bitset_get (b, o->index);
}

guint
pl_renderer_count_triangles (const PlModel *m, const PlVisibleSet *set)
{
  if (set == NULL)
    return pl_model_n_triangles (m);
  guint n = 0;
  const struct { const PlBitset *b; const PlRange *r; guint n; } groups[3] = {
    { &set->objects, m->object_tris, m->n_objects },
    { &set->cells, m->cell_tris, m->n_cells },
    { &set->doors, m->door_tris, m->n_openings },
  };
  for (guint g = 0; g < (set->polygon_level ? 1u : 3u); g++)
    for (guint i = 0; i < MIN (groups[g].n, groups[g].b->n_bits); i++)
      if (pl_bitset_get (groups[g].b, i))
        n += groups[g].r[i].count;
  for (guint i = 0; i < set->polygons.n; i++)
    {
      guint t = set->polygons.v[i];
      if (t >= pl_model_n_triangles (m))
        continue;
      if (!pl_visible_set_draws_whole (set, &m->owners[t]))
        n++;
    }
  return n;
}

/* Back-face culling from the dot product of the view vector with the
 * polygon's normal (paper §5): the CPU path needs it anyway for the
 * headlight, and a triangle facing away (or edge-on) covers no pixel. */
static void
cull_back_faces (PlRenderer *r, const PlView *view, const PlRunList *in, PlRunList *out)
{
  const PlModel *m = r->model;
  const float *tn = m->tri_normals;
  const guint32 *idx = m->mesh.indices.v;
  const PlVertex *verts = m->mesh.vertices.v;
  double ex = view->eye.x, ey = view->eye.y, ez = view->eye.z;
  out->n = 0;
  for (guint k = 0; k < in->n; k++)
    {
      guint end = in->v[k].first + in->v[k].count;
      for (guint t = in->v[k].first; t < end; t++)
        {
          const float *p = verts[idx[3 * t]].position, *n = &tn[3 * t];
          double d = n[0] * (ex - p[0]) + n[1] * (ey - p[1]) + n[2] * (ez - p[2]);
          if (d > 0)
            pl_run_list_push (out, t, 1);
        }
    }
}

/* PL_SUBMIT_AUTO: multi-draw for few long runs, a streamed index list for
 * many short ones.
 *
 * Measured on llvmpipe (Mesa 22.3.6, LLVM 15, 2 cores, shared with other
 * jobs), the department tour, 96 frames spread over the path, every frame
 * drawn stream / multi / multi / stream and timed to glFinish; paired
 * median of multi ÷ stream per frame, at 160x128 so that rasterisation does
 * not hide the submission cost (at 1280x1024 all ratios are 0.90-1.12,
 * i.e. noise around fill):
 *   hw, object-level sets, few long runs:   none 1 run 0.99, vfc-box 13 runs
 *     0.96, pvs+vfc 14 runs 0.99, dv-object 6 runs 1.01
 *   hw, dv-polygon, 110 runs of ~11 triangles:                      1.03
 *   sw with CPU back-face culling, thousands of 2-5 triangle runs:
 *     none 13837 runs 1.01, vfc-box 3791 runs 1.05, pvs+vfc 1.00
 * So the two are within a few per cent: neither changes the vertex work,
 * which dominates. Why: llvmpipe runs glMultiDrawElements as a loop of
 * draws in its draw module, each sub-draw shading its own index range, so
 * the vertices shaded are the same as for one glDrawElements over the
 * concatenated indices; what differs is a fixed cost per sub-draw (state
 * setup, a fresh vertex cache), which shows only with hundreds of tiny runs,
 * against the stream's cost of copying 12 bytes per triangle, uploading
 * them (llvmpipe copies buffer data once more) and Mesa scanning the new
 * indices for their bounds, which shows only with long runs. Hence the
 * rule below: multi-draw when runs average 32 triangles or more. */
static PlSubmitMode
choose_submit (const PlRenderOptions *opt, const PlRunList *runs, guint triangles)
{
  if (opt->submit != PL_SUBMIT_AUTO)
    return opt->submit;
  return triangles >= 32 * runs->n ? PL_SUBMIT_MULTI_DRAW : PL_SUBMIT_STREAM;
}

/* Issues the draw. The CPU-side preparation (index stream, run tables and
 * their upload) is added to *cpu_ns; the draw call itself is not, because on
 * llvmpipe it is where the "GPU" work (vertex shading, binning) runs. */
static guint
submit (PlRenderer *r, const PlRunList *runs, guint triangles, gboolean separate, guint *draw_calls,
        guint64 *cpu_ns)
{
  guint64 t0 = now_ns ();
  const guint32 *idx = r->model->mesh.indices.v;
  if (runs->n == 0)
    return 0;
  PlSubmitMode mode = choose_submit (&r->opt, runs, triangles);
  glBindVertexArray (separate ? r->vao_separate : r->vao_indexed);
  if (mode == PL_SUBMIT_STREAM)
    {
      r->stream.n = 0;
      r->stream.v = pl_array_reserve (r->stream.v, &r->stream.cap, triangles * 3, sizeof (guint32));
      guint32 *o = r->stream.v;
      for (guint k = 0; k < runs->n; k++)
        {
          guint first = runs->v[k].first, count = runs->v[k].count;
          if (separate)
            for (guint i = 3 * first; i < 3 * (first + count); i++)
              *o++ = i;
          else
            {
              memcpy (o, &idx[3 * first], (gsize) count * 3 * sizeof (guint32));
              o += 3 * count;
            }
        }
      gsize n = (gsize) (o - r->stream.v);
      glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, separate ? r->ebo_sep_stream : r->ebo_stream);
      /* Orphaning upload: the driver may still read last frame's indices. */
      glBufferData (GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr) (n * sizeof (guint32)), r->stream.v, GL_STREAM_DRAW);
      *cpu_ns += now_ns () - t0;
      glDrawElements (GL_TRIANGLES, (GLsizei) n, GL_UNSIGNED_INT, NULL);
      *draw_calls += 1;
    }
  else if (separate)
    {
      r->md_firsts.n = r->md_counts.n = 0;
      for (guint k = 0; k < runs->n; k++)
        {
          PL_ARRAY_APPEND (r->md_firsts, (GLint) (3 * runs->v[k].first));
          PL_ARRAY_APPEND (r->md_counts, (GLsizei) (3 * runs->v[k].count));
        }
      *cpu_ns += now_ns () - t0;
      glMultiDrawArrays (GL_TRIANGLES, r->md_firsts.v, r->md_counts.v, (GLsizei) runs->n);
      *draw_calls += 1;
    }
  else
    {
      r->md_offsets.n = r->md_counts.n = 0;
      for (guint k = 0; k < runs->n; k++)
        {
          PL_ARRAY_APPEND (r->md_offsets, (void *) ((gsize) runs->v[k].first * 3 * sizeof (guint32)));
          PL_ARRAY_APPEND (r->md_counts, (GLsizei) (3 * runs->v[k].count));
        }
      glBindBuffer (GL_ELEMENT_ARRAY_BUFFER, r->ebo_static);
      *cpu_ns += now_ns () - t0;
      glMultiDrawElements (GL_TRIANGLES, r->md_counts.v, GL_UNSIGNED_INT,
                           (const void *const *) r->md_offsets.v, (GLsizei) runs->n);
      *draw_calls += 1;
    }
  return triangles;
}

static guint
runs_triangles (const PlRunList *runs)
{
  guint n = 0;
  for (guint k = 0; k < runs->n; k++)
    n += runs->v[k].count;
  return n;
}

static void
setup_hw (PlRenderer *r, const PlView *view, const float vp[16], gboolean lightmap, PlRenderStats *stats)
{
  const PlSceneProgram *p = lightmap ? &r->hw_lm : &r->hw;
  PlGpuLight lights[PL_HW_MAX_LIGHTS];
  guint max = PL_HW_MAX_LIGHTS - (r->opt.headlight ? 1 : 0);
  guint n = pl_select_hw_lights (r->scene, view, r->opt.light_range, lights, r->hw_lights, max);
  r->n_hw_lights = n;
  float pos[PL_HW_MAX_LIGHTS * 3], col[PL_HW_MAX_LIGHTS * 3], z[PL_HW_MAX_LIGHTS * 2];
  for (guint i = 0; i < n; i++)
    {
      memcpy (&pos[3 * i], lights[i].pos, sizeof lights[i].pos);
      memcpy (&col[3 * i], lights[i].color, sizeof lights[i].color);
      z[2 * i] = lights[i].zmin;
      z[2 * i + 1] = lights[i].zmax;
    }
  glUseProgram (p->program);
  glUniformMatrix4fv (p->u_view_proj, 1, GL_FALSE, vp);
  glUniform3f (p->u_eye, (float) view->eye.x, (float) view->eye.y, (float) view->eye.z);
  glUniform1f (p->u_ambient, r->opt.ambient);
  glUniform1f (p->u_headlight, r->opt.headlight ? r->opt.headlight_intensity : 0.0f);
  glUniform1f (p->u_specular, r->opt.specular);
  glUniform1f (p->u_range, r->opt.light_range);
  glUniform1i (p->u_n_lights, (GLint) n);
  if (n > 0)
    {
      glUniform3fv (p->u_light_pos, (GLsizei) n, pos);
      glUniform3fv (p->u_light_color, (GLsizei) n, col);
      glUniform2fv (p->u_light_z, (GLsizei) n, z);
    }
  stats->lights = n + (r->opt.headlight ? 1 : 0);
}

/* CPU lighting of the drawn vertices, uploaded as the colour stream (only
 * the span of vertices touched this frame). */
static void
setup_sw (PlRenderer *r, const PlView *view, const float vp[16], const PlRunList *runs,
          gboolean separate, gboolean lightmap, PlRenderStats *stats)
{
  if (r->swl == NULL)
    r->swl = pl_sw_lighting_new (r->scene, r->model, r->opt.light_range);
  guint lo = 0, hi = 0;
  stats->vertices_lit = pl_sw_lighting_compute (r->swl, &r->opt, view, runs, separate, lightmap, &lo, &hi);
  stats->lights = pl_sw_lighting_n_lights (r->swl) + (r->opt.headlight ? 1 : 0);
  if (hi > lo)
    {
      glBindBuffer (GL_ARRAY_BUFFER, separate ? r->vbo_sep_lit : r->vbo_lit);
      glBufferSubData (GL_ARRAY_BUFFER, (GLintptr) lo * 4, (GLsizeiptr) (hi - lo) * 4,
                       pl_sw_lighting_colors (r->swl, separate) + (gsize) lo * 4);
      if (lightmap)
        {
          glBindBuffer (GL_ARRAY_BUFFER, separate ? r->vbo_sep_lamp : r->vbo_lamp);
          glBufferSubData (GL_ARRAY_BUFFER, (GLintptr) lo * 4, (GLsizeiptr) (hi - lo) * 4,
                           pl_sw_lighting_lamp_colors (r->swl, separate) + (gsize) lo * 4);
        }
      glBindBuffer (GL_ARRAY_BUFFER, 0);
    }
  glUseProgram (r->sw.program);
  glUniformMatrix4fv (r->sw.u_view_proj, 1, GL_FALSE, vp);
}

void
pl_renderer_draw (PlRenderer *r, const PlView *view, const PlVisibleSet *set,
                  guint width, guint height, PlRenderStats *stats)
{
  PlRenderStats local = { 0 };
  PlRenderStats *st = stats != NULL ? stats : &local;
  memset (st, 0, sizeof *st);
  guint64 cpu = 0, t0 = now_ns ();

  gboolean sw = r->opt.lighting == PL_LIGHTING_SW;
  gboolean separate = r->opt.geometry == PL_GEOMETRY_SEPARATE;
  if (separate)
    pl_renderer_ensure_separate (r);
  pl_renderer_collect_runs (r, set, &r->runs);
  const PlRunList *draw_runs = &r->runs;
  if (sw && r->opt.backface_cull)
    {
      cull_back_faces (r, view, &r->runs, &r->front_runs);
      draw_runs = &r->front_runs;
    }
  guint triangles = runs_triangles (draw_runs);
  float vp[16];
  pl_view_proj_matrix (view, vp);
  cpu += now_ns () - t0;

  glViewport (0, 0, (GLsizei) width, (GLsizei) height);
  glClearColor (r->opt.clear_color[0], r->opt.clear_color[1], r->opt.clear_color[2], r->opt.clear_color[3]);
  glDepthMask (GL_TRUE);
  glClear (GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable (GL_DEPTH_TEST);
  glDepthFunc (GL_LESS);
  glDisable (GL_BLEND);
  glFrontFace (GL_CCW);
  glCullFace (GL_BACK);
  if (!sw && r->opt.backface_cull)
    glEnable (GL_CULL_FACE);
  else
    glDisable (GL_CULL_FACE);

  /* The wall shadow maps live in the scene pass. The triangles a shade
   * reaches are drawn with the atlas variant of the program (the atlas on
   * unit 0, one fetch per pixel), the rest with the plain one, so pixels no
   * shade touches pay nothing: on llvmpipe the bilinear fetch is most of
   * the atlas's cost (docs/benchmarks.md). Without an atlas (no lights,
   * shadow maps off, no wall shaded) only the plain program runs: no
   * texture, no fetch, one draw. */
  GLuint atlas = 0;
  const PlLightmap *lm = r->opt.shadow_maps ? pl_illumination_lightmap (r->illum, &atlas) : NULL;
  t0 = now_ns ();
  const PlRunList *plain_runs = draw_runs;
  guint shaded = 0;
  if (lm != NULL)
    {
      shaded = pl_lightmap_split_runs (lm, draw_runs, &r->shaded_runs, &r->plain_runs);
      plain_runs = &r->plain_runs;
    }
  if (sw)
    setup_sw (r, view, vp, draw_runs, separate, lm != NULL, st);
  else
    setup_hw (r, view, vp, FALSE, st);
  cpu += now_ns () - t0;
  st->triangles = submit (r, plain_runs, triangles - shaded, separate, &st->draw_calls, &cpu);
  if (shaded > 0)
    {
      t0 = now_ns ();
      if (sw)
        {
          glUseProgram (r->sw_lm.program);
          glUniformMatrix4fv (r->sw_lm.u_view_proj, 1, GL_FALSE, vp);
        }
      else
        setup_hw (r, view, vp, TRUE, st);
      glActiveTexture (GL_TEXTURE0);
      glBindTexture (GL_TEXTURE_2D, atlas);
      cpu += now_ns () - t0;
      st->triangles += submit (r, &r->shaded_runs, shaded, separate, &st->draw_calls, &cpu);
      glBindTexture (GL_TEXTURE_2D, 0);
      st->decal_triangles = shaded;
    }

  if (r->illum != NULL)
    pl_illumination_draw (r->illum, &r->opt, view, vp, set != NULL ? &r->tri_mark : NULL, st);

  glBindVertexArray (0);
  glUseProgram (0);
  glDisable (GL_CULL_FACE);
  glDisable (GL_BLEND);
  glDisable (GL_DEPTH_TEST);
  glDepthMask (GL_TRUE);
  st->cpu_ns = cpu;
}
