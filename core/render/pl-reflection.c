/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-geom.h"
#include "pl-render-private.h"

/* The floor reflection map (paper §3.1). A semi-reflective rough floor
 * shows each lamp's mirror image where the eye's ray to the mirrored lamp
 * crosses the floor; the spot moves with the eye, so it cannot be baked into
 * the floor. Each frame up to MAX_REFLECTIONS quads carry a radial highlight
 * texture slightly above the floor at those points, stretched along the view
 * direction as grazing highlights are, and are added to the image. */

#define REFLECT_SIZE     64
#define MAX_REFLECTIONS  4
#define REFLECTIVITY     0.45
#define FLOOR_LIFT       0.01                     /* metres above the floor */

typedef struct {
  float pos[3];
  float uv[2];
  float tint[3];
} QuadVertex;

struct _PlReflection {
  const PlScene *scene;
  const PlModel *model;
  double range;
  GLuint reflect_prog, reflect_tex, quad_vao, quad_vbo;
  GLint  u_reflect_vp, u_reflect_tex;
};

typedef struct { double dist; PlVec2 f; guint light; } Reflection;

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

/* Where the eye sees lamp l mirrored in the floor: F on the floor between
 * the eye and the mirror image, in a drawn cell that also holds the lamp
 * (a lamp's image is seen in its own room's floor). */
static gboolean
reflection_of (const PlReflection *rf, const PlView *view, const PlBitset *drawn, guint li, Reflection *out)
{
  const PlScene *s = rf->scene;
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
  if (dist >= rf->range)
    return FALSE;
  guint cells[8];
  guint nc = pl_scene_locate (s, l->storey, f, cells, G_N_ELEMENTS (cells));
  for (guint k = 0; k < nc; k++)
    {
      const PlCell *c = &s->cells.v[cells[k]];
      if (!c->has_floor || cells[k] >= rf->model->n_cells || !pl_model_cell_drawn (rf->model, drawn, cells[k]))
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
build_quads (PlReflection *rf, const PlView *view, const PlBitset *drawn, QuadVertex *q)
{
  Reflection best[MAX_REFLECTIONS];
  guint n = 0;
  for (guint li = 0; li < rf->scene->lights.n; li++)
    {
      Reflection r;
      if (!reflection_of (rf, view, drawn, li, &r))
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
      const PlLight *l = &rf->scene->lights.v[best[i].light];
      double floor_z = pl_scene_floor_z (rf->scene, l->storey);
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
      double qd = best[i].dist / rf->range, att = (1 - qd * qd) * (1 - qd * qd);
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

void
pl_reflection_draw (PlReflection *rf, const PlView *view, const float vp[16], const PlBitset *drawn,
                  PlRenderStats *stats)
{
  QuadVertex quads[MAX_REFLECTIONS * 6];
  guint n = build_quads (rf, view, drawn, quads);
  if (n == 0)
    return;
  glBindBuffer (GL_ARRAY_BUFFER, rf->quad_vbo);
  glBufferSubData (GL_ARRAY_BUFFER, 0, (GLsizeiptr) (n * 6 * sizeof (QuadVertex)), quads);
  glBindBuffer (GL_ARRAY_BUFFER, 0);
  glUseProgram (rf->reflect_prog);
  glUniformMatrix4fv (rf->u_reflect_vp, 1, GL_FALSE, vp);
  glUniform1i (rf->u_reflect_tex, 0);
  glActiveTexture (GL_TEXTURE0);
  glBindTexture (GL_TEXTURE_2D, rf->reflect_tex);
  glBlendFunc (GL_ONE, GL_ONE);
  /* The quad's orientation follows the eye; never cull it. */
  glDisable (GL_CULL_FACE);
  glBindVertexArray (rf->quad_vao);
  glDrawArrays (GL_TRIANGLES, 0, (GLsizei) (6 * n));
  stats->reflections = n;
  stats->draw_calls++;
}

PlReflection *
pl_reflection_new (const PlScene *scene, const PlModel *model, double range, GError **error)
{
  PlReflection *rf = g_new0 (PlReflection, 1);
  rf->scene = scene;
  rf->model = model;
  rf->range = range;
  rf->reflect_prog = pl_gl_program_new ("reflect.vert.glsl", "reflect.frag.glsl", error);
  if (rf->reflect_prog == 0)
    {
      g_free (rf);
      return NULL;
    }
  rf->u_reflect_vp = glGetUniformLocation (rf->reflect_prog, "u_view_proj");
  rf->u_reflect_tex = glGetUniformLocation (rf->reflect_prog, "u_reflection");
  g_autofree guint8 *texels = g_malloc (REFLECT_SIZE * REFLECT_SIZE);
  generate_reflection_map (texels);
  rf->reflect_tex = pl_illumination_texture_new (texels, REFLECT_SIZE);

  glGenVertexArrays (1, &rf->quad_vao);
  glBindVertexArray (rf->quad_vao);
  glGenBuffers (1, &rf->quad_vbo);
  glBindBuffer (GL_ARRAY_BUFFER, rf->quad_vbo);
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
  return rf;
}

void
pl_reflection_free (PlReflection *rf)
{
  if (rf == NULL)
    return;
  if (rf->reflect_prog != 0)
    glDeleteProgram (rf->reflect_prog);
  if (rf->reflect_tex != 0)
    glDeleteTextures (1, &rf->reflect_tex);
  if (rf->quad_vao != 0)
    glDeleteVertexArrays (1, &rf->quad_vao);
  if (rf->quad_vbo != 0)
    glDeleteBuffers (1, &rf->quad_vbo);
  g_free (rf);
}
