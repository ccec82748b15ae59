/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-geom.h"
#include "pl-render-private.h"

/* Illumination textures (paper §3.1), generated in code.
 *
 * Soft shadows. A ceiling lamp with a shade throws light downwards in a cone
 * of half-angle THETA; the cone meets a vertical wall at distance d in a
 * hyperbola. In the light's wall coordinates s = u / d, t = (z_light - z) / d
 * the lit region is t tan THETA > sqrt (1 + s²), the same for every d, so ONE
 * texture over (atan s, atan t) serves every (light, wall) pair. Each wall
 * triangle of the lamp's cell facing it gets a decal: a copy of the triangle
 * with (s, t) per vertex, drawn after the scene at an exactly equal depth
 * (same vertices, `invariant gl_Position`). The decal carries, per vertex,
 * that lamp's own diffuse contribution to the wall (the term of the light
 * model in pl-render-private.h, Gouraud-interpolated like the scene's) and
 * subtracts the part the shade blocks: dst -= contribution × (1 - lit) ×
 * SHADOW_STRENGTH. Subtracting each lamp's own light, rather than
 * multiplying the colour, keeps several lamps in one room right: a wall in
 * one lamp's shade still gets the others' light. Only lamps that lit the
 * frame are subtracted (the hw path uploads at most 8).
 *
 * The floor reflection map is in pl-reflection.c. */

#define SHADOW_SIZE      128
#define THETA            (58.0 * G_PI / 180.0)   /* lamp cone half-angle */
#define PENUMBRA         (14.0 * G_PI / 180.0)   /* half-width of the soft edge */
#define SHADOW_STRENGTH  0.85                     /* share of a lamp's light its shade blocks */
#define CEILING_BAND     0.8                      /* lamps this close under the ceiling are ceiling lights */

typedef struct {
  float pos[3];
  float st[2];
  float loss[3];     /* the lamp's blockable contribution at this vertex */
} DecalVertex;

#define MAX_LIGHT_CELLS 4

struct _PlIllumination {
  const PlScene *scene;
  const PlModel *model;
  double range;

  /* shadows */
  GLuint shadow_prog, shadow_tex, decal_vao, decal_vbo;
  GLint  u_shadow_vp, u_shadow_tex;
  guint  n_decals;            /* decal triangles, grouped by lamp */
  PlRange *light_decals;      /* per scene light: its decals */
  guint  *light_cells;        /* per scene light: MAX_LIGHT_CELLS cells it shades ... */
  guint8 *light_n_cells;      /* ... of which this many are used */
  PL_ARRAY (GLint)   firsts;
  PL_ARRAY (GLsizei) counts;

  PlReflection *reflection;   /* floor reflection map, pl-reflection.c */
};

static double
smoothstep (double e0, double e1, double x)
{
  double t = CLAMP ((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/* An R8 texture, mipmapped, clamped: the illumination maps. */
GLuint
pl_illumination_texture_new (const guint8 *texels, guint size)
{
  GLuint tex = 0;
  GLint prev_align = 4;
  glGetIntegerv (GL_UNPACK_ALIGNMENT, &prev_align);
  glGenTextures (1, &tex);
  glBindTexture (GL_TEXTURE_2D, tex);
  glPixelStorei (GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D (GL_TEXTURE_2D, 0, GL_R8, (GLsizei) size, (GLsizei) size, 0, GL_RED, GL_UNSIGNED_BYTE, texels);
  glPixelStorei (GL_UNPACK_ALIGNMENT, prev_align);
  glGenerateMipmap (GL_TEXTURE_2D);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri (GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture (GL_TEXTURE_2D, 0);
  return tex;
}

/* The shared hyperbolic shadow map over (atan s, atan t) in (-pi/2, pi/2)²:
 * 1 where the lamp's cone reaches the wall, 0 in full shade, a smooth
 * penumbra across the cone's edge. phi is the angle between straight down
 * and the ray from the lamp: tan phi = sqrt (1 + s²) / t. */
static void
generate_shadow_map (guint8 *out)
{
  for (guint j = 0; j < SHADOW_SIZE; j++)
    {
      double t = tan (((j + 0.5) / SHADOW_SIZE - 0.5) * G_PI);
      for (guint i = 0; i < SHADOW_SIZE; i++)
        {
          double s = tan (((i + 0.5) / SHADOW_SIZE - 0.5) * G_PI);
          double phi = atan2 (sqrt (1 + s * s), t);
          double lit = smoothstep (THETA + PENUMBRA, THETA - PENUMBRA, phi);
          out[j * SHADOW_SIZE + i] = (guint8) lround (lit * 255);
        }
    }
}

static gboolean
is_ceiling_light (const PlScene *s, const PlLight *l)
{
  if (l->storey >= s->storeys.n)
    return FALSE;
  double ceil = pl_scene_ceiling_z (s, l->storey);
  return l->position.z <= ceil + PL_LIGHT_Z_SLACK && l->position.z >= ceil - CEILING_BAND;
}

typedef struct { guint light, tri; double d; } DecalSource;

static int
cmp_decal_source (gconstpointer a, gconstpointer b)
{
  const DecalSource *x = a, *y = b;
  if (x->light != y->light)
    return x->light < y->light ? -1 : 1;
  return x->tri < y->tri ? -1 : x->tri > y->tri;
}

/* Every (ceiling lamp, wall triangle of the lamp's own cell facing it) pair
 * within range, grouped by lamp. Lamps shade only their own cell: through a
 * wall there is no cone to see. */
static void
collect_decal_sources (PlIllumination *il, GArray *src)
{
  const PlScene *s = il->scene;
  const PlModel *m = il->model;
  for (guint li = 0; li < s->lights.n; li++)
    {
      const PlLight *l = &s->lights.v[li];
      if (!is_ceiling_light (s, l) || l->intensity <= 0)
        continue;
      guint cells[MAX_LIGHT_CELLS];
      guint nc = pl_scene_locate (s, l->storey, pl_vec2 (l->position.x, l->position.y), cells, MAX_LIGHT_CELLS);
      for (guint k = 0; k < nc; k++)
        {
          if (cells[k] >= m->n_cells)
            continue;
          il->light_cells[li * MAX_LIGHT_CELLS + il->light_n_cells[li]++] = cells[k];
          PlRange tr = m->cell_tris[cells[k]];
          for (guint t = tr.first; t < tr.first + tr.count; t++)
            {
              const float *n = &m->tri_normals[3 * t];
              if (fabsf (n[2]) > 0.2f)
                continue;   /* floors and ceilings */
              double dmin2 = 0, plane = G_MAXDOUBLE;
              float lo[3] = { G_MAXFLOAT, G_MAXFLOAT, G_MAXFLOAT }, hi[3] = { -G_MAXFLOAT, -G_MAXFLOAT, -G_MAXFLOAT };
              for (guint c = 0; c < 3; c++)
                {
                  const float *p = m->mesh.vertices.v[m->mesh.indices.v[3 * t + c]].position;
                  for (int a = 0; a < 3; a++)
                    {
                      lo[a] = MIN (lo[a], p[a]);
                      hi[a] = MAX (hi[a], p[a]);
                    }
                  if (c == 0)
                    plane = n[0] * (l->position.x - p[0]) + n[1] * (l->position.y - p[1]) + n[2] * (l->position.z - p[2]);
                }
              const double lp[3] = { l->position.x, l->position.y, l->position.z };
              for (int a = 0; a < 3; a++)
                {
                  double e = lp[a] < lo[a] ? lo[a] - lp[a] : lp[a] > hi[a] ? lp[a] - hi[a] : 0;
                  dmin2 += e * e;
                }
              if (plane < 0.02 || plane >= il->range || dmin2 >= il->range * il->range)
                continue;
              DecalSource ds = { li, t, plane };
              g_array_append_val (src, ds);
            }
        }
    }
  g_array_sort (src, cmp_decal_source);
}

/* The lamp's diffuse term at a vertex, as the scene pass computed it (the
 * light model of pl-render-private.h), times the vertex's albedo. */
static void
lamp_contribution (const PlScene *s, guint li, const PlVertex *v, double range, float out[3])
{
  PlGpuLight g;
  pl_gpu_light_from_scene (s, li, &g);
  out[0] = out[1] = out[2] = 0;
  if (v->position[2] < g.zmin || v->position[2] > g.zmax)
    return;
  double d[3] = { g.pos[0] - v->position[0], g.pos[1] - v->position[1], g.pos[2] - v->position[2] };
  double dist = sqrt (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (dist <= 0)
    return;
  double ndl = (v->normal[0] * d[0] + v->normal[1] * d[1] + v->normal[2] * d[2]) / dist;
  double att = pl_light_attenuation (dist, range);
  if (ndl <= 0 || att <= 0)
    return;
  for (int c = 0; c < 3; c++)
    out[c] = (float) (SHADOW_STRENGTH * g.color[c] * ndl * att * v->color[c] / 255.0);
}

static void
build_decals (PlIllumination *il)
{
  const PlModel *m = il->model;
  guint nl = il->scene->lights.n;
  il->light_decals = g_new0 (PlRange, MAX (nl, 1u));
  il->light_cells = g_new0 (guint, MAX (nl, 1u) * MAX_LIGHT_CELLS);
  il->light_n_cells = g_new0 (guint8, MAX (nl, 1u));
  g_autoptr (GArray) src = g_array_new (FALSE, FALSE, sizeof (DecalSource));
  collect_decal_sources (il, src);
  il->n_decals = src->len;
  if (src->len == 0)
    return;

  g_autofree DecalVertex *verts = g_new (DecalVertex, (gsize) src->len * 3);
  for (guint i = 0; i < src->len; i++)
    {
      const DecalSource *ds = &g_array_index (src, DecalSource, i);
      const PlLight *l = &il->scene->lights.v[ds->light];
      const float *n = &m->tri_normals[3 * ds->tri];
      if (il->light_decals[ds->light].count++ == 0)
        il->light_decals[ds->light].first = i;
      /* Horizontal tangent of the wall plane; s and t are linear on it. */
      double ex = -n[1], ey = n[0], el = sqrt (ex * ex + ey * ey);
      ex /= el > 0 ? el : 1;
      ey /= el > 0 ? el : 1;
      for (guint c = 0; c < 3; c++)
        {
          const PlVertex *pv = &m->mesh.vertices.v[m->mesh.indices.v[3 * ds->tri + c]];
          const float *p = pv->position;
          DecalVertex *v = &verts[3 * i + c];
          memcpy (v->pos, p, sizeof v->pos);
          v->st[0] = (float) (((p[0] - l->position.x) * ex + (p[1] - l->position.y) * ey) / ds->d);
          v->st[1] = (float) ((l->position.z - p[2]) / ds->d);
          lamp_contribution (il->scene, ds->light, pv, il->range, v->loss);
        }
    }

  glGenVertexArrays (1, &il->decal_vao);
  glBindVertexArray (il->decal_vao);
  glGenBuffers (1, &il->decal_vbo);
  glBindBuffer (GL_ARRAY_BUFFER, il->decal_vbo);
  glBufferData (GL_ARRAY_BUFFER, (GLsizeiptr) src->len * 3 * sizeof (DecalVertex), verts, GL_STATIC_DRAW);
  glEnableVertexAttribArray (PL_ATTR_POSITION);
  glVertexAttribPointer (PL_ATTR_POSITION, 3, GL_FLOAT, GL_FALSE, sizeof (DecalVertex),
                         (void *) G_STRUCT_OFFSET (DecalVertex, pos));
  glEnableVertexAttribArray (PL_ATTR_TEXCOORD);
  glVertexAttribPointer (PL_ATTR_TEXCOORD, 2, GL_FLOAT, GL_FALSE, sizeof (DecalVertex),
                         (void *) G_STRUCT_OFFSET (DecalVertex, st));
  glEnableVertexAttribArray (PL_ATTR_WEIGHT);
  glVertexAttribPointer (PL_ATTR_WEIGHT, 3, GL_FLOAT, GL_FALSE, sizeof (DecalVertex),
                         (void *) G_STRUCT_OFFSET (DecalVertex, loss));
  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
}

static gboolean
init_shadows (PlIllumination *il, GError **error)
{
  build_decals (il);
  if (il->n_decals == 0)
    return TRUE;   /* no ceiling lamp near a wall: no texture, no pass */
  il->shadow_prog = pl_gl_program_new ("shadow.vert.glsl", "shadow.frag.glsl", error);
  if (il->shadow_prog == 0)
    return FALSE;
  il->u_shadow_vp = glGetUniformLocation (il->shadow_prog, "u_view_proj");
  il->u_shadow_tex = glGetUniformLocation (il->shadow_prog, "u_shadow");
  g_autofree guint8 *texels = g_malloc (SHADOW_SIZE * SHADOW_SIZE);
  generate_shadow_map (texels);
  il->shadow_tex = pl_illumination_texture_new (texels, SHADOW_SIZE);
  return TRUE;
}

PlIllumination *
pl_illumination_new (const PlScene *scene, const PlModel *model, const PlRenderOptions *opt, GError **error)
{
  PlIllumination *il = g_new0 (PlIllumination, 1);
  il->scene = scene;
  il->model = model;
  il->range = opt->light_range;
  if (opt->shadow_maps && !init_shadows (il, error))
    {
      pl_illumination_free (il);
      return NULL;
    }
  if (opt->floor_reflection)
    il->reflection = pl_reflection_new (scene, model, opt->light_range, error);
  if (opt->floor_reflection && il->reflection == NULL)
    {
      pl_illumination_free (il);
      return NULL;
    }
  return il;
}

void
pl_illumination_free (PlIllumination *il)
{
  if (il == NULL)
    return;
  if (il->shadow_prog != 0)
    glDeleteProgram (il->shadow_prog);
  if (il->shadow_tex != 0)
    glDeleteTextures (1, &il->shadow_tex);
  if (il->decal_vao != 0)
    glDeleteVertexArrays (1, &il->decal_vao);
  if (il->decal_vbo != 0)
    glDeleteBuffers (1, &il->decal_vbo);
  g_clear_pointer (&il->reflection, pl_reflection_free);
  g_free (il->light_decals);
  g_free (il->light_cells);
  g_free (il->light_n_cells);
  PL_ARRAY_CLEAR (il->firsts);
  PL_ARRAY_CLEAR (il->counts);
  g_free (il);
}

/* The decals of the lamps that lit this frame (`lights`, or every lamp when
 * NULL) whose cell is drawn. Decals of wall triangles the set culled need no
 * filtering: such a triangle is out of the frustum or behind something
 * drawn, and the depth test rejects its decal the same way. */
static void
draw_shadows (PlIllumination *il, const float vp[16], const PlBitset *drawn, const guint *lights,
              guint n_lights, PlRenderStats *stats)
{
  il->firsts.n = il->counts.n = 0;
  guint total = 0, n = lights != NULL ? n_lights : il->scene->lights.n;
  for (guint k = 0; k < n; k++)
    {
      guint li = lights != NULL ? lights[k] : k;
      PlRange dr = il->light_decals[li];
      if (dr.count == 0)
        continue;
      gboolean any = FALSE;
      for (guint c = 0; c < il->light_n_cells[li] && !any; c++)
        any = pl_model_cell_drawn (il->model, drawn, il->light_cells[li * MAX_LIGHT_CELLS + c]);
      if (!any)
        continue;
      PL_ARRAY_APPEND (il->firsts, (GLint) (3 * dr.first));
      PL_ARRAY_APPEND (il->counts, (GLsizei) (3 * dr.count));
      total += dr.count;
    }
  if (total == 0)
    return;
  glUseProgram (il->shadow_prog);
  glUniformMatrix4fv (il->u_shadow_vp, 1, GL_FALSE, vp);
  glUniform1i (il->u_shadow_tex, 0);
  glActiveTexture (GL_TEXTURE0);
  glBindTexture (GL_TEXTURE_2D, il->shadow_tex);
  glBlendEquation (GL_FUNC_REVERSE_SUBTRACT);
  glBlendFunc (GL_ONE, GL_ONE);
  glBindVertexArray (il->decal_vao);
  glMultiDrawArrays (GL_TRIANGLES, il->firsts.v, il->counts.v, (GLsizei) il->counts.n);
  glBlendEquation (GL_FUNC_ADD);
  stats->decal_triangles = total;
  stats->draw_calls++;
}

void
pl_illumination_draw (PlIllumination *il, const PlRenderOptions *opt, const PlView *view,
                      const float view_proj[16], const PlBitset *drawn, const guint *lights,
                      guint n_lights, PlRenderStats *stats)
{
  glEnable (GL_BLEND);
  glDepthMask (GL_FALSE);
  glDepthFunc (GL_LEQUAL);
  if (opt->shadow_maps && il->n_decals > 0)
    draw_shadows (il, view_proj, drawn, lights, n_lights, stats);
  if (opt->floor_reflection && il->reflection != NULL)
    pl_reflection_draw (il->reflection, view, view_proj, drawn, stats);
  glBindTexture (GL_TEXTURE_2D, 0);
  glBlendFunc (GL_ONE, GL_ZERO);
  glDepthFunc (GL_LESS);
  glDepthMask (GL_TRUE);
  glDisable (GL_BLEND);
}
