/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-mesh"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-mesh-private.h"
#include "pl-geom.h"

/* Swept solids: surfaces of revolution (lathe) and extrusions (prism), with
 * the ear clipper that triangulates the extrusions' caps. */

/* Outward normal in the (r, z) plane of the profile segment a→b of a
 * counter-clockwise profile: the direction turned clockwise. */
static PlVec2
profile_normal (PlVec2 a, PlVec2 b)
{
  PlVec2 d = pl_vec2_sub (b, a);
  double l = hypot (d.x, d.y);
  return l > 0 ? pl_vec2 (d.y / l, -d.x / l) : pl_vec2 (0, 0);
}

/* Profile normals closer than this (cos 40°) are averaged at their shared
 * point so curved profiles shade smoothly; sharper bends stay creases. */
#define SMOOTH_COS 0.766

void
pl_mesh_add_lathe (PlMesh *m, PlVec3 c, const PlVec2 *profile, guint n, gboolean loop,
                   guint segments, const guint8 rgba[4])
{
  g_return_if_fail (profile != NULL && n >= (loop ? 3u : 2u));
  segments = MAX (segments, 3u);

  /* Working copy. An open profile is closed through the axis by discs at
   * its ends; a disc is just a profile segment with one end at r = 0. */
  PlVec2 *p = g_new (PlVec2, n + 2);
  guint k = 0;
  if (!loop && profile[0].x > 0)
    p[k++] = pl_vec2 (0, profile[0].y);
  for (guint i = 0; i < n; i++)
    p[k++] = pl_vec2 (MAX (profile[i].x, 0.0), profile[i].y);
  if (!loop && profile[n - 1].x > 0)
    p[k++] = pl_vec2 (0, profile[n - 1].y);

  /* Orient counter-clockwise in (r, z) so (dz, -dr) points out of the solid. */
  double area2 = 0;
  for (guint i = 0; i < k; i++)
    area2 += pl_vec2_cross (p[i], p[(i + 1) % k]);
  if (area2 < 0)
    for (guint i = 0; i < k / 2; i++)
      {
        PlVec2 t = p[i];
        p[i] = p[k - 1 - i];
        p[k - 1 - i] = t;
      }

  guint nseg = loop ? k : k - 1;
  for (guint s = 0; s < nseg; s++)
    {
      PlVec2 a = p[s], b = p[(s + 1) % k];
      if ((a.x == 0 && b.x == 0) || (a.x == b.x && a.y == b.y))
        continue;
      PlVec2 ns = profile_normal (a, b), na = ns, nb = ns;
      if (loop || s > 0)
        {
          PlVec2 np = profile_normal (p[(s + k - 1) % k], a);
          if (pl_vec2_dot (np, ns) > SMOOTH_COS)
            na = pl_vec2_scale (pl_vec2_add (np, ns), 1.0 / hypot (np.x + ns.x, np.y + ns.y));
        }
      if (loop || s + 2 < k)
        {
          PlVec2 nn = profile_normal (b, p[(s + 2) % k]);
          if (pl_vec2_dot (nn, ns) > SMOOTH_COS)
            nb = pl_vec2_scale (pl_vec2_add (nn, ns), 1.0 / hypot (nn.x + ns.x, nn.y + ns.y));
        }
      guint32 base = m->vertices.n;
      for (guint i = 0; i < segments; i++)
        {
          double th = 2 * G_PI * i / segments, ct = cos (th), st = sin (th);
          pl_mesh_emit_vertex (m, pl_vec3 (c.x + a.x * ct, c.y + a.x * st, c.z + a.y),
                      pl_vec3 (na.x * ct + 0.0, na.x * st + 0.0, na.y), rgba); /* +0.0: no −0 */
          pl_mesh_emit_vertex (m, pl_vec3 (c.x + b.x * ct, c.y + b.x * st, c.z + b.y),
                      pl_vec3 (nb.x * ct + 0.0, nb.x * st + 0.0, nb.y), rgba);
        }
      for (guint i = 0; i < segments; i++)
        {
          guint32 a0 = base + 2 * i, a1 = a0 + 1;
          guint32 b0 = base + 2 * ((i + 1) % segments), b1 = b0 + 1;
          /* A ring on the axis collapses to a point: drop its zero-area halves. */
          if (a.x > 0)
            pl_mesh_emit_triangle (m, a0, b0, b1);
          if (b.x > 0)
            pl_mesh_emit_triangle (m, a0, b1, a1);
        }
    }
  g_free (p);
}

/* Shape quality of a triangle: twice its area over its longest edge squared
 * (0 for a sliver, √3/2 for an equilateral one). */
static double
tri_quality (PlVec2 a, PlVec2 b, PlVec2 c)
{
  double area2 = pl_vec2_cross (pl_vec2_sub (b, a), pl_vec2_sub (c, a));
  PlVec2 e[3] = { pl_vec2_sub (b, a), pl_vec2_sub (c, b), pl_vec2_sub (a, c) };
  double l2 = 0;
  for (int k = 0; k < 3; k++)
    l2 = MAX (l2, pl_vec2_dot (e[k], e[k]));
  return l2 > 0 ? area2 / l2 : 0;
}

/* |sin| of the turn at v between p→v and v→q: 0 when the three are collinear. */
static double
turn_sine (PlVec2 p, PlVec2 v, PlVec2 q)
{
  PlVec2 a = pl_vec2_sub (v, p), b = pl_vec2_sub (q, v);
  double l = hypot (a.x, a.y) * hypot (b.x, b.y);
  return l > 0 ? fabs (pl_vec2_cross (a, b)) / l : 0;
}

/* The three edges of a candidate ear, for near_triangle(). */
typedef struct { PlVec2 o[3], d[3]; double slack[3]; } EarEdges;

static void
ear_edges (EarEdges *e, PlVec2 a, PlVec2 b, PlVec2 c, double tol)
{
  const PlVec2 v[3] = { a, b, c };
  for (int k = 0; k < 3; k++)
    {
      e->o[k] = v[k];
      e->d[k] = pl_vec2_sub (v[(k + 1) % 3], v[k]);
      e->slack[k] = -tol * hypot (e->d[k].x, e->d[k].y);
    }
}

/* TRUE when q lies inside the counter-clockwise triangle of e or within tol
 * of it. The slack matters: a corner that is collinear with an ear's new
 * edge in exact decimals (a staircase's step corners along its pitch) can
 * come out a hair outside in binary, and cutting that ear would leave a
 * polygon pinched along the line. */
static gboolean
near_triangle (const EarEdges *e, PlVec2 q)
{
  for (int k = 0; k < 3; k++)
    if (pl_vec2_cross (e->d[k], pl_vec2_sub (q, e->o[k])) < e->slack[k])
      return FALSE;
  return TRUE;
}

/* Below these an ear is a sliver, or leaves a corner that is all but straight. */
#define EAR_MIN_QUALITY 1e-9
#define EAR_MIN_SINE    1e-6

/* Ear clipping of a simple counter-clockwise polygon with no repeated or
 * collinear consecutive corners. Writes 3·(n−2) indices to tri. Convexity
 * of an ear is decided exactly. Corners collinear across the polygon (a
 * staircase's step corners) are the hard case: cutting the wrong ear leaves
 * a run of straight corners that only zero-area triangles can remove. So an
 * ear must keep every other corner out of it, edges included (with a
 * nanometre of slack); an ear that leaves no straight corner behind is
 * preferred, then the best-shaped one; slivers are never cut. Returns FALSE
 * when no ear can be cut (the polygon is not simple). O(n³), meant for a
 * few dozen corners. */
static gboolean
ear_clip (const PlVec2 *p, guint n, guint32 *tri)
{
  guint32 *idx = g_new (guint32, n);
  guint cnt = n, t = 0;
  PlBox2 box = pl_box2_empty ();
  for (guint i = 0; i < n; i++)
    {
      idx[i] = i;
      pl_box2_add (&box, p[i]);
    }
  /* A nanometre on a room-sized profile: far above rounding, far below any real feature. */
  double tol = 1e-9 * MAX (1.0, MAX (box.max.x - box.min.x, box.max.y - box.min.y));
  while (cnt > 3)
    {
      guint best = G_MAXUINT;
      gboolean best_clean = FALSE;
      double best_q = 0;
      for (guint i = 0; i < cnt; i++)
        {
          guint32 a = idx[(i + cnt - 1) % cnt], b = idx[i], c = idx[(i + 1) % cnt];
          if (pl_orient2d (p[a], p[b], p[c]) <= 0)
            continue;
          double q = tri_quality (p[a], p[b], p[c]);
          if (q < EAR_MIN_QUALITY)
            continue;
          EarEdges e;
          ear_edges (&e, p[a], p[b], p[c], tol);
          gboolean empty = TRUE;
          for (guint j = 0; j < cnt && empty; j++)
            {
              guint32 v = idx[j];
              if (v != a && v != b && v != c && near_triangle (&e, p[v]))
                empty = FALSE;
            }
          if (!empty)
            continue;
          guint32 pa = idx[(i + cnt - 2) % cnt], nc = idx[(i + 2) % cnt];
          gboolean clean = turn_sine (p[pa], p[a], p[c]) > EAR_MIN_SINE &&
                           turn_sine (p[a], p[c], p[nc]) > EAR_MIN_SINE;
          if (best == G_MAXUINT || (clean && !best_clean) || (clean == best_clean && q > best_q))
            best = i, best_q = q, best_clean = clean;
        }
      if (best == G_MAXUINT)
        {
          g_free (idx);
          return FALSE;
        }
      tri[t++] = idx[(best + cnt - 1) % cnt]; tri[t++] = idx[best]; tri[t++] = idx[(best + 1) % cnt];
      memmove (&idx[best], &idx[best + 1], (cnt - best - 1) * sizeof *idx);
      cnt--;
    }
  gboolean ok = pl_orient2d (p[idx[0]], p[idx[1]], p[idx[2]]) > 0 &&
                tri_quality (p[idx[0]], p[idx[1]], p[idx[2]]) >= EAR_MIN_QUALITY;
  tri[t++] = idx[0]; tri[t++] = idx[1]; tri[t++] = idx[2];
  g_free (idx);
  return ok;
}

/* Profile plane coordinates (u, v) and extrusion coordinate w to x, y, z.
 * The working frame is always a rotation of (x, y, z), so counter-clockwise
 * in (u, v) means facing +w. */
static PlVec3
prism_point (int axis, PlVec2 q, double w)
{
  switch (axis)
    {
    case 0:  return pl_vec3 (w, q.x, q.y);   /* (u, v) = (y, z) */
    case 1:  return pl_vec3 (q.y, w, q.x);   /* (u, v) = (z, x) */
    default: return pl_vec3 (q.x, q.y, w);   /* (u, v) = (x, y) */
    }
}

void
pl_mesh_add_prism (PlMesh *m, const PlVec2 *profile, guint n, int axis, double w0, double w1,
                   const guint8 rgba[4])
{
  g_return_if_fail (profile != NULL && n >= 3 && axis >= 0 && axis <= 2 && w0 != w1);
  if (w1 < w0)
    {
      double t = w0;
      w0 = w1;
      w1 = t;
    }
  /* Into the right-handed working frame: for axis y the caller's (x, z) is (v, u). */
  PlVec2 *p = g_new (PlVec2, n);
  for (guint i = 0; i < n; i++)
    p[i] = axis == 1 ? pl_vec2 (profile[i].y, profile[i].x) : profile[i];
  double area2 = 0;
  for (guint i = 0; i < n; i++)
    area2 += pl_vec2_cross (p[i], p[(i + 1) % n]);
  if (area2 < 0)
    for (guint i = 0; i < n / 2; i++)
      {
        PlVec2 t = p[i];
        p[i] = p[n - 1 - i];
        p[n - 1 - i] = t;
      }
  guint32 *tri = g_new (guint32, 3 * (n - 2));
  if (!ear_clip (p, n, tri))
    {
      g_critical ("pl_mesh_add_prism: profile of %u corners is not a simple polygon", n);
      g_free (tri);
      g_free (p);
      return;
    }
  for (guint i = 0; i < n; i++)
    {
      PlVec2 a = p[i], b = p[(i + 1) % n];
      pl_mesh_add_quad (m, prism_point (axis, a, w0), prism_point (axis, b, w0),
                        prism_point (axis, b, w1), prism_point (axis, a, w1), rgba);
    }
  double e[3] = { 0, 0, 0 };
  e[axis] = 1;
  PlVec3 up = pl_vec3 (e[0], e[1], e[2]), down = pl_vec3_scale (up, -1);
  for (int cap = 0; cap < 2; cap++)
    {
      guint32 first = m->vertices.n;
      for (guint i = 0; i < n; i++)
        pl_mesh_emit_vertex (m, prism_point (axis, p[i], cap ? w1 : w0), cap ? up : down, rgba);
      for (guint t = 0; t < 3 * (n - 2); t += 3)
        {
          if (cap)
            pl_mesh_emit_triangle (m, first + tri[t], first + tri[t + 1], first + tri[t + 2]);
          else
            pl_mesh_emit_triangle (m, first + tri[t], first + tri[t + 2], first + tri[t + 1]);
        }
    }
  g_free (tri);
  g_free (p);
}
