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
 * with (s, t) per vertex, drawn after the scene with multiplicative blending
 * and an exactly equal depth (same vertices, `invariant gl_Position`).
 *
 * Floor reflection. A semi-reflective rough floor shows each lamp's mirror
 * image where the eye's ray to the mirrored lamp crosses the floor; the spot
 * moves with the eye, so it cannot be baked into the floor. Each frame up to
 * MAX_REFLECTIONS quads carry a radial highlight texture slightly above the
 * floor at those points, stretched along the view direction as grazing
 * highlights are, and are added to the image. */

#define SHADOW_SIZE      128
#define REFLECT_SIZE     64
#define THETA            (58.0 * G_PI / 180.0)   /* lamp cone half-angle */
#define PENUMBRA         (14.0 * G_PI / 180.0)   /* half-width of the soft edge */
#define SHADOW_STRENGTH  0.55                     /* how dark the shaded wall gets next to the lamp */
#define CEILING_BAND     0.8                      /* lamps this close under the ceiling are ceiling lights */
#define MAX_REFLECTIONS  4
#define REFLECTIVITY     0.45
#define FLOOR_LIFT       0.01                     /* metres above the floor */

typedef struct {
  float pos[3];
  float st[2];
  float weight;
} DecalVertex;

typedef struct {
  float pos[3];
  float uv[2];
  float tint[3];
} QuadVertex;

struct _PlIllumination {
  const PlScene *scene;
  const PlModel *model;
  double range;

  /* shadows */
  GLuint shadow_prog, shadow_tex, decal_vao, decal_vbo;
  GLint  u_shadow_vp, u_shadow_tex;
  guint  n_decals;            /* decal triangles */
  guint *decal_prefix;        /* per architecture triangle t: first decal; [n_arch] = n_decals */
  PL_ARRAY (GLint)   firsts;
  PL_ARRAY (GLsizei) counts;

  /* reflections */
  GLuint reflect_prog, reflect_tex, quad_vao, quad_vbo;
  GLint  u_reflect_vp, u_reflect_tex;
};

static double
smoothstep (double e0, double e1, double x)
{
  double t = CLAMP ((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

static GLuint
make_texture (const guint8 *texels, guint size)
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

/* A radial highlight that falls to exactly 0 at the quad's rim. */
static void
generate_reflection_map (guint8 *out)
{
  for (guint j = 0; j < REFLECT_SIZE; j++)
    for (guint i = 0; i < REFLECT_SIZE; i++)
      {
        double x = (i + 0.5) / REFLECT_SIZE * 2 - 1, y = (j + 0.5) / REFLECT_SIZE * 2 - 1;
        double r2 = x * x + y * y;
        double h = r2 < 1 ? (1 - r2) * (1 - r2) * exp (-3 * r2) : 0;
        out[j * REFLECT_SIZE + i] = (guint8) lround (h * 255);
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

typedef struct { guint tri, light; double d; } DecalSource;

static int
cmp_decal_source (gconstpointer a, gconstpointer b)
{
  const DecalSource *x = a, *y = b;
  if (x->tri != y->tri)
    return x->tri < y->tri ? -1 : 1;
  return x->light < y->light ? -1 : x->light > y->light;
}

/* Every (wall triangle, ceiling lamp of the triangle's own cell) pair within
 * range, sorted by triangle, so a run of architecture triangles maps to one
 * run of decals. Lamps shade only their own cell: through a wall there is
 * no cone to see. */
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
      guint cells[8];
      guint nc = pl_scene_locate (s, l->storey, pl_vec2 (l->position.x, l->position.y), cells, G_N_ELEMENTS (cells));
      for (guint k = 0; k < nc; k++)
        {
          if (cells[k] >= m->n_cells)
            continue;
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
              DecalSource ds = { t, li, plane };
              g_array_append_val (src, ds);
            }
        }
    }
  g_array_sort (src, cmp_decal_source);
}

static void
build_decals (PlIllumination *il)
{
  const PlModel *m = il->model;
  g_autoptr (GArray) src = g_array_new (FALSE, FALSE, sizeof (DecalSource));
  collect_decal_sources (il, src);
  il->n_decals = src->len;
  il->decal_prefix = g_new0 (guint, m->n_arch_triangles + 1);
  if (src->len == 0)
    return;

  g_autofree DecalVertex *verts = g_new (DecalVertex, (gsize) src->len * 3);
  for (guint i = 0; i < src->len; i++)
    {
      const DecalSource *ds = &g_array_index (src, DecalSource, i);
      const PlLight *l = &il->scene->lights.v[ds->light];
      const float *n = &m->tri_normals[3 * ds->tri];
      /* Horizontal tangent of the wall plane; s and t are linear on it. */
      double ex = -n[1], ey = n[0], el = sqrt (ex * ex + ey * ey);
      ex /= el > 0 ? el : 1;
      ey /= el > 0 ? el : 1;
      double q = ds->d / il->range, fade = (1 - q * q) * (1 - q * q);
      for (guint c = 0; c < 3; c++)
        {
          const float *p = m->mesh.vertices.v[m->mesh.indices.v[3 * ds->tri + c]].position;
          DecalVertex *v = &verts[3 * i + c];
          memcpy (v->pos, p, sizeof v->pos);
          v->st[0] = (float) (((p[0] - l->position.x) * ex + (p[1] - l->position.y) * ey) / ds->d);
          v->st[1] = (float) ((l->position.z - p[2]) / ds->d);
          v->weight = (float) (SHADOW_STRENGTH * fade);
        }
      if (ds->tri < m->n_arch_triangles)
        il->decal_prefix[ds->tri + 1]++;
    }
  for (guint t = 0; t < m->n_arch_triangles; t++)
    il->decal_prefix[t + 1] += il->decal_prefix[t];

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
  glVertexAttribPointer (PL_ATTR_WEIGHT, 1, GL_FLOAT, GL_FALSE, sizeof (DecalVertex),
                         (void *) G_STRUCT_OFFSET (DecalVertex, weight));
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
  il->shadow_tex = make_texture (texels, SHADOW_SIZE);
  return TRUE;
}

static gboolean
init_reflections (PlIllumination *il, GError **error)
{
  il->reflect_prog = pl_gl_program_new ("reflect.vert.glsl", "reflect.frag.glsl", error);
  if (il->reflect_prog == 0)
    return FALSE;
  il->u_reflect_vp = glGetUniformLocation (il->reflect_prog, "u_view_proj");
  il->u_reflect_tex = glGetUniformLocation (il->reflect_prog, "u_reflection");
  g_autofree guint8 *texels = g_malloc (REFLECT_SIZE * REFLECT_SIZE);
  generate_reflection_map (texels);
  il->reflect_tex = make_texture (texels, REFLECT_SIZE);

  glGenVertexArrays (1, &il->quad_vao);
  glBindVertexArray (il->quad_vao);
  glGenBuffers (1, &il->quad_vbo);
  glBindBuffer (GL_ARRAY_BUFFER, il->quad_vbo);
  glBufferData (GL_ARRAY_BUFFER, MAX_REFLECTIONS * 6 * sizeof (QuadVertex), NULL, GL_STREAM_DRAW);
  glEnableVertexAttribArray (PL_ATTR_POSITION);
  glVertexAttribPointer (PL_ATTR_POSITION, 3, GL_FLOAT, GL_FALSE, sizeof (QuadVertex),
                         (void *) G_STRUCT_OFFSET (QuadVertex, pos));
  glEnableVertexAttribArray (PL_ATTR_TEXCOORD);
  glVertexAttribPointer (PL_ATTR_TEXCOORD, 2, GL_FLOAT, GL_FALSE, sizeof (QuadVertex),
                         (void *) G_STRUCT_OFFSET (QuadVertex, uv));
  glEnableVertexAttribArray (PL_ATTR_COLOR);
  glVertexAttribPointer (PL_ATTR_COLOR, 3, GL_FLOAT, GL_FALSE, sizeof (QuadVertex),
                         (void *) G_STRUCT_OFFSET (QuadVertex, tint));
  glBindVertexArray (0);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
  return TRUE;
}

PlIllumination *
pl_illumination_new (const PlScene *scene, const PlModel *model, const PlRenderOptions *opt, GError **error)
{
  PlIllumination *il = g_new0 (PlIllumination, 1);
  il->scene = scene;
  il->model = model;
  il->range = opt->light_range;
  if ((opt->shadow_maps && !init_shadows (il, error)) ||
      (opt->floor_reflection && !init_reflections (il, error)))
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
  GLuint progs[2] = { il->shadow_prog, il->reflect_prog };
  GLuint texs[2] = { il->shadow_tex, il->reflect_tex };
  GLuint vaos[2] = { il->decal_vao, il->quad_vao };
  GLuint bufs[2] = { il->decal_vbo, il->quad_vbo };
  for (guint i = 0; i < 2; i++)
    {
      if (progs[i] != 0)
        glDeleteProgram (progs[i]);
      if (texs[i] != 0)
        glDeleteTextures (1, &texs[i]);
      if (vaos[i] != 0)
        glDeleteVertexArrays (1, &vaos[i]);
      if (bufs[i] != 0)
        glDeleteBuffers (1, &bufs[i]);
    }
  g_free (il->decal_prefix);
  PL_ARRAY_CLEAR (il->firsts);
  PL_ARRAY_CLEAR (il->counts);
  g_free (il);
}

static void
draw_shadows (PlIllumination *il, const float vp[16], const PlRunList *runs, PlRenderStats *stats)
{
  guint n_arch = il->model->n_arch_triangles;
  il->firsts.n = il->counts.n = 0;
  guint total = 0;
  for (guint k = 0; k < runs->n && runs->v[k].first < n_arch; k++)
    {
      guint a = runs->v[k].first, b = MIN (runs->v[k].first + runs->v[k].count, n_arch);
      guint d0 = il->decal_prefix[a], d1 = il->decal_prefix[b];
      if (d1 == d0)
        continue;
      if (il->counts.n > 0 && (guint) (il->firsts.v[il->firsts.n - 1] + il->counts.v[il->counts.n - 1]) == 3 * d0)
        il->counts.v[il->counts.n - 1] += (GLsizei) (3 * (d1 - d0));
      else
        {
          PL_ARRAY_APPEND (il->firsts, (GLint) (3 * d0));
          PL_ARRAY_APPEND (il->counts, (GLsizei) (3 * (d1 - d0)));
        }
      total += d1 - d0;
    }
  if (total == 0)
    return;
  glUseProgram (il->shadow_prog);
  glUniformMatrix4fv (il->u_shadow_vp, 1, GL_FALSE, vp);
  glUniform1i (il->u_shadow_tex, 0);
  glActiveTexture (GL_TEXTURE0);
  glBindTexture (GL_TEXTURE_2D, il->shadow_tex);
  glBlendFunc (GL_DST_COLOR, GL_ZERO);
  glBindVertexArray (il->decal_vao);
  glMultiDrawArrays (GL_TRIANGLES, il->firsts.v, il->counts.v, (GLsizei) il->counts.n);
  stats->decal_triangles = total;
  stats->draw_calls++;
}

/* A cell counts as drawn when any of its architecture triangles is: a
 * polygon-level set lists them one by one instead of setting the cell. */
static gboolean
cell_drawn (const PlIllumination *il, const PlBitset *drawn, guint cell)
{
  if (drawn == NULL)
    return TRUE;
  PlRange r = il->model->cell_tris[cell];
  for (guint t = r.first; t < r.first + r.count; t++)
    if (pl_bitset_get (drawn, t))
      return TRUE;
  return FALSE;
}

typedef struct { double dist; PlVec2 f; guint light; } Reflection;

/* Where the eye sees lamp l mirrored in the floor: F on the floor between
 * the eye and the mirror image, in a drawn cell that also holds the lamp
 * (a lamp's image is seen in its own room's floor). */
static gboolean
reflection_of (const PlIllumination *il, const PlView *view, const PlBitset *drawn, guint li, Reflection *out)
{
  const PlScene *s = il->scene;
  const PlLight *l = &s->lights.v[li];
  if (l->storey != view->storey || l->storey >= s->storeys.n || l->intensity <= 0)
    return FALSE;
  double floor_z = pl_scene_floor_z (s, l->storey);
  double he = view->eye.z - floor_z, hl = l->position.z - floor_z;
  if (he <= 0.05 || hl <= 0.1)
    return FALSE;
  PlVec2 e = pl_vec2 (view->eye.x, view->eye.y), lp = pl_vec2 (l->position.x, l->position.y);
  PlVec2 f = pl_vec2_lerp (e, lp, he / (he + hl));
  PlVec2 el = pl_vec2_sub (lp, e);
  double dist = sqrt (pl_vec2_dot (el, el) + (he + hl) * (he + hl));
  if (dist >= il->range)
    return FALSE;
  guint cells[8];
  guint nc = pl_scene_locate (s, l->storey, f, cells, G_N_ELEMENTS (cells));
  for (guint k = 0; k < nc; k++)
    {
      const PlCell *c = &s->cells.v[cells[k]];
      if (!c->has_floor || cells[k] >= il->model->n_cells || !cell_drawn (il, drawn, cells[k]))
        continue;
      if (pl_convex_contains (c->polygon.v, c->polygon.n, lp) >= 0)
        {
          out->dist = dist;
          out->f = f;
          out->light = li;
          return TRUE;
        }
    }
  return FALSE;
}

static guint
build_quads (PlIllumination *il, const PlView *view, const PlBitset *drawn, QuadVertex *q)
{
  Reflection best[MAX_REFLECTIONS];
  guint n = 0;
  for (guint li = 0; li < il->scene->lights.n; li++)
    {
      Reflection r;
      if (!reflection_of (il, view, drawn, li, &r))
        continue;
      if (n == MAX_REFLECTIONS && r.dist >= best[n - 1].dist)
        continue;
      guint k = n < MAX_REFLECTIONS ? n++ : n - 1;
      while (k > 0 && best[k - 1].dist > r.dist)
        {
          best[k] = best[k - 1];
          k--;
        }
      best[k] = r;
    }
  for (guint i = 0; i < n; i++)
    {
      const PlLight *l = &il->scene->lights.v[best[i].light];
      double floor_z = pl_scene_floor_z (il->scene, l->storey);
      double he = view->eye.z - floor_z, hl = l->position.z - floor_z;
      PlVec2 e = pl_vec2 (view->eye.x, view->eye.y);
      PlVec2 a = pl_vec2_sub (best[i].f, e);
      double al = sqrt (pl_vec2_dot (a, a));
      a = al > 1e-6 ? pl_vec2_scale (a, 1 / al) : pl_vec2 (cos (view->yaw), sin (view->yaw));
      PlVec2 b = pl_vec2 (-a.y, a.x);
      /* Grazing highlights stretch along the view: 1 / sin (elevation). */
      double stretch = CLAMP (sqrt (al * al + he * he) / he, 1.0, 4.0);
      double rb = 0.25 + 0.12 * hl, ra = rb * stretch;
      /* The eye looks at the lamp's image, a bright source: no inverse-square
       * dimming, only the range window so that far images fade out. */
      double qd = best[i].dist / il->range, att = (1 - qd * qd) * (1 - qd * qd);
      float tint[3];
      for (int c = 0; c < 3; c++)
        tint[c] = (float) (REFLECTIVITY * l->intensity * l->color[c] * att);
      static const float corner[6][2] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, -1 }, { 1, 1 }, { -1, 1 } };
      for (guint k = 0; k < 6; k++)
        {
          QuadVertex *v = &q[6 * i + k];
          PlVec2 p = pl_vec2_add (best[i].f, pl_vec2_add (pl_vec2_scale (a, corner[k][0] * ra),
                                                           pl_vec2_scale (b, corner[k][1] * rb)));
          v->pos[0] = (float) p.x;
          v->pos[1] = (float) p.y;
          v->pos[2] = (float) (floor_z + FLOOR_LIFT);
          v->uv[0] = (corner[k][0] + 1) * 0.5f;
          v->uv[1] = (corner[k][1] + 1) * 0.5f;
          memcpy (v->tint, tint, sizeof tint);
        }
    }
  return n;
}

static void
draw_reflections (PlIllumination *il, const PlView *view, const float vp[16], const PlBitset *drawn,
                  PlRenderStats *stats)
{
  QuadVertex quads[MAX_REFLECTIONS * 6];
  guint n = build_quads (il, view, drawn, quads);
  if (n == 0)
    return;
  glBindBuffer (GL_ARRAY_BUFFER, il->quad_vbo);
  glBufferSubData (GL_ARRAY_BUFFER, 0, (GLsizeiptr) (n * 6 * sizeof (QuadVertex)), quads);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
  glUseProgram (il->reflect_prog);
  glUniformMatrix4fv (il->u_reflect_vp, 1, GL_FALSE, vp);
  glUniform1i (il->u_reflect_tex, 0);
  glActiveTexture (GL_TEXTURE0);
  glBindTexture (GL_TEXTURE_2D, il->reflect_tex);
  glBlendFunc (GL_ONE, GL_ONE);
  /* The quad's orientation follows the eye; never cull it. */
  glDisable (GL_CULL_FACE);
  glBindVertexArray (il->quad_vao);
  glDrawArrays (GL_TRIANGLES, 0, (GLsizei) (6 * n));
  stats->reflections = n;
  stats->draw_calls++;
}

void
pl_illumination_draw (PlIllumination *il, const PlRenderOptions *opt, const PlView *view,
                      const float view_proj[16], const PlBitset *drawn, const PlRunList *runs,
                      PlRenderStats *stats)
{
  glEnable (GL_BLEND);
  glDepthMask (GL_FALSE);
  glDepthFunc (GL_LEQUAL);
  if (opt->shadow_maps && il->n_decals > 0)
    draw_shadows (il, view_proj, runs, stats);
  if (opt->floor_reflection && il->reflect_prog != 0)
    draw_reflections (il, view, view_proj, drawn, stats);
  glBindTexture (GL_TEXTURE_2D, 0);
  glBlendFunc (GL_ONE, GL_ZERO);
  glDepthFunc (GL_LESS);
  glDepthMask (GL_TRUE);
  glDisable (GL_BLEND);
}
