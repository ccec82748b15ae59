/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-render"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-lightmap-private.h"

/* The texels of the wall shadow atlas: the shade's formula, the light model
 * at a wall's vertices, and per chart the interpolation of both (the
 * contract is pl-lightmap.c's file comment). */

static double
smoothstep (double e0, double e1, double x)
{
  double t = CLAMP ((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

/* atan2 (y, x) for y > 0, to within 2e-5 rad (a minimax polynomial for
 * atan on [-1, 1], reflected outside): far below the 8-bit texel's
 * precision, and it is most of the bake's time with libm's atan2. */
static inline double
atan2_upper (double y, double x)
{
  gboolean swap = fabs (x) < y;
  double q = swap ? x / y : y / x;
  double q2 = q * q;
  double a = q * (0.99997726 + q2 * (-0.33262347 + q2 * (0.19354346 + q2 * (-0.11643287 +
             q2 * (0.05265332 + q2 * -0.01172120)))));
  if (swap)
    return G_PI / 2 - a;
  return x > 0 ? a : a + G_PI;
}

/* The lit fraction in the lamp's wall coordinates (s, t). tan phi =
 * sqrt (1 + s²) / t: most texels lie clearly outside or inside the soft
 * edge, decided without a square root or an arctangent (the tangents of
 * constants fold at compile time). */
static inline double
lit_st (double s, double t)
{
  const double tan_out = tan (PL_SHADE_THETA + PL_SHADE_PENUMBRA), tan_in = tan (PL_SHADE_THETA - PL_SHADE_PENUMBRA);
  double y2 = 1 + s * s;
  if (t <= 0 || y2 >= t * t * tan_out * tan_out)
    return 0;
  if (y2 <= t * t * tan_in * tan_in)
    return 1;
  double phi = atan2_upper (sqrt (y2), t);
  return smoothstep (PL_SHADE_THETA + PL_SHADE_PENUMBRA, PL_SHADE_THETA - PL_SHADE_PENUMBRA, phi);
}

double
pl_lightmap_lit (const PlScene *scene, guint light, const float n[3], double plane, const double p[3])
{
  const PlLight *l = &scene->lights.v[light];
  double el = sqrt ((double) n[0] * n[0] + (double) n[1] * n[1]);
  double ex = el > 0 ? -n[1] / el : 1, ey = el > 0 ? n[0] / el : 0;
  double s = ((p[0] - l->position.x) * ex + (p[1] - l->position.y) * ey) / plane;
  double t = (l->position.z - p[2]) / plane;
  return lit_st (s, t);
}

/* One light's diffuse term at a point with normal n (light units: colour ×
 * intensity × n·l × att), the light model of pl-render-private.h. */
static void
light_term (const PlGpuLight *g, const float p[3], const float n[3], double range, double out[3])
{
  out[0] = out[1] = out[2] = 0;
  if (p[2] < g->zmin || p[2] > g->zmax)
    return;
  double d[3] = { g->pos[0] - p[0], g->pos[1] - p[1], g->pos[2] - p[2] };
  double dist = sqrt (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (dist <= 0)
    return;
  double ndl = (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / dist;
  double att = pl_light_attenuation (dist, range);
  if (ndl <= 0 || att <= 0)
    return;
  for (int c = 0; c < 3; c++)
    out[c] = g->color[c] * ndl * att;
}

/* Per triangle of a face: 2D corners, and per corner the shading lamps'
 * terms (S · G_k, RGB) and every light's sum (RGB). */
typedef struct {
  double a[3], b[3];
  double inv_det;
} Tri2;

/* The texels (i0..i1, j0..j1, border included) that bilinear filtering
 * can read for triangle t2: its box grown by one texel. */
static void
tri_footprint (const Face *face, const Tri2 *t2, double hu, double hv, int *i0, int *i1, int *j0, int *j1)
{
  double alo = MIN (t2->a[0], MIN (t2->a[1], t2->a[2])), ahi = MAX (t2->a[0], MAX (t2->a[1], t2->a[2]));
  double blo = MIN (t2->b[0], MIN (t2->b[1], t2->b[2])), bhi = MAX (t2->b[0], MAX (t2->b[1], t2->b[2]));
  *i0 = MAX ((int) floor ((alo - face->amin) / hu) - 1, -1);
  *i1 = MIN ((int) ceil ((ahi - face->amin) / hu) + 1, (int) face->nu);
  *j0 = MAX ((int) floor ((blo - face->bmin) / hv) - 1, -1);
  *j1 = MIN ((int) ceil ((bhi - face->bmin) / hv) + 1, (int) face->nv);
}

/* Barycentric weights of (a, b) in t2 (extrapolated outside); returns the
 * smallest, >= 0 inside. */
static double
barycentric (const Tri2 *t2, double a, double b, double w[3])
{
  w[1] = ((a - t2->a[0]) * (t2->b[2] - t2->b[0]) - (t2->a[2] - t2->a[0]) * (b - t2->b[0])) * t2->inv_det;
  w[2] = ((t2->a[1] - t2->a[0]) * (b - t2->b[0]) - (a - t2->a[0]) * (t2->b[1] - t2->b[0])) * t2->inv_det;
  w[0] = 1 - w[1] - w[2];
  return MIN (w[0], MIN (w[1], w[2]));
}

void
_pl_lightmap_bake_face (const Baker *b, const Face *face, PlLightmap *lm)
{
  const PlModel *m = b->model;
  guint nt = face->tris.n, nl = face->lamps.n;
  double e[3], f[3];
  pl_lightmap_face_axes (face->n, e, f);
  g_autofree Tri2 *tris = g_new (Tri2, nt);
  g_autofree double *shade = g_new (double, (gsize) nt * 3 * nl * 3);
  g_autofree double *total = g_new0 (double, (gsize) nt * 3 * 3);
  g_autofree guint8 *live = g_new0 (guint8, (gsize) nt * MAX (nl, 1u));   /* lamp k reaches triangle i */
  for (guint i = 0; i < nt; i++)
    {
      Tri2 *t2 = &tris[i];
      for (guint c = 0; c < 3; c++)
        {
          const PlVertex *v = &m->mesh.vertices.v[m->mesh.indices.v[3 * face->tris.v[i] + c]];
          const float *p = v->position;
          t2->a[c] = p[0] * e[0] + p[1] * e[1] + p[2] * e[2];
          t2->b[c] = p[0] * f[0] + p[1] * f[1] + p[2] * f[2];
          for (guint k = 0; k < nl; k++)
            {
              double g[3];
              light_term (&b->lights[face->lamps.v[k]], p, v->normal, b->range, g);
              for (int ch = 0; ch < 3; ch++)
                shade[((i * 3 + c) * nl + k) * 3 + ch] = PL_SHADE_STRENGTH * g[ch];
              live[i * nl + k] |= g[0] > 0 || g[1] > 0 || g[2] > 0;
            }
          for (guint j = 0; j < b->scene->lights.n; j++)
            {
              double g[3];
              light_term (&b->lights[j], p, v->normal, b->range, g);
              for (int ch = 0; ch < 3; ch++)
                total[(i * 3 + c) * 3 + ch] += g[ch];
            }
        }
      double det = (t2->a[1] - t2->a[0]) * (t2->b[2] - t2->b[0]) - (t2->a[2] - t2->a[0]) * (t2->b[1] - t2->b[0]);
      t2->inv_det = fabs (det) > 1e-12 ? 1 / det : 0;
    }

  /* Texel i's centre lies at a = amin + i·hu (a degenerate extent keeps a
   * unit spacing so the coordinates stay finite). */
  /* Per lamp, its wall coordinates are affine in the texel's (a, z):
   * s = (a - la) / d (e is the lamp's horizontal tangent too), t = (lz - z) / d. */
  g_autofree double *lamp_st = g_new (double, (gsize) MAX (nl, 1u) * 3);
  for (guint k = 0; k < nl; k++)
    {
      const PlLight *l = &b->scene->lights.v[face->lamps.v[k]];
      lamp_st[3 * k] = l->position.x * e[0] + l->position.y * e[1];
      lamp_st[3 * k + 1] = l->position.z;
      lamp_st[3 * k + 2] = 1 / face->plane.v[k];
    }
  double hu = face->amax > face->amin ? (face->amax - face->amin) / (face->nu - 1) : 1;
  double hv = face->bmax > face->bmin ? (face->bmax - face->bmin) / (face->nv - 1) : 1;
  /* Which triangle's terms each texel takes: the one holding its centre,
   * else the one it is least outside of (border texels and texels in an
   * opening extrapolate). Each triangle scores the texels of its bounding
   * box grown by one texel; a texel no box reaches (inside a wide opening)
   * falls back to scoring every triangle. */
  guint cw = face->nu + 2, chh = face->nv + 2;
  g_autofree guint *owner = g_new (guint, (gsize) cw * chh);
  g_autofree double *score = g_new (double, (gsize) cw * chh);
  for (gsize k = 0; k < (gsize) cw * chh; k++)
    score[k] = -G_MAXDOUBLE;
  for (guint k = 0; k < nt; k++)
    {
      const Tri2 *t2 = &tris[k];
      if (t2->inv_det == 0)
        continue;
      int i0, i1, j0, j1;
      tri_footprint (face, t2, hu, hv, &i0, &i1, &j0, &j1);
      for (int j = j0; j <= j1; j++)
        for (int i = i0; i <= i1; i++)
          {
            double w[3];
            double sc = barycentric (t2, face->amin + i * hu, face->bmin + j * hv, w);
            gsize at = (gsize) (j + 1) * cw + (gsize) (i + 1);
            if (sc > score[at])
              {
                score[at] = sc;
                owner[at] = k;
              }
          }
    }

  for (int j = -1; j <= (int) face->nv; j++)
    for (int i = -1; i <= (int) face->nu; i++)
      {
        double a = face->amin + i * hu, bb = face->bmin + j * hv, w[3];
        gsize at = (gsize) (j + 1) * cw + (gsize) (i + 1);
        if (score[at] == -G_MAXDOUBLE)
          for (guint k = 0; k < nt; k++)
            {
              double sc = tris[k].inv_det != 0 ? barycentric (&tris[k], a, bb, w) : -G_MAXDOUBLE;
              if (sc > score[at])
                {
                  score[at] = sc;
                  owner[at] = k;
                }
            }
        guint8 *texel = &lm->texels[((gsize) (face->y0 + 1 + j) * lm->width + face->x0 + 1 + i) * 4];
        if (score[at] == -G_MAXDOUBLE)
          {
            memset (texel, 255, 4);   /* only degenerate triangles: nothing to shade */
            continue;
          }
        guint best = owner[at];
        barycentric (&tris[best], a, bb, w);
        double z = bb * f[2] + face->offset * face->n[2];
        double num[3] = { 0, 0, 0 }, den[3] = { 0, 0, 0 };
        for (guint c = 0; c < 3; c++)
          for (int ch = 0; ch < 3; ch++)
            den[ch] += w[c] * total[(best * 3 + c) * 3 + ch];
        for (guint k = 0; k < nl; k++)
          {
            if (!live[best * nl + k])
              continue;   /* out of the lamp's range or behind it: no term to scale */
            double blocked = 1 - lit_st ((a - lamp_st[3 * k]) * lamp_st[3 * k + 2],
                                         (lamp_st[3 * k + 1] - z) * lamp_st[3 * k + 2]);
            if (blocked <= 0)
              continue;
            for (guint c = 0; c < 3; c++)
              for (int ch = 0; ch < 3; ch++)
                num[ch] += w[c] * shade[((best * 3 + c) * nl + k) * 3 + ch] * blocked;
          }
        for (int ch = 0; ch < 3; ch++)
          {
            double keep = den[ch] > 1e-9 ? 1 - num[ch] / den[ch] : 1;
            texel[ch] = (guint8) lround (CLAMP (keep, 0.0, 1.0) * 255);
          }
        texel[3] = 255;
      }

  /* The face's vertices: centre of texel (i, j) at a = amin + i·hu. A
   * triangle every texel of whose footprint (its box grown by the bilinear
   * reach) is white needs no fetch: it is drawn by the plain program. */
  for (guint i = 0; i < nt; i++)
    {
      const Tri2 *t2 = &tris[i];
      int i0, i1, j0, j1;
      tri_footprint (face, t2, hu, hv, &i0, &i1, &j0, &j1);
      gboolean shaded = FALSE;
      for (int j = j0; j <= j1 && !shaded; j++)
        for (int ii = i0; ii <= i1 && !shaded; ii++)
          {
            const guint8 *texel = &lm->texels[((gsize) (face->y0 + 1 + j) * lm->width + face->x0 + 1 + ii) * 4];
            shaded = texel[0] < 255 || texel[1] < 255 || texel[2] < 255;
          }
      lm->tri_shaded[face->tris.v[i]] = (guint8) shaded;
      for (guint c = 0; c < 3; c++)
        {
          guint vi = m->mesh.indices.v[3 * face->tris.v[i] + c];
          lm->uv[2 * vi] = (float) ((face->x0 + 1.5 + (t2->a[c] - face->amin) / hu) / lm->width);
          lm->uv[2 * vi + 1] = (float) ((face->y0 + 1.5 + (t2->b[c] - face->bmin) / hv) / lm->height);
        }
    }
}

