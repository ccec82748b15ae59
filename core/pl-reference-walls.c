/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-reference-walls.c: the occluders of each storey for the 2D reference
 * (see pl-reference.h): wall solids cut by their openings, closed doors as
 * slabs, stair footprints, all split at their crossings so that the sweep
 * (pl-reference-sweep.c) never sees two segments cross inside an interval. */
#define G_LOG_DOMAIN "pl-reference"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-reference-private.h"
#include "pl-geom.h"

#define LEAF_HALF 0.02          /* half the door leaf's thickness (pl-model.c) */

/* ---- occluders ---- */

static void
add_seg (RefStorey *st, PlVec2 a, PlVec2 b, guint8 kind, guint tag)
{
  if (a.x == b.x && a.y == b.y)
    return;
  RefSeg *s = PL_ARRAY_PUSH (st->segs);
  s->a = a, s->b = b, s->kind = kind, s->tag = tag;
}

/* Solid rectangle [u0, u1] x [-v, v] of a wall frame, as four CCW edges. */
static void
add_rect (RefStorey *st, PlVec2 o, PlVec2 d, PlVec2 n, double u0, double u1, double v)
{
  PlVec2 p[4];
  const double uu[4] = { u0, u1, u1, u0 }, vv[4] = { -v, -v, v, v };
  for (int k = 0; k < 4; k++)
    p[k] = pl_vec2 (o.x + d.x * uu[k] + n.x * vv[k], o.y + d.y * uu[k] + n.y * vv[k]);
  if (v > 0)
    {
      RefRect *r = PL_ARRAY_PUSH (st->rects);
      memcpy (r->p, p, sizeof p);
      for (int k = 0; k < 4; k++)
        add_seg (st, p[k], p[(k + 1) % 4], REF_SEG_OCCLUDER, st->rects.n);
    }
  else
    {
      /* No thickness: a two-sided segment. */
      add_seg (st, p[0], p[1], REF_SEG_OCCLUDER, 0);
      add_seg (st, p[1], p[0], REF_SEG_OCCLUDER, 0);
    }
}

static int
cmp_opening_offset (gconstpointer a, gconstpointer b, gpointer data)
{
  const PlScene *s = data;
  double x = s->openings.v[*(const guint *) a].offset, y = s->openings.v[*(const guint *) b].offset;
  return x < y ? -1 : x > y;
}

static void
add_wall (PlReference *ref, guint w, const guint *ops, guint n_ops)
{
  const PlScene *s = ref->scene;
  const PlWall *wall = &s->walls.v[w];
  if (wall->storey >= ref->n_storeys)
    return;
  RefStorey *st = &ref->storeys[wall->storey];
  PlVec2 d = pl_vec2_sub (wall->b, wall->a);
  double len = sqrt (pl_vec2_dot (d, d));
  if (!(len > 0))
    return;
  d = pl_vec2_scale (d, 1.0 / len);
  PlVec2 n = pl_vec2 (-d.y, d.x);
  double t2 = MAX (wall->thickness, 0) / 2, h = wall->height;
  double cur = 0;
  for (guint k = 0; k < n_ops; k++)
    {
      const PlOpening *op = &s->openings.v[ops[k]];
      double u0 = CLAMP (op->offset, cur, len), u1 = CLAMP (op->offset + op->width, u0, len);
      double sill = CLAMP (op->sill, 0, h), head = CLAMP (op->head, sill, h);
      if (u1 <= u0 || head <= sill)
        continue;               /* the model builds no hole: solid */
      if (u0 > cur)
        add_rect (st, wall->a, d, n, cur, u0, t2);
      if (op->kind == PL_OPENING_DOOR && !op->open)
        add_rect (st, wall->a, d, n, u0, u1, MIN (LEAF_HALF, t2));
      cur = u1;
    }
  if (cur < len)
    add_rect (st, wall->a, d, n, cur, len, t2);
}

/* Splits every segment of a storey at its proper crossings with the others.
 * Crossings are found through a uniform grid of buckets over the storey. */
static void
split_storey (RefStorey *st)
{
  guint n = st->segs.n;
  if (n < 2)
    return;
  PlBox2 all = pl_box2_empty ();
  for (guint i = 0; i < n; i++)
    {
      pl_box2_add (&all, st->segs.v[i].a);
      pl_box2_add (&all, st->segs.v[i].b);
    }
  guint side = CLAMP ((guint) sqrt (n / 2.0), 1u, 512u);
  double sx = side / MAX (all.max.x - all.min.x, 1e-300), sy = side / MAX (all.max.y - all.min.y, 1e-300);
  /* Bucket lists: count, then fill. */
  guint *count = g_new0 (guint, side * side + 1);
  guint *b0 = g_new (guint, 4 * n);
#define BX(val) MIN ((guint) MAX (((val) - all.min.x) * sx, 0.0), side - 1)
#define BY(val) MIN ((guint) MAX (((val) - all.min.y) * sy, 0.0), side - 1)
  for (guint i = 0; i < n; i++)
    {
      const RefSeg *s = &st->segs.v[i];
      b0[4 * i + 0] = BX (MIN (s->a.x, s->b.x)), b0[4 * i + 1] = BX (MAX (s->a.x, s->b.x));
      b0[4 * i + 2] = BY (MIN (s->a.y, s->b.y)), b0[4 * i + 3] = BY (MAX (s->a.y, s->b.y));
      for (guint y = b0[4 * i + 2]; y <= b0[4 * i + 3]; y++)
        for (guint x = b0[4 * i + 0]; x <= b0[4 * i + 1]; x++)
          count[y * side + x + 1]++;
    }
  for (guint k = 0; k < side * side; k++)
    count[k + 1] += count[k];
  guint *fill = g_memdup2 (count, (side * side + 1) * sizeof (guint));
  guint *items = g_new (guint, count[side * side] + 1);
  for (guint i = 0; i < n; i++)
    for (guint y = b0[4 * i + 2]; y <= b0[4 * i + 3]; y++)
      for (guint x = b0[4 * i + 0]; x <= b0[4 * i + 1]; x++)
        items[fill[y * side + x]++] = i;

  /* Split points per segment: (segment, parameter, point). */
  typedef struct { guint seg; double t; PlVec2 p; } Split;
  PL_ARRAY (Split) splits = { 0 };
  for (guint k = 0; k < side * side; k++)
    for (guint i1 = count[k]; i1 < count[k + 1]; i1++)
      for (guint i2 = i1 + 1; i2 < count[k + 1]; i2++)
        {
          guint i = items[i1], j = items[i2];
          const RefSeg *s = &st->segs.v[i], *t = &st->segs.v[j];
          /* Report each pair once: in the first bucket both share. */
          guint bx = MAX (b0[4 * i], b0[4 * j]), by = MAX (b0[4 * i + 2], b0[4 * j + 2]);
          if (by * side + bx != k)
            continue;
          int o1 = pl_orient2d (s->a, s->b, t->a), o2 = pl_orient2d (s->a, s->b, t->b);
          if (o1 * o2 >= 0)
            continue;
          int o3 = pl_orient2d (t->a, t->b, s->a), o4 = pl_orient2d (t->a, t->b, s->b);
          if (o3 * o4 >= 0)
            continue;
          PlVec2 ds = pl_vec2_sub (s->b, s->a), dt = pl_vec2_sub (t->b, t->a);
          double u = pl_vec2_cross (pl_vec2_sub (t->a, s->a), dt) / pl_vec2_cross (ds, dt);
          u = CLAMP (u, 0.0, 1.0);
          PlVec2 p = pl_vec2_lerp (s->a, s->b, u);
          double v = pl_vec2_dot (pl_vec2_sub (p, t->a), dt) / pl_vec2_dot (dt, dt);
          Split *sp = PL_ARRAY_PUSH (splits);
          sp->seg = i, sp->t = u, sp->p = p;
          sp = PL_ARRAY_PUSH (splits);
          sp->seg = j, sp->t = CLAMP (v, 0.0, 1.0), sp->p = p;
        }
#undef BX
#undef BY
  g_free (count);
  g_free (fill);
  g_free (items);
  g_free (b0);
  if (splits.n == 0)
    {
      PL_ARRAY_CLEAR (splits);
      return;
    }
  /* Group by segment (insertion into per-segment lists via sorting). */
  guint *start = g_new0 (guint, n + 1);
  for (guint k = 0; k < splits.n; k++)
    start[splits.v[k].seg + 1]++;
  for (guint i = 0; i < n; i++)
    start[i + 1] += start[i];
  Split *by = g_new (Split, splits.n);
  guint *pos = g_memdup2 (start, (n + 1) * sizeof (guint));
  for (guint k = 0; k < splits.n; k++)
    by[pos[splits.v[k].seg]++] = splits.v[k];
  RefStorey out = { 0 };
  for (guint i = 0; i < n; i++)
    {
      RefSeg s = st->segs.v[i];
      Split *list = by + start[i];
      guint m = start[i + 1] - start[i];
      /* Few splits per segment: insertion sort by parameter. */
      for (guint a = 1; a < m; a++)
        for (guint b = a; b > 0 && list[b].t < list[b - 1].t; b--)
          {
            Split tmp = list[b];
            list[b] = list[b - 1];
            list[b - 1] = tmp;
          }
      PlVec2 prev = s.a;
      for (guint a = 0; a < m; a++)
        {
          add_seg (&out, prev, list[a].p, s.kind, s.tag);
          prev = list[a].p;
        }
      add_seg (&out, prev, s.b, s.kind, s.tag);
    }
  PL_ARRAY_CLEAR (st->segs);
  st->segs = out.segs;
  g_free (start);
  g_free (pos);
  g_free (by);
  PL_ARRAY_CLEAR (splits);
}

void
_pl_reference_free_storeys (PlReference *ref)
{
  for (guint i = 0; i < ref->n_storeys; i++)
    {
      PL_ARRAY_CLEAR (ref->storeys[i].segs);
      PL_ARRAY_CLEAR (ref->storeys[i].rects);
    }
  g_clear_pointer (&ref->storeys, g_free);
  ref->n_storeys = 0;
}

void
_pl_reference_prepare (PlReference *ref)
{
  const PlScene *s = ref->scene;
  if (ref->ready && ref->revision == s->revision)
    return;
  _pl_reference_free_storeys (ref);
  ref->n_storeys = s->storeys.n;
  ref->storeys = g_new0 (RefStorey, MAX (ref->n_storeys, 1u));

  double m = 1;
  ref->bounds = pl_box2_empty ();
  for (guint i = 0; i < s->cells.n; i++)
    for (guint k = 0; k < s->cells.v[i].polygon.n; k++)
      {
        PlVec2 p = s->cells.v[i].polygon.v[k];
        pl_box2_add (&ref->bounds, p);
        m = MAX (m, MAX (fabs (p.x), fabs (p.y)));
      }
  for (guint i = 0; i < s->walls.n; i++)
    {
      pl_box2_add (&ref->bounds, s->walls.v[i].a);
      pl_box2_add (&ref->bounds, s->walls.v[i].b);
      m = MAX (m, MAX (MAX (fabs (s->walls.v[i].a.x), fabs (s->walls.v[i].a.y)),
                       MAX (fabs (s->walls.v[i].b.x), fabs (s->walls.v[i].b.y))));
    }
  ref->eps_geom = 1e-9 * m;
  ref->eps_tri = ref->eps_geom + ldexp (m, -22);

  /* Openings grouped per wall, sorted by offset. */
  guint *start = g_new0 (guint, s->walls.n + 1);
  for (guint i = 0; i < s->openings.n; i++)
    if (s->openings.v[i].wall < s->walls.n)
      start[s->openings.v[i].wall + 1]++;
  for (guint i = 0; i < s->walls.n; i++)
    start[i + 1] += start[i];
  guint *pos = g_memdup2 (start, (s->walls.n + 1) * sizeof (guint));
  guint *ops = g_new (guint, MAX (s->openings.n, 1u));
  for (guint i = 0; i < s->openings.n; i++)
    if (s->openings.v[i].wall < s->walls.n)
      ops[pos[s->openings.v[i].wall]++] = i;
  for (guint w = 0; w < s->walls.n; w++)
    {
      g_qsort_with_data (ops + start[w], start[w + 1] - start[w], sizeof (guint),
                         cmp_opening_offset, (gpointer) s);
      add_wall (ref, w, ops + start[w], start[w + 1] - start[w]);
    }
  g_free (start);
  g_free (pos);
  g_free (ops);

  for (guint p = 0; p < s->portals.n; p++)
    {
      const PlPortal *po = &s->portals.v[p];
      if (po->kind != PL_PORTAL_STAIR || po->cell[0] >= s->cells.n || po->cell[1] >= s->cells.n)
        continue;
      for (guint k = 0; k < 2; k++)
        {
          const PlCell *c = &s->cells.v[po->cell[k]];
          if (c->storey >= ref->n_storeys)
            continue;
          for (guint j = 0; j < c->polygon.n; j++)
            add_seg (&ref->storeys[c->storey], c->polygon.v[j], c->polygon.v[(j + 1) % c->polygon.n],
                     REF_SEG_STAIR, 2 * p + k);
        }
    }
  for (guint i = 0; i < ref->n_storeys; i++)
    split_storey (&ref->storeys[i]);
  ref->revision = s->revision;
  ref->ready = TRUE;
}

