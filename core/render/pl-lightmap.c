/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pl-lightmap-private.h"

/* The wall shadow atlas (paper §3.1 "illumination textures"), baked on the
 * CPU. No GL here: pl-illumination.c uploads the result.
 *
 * Soft shadows. A ceiling lamp with a shade throws light downwards in a cone
 * of half-angle PL_SHADE_THETA; the cone meets a vertical wall at distance d
 * in a hyperbola. In the light's wall coordinates s = u / d, t = (z_l - z) / d
 * (u along the wall from the foot of the light's perpendicular) the lit
 * region is t tan THETA > sqrt (1 + s²); pl_lightmap_lit() gives the soft
 * version. A lamp shades the walls of its own cell that face it.
 *
 * What a texel stores. Both lighting paths compute, per vertex, the lights'
 * diffuse terms G_j (the light model of pl-render-private.h, Gouraud-
 * interpolated). The shade of lamp k blocks S (1 - lit_k) G_k of it. A texel
 * of a face holds, per colour channel, the share of the face's light that
 * survives the shades:
 *     m = 1 - S Σ_{k shading the face} G_k (1 - lit_k) / Σ_{j every light} G_j
 * with every G taken, like the scene pass does, as the barycentric
 * interpolation of the per-vertex terms of the face's triangle that holds
 * the texel. Albedo cancels, so one texel serves any wall colour. The scene
 * pass subtracts lamp_part × (1 - m), lamp_part being the albedo times the
 * light the pass itself summed over its lights (at most the displayed
 * colour less its ambient and headlight part). With every light in the sum
 * (always in sw) that is exactly the blocked light albedo · S Σ_k G_k
 * (1 - lit_k) at texel centres, bilinear in between.
 *
 * The hw path's at most 8 lights. The atlas is baked once for every lamp, so
 * it cannot know which lamps a frame uploads. Storing a share rather than an
 * amount of light makes that harmless: a frame that left some of a face's
 * lights out (far from the eye) takes off the same share of the light it did
 * add, never light it did not add, so a wall is never darker than its
 * ambient and headlight colour and, where every light reaching it was
 * uploaded (the lamps of the room the eye is in normally are: they are
 * the nearest), it is exact. Subtracting baked amounts instead would carve
 * shadows of unlit lamps into far walls; subtracting only uploaded lamps
 * would need one layer per lamp and a per-frame choice.
 *
 * Layout. One chart per shaded face (the coplanar wall triangles of one cell:
 * the model gives every wall piece its own vertices, so a vertex lies on one
 * face), PL_LIGHTMAP_TEXEL metres per texel along the wall and up it,
 * clamped to PL_LIGHTMAP_MAX_CHART texels per side, with a one-texel border
 * evaluated by extrapolating the same linear terms so bilinear filtering
 * never reads a neighbour's chart. Charts are shelf-packed by height. Texel
 * block (0..1, 0..1) is white (m = 1); every vertex no lamp shades points at
 * its shared corner. Only triangles whose footprint holds a texel below
 * white are marked shaded: the renderer draws them with the atlas variant
 * and everything else (floors, ceilings, doors, furniture, unshaded walls)
 * with the plain programs, because on llvmpipe the fetch, not the texture's
 * size, is what a textured pixel costs (docs/benchmarks.md).
 *
 * Rebuilding. The bake is a function of the scene's lights, the model's
 * architecture and the light range only; the renderer rebakes it whole when
 * any of them changes (pl_renderer_update_lights(), a range or effect change,
 * a new renderer for a new model): the department (801 shaded faces, 0.86 M
 * texels) bakes in about 75 ms and uploads in about 10 ms, once per such
 * edit (docs/benchmarks.md); tracking which charts an edit touched would
 * save little of that. Door leaves and furniture carry no chart, so swinging
 * doors and moving objects leave the atlas alone. */

#define CEILING_BAND  0.8    /* lamps this close under the ceiling are ceiling lights */
#define MAX_ATLAS_SIDE 8192  /* texels: the atlas is coarsened beyond this */

static gboolean
is_ceiling_light (const PlScene *s, const PlLight *l)
{
  if (l->storey >= s->storeys.n || l->intensity <= 0)
    return FALSE;
  double ceil = pl_scene_ceiling_z (s, l->storey);
  return l->position.z <= ceil + PL_LIGHT_Z_SLACK && l->position.z >= ceil - CEILING_BAND;
}

/* Groups the wall triangles of every cell into planar faces. */
static void
collect_faces (Baker *b)
{
  const PlModel *m = b->model;
  for (guint c = 0; c < m->n_cells; c++)
    {
      guint first_face = b->faces.n;
      PlRange tr = m->cell_tris[c];
      for (guint t = tr.first; t < tr.first + tr.count; t++)
        {
          const float *n = &m->tri_normals[3 * t];
          if (fabsf (n[2]) > 0.2f)
            continue;   /* floors and ceilings */
          const float *p = pl_lightmap_tri_pos (m, t, 0);
          double off = (double) n[0] * p[0] + (double) n[1] * p[1] + (double) n[2] * p[2];
          Face *face = NULL;
          for (guint k = first_face; k < b->faces.n && face == NULL; k++)
            {
              Face *g = &b->faces.v[k];
              double dot = (double) g->n[0] * n[0] + (double) g->n[1] * n[1] + (double) g->n[2] * n[2];
              if (dot > 0.9999 && fabs (g->offset - off) < 1e-3)
                face = g;
            }
          if (face == NULL)
            {
              face = PL_ARRAY_PUSH (b->faces);
              face->cell = c;
              memcpy (face->n, n, sizeof face->n);
              face->offset = off;
            }
          PL_ARRAY_APPEND (face->tris, t);
        }
    }
}

/* The ceiling lamps of the face's cell in front of it and within range of
 * one of its triangles. */
static void
find_face_lamps (Baker *b, Face *face)
{
  const PlScene *s = b->scene;
  for (guint li = 0; li < s->lights.n; li++)
    {
      gboolean in_cell = FALSE;
      for (guint k = 0; k < b->lamp_cells_n[li]; k++)
        in_cell |= b->lamp_cells[li * MAX_LIGHT_CELLS + k] == face->cell;
      if (!in_cell)
        continue;
      const PlLight *l = &s->lights.v[li];
      double lp[3] = { l->position.x, l->position.y, l->position.z };
      double plane = face->n[0] * lp[0] + face->n[1] * lp[1] + face->n[2] * lp[2] - face->offset;
      if (plane < 0.02 || plane >= b->range)
        continue;
      gboolean near = FALSE;
      for (guint i = 0; i < face->tris.n && !near; i++)
        {
          double d2 = 0;
          for (int a = 0; a < 3; a++)
            {
              float lo = G_MAXFLOAT, hi = -G_MAXFLOAT;
              for (guint c = 0; c < 3; c++)
                {
                  lo = MIN (lo, pl_lightmap_tri_pos (b->model, face->tris.v[i], c)[a]);
                  hi = MAX (hi, pl_lightmap_tri_pos (b->model, face->tris.v[i], c)[a]);
                }
              double e = lp[a] < lo ? lo - lp[a] : lp[a] > hi ? lp[a] - hi : 0;
              d2 += e * e;
            }
          near = d2 < b->range * b->range;
        }
      if (!near)
        continue;
      PL_ARRAY_APPEND (face->lamps, li);
      PL_ARRAY_APPEND (face->plane, plane);
    }
}

static void
face_extent (const PlModel *m, Face *face)
{
  double e[3], f[3];
  pl_lightmap_face_axes (face->n, e, f);
  face->amin = face->bmin = G_MAXDOUBLE;
  face->amax = face->bmax = -G_MAXDOUBLE;
  for (guint i = 0; i < face->tris.n; i++)
    for (guint c = 0; c < 3; c++)
      {
        const float *p = pl_lightmap_tri_pos (m, face->tris.v[i], c);
        double a = p[0] * e[0] + p[1] * e[1] + p[2] * e[2], bb = p[0] * f[0] + p[1] * f[1] + p[2] * f[2];
        face->amin = MIN (face->amin, a);
        face->amax = MAX (face->amax, a);
        face->bmin = MIN (face->bmin, bb);
        face->bmax = MAX (face->bmax, bb);
      }
}

static guint
chart_side (double extent, double texel)
{
  double n = ceil (extent / texel) + 1;
  return (guint) CLAMP (n, 2.0, (double) PL_LIGHTMAP_MAX_CHART);
}

static int
cmp_face_height (gconstpointer a, gconstpointer b, gpointer data)
{
  const Face *faces = data;
  guint x = *(const guint *) a, y = *(const guint *) b;
  if (faces[x].nv != faces[y].nv)
    return faces[x].nv > faces[y].nv ? -1 : 1;
  return x < y ? -1 : x > y;
}

/* Shelf packing, tallest charts first; the white block opens the first
 * shelf. Returns FALSE when the atlas would exceed MAX_ATLAS_SIDE. */
static gboolean
pack (Baker *b, const guint *order, guint n, guint *width, guint *height)
{
  gsize area = 4;
  guint widest = 2;
  for (guint i = 0; i < n; i++)
    {
      const Face *f = &b->faces.v[order[i]];
      area += (gsize) (f->nu + 2) * (f->nv + 2);
      widest = MAX (widest, f->nu + 2);
    }
  guint w = 64;
  while ((gsize) w * w < area * 5 / 4 || w < widest)
    w *= 2;
  if (w > MAX_ATLAS_SIDE)
    return FALSE;
  guint x = 2, y = 0, shelf = 2;
  for (guint i = 0; i < n; i++)
    {
      Face *f = &b->faces.v[order[i]];
      guint cw = f->nu + 2, ch = f->nv + 2;
      if (x + cw > w)
        {
          y += shelf;
          x = 0;
          shelf = 0;
        }
      f->x0 = x;
      f->y0 = y;
      x += cw;
      shelf = MAX (shelf, ch);
    }
  guint h = y + shelf;
  if (h > MAX_ATLAS_SIDE)
    return FALSE;
  *width = w;
  *height = MAX ((h + 3) & ~3u, 4u);
  return TRUE;
}

gboolean
pl_lightmap_bake (PlLightmap *lm, const PlScene *scene, const PlModel *model, double range)
{
  memset (lm, 0, sizeof *lm);
  Baker b = { scene, model, range, NULL, NULL, NULL, { 0 } };
  guint nl = scene->lights.n;
  b.lights = g_new (PlGpuLight, MAX (nl, 1u));
  b.lamp_cells_n = g_new0 (guint8, MAX (nl, 1u));
  b.lamp_cells = g_new0 (guint, MAX (nl, 1u) * MAX_LIGHT_CELLS);
  gboolean any_lamp = FALSE;
  for (guint li = 0; li < nl; li++)
    {
      pl_gpu_light_from_scene (scene, li, &b.lights[li]);
      const PlLight *l = &scene->lights.v[li];
      if (!is_ceiling_light (scene, l))
        continue;
      b.lamp_cells_n[li] = (guint8) pl_scene_locate (scene, l->storey, pl_vec2 (l->position.x, l->position.y),
                                                     &b.lamp_cells[li * MAX_LIGHT_CELLS], MAX_LIGHT_CELLS);
      any_lamp |= b.lamp_cells_n[li] > 0;
    }
  g_autofree guint *order = NULL;
  guint n_shaded = 0;
  if (any_lamp)
    {
      collect_faces (&b);
      order = g_new (guint, MAX (b.faces.n, 1u));
      for (guint i = 0; i < b.faces.n; i++)
        {
          find_face_lamps (&b, &b.faces.v[i]);
          if (b.faces.v[i].lamps.n > 0)
            {
              face_extent (model, &b.faces.v[i]);
              order[n_shaded++] = i;
            }
        }
    }
  if (n_shaded > 0)
    {
      g_qsort_with_data (order, (gint) n_shaded, sizeof (guint), cmp_face_height, b.faces.v);
      double texel = PL_LIGHTMAP_TEXEL;
      for (;;)
        {
          for (guint i = 0; i < n_shaded; i++)
            {
              Face *f = &b.faces.v[order[i]];
              f->nu = chart_side (f->amax - f->amin, texel);
              f->nv = chart_side (f->bmax - f->bmin, texel);
            }
          g_qsort_with_data (order, (gint) n_shaded, sizeof (guint), cmp_face_height, b.faces.v);
          if (pack (&b, order, n_shaded, &lm->width, &lm->height))
            break;
          texel *= 1.5;   /* a huge scene: coarser texels rather than no shadows */
        }
      lm->texel_size = texel;
      lm->n_charts = n_shaded;
      guint nv = model->mesh.vertices.n, nt = pl_model_n_triangles (model);
      lm->texels = g_malloc0 ((gsize) lm->width * lm->height * 4);
      for (guint k = 0; k < 2; k++)
        for (guint j = 0; j < 2; j++)
          memset (&lm->texels[((gsize) j * lm->width + k) * 4], 255, 4);
      lm->uv = g_new (float, (gsize) MAX (nv, 1u) * 2);
      for (guint v = 0; v < nv; v++)
        {
          lm->uv[2 * v] = 1.0f / lm->width;
          lm->uv[2 * v + 1] = 1.0f / lm->height;
        }
      lm->tri_shaded = g_new0 (guint8, MAX (nt, 1u));
      for (guint i = 0; i < n_shaded; i++)
        _pl_lightmap_bake_face (&b, &b.faces.v[order[i]], lm);
      for (guint t = 0; t < nt; t++)
        if (lm->tri_shaded[t])
          {
            lm->n_shaded_triangles++;
            pl_run_list_push (&lm->shaded_runs, t, 1);
          }
    }
  for (guint i = 0; i < b.faces.n; i++)
    {
      PL_ARRAY_CLEAR (b.faces.v[i].tris);
      PL_ARRAY_CLEAR (b.faces.v[i].lamps);
      PL_ARRAY_CLEAR (b.faces.v[i].plane);
    }
  PL_ARRAY_CLEAR (b.faces);
  g_free (b.lights);
  g_free (b.lamp_cells_n);
  g_free (b.lamp_cells);
  return n_shaded > 0;
}

void
pl_lightmap_clear (PlLightmap *lm)
{
  g_free (lm->texels);
  g_free (lm->uv);
  g_free (lm->tri_shaded);
  PL_ARRAY_CLEAR (lm->shaded_runs);
  memset (lm, 0, sizeof *lm);
}

/* The first shaded run that ends after t (binary search). */
static guint
first_run_after (const PlRunList *sr, guint t)
{
  guint lo = 0, hi = sr->n;
  while (lo < hi)
    {
      guint mid = (lo + hi) / 2;
      if (sr->v[mid].first + sr->v[mid].count <= t)
        lo = mid + 1;
      else
        hi = mid;
    }
  return lo;
}

/* Each run is cut at the shaded runs it overlaps, found by binary search:
 * O(runs × log shaded runs + pieces), microseconds per frame. */
guint
pl_lightmap_split_runs (const PlLightmap *lm, const PlRunList *runs, PlRunList *shaded, PlRunList *plain)
{
  const PlRunList *sr = &lm->shaded_runs;
  guint n = 0;
  shaded->n = plain->n = 0;
  for (guint k = 0; k < runs->n; k++)
    {
      guint t = runs->v[k].first, end = t + runs->v[k].count;
      for (guint i = first_run_after (sr, t); t < end && i < sr->n && sr->v[i].first < end; i++)
        {
          guint s0 = MAX (sr->v[i].first, t), s1 = MIN (sr->v[i].first + sr->v[i].count, end);
          pl_run_list_push (plain, t, s0 - t);
          pl_run_list_push (shaded, s0, s1 - s0);
          n += s1 - s0;
          t = s1;
        }
      pl_run_list_push (plain, t, end - t);
    }
  return n;
}
