/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-render-private.h"

/* Software vertex colours (paper §5). The CPU evaluates the diffuse light
 * model of pl-render-private.h once per shared vertex per frame, for the
 * vertices of the triangles actually drawn, with any number of lights. To
 * keep that linear in what is drawn rather than in the number of lights,
 * every owner block (a cell's architecture, a door leaf, an object) keeps
 * the list of lights whose finite range reaches its bounding box; because
 * the attenuation window is exactly zero beyond the range, skipping the
 * other lights changes nothing. */

typedef PL_ARRAY (guint) PlLightList;

struct _PlSwLighting {
  const PlScene *scene;
  const PlModel *model;
  double range;
  PL_ARRAY (PlGpuLight) lights;
  guint n_slots;              /* cells + openings + objects */
  PlLightList *lists;         /* per owner slot */
  guint8  *colors;            /* RGBA8 per shared vertex */
  guint8  *sep_colors;        /* RGBA8 per triangle corner (separate triangles) */
  guint8  *lamp_colors;       /* the lamps' share of colors, when asked (shadow atlas) */
  guint8  *sep_lamp_colors;
  guint32 *stamp;             /* frame in which a vertex was last lit */
  guint32  frame;
};

double
pl_light_attenuation (double d, double range)
{
  if (d >= range)
    return 0.0;
  double q = d / range, w = 1.0 - q * q;
  return w * w / (1.0 + (d / PL_LIGHT_D0) * (d / PL_LIGHT_D0));
}

void
pl_gpu_light_from_scene (const PlScene *scene, guint light, PlGpuLight *out)
{
  const PlLight *l = &scene->lights.v[light];
  out->pos[0] = (float) l->position.x;
  out->pos[1] = (float) l->position.y;
  out->pos[2] = (float) l->position.z;
  for (int c = 0; c < 3; c++)
    out->color[c] = (float) (l->color[c] * l->intensity);
  guint st = MIN (l->storey, scene->storeys.n > 0 ? scene->storeys.n - 1 : 0);
  if (scene->storeys.n > 0)
    {
      out->zmin = (float) (pl_scene_floor_z (scene, st) - PL_LIGHT_Z_SLACK);
      out->zmax = (float) (pl_scene_ceiling_z (scene, st) + PL_LIGHT_Z_SLACK);
    }
  else
    {
      out->zmin = -G_MAXFLOAT;
      out->zmax = G_MAXFLOAT;
    }
}

/* hw path: the lights that matter most at the eye, by intensity over the
 * distance falloff (the window is left out so that the ranking never drops
 * to all zeros when the eye is far from every light). Ties keep scene order,
 * so the choice is deterministic. */
guint
pl_select_hw_lights (const PlScene *scene, const PlView *view, double range, PlGpuLight *out, guint *indices,
                     guint max)
{
  double score[PL_HW_MAX_LIGHTS];
  guint idx[PL_HW_MAX_LIGHTS];
  guint n = 0;
  max = MIN (max, (guint) PL_HW_MAX_LIGHTS);
  if (max == 0)
    return 0;
  for (guint i = 0; i < scene->lights.n; i++)
    {
      const PlLight *l = &scene->lights.v[i];
      double bright = l->intensity * MAX (l->color[0], MAX (l->color[1], l->color[2]));
      if (bright <= 0)
        continue;
      PlVec3 d = pl_vec3_sub (l->position, view->eye);
      double dist = sqrt (pl_vec3_dot (d, d));
      double s = bright / (1.0 + (dist / PL_LIGHT_D0) * (dist / PL_LIGHT_D0));
      if (l->storey != view->storey)
        s *= 0.25;   /* a lamp on another storey lights little of what the eye sees */
      if (n == max && s <= score[n - 1])
        continue;
      guint k = n < max ? n++ : n - 1;
      while (k > 0 && score[k - 1] < s)
        {
          score[k] = score[k - 1];
          idx[k] = idx[k - 1];
          k--;
        }
      score[k] = s;
      idx[k] = i;
    }
  for (guint k = 0; k < n; k++)
    {
      pl_gpu_light_from_scene (scene, idx[k], &out[k]);
      indices[k] = idx[k];
    }
  (void) range;
  return n;
}

static guint
slot_of (const PlModel *m, const PlTriOwner *o)
{
  switch (o->kind)
    {
    case PL_OWNER_CELL: return o->index;
    case PL_OWNER_DOOR: return m->n_cells + o->index;
    default: return m->n_cells + m->n_openings + o->index;
    }
}

static PlRange
slot_vertices (const PlModel *m, guint slot)
{
  if (slot < m->n_cells)
    return m->cell_verts[slot];
  slot -= m->n_cells;
  if (slot < m->n_openings)
    return m->door_verts[slot];
  return m->object_verts[slot - m->n_openings];
}

/* Recomputes one owner's candidate lights from its vertex block's bounds. */
static void
update_slot (PlSwLighting *swl, guint slot)
{
  PlLightList *list = &swl->lists[slot];
  list->n = 0;
  PlRange vr = slot_vertices (swl->model, slot);
  if (vr.count == 0)
    return;
  float lo[3] = { G_MAXFLOAT, G_MAXFLOAT, G_MAXFLOAT }, hi[3] = { -G_MAXFLOAT, -G_MAXFLOAT, -G_MAXFLOAT };
  for (guint v = vr.first; v < vr.first + vr.count; v++)
    for (int c = 0; c < 3; c++)
      {
        float p = swl->model->mesh.vertices.v[v].position[c];
        lo[c] = MIN (lo[c], p);
        hi[c] = MAX (hi[c], p);
      }
  for (guint i = 0; i < swl->lights.n; i++)
    {
      const PlGpuLight *l = &swl->lights.v[i];
      if (hi[2] < l->zmin || lo[2] > l->zmax)
        continue;
      double d2 = 0;
      for (int c = 0; c < 3; c++)
        {
          double e = l->pos[c] < lo[c] ? lo[c] - l->pos[c] : l->pos[c] > hi[c] ? l->pos[c] - hi[c] : 0;
          d2 += e * e;
        }
      if (d2 < swl->range * swl->range)
        PL_ARRAY_APPEND (*list, i);
    }
}

PlSwLighting *
pl_sw_lighting_new (const PlScene *scene, const PlModel *model, double range)
{
  PlSwLighting *swl = g_new0 (PlSwLighting, 1);
  swl->scene = scene;
  swl->model = model;
  swl->n_slots = model->n_cells + model->n_openings + model->n_objects;
  swl->lists = g_new0 (PlLightList, MAX (swl->n_slots, 1u));
  guint nv = model->mesh.vertices.n, nt = pl_model_n_triangles (model);
  swl->colors = g_malloc0 ((gsize) MAX (nv, 1u) * 4);
  swl->sep_colors = g_malloc0 ((gsize) MAX (nt, 1u) * 12);
  swl->lamp_colors = g_malloc0 ((gsize) MAX (nv, 1u) * 4);
  swl->sep_lamp_colors = g_malloc0 ((gsize) MAX (nt, 1u) * 12);
  swl->stamp = g_new0 (guint32, MAX (nv, 1u));
  pl_sw_lighting_update_lights (swl, range);
  return swl;
}

void
pl_sw_lighting_free (PlSwLighting *swl)
{
  if (swl == NULL)
    return;
  for (guint i = 0; i < swl->n_slots; i++)
    PL_ARRAY_CLEAR (swl->lists[i]);
  g_free (swl->lists);
  PL_ARRAY_CLEAR (swl->lights);
  g_free (swl->colors);
  g_free (swl->sep_colors);
  g_free (swl->lamp_colors);
  g_free (swl->sep_lamp_colors);
  g_free (swl->stamp);
  g_free (swl);
}

void
pl_sw_lighting_update_lights (PlSwLighting *swl, double range)
{
  swl->range = range;
  swl->lights.n = 0;
  for (guint i = 0; i < swl->scene->lights.n; i++)
    pl_gpu_light_from_scene (swl->scene, i, PL_ARRAY_PUSH (swl->lights));
  for (guint s = 0; s < swl->n_slots; s++)
    update_slot (swl, s);
}

void
pl_sw_lighting_update_object (PlSwLighting *swl, guint object)
{
  update_slot (swl, swl->model->n_cells + swl->model->n_openings + object);
}

void
pl_sw_lighting_update_door (PlSwLighting *swl, guint opening)
{
  update_slot (swl, swl->model->n_cells + opening);
}

guint
pl_sw_lighting_n_lights (PlSwLighting *swl)
{
  return swl->lights.n;
}

const guint8 *
pl_sw_lighting_colors (PlSwLighting *swl, gboolean separate)
{
  return separate ? swl->sep_colors : swl->colors;
}

const guint8 *
pl_sw_lighting_lamp_colors (PlSwLighting *swl, gboolean separate)
{
  return separate ? swl->sep_lamp_colors : swl->lamp_colors;
}

/* The diffuse model of pl-render-private.h for one vertex, in float like the
 * shader, written as RGBA8 with rounding to nearest; `lamp_out` (may be
 * NULL) gets the lights' share of the clamped colour, as the shader's
 * v_lamp: min (albedo · Σ lights, colour - min (albedo · unlit, colour)). */
static inline void
light_vertex (const PlSwLighting *swl, const PlLightList *list, const PlVertex *v,
              const float eye[3], float ambient, float headlight, guint8 out[4], guint8 *lamp_out)
{
  const float *p = v->position, *n = v->normal;
  float te[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] };
  float de = sqrtf (te[0] * te[0] + te[1] * te[1] + te[2] * te[2]);
  float ndv = de > 0 ? (n[0] * te[0] + n[1] * te[1] + n[2] * te[2]) / de : 0;
  float base = ambient + headlight * MAX (ndv, 0.0f);
  float L[3] = { 0, 0, 0 };
  float range = (float) swl->range;
  for (guint k = 0; k < list->n; k++)
    {
      const PlGpuLight *l = &swl->lights.v[list->v[k]];
      if (p[2] < l->zmin || p[2] > l->zmax)
        continue;
      float d[3] = { l->pos[0] - p[0], l->pos[1] - p[1], l->pos[2] - p[2] };
      float dist = sqrtf (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (dist <= 0 || dist >= range)
        continue;
      float ndl = (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / dist;
      if (ndl <= 0)
        continue;
      float q = dist / range, w = 1.0f - q * q, r = dist / (float) PL_LIGHT_D0;
      float att = w * w / (1.0f + r * r);
      for (int c = 0; c < 3; c++)
        L[c] += l->color[c] * ndl * att;
    }
  for (int c = 0; c < 3; c++)
    {
      float albedo = v->color[c] / 255.0f, unlit = albedo * base;
      float x = CLAMP (unlit + albedo * L[c], 0.0f, 1.0f);
      out[c] = (guint8) (x * 255.0f + 0.5f);
      if (lamp_out != NULL)
        lamp_out[c] = (guint8) (MIN (albedo * L[c], x - MIN (unlit, x)) * 255.0f + 0.5f);
    }
  out[3] = 255;
  if (lamp_out != NULL)
    lamp_out[3] = 255;
}

guint
pl_sw_lighting_compute (PlSwLighting *swl, const PlRenderOptions *opt, const PlView *view,
                        const PlRunList *runs, gboolean separate, gboolean lamps, guint *lo, guint *hi)
{
  const PlModel *m = swl->model;
  const PlVertex *verts = m->mesh.vertices.v;
  const guint32 *idx = m->mesh.indices.v;
  float eye[3] = { (float) view->eye.x, (float) view->eye.y, (float) view->eye.z };
  float headlight = opt->headlight ? opt->headlight_intensity : 0.0f;
  guint n_lit = 0, vlo = G_MAXUINT, vhi = 0;

  if (++swl->frame == 0)
    {
      /* The stamp wrapped after 2^32 frames: forget every old stamp. */
      memset (swl->stamp, 0, (gsize) m->mesh.vertices.n * sizeof (guint32));
      swl->frame = 1;
    }
  for (guint r = 0; r < runs->n; r++)
    {
      PlRange run = runs->v[r];
      for (guint t = run.first; t < run.first + run.count; t++)
        {
          const PlLightList *list = &swl->lists[slot_of (m, &m->owners[t])];
          for (guint k = 0; k < 3; k++)
            {
              guint vi = idx[3 * t + k];
              if (separate)
                {
                  /* Nothing is shared: every corner is lit on its own. */
                  gsize corner = (3 * (gsize) t + k) * 4;
                  light_vertex (swl, list, &verts[vi], eye, opt->ambient, headlight, &swl->sep_colors[corner],
                                lamps ? &swl->sep_lamp_colors[corner] : NULL);
                  n_lit++;
                  continue;
                }
              if (swl->stamp[vi] == swl->frame)
                continue;
              swl->stamp[vi] = swl->frame;
              light_vertex (swl, list, &verts[vi], eye, opt->ambient, headlight, &swl->colors[(gsize) vi * 4],
                            lamps ? &swl->lamp_colors[(gsize) vi * 4] : NULL);
              n_lit++;
              vlo = MIN (vlo, vi);
              vhi = MAX (vhi, vi + 1);
            }
        }
    }
  if (separate)
    {
      vlo = runs->n > 0 ? 3 * runs->v[0].first : 0;
      vhi = runs->n > 0 ? 3 * (runs->v[runs->n - 1].first + runs->v[runs->n - 1].count) : 0;
    }
  *lo = vlo <= vhi ? vlo : 0;
  *hi = vlo <= vhi ? vhi : 0;
  return n_lit;
}
