/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-model-walls.c: walls extruded as solids with their openings cut, and the
 * split of every wall polygon between the cells it lies in (paper §3).
 *
 * A wall is described in its own frame: u along the centre line from a (0) to
 * b (len), v across it (+ to the left of a→b, ± half the thickness), z up from
 * the storey floor. Along u the wall is a row of columns — solid stretches and
 * openings — each with a material profile: the z intervals filled with wall
 * (everything for a solid stretch; below the sill and above the head for an
 * opening). Faces follow from the profiles: the two long faces of every
 * column, horizontal faces where material starts or stops (sill tops, lintel
 * undersides, the wall top when it is below the ceiling), and at every column
 * boundary the faces where one side has material and the other has not (end
 * caps, door and window jambs). Nothing is special-cased, so doors touching a
 * wall's end or openings side by side come out right. */
#define G_LOG_DOMAIN "pl-model"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-model-private.h"
#include "pl-geom.h"

const guint8 _pl_model_wall_rgba[4] = { 226, 222, 212, 255 };
const guint8 _pl_model_frame_rgba[4] = { 245, 245, 240, 255 };

/* Window frame: profile width and depth (m), and the opening width above
 * which a vertical mullion splits the window. */
#define FRAME_WIDTH    0.05
#define FRAME_DEPTH    0.06
#define MULLION_WIDTH  1.5
/* A cap is hidden inside another wall when it lies within that wall's
 * footprint up to this distance (m); only an optimisation, so the tolerance
 * merely has to exceed rounding. */
#define COVER_TOL      1e-6
/* Pieces smaller than this (m²) are slivers from rounding and are dropped. */
#define MIN_PIECE_AREA 1e-12

typedef struct {
  PlModelBuilder *b;
  guint  storey;
  PlVec2 a, d, n;       /* origin, unit direction, unit left normal */
  double len, t2;       /* length, half thickness */
  double z0, h;         /* absolute floor z, wall height */
  gboolean top_visible; /* the wall's top lies below the ceiling */
} WallFrame;

/* Up to three disjoint z intervals [z[2i], z[2i+1]], ascending. */
typedef struct { double z[6]; guint n; } ZSet;

typedef struct {
  double u0, u1;
  ZSet   mat;
} Column;

static PlVec3
wf_point (const WallFrame *f, double u, double v, double z)
{
  return pl_vec3 (f->a.x + f->d.x * u + f->n.x * v, f->a.y + f->d.y * u + f->n.y * v, f->z0 + z);
}

/* Newell's normal: twice the vector area of the polygon, computed relative to
 * its first vertex so that far-off coordinates keep their precision. */
static PlVec3
newell (const PlVec3 *p, guint n)
{
  PlVec3 s = { 0, 0, 0 };
  for (guint i = 1; i + 1 < n; i++)
    s = pl_vec3_add (s, pl_vec3_cross (pl_vec3_sub (p[i], p[0]), pl_vec3_sub (p[i + 1], p[0])));
  return s;
}

/* Sends one convex polygon of the wall (any winding; reversed here so it is
 * counter-clockwise seen from `normal`) to every candidate cell it may touch. */
static void
emit (const WallFrame *f, PlVec3 *p, guint n, PlVec3 normal, const guint8 rgba[4])
{
  PlModelBuilder *b = f->b;
  if (pl_vec3_dot (newell (p, n), normal) < 0)
    for (guint i = 0; i < n / 2; i++)
      {
        PlVec3 t = p[i];
        p[i] = p[n - 1 - i];
        p[n - 1 - i] = t;
      }
  PlBox2 box = pl_box2_empty ();
  for (guint i = 0; i < n; i++)
    pl_box2_add (&box, pl_vec2 (p[i].x, p[i].y));
  /* Ask the grid per polygon: a long wall crosses many cells, but each of
   * its polygons only a few. */
  guint mark = b->candidates.n;
  _pl_model_grid_query (b, &b->cell_grids[f->storey], b->cell_stamp, &box);
  for (guint k = mark; k < b->candidates.n; k++)
    {
      guint c = b->candidates.v[k];
      if (pl_box2_overlaps (&box, &b->scene->cells.v[c].bounds))
        _pl_model_clip_to_cell (b, p, n, normal, rgba, c);
    }
  b->candidates.n = mark;
}

/* Quad at constant u (normal ±d), constant v (normal ±n) or constant z (±z). */
static void
face_u (const WallFrame *f, double u, double v0, double v1, double z0, double z1, int sign, const guint8 *rgba)
{
  PlVec3 p[4] = { wf_point (f, u, v0, z0), wf_point (f, u, v1, z0), wf_point (f, u, v1, z1), wf_point (f, u, v0, z1) };
  emit (f, p, 4, pl_vec3 (sign * f->d.x, sign * f->d.y, 0), rgba);
}

static void
face_v (const WallFrame *f, double v, double u0, double u1, double z0, double z1, int sign, const guint8 *rgba)
{
  PlVec3 p[4] = { wf_point (f, u0, v, z0), wf_point (f, u1, v, z0), wf_point (f, u1, v, z1), wf_point (f, u0, v, z1) };
  emit (f, p, 4, pl_vec3 (sign * f->n.x, sign * f->n.y, 0), rgba);
}

static void
face_z (const WallFrame *f, double z, double u0, double u1, double v0, double v1, int sign, const guint8 *rgba)
{
  PlVec3 p[4] = { wf_point (f, u0, v0, z), wf_point (f, u1, v0, z), wf_point (f, u1, v1, z), wf_point (f, u0, v1, z) };
  emit (f, p, 4, pl_vec3 (0, 0, sign), rgba);
}

/* out = a \ b for interval sets. */
static void
zset_diff (const ZSet *a, const ZSet *b, ZSet *out)
{
  out->n = 0;
  for (guint i = 0; i < a->n; i++)
    {
      /* Subtract b's intervals (ascending, disjoint) from [lo, hi]. */
      double lo = a->z[2 * i], hi = a->z[2 * i + 1];
      for (guint j = 0; j < b->n && lo < hi; j++)
        {
          double blo = b->z[2 * j], bhi = b->z[2 * j + 1];
          if (bhi <= lo || blo >= hi)
            continue;
          if (blo > lo && out->n < 3)
            {
              out->z[2 * out->n] = lo;
              out->z[2 * out->n + 1] = blo;
              out->n++;
            }
          lo = bhi;
        }
      if (lo < hi && out->n < 3)
        {
          out->z[2 * out->n] = lo;
          out->z[2 * out->n + 1] = hi;
          out->n++;
        }
    }
}

static void
zset_add (ZSet *s, double lo, double hi)
{
  if (hi > lo && s->n < 3)
    {
      s->z[2 * s->n] = lo;
      s->z[2 * s->n + 1] = hi;
      s->n++;
    }
}

/* TRUE when the end cap at `end` (0: a, 1: b) lies wholly inside the solid of
 * another wall of the storey at least as high, away from that wall's
 * openings: the cap can then never be seen (T and cross junctions). An
 * L-corner's caps are not covered and stay, closing the corner. */
static gboolean
cap_hidden (const WallFrame *f, guint wall, int end)
{
  PlModelBuilder *b = f->b;
  const PlScene *s = b->scene;
  PlVec2 e = end ? pl_vec2_add (f->a, pl_vec2_scale (f->d, f->len)) : f->a;
  PlVec2 q[2] = { pl_vec2_add (e, pl_vec2_scale (f->n, f->t2)), pl_vec2_sub (e, pl_vec2_scale (f->n, f->t2)) };
  PlBox2 box = pl_box2_empty ();
  pl_box2_add (&box, q[0]);
  pl_box2_add (&box, q[1]);

  guint mark = b->candidates.n;
  _pl_model_grid_query (b, &b->wall_grids[s->walls.v[wall].storey], b->wall_stamp, &box);
  gboolean hidden = FALSE;
  for (guint k = mark; k < b->candidates.n && !hidden; k++)
    {
      guint w2 = b->candidates.v[k];
      const PlWall *o = &s->walls.v[w2];
      if (w2 == wall || o->height < f->h)
        continue;
      PlVec2 d = pl_vec2_sub (o->b, o->a);
      double len = sqrt (pl_vec2_dot (d, d));
      if (len <= 0)
        continue;
      d = pl_vec2_scale (d, 1.0 / len);
      PlVec2 nn = pl_vec2 (-d.y, d.x);
      double umin = G_MAXDOUBLE, umax = -G_MAXDOUBLE;
      gboolean inside = TRUE;
      for (guint j = 0; j < 2; j++)
        {
          PlVec2 r = pl_vec2_sub (q[j], o->a);
          double u = pl_vec2_dot (r, d), v = pl_vec2_dot (r, nn);
          inside = inside && u >= -COVER_TOL && u <= len + COVER_TOL && fabs (v) <= o->thickness / 2 + COVER_TOL;
          umin = MIN (umin, u);
          umax = MAX (umax, u);
        }
      if (!inside)
        continue;
      /* An opening of the covering wall at the cap would expose it. */
      for (guint k2 = b->wall_open_start[w2]; k2 < b->wall_open_start[w2 + 1] && inside; k2++)
        {
          const PlOpening *op = &s->openings.v[b->wall_open[k2]];
          if (op->offset < umax + COVER_TOL && op->offset + op->width > umin - COVER_TOL)
            inside = FALSE;
        }
      hidden = inside;
    }
  b->candidates.n = mark;
  return hidden;
}

/* The window's frame: stiles, rails and perhaps a mullion, as open boxes
 * whose faces against the reveals are left out (they could never be seen). */
static void
add_window_frame (const WallFrame *f, double u0, double u1, double sill, double head)
{
  const guint8 *c = _pl_model_frame_rgba;
  double fw = MIN (FRAME_WIDTH, MIN (u1 - u0, head - sill) / 4);
  double fd = MIN (FRAME_DEPTH, 2 * f->t2) / 2;
  if (fw <= 0 || fd <= 0)
    return;
  /* Stiles. */
  face_u (f, u0 + fw, -fd, fd, sill, head, +1, c);
  face_u (f, u1 - fw, -fd, fd, sill, head, -1, c);
  for (int side = -1; side <= 1; side += 2)
    {
      face_v (f, side * fd, u0, u0 + fw, sill, head, side, c);
      face_v (f, side * fd, u1 - fw, u1, sill, head, side, c);
      face_v (f, side * fd, u0 + fw, u1 - fw, sill, sill + fw, side, c);
      face_v (f, side * fd, u0 + fw, u1 - fw, head - fw, head, side, c);
    }
  /* Rails. */
  face_z (f, sill + fw, u0 + fw, u1 - fw, -fd, fd, +1, c);
  face_z (f, head - fw, u0 + fw, u1 - fw, -fd, fd, -1, c);
  if (u1 - u0 > MULLION_WIDTH)
    {
      double um = (u0 + u1) / 2;
      face_u (f, um - fw / 2, -fd, fd, sill + fw, head - fw, -1, c);
      face_u (f, um + fw / 2, -fd, fd, sill + fw, head - fw, +1, c);
      for (int side = -1; side <= 1; side += 2)
        face_v (f, side * fd, um - fw / 2, um + fw / 2, sill + fw, head - fw, side, c);
    }
}

/* Splits the wall into columns: solid stretches and openings, with openings
 * clamped to the wall and overlapping ones trimmed (validation refuses
 * those, but the builder must never produce garbage). */
static guint
wall_columns (const WallFrame *f, guint wall, Column *cols)
{
  PlModelBuilder *b = f->b;
  const PlScene *s = b->scene;
  guint n = 0;
  double cur = 0;
  for (guint k = b->wall_open_start[wall]; k < b->wall_open_start[wall + 1]; k++)
    {
      const PlOpening *op = &s->openings.v[b->wall_open[k]];
      double u0 = CLAMP (op->offset, cur, f->len);
      double u1 = CLAMP (op->offset + op->width, u0, f->len);
      double sill = CLAMP (op->sill, 0, f->h), head = CLAMP (op->head, sill, f->h);
      if (u1 <= u0 || head <= sill)
        continue;
      if (u0 > cur)
        {
          Column *c = &cols[n++];
          c->u0 = cur, c->u1 = u0, c->mat.n = 0;
          zset_add (&c->mat, 0, f->h);
        }
      Column *c = &cols[n++];
      c->u0 = u0, c->u1 = u1, c->mat.n = 0;
      zset_add (&c->mat, 0, sill);
      zset_add (&c->mat, head, f->h);
      if (op->kind == PL_OPENING_WINDOW)
        add_window_frame (f, u0, u1, sill, head);
      cur = u1;
    }
  if (cur < f->len)
    {
      Column *c = &cols[n++];
      c->u0 = cur, c->u1 = f->len, c->mat.n = 0;
      zset_add (&c->mat, 0, f->h);
    }
  return n;
}

void
_pl_model_add_wall (PlModelBuilder *b, guint wall)
{
  const PlScene *s = b->scene;
  const PlWall *w = &s->walls.v[wall];
  const guint8 *rgba = _pl_model_wall_rgba;
  WallFrame f = { .b = b, .a = w->a };
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  f.len = sqrt (pl_vec2_dot (d, d));
  if (!(f.len > 0) || !(w->height > 0) || w->storey >= s->storeys.n)
    return;
  f.d = pl_vec2_scale (d, 1.0 / f.len);
  f.n = pl_vec2 (-f.d.y, f.d.x);
  f.t2 = MAX (w->thickness, 0) / 2;
  f.z0 = pl_scene_floor_z (s, w->storey);
  f.h = w->height;
  f.top_visible = f.z0 + f.h < pl_scene_ceiling_z (s, w->storey);

  /* A wall touching no cell at all has nothing to contribute. */
  f.storey = w->storey;
  b->candidates.n = 0;
  PlBox2 box = pl_box2_empty ();
  for (int i = 0; i < 4; i++)
    {
      PlVec3 p = wf_point (&f, i & 1 ? f.len : 0, i & 2 ? f.t2 : -f.t2, 0);
      pl_box2_add (&box, pl_vec2 (p.x, p.y));
    }
  _pl_model_grid_query (b, &b->cell_grids[w->storey], b->cell_stamp, &box);
  if (b->candidates.n == 0)
    return;
  /* A wall of a stairwell open above rises through the slab to the next
   * floor; the pieces above the ceiling of its other cells are clipped off. */
  for (guint k = 0; k < b->candidates.n; k++)
    f.h = MAX (f.h, _pl_model_cell_top (s, &s->cells.v[b->candidates.v[k]]) - f.z0);
  /* Its top then lies in the upper floor's plane, where the stairwell above
   * has no floor: it must close the threshold of a door up there. */
  if (f.h > w->height)
    f.top_visible = TRUE;
  b->candidates.n = 0;
  gboolean hide_a = cap_hidden (&f, wall, 0), hide_b = cap_hidden (&f, wall, 1);

  guint n_open = b->wall_open_start[wall + 1] - b->wall_open_start[wall];
  Column stack_cols[17];
  Column *cols = 2 * n_open + 1 <= G_N_ELEMENTS (stack_cols) ? stack_cols : g_new (Column, 2 * n_open + 1);
  guint n = wall_columns (&f, wall, cols);

  for (guint i = 0; i < n; i++)
    {
      const Column *c = &cols[i];
      for (guint k = 0; k < c->mat.n; k++)
        {
          double z0 = c->mat.z[2 * k], z1 = c->mat.z[2 * k + 1];
          face_v (&f, f.t2, c->u0, c->u1, z0, z1, +1, rgba);
          face_v (&f, -f.t2, c->u0, c->u1, z0, z1, -1, rgba);
          if (z0 > 0)
            face_z (&f, z0, c->u0, c->u1, -f.t2, f.t2, -1, rgba);   /* lintel underside */
          if (z1 < f.h || f.top_visible)
            face_z (&f, z1, c->u0, c->u1, -f.t2, f.t2, +1, rgba);   /* sill top, wall top */
        }
    }
  /* Column boundaries: material on one side only makes a face looking
   * towards the empty side (jambs; end caps at the two ends). */
  static const ZSet none = { .n = 0 };
  for (guint i = 0; i <= n; i++)
    {
      const ZSet *left = i > 0 ? &cols[i - 1].mat : &none;
      const ZSet *right = i < n ? &cols[i].mat : &none;
      double u = i < n ? cols[i].u0 : cols[n - 1].u1;
      ZSet diff;
      if (!(i == n && hide_b))
        {
          zset_diff (left, right, &diff);
          for (guint k = 0; k < diff.n; k++)
            face_u (&f, u, -f.t2, f.t2, diff.z[2 * k], diff.z[2 * k + 1], +1, rgba);
        }
      if (!(i == 0 && hide_a))
        {
          zset_diff (right, left, &diff);
          for (guint k = 0; k < diff.n; k++)
            face_u (&f, u, -f.t2, f.t2, diff.z[2 * k], diff.z[2 * k + 1], -1, rgba);
        }
    }
  if (cols != stack_cols)
    g_free (cols);
}

/* Returned by the clippers when the polygon is kept whole (nothing written). */
#define CLIP_WHOLE G_MAXUINT

/* TRUE when every vertex of in[0..n) lies within rounding (1e-12 relative
 * to the coordinates) of the vertical plane through ea along e: such a
 * polygon was constructed in that plane and only rounding moved it off.
 * `off` says the exact test found some vertex off the plane. */
static gboolean
in_plane (const PlVec3 *in, guint n, PlVec2 ea, PlVec2 e, gboolean off)
{
  if (!off)
    return TRUE;
  double e2 = pl_vec2_dot (e, e);
  double scale = 1 + MAX (MAX (fabs (ea.x), fabs (ea.y)), MAX (fabs (ea.x + e.x), fabs (ea.y + e.y)));
  for (guint i = 0; i < n; i++)
    {
      PlVec2 q = pl_vec2 (in[i].x, in[i].y);
      double s = MAX (scale, 1 + MAX (fabs (q.x), fabs (q.y))) * 1e-12;
      double c = pl_vec2_cross (e, pl_vec2_sub (q, ea));
      /* |c| / |e| is the distance to the plane; compare squares. */
      if (c * c > s * s * e2)
        return FALSE;
    }
  return TRUE;
}

/* Clips poly in[0..n) against the vertical plane of the directed cell edge
 * ea→eb, keeping the left side. Sides are decided with the exact orientation
 * predicate; a polygon lying in the plane (exactly, or within rounding of its
 * construction) is kept whole when it faces into the cell and dropped
 * otherwise, so a face on a shared boundary goes to the cell it faces.
 * Returns the number of vertices written to out, or CLIP_WHOLE. */
static guint
clip_edge (const PlVec3 *in, guint n, PlVec2 ea, PlVec2 eb, PlVec3 normal, PlVec3 *out)
{
  int o[n];
  gboolean pos = FALSE, neg = FALSE;
  PlVec2 e = pl_vec2_sub (eb, ea);
  for (guint i = 0; i < n; i++)
    {
      o[i] = pl_orient2d (ea, eb, pl_vec2 (in[i].x, in[i].y));
      pos = pos || o[i] > 0;
      neg = neg || o[i] < 0;
    }
  if (in_plane (in, n, ea, e, pos || neg))
    {
      /* In the plane: the inward normal of a CCW edge is its left normal. */
      return pl_vec2_cross (e, pl_vec2 (normal.x, normal.y)) > 0 ? CLIP_WHOLE : 0;
    }
  if (!neg)
    return CLIP_WHOLE;
  if (!pos)
    return 0;
  guint m = 0;
  for (guint i = 0; i < n; i++)
    {
      guint j = (i + 1) % n;
      if (o[i] >= 0)
        out[m++] = in[i];
      if (o[i] * o[j] < 0)
        {
          double dp = pl_vec2_cross (e, pl_vec2_sub (pl_vec2 (in[i].x, in[i].y), ea));
          double dq = pl_vec2_cross (e, pl_vec2_sub (pl_vec2 (in[j].x, in[j].y), ea));
          double t = dp != dq ? CLAMP (dp / (dp - dq), 0.0, 1.0) : 0.5;
          out[m++] = pl_vec3_add (in[i], pl_vec3_scale (pl_vec3_sub (in[j], in[i]), t));
        }
    }
  return m;
}

/* Clips against the horizontal plane z = h keeping z >= h (up > 0) or
 * z <= h (up < 0). Comparisons of z are exact; a polygon in the plane is
 * kept when it faces into the block, or always when `keep_in_plane` (the
 * open top of a stairwell, whose wall tops are seen from the storey above).
 * Returns a count or CLIP_WHOLE. */
static guint
clip_z (const PlVec3 *in, guint n, double h, int up, PlVec3 normal, gboolean keep_in_plane, PlVec3 *out)
{
  int o[n];
  gboolean pos = FALSE, neg = FALSE;
  for (guint i = 0; i < n; i++)
    {
      double dz = up * (in[i].z - h);
      o[i] = dz > 0 ? 1 : dz < 0 ? -1 : 0;
      pos = pos || o[i] > 0;
      neg = neg || o[i] < 0;
    }
  if (!pos && !neg)
    return up * normal.z > 0 || keep_in_plane ? CLIP_WHOLE : 0;
  if (!neg)
    return CLIP_WHOLE;
  if (!pos)
    return 0;
  guint m = 0;
  for (guint i = 0; i < n; i++)
    {
      guint j = (i + 1) % n;
      if (o[i] >= 0)
        out[m++] = in[i];
      if (o[i] * o[j] < 0)
        {
          double t = (h - in[i].z) / (in[j].z - in[i].z);
          PlVec3 q = pl_vec3_add (in[i], pl_vec3_scale (pl_vec3_sub (in[j], in[i]), CLAMP (t, 0.0, 1.0)));
          q.z = h;
          out[m++] = q;
        }
    }
  return m;
}

double
_pl_model_cell_top (const PlScene *s, const PlCell *cell)
{
  if (!cell->has_ceiling && cell->storey + 1 < s->storeys.n)
    return MAX (pl_scene_floor_z (s, cell->storey + 1), pl_scene_ceiling_z (s, cell->storey));
  return pl_scene_ceiling_z (s, cell->storey);
}

void
_pl_model_clip_to_cell (PlModelBuilder *b, const PlVec3 *p, guint n, PlVec3 normal,
                        const guint8 rgba[4], guint cell)
{
  const PlScene *s = b->scene;
  const PlCell *c = &s->cells.v[cell];
  guint k = c->polygon.n;
  if (n + k + 3 > b->clip_cap)
    {
      b->clip_cap = n + k + 3;
      b->clip_a = g_renew (PlVec3, b->clip_a, b->clip_cap);
      b->clip_b = g_renew (PlVec3, b->clip_b, b->clip_cap);
    }
  /* cur is the polygon so far; a clip that changes it writes to the other
   * scratch buffer, one that keeps it whole costs no copy. */
  const PlVec3 *cur = p;
  PlVec3 *buf[2] = { b->clip_a, b->clip_b };
  guint m = n, which = 0;
  for (guint i = 0; i <= k + 1 && m >= 3; i++)
    {
      guint r;
      if (i < k)
        r = clip_edge (cur, m, c->polygon.v[i], c->polygon.v[(i + 1) % k], normal, buf[which]);
      else if (i == k)
        r = clip_z (cur, m, pl_scene_floor_z (s, c->storey), +1, normal, FALSE, buf[which]);
      else
        r = clip_z (cur, m, _pl_model_cell_top (s, c), -1, normal, !c->has_ceiling, buf[which]);
      if (r == CLIP_WHOLE)
        continue;
      m = r;
      cur = buf[which];
      which ^= 1;
    }
  if (m < 3)
    return;
  PlVec3 area = newell (cur, m);
  if (sqrt (pl_vec3_dot (area, area)) / 2 <= MIN_PIECE_AREA)
    return;

  PlModelPiece *piece = PL_ARRAY_PUSH (b->pieces);
  piece->cell = cell;
  piece->first = b->pool.n;
  piece->n = m;
  piece->normal = normal;
  memcpy (piece->rgba, rgba, 4);
  b->pool.v = pl_array_reserve (b->pool.v, &b->pool.cap, b->pool.n + m, sizeof (PlVec3));
  memcpy (&b->pool.v[b->pool.n], cur, m * sizeof *cur);
  b->pool.n += m;
}
