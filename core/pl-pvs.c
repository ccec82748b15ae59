/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-pvs.c: the potential visible set of every cell, precomputed in the manner
 * of Teller and Séquin (paper §4.1).
 *
 * From each source cell A a depth-first search walks the portal graph,
 * carrying the sequence of portals crossed. Each portal contributes its left
 * and right endpoints as seen travelling away from A; the search goes on into
 * the next cell only while some line stabs the whole sequence
 * (_pl_stab_feasible, exact). Cell-to-object: an object of a reached cell
 * joins A's set when some line stabbing the sequence also meets its bound.
 *
 * Conservative choices, each making the set larger, never smaller:
 * - every portal is widened by eps at both ends before the test (eps =
 *   1e-9 m + 1e-12 of the largest coordinate), so a sight line that grazes a
 *   jamb within rounding of the scene data counts as passing;
 * - the bound of an object is the convex hull of its bounding box and of a
 *   regular octagon around its bounding circle, both grown by eps: whatever
 *   box or circle test a run-time culler applies, its bound lies inside;
 * - objects of A, and of every cell entered, are tested against lines that
 *   may meet the bound anywhere, even before the last portal;
 * - stair portals are always passable: the stair cell of the other storey
 *   joins the set with all its objects, and the search continues from it
 *   with an empty sequence, as if the stair footprint (which is that cell's
 *   own polygon) were the portal; the stair is not taken back down in the
 *   same sequence.
 * Closed doors block. A cell never appears twice in one sequence (a line
 * crosses a convex cell once), so there is no depth limit to drop anything. */
#define G_LOG_DOMAIN "pl-pvs"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-pvs.h"
#include "pl-pvs-private.h"
#include "pl-geom.h"

struct _PlPvs {
  guint     n_cells, n_objects;
  PlBitset *cells;      /* per source cell: visible cells */
  PlBitset *objects;    /* per source cell: visible objects */
  guint64   ns;
  guint64   revision;
};

#define OCTAGON 8

typedef struct {
  guint cell;
  guint k;              /* next portal of the cell to try */
  guint base;           /* first constraint of the current sequence */
  gboolean pushed;      /* this frame added one (L, R) pair */
  guint hull;           /* its sequence's hulls in Ctx.hulls: H(L) then H(R) */
  guint nhl, nhr;
} Frame;

typedef struct {
  const PlScene *s;
  double    eps;
  PlVec2   *centroid;   /* per cell: a point strictly inside */
  PlVec2   *bound;      /* object bounds, OCTAGON + 4 points each ... */
  guint    *bound_n;    /* ... of which bound_n[o] are the hull */
  PL_ARRAY (PlVec2) L;
  PL_ARRAY (PlVec2) R;
  PL_ARRAY (PlVec2) scratch;
  PL_ARRAY (Frame) stack;
  PL_ARRAY (PlVec2) hulls;  /* a stack: the hulls of every frame's sequence */
  guint8   *on_path;
  guint64   n_sequences, n_rejected, n_object_tests;   /* for the debug log */
} Ctx;

static void
ctx_init (Ctx *c, const PlScene *s)
{
  memset (c, 0, sizeof *c);
  c->s = s;
  double m = 0;
  c->centroid = g_new0 (PlVec2, MAX (s->cells.n, 1u));
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *cell = &s->cells.v[i];
      PlVec2 sum = { 0, 0 };
      for (guint k = 0; k < cell->polygon.n; k++)
        {
          sum = pl_vec2_add (sum, cell->polygon.v[k]);
          m = MAX (m, MAX (fabs (cell->polygon.v[k].x), fabs (cell->polygon.v[k].y)));
        }
      c->centroid[i] = cell->polygon.n ? pl_vec2_scale (sum, 1.0 / cell->polygon.n) : sum;
    }
  c->eps = 1e-9 + 1e-12 * m;

  guint per = OCTAGON + 4;
  c->bound = g_new (PlVec2, MAX (s->objects.n, 1u) * per);
  c->bound_n = g_new0 (guint, MAX (s->objects.n, 1u));
  PlVec2 pts[OCTAGON + 4];
  /* Circumscribed octagon: its inscribed circle has radius r. */
  double grow = 1.0 / cos (G_PI / OCTAGON) * (1 + 1e-9);
  for (guint o = 0; o < s->objects.n; o++)
    {
      const PlObject *ob = &s->objects.v[o];
      double r = (MAX (ob->radius, 0) + c->eps) * grow;
      for (guint k = 0; k < OCTAGON; k++)
        {
          double a = 2 * G_PI * k / OCTAGON;
          pts[k] = pl_vec2 (ob->center.x + r * cos (a), ob->center.y + r * sin (a));
        }
      pts[OCTAGON + 0] = pl_vec2 (ob->box.min.x - c->eps, ob->box.min.y - c->eps);
      pts[OCTAGON + 1] = pl_vec2 (ob->box.max.x + c->eps, ob->box.min.y - c->eps);
      pts[OCTAGON + 2] = pl_vec2 (ob->box.max.x + c->eps, ob->box.max.y + c->eps);
      pts[OCTAGON + 3] = pl_vec2 (ob->box.min.x - c->eps, ob->box.max.y + c->eps);
      PlVec2 hull[2 * (OCTAGON + 4) + 1];
      guint nh = _pl_convex_hull (pts, per, hull);
      memcpy (&c->bound[o * per], hull, MIN (nh, per) * sizeof *hull);
      c->bound_n[o] = MIN (nh, per);
    }
  c->on_path = g_new0 (guint8, MAX (s->cells.n, 1u));
}

static void
ctx_clear (Ctx *c)
{
  g_free (c->centroid);
  g_free (c->bound);
  g_free (c->bound_n);
  g_free (c->on_path);
  PL_ARRAY_CLEAR (c->L);
  PL_ARRAY_CLEAR (c->R);
  PL_ARRAY_CLEAR (c->scratch);
  PL_ARRAY_CLEAR (c->stack);
  PL_ARRAY_CLEAR (c->hulls);
}

/* Left and right endpoints of `portal` for a line travelling from cell `from`
 * into the neighbour, each pushed eps outwards along the portal. */
static void
portal_ends (const Ctx *c, guint portal, guint from, PlVec2 *l, PlVec2 *r)
{
  const PlPortal *p = &c->s->portals.v[portal];
  /* Seen from inside `from`, the left end is the counter-clockwise one. */
  if (pl_orient2d (c->centroid[from], p->a, p->b) > 0)
    *l = p->b, *r = p->a;
  else
    *l = p->a, *r = p->b;
  PlVec2 d = pl_vec2_sub (*l, *r);
  double len = sqrt (pl_vec2_dot (d, d));
  if (len > 0)
    {
      d = pl_vec2_scale (d, c->eps / len);
      *l = pl_vec2_add (*l, d);
      *r = pl_vec2_sub (*r, d);
    }
}

static void
reserve (Ctx *c)
{
  /* Room for the sequence, one extra point per set and the hull scratch. */
  guint need = c->L.n + 2;
  c->L.v = pl_array_reserve (c->L.v, &c->L.cap, need, sizeof (PlVec2));
  c->R.v = pl_array_reserve (c->R.v, &c->R.cap, need, sizeof (PlVec2));
  c->scratch.v = pl_array_reserve (c->scratch.v, &c->scratch.cap, 4 * need + 32, sizeof (PlVec2));
}

static void
add_all_objects (const Ctx *c, guint cell, PlBitset *objects)
{
  const PlCell *cl = &c->s->cells.v[cell];
  for (guint k = 0; k < cl->objects.n; k++)
    if (cl->objects.v[k] < objects->n_bits)
      pl_bitset_set (objects, cl->objects.v[k]);
}

static void
push_frame (Ctx *c, guint cell, guint base, gboolean pushed, guint hull, guint nhl, guint nhr)
{
  Frame *f = PL_ARRAY_PUSH (c->stack);
  f->cell = cell;
  f->k = 0;
  f->base = base;
  f->pushed = pushed;
  f->hull = hull;
  f->nhl = nhl;
  f->nhr = nhr;
  c->on_path[cell] = 1;
}

/* Does some line stabbing the sequence L, R [base, base + n) meet the bound
 * g? First the line the stabbing test found (if it crosses g: yes), then
 * the first and last portals alone (if no line through both meets g: no),
 * and only then the whole exact test. */
static gboolean
object_seen (Ctx *c, guint base, guint n, PlVec2 *hl, guint nhl, PlVec2 *hr, guint nhr,
             const PlVec2 *line, const PlVec2 *g, guint ng)
{
  gboolean left = FALSE, right = FALSE;
  for (guint j = 0; j < ng; j++)
    {
      int o = pl_orient2d (line[0], line[1], g[j]);
      left = left || o >= 0;
      right = right || o <= 0;
    }
  if (left && right)
    return TRUE;
  if (n > 2)
    {
      PlVec2 L2[3] = { c->L.v[base], c->L.v[base + n - 1] }, R2[3] = { c->R.v[base], c->R.v[base + n - 1] };
      if (!_pl_stab_meets_polygon (L2, 2, R2, 2, g, ng, c->scratch.v))
        return FALSE;
    }
  /* Stabbing depends only on the convex hulls of L and R. */
  return _pl_stab_meets_polygon (hl, nhl, hr, nhr, g, ng, c->scratch.v);
}

/* Reserves room for two hulls of up to `need` points each (plus one spare
 * point each, for the object tests) on top of the hull stack; returns the offset. */
static guint
hull_room (Ctx *c, guint need)
{
  guint top = c->stack.n ? c->stack.v[c->stack.n - 1].hull + c->stack.v[c->stack.n - 1].nhl +
                           c->stack.v[c->stack.n - 1].nhr + 2 : 0;
  c->hulls.v = pl_array_reserve (c->hulls.v, &c->hulls.cap, top + 4 * need + 8, sizeof (PlVec2));
  return top;
}

/* The depth-first search from one source cell. Each frame keeps the convex
 * hulls of its sequence's left and right endpoints, so extending the
 * sequence by one portal costs a hull of (hull + 1 point), not of the whole
 * sequence. */
static void
compute_source (Ctx *c, guint src, PlBitset *cells, PlBitset *objects)
{
  const PlScene *s = c->s;
  pl_bitset_set (cells, src);
  add_all_objects (c, src, objects);
  c->L.n = c->R.n = 0;
  c->stack.n = 0;
  push_frame (c, src, 0, FALSE, 0, 0, 0);
  while (c->stack.n > 0)
    {
      Frame *f = &c->stack.v[c->stack.n - 1];
      const PlCell *cell = &s->cells.v[f->cell];
      if (f->k >= cell->portals.n)
        {
          c->on_path[f->cell] = 0;
          if (f->pushed)
            c->L.n--, c->R.n--;
          c->stack.n--;
          continue;
        }
      guint p = cell->portals.v[f->k++];
      const PlPortal *po = &s->portals.v[p];
      guint other = pl_portal_other (po, f->cell);
      if (other >= s->cells.n || other == f->cell || c->on_path[other] || !pl_scene_portal_passable (s, p))
        continue;
      guint from = f->cell, base = f->base;
      if (po->kind == PL_PORTAL_STAIR)
        {
          pl_bitset_set (cells, other);
          add_all_objects (c, other, objects);
          guint top = hull_room (c, 1);
          push_frame (c, other, c->L.n, FALSE, top, 0, 0);
          continue;
        }
      reserve (c);
      PlVec2 l, r;
      portal_ends (c, p, from, &l, &r);
      /* New hulls: the frame's hulls plus the new endpoints. */
      guint fh = f->hull, fnl = f->nhl, fnr = f->nhr;
      guint top = hull_room (c, MAX (fnl, fnr) + 1);
      c->scratch.v = pl_array_reserve (c->scratch.v, &c->scratch.cap, 4 * (fnl + fnr) + 16, sizeof (PlVec2));
      PlVec2 *pts = c->scratch.v;
      memcpy (pts, c->hulls.v + fh, fnl * sizeof (PlVec2));
      pts[fnl] = l;
      PlVec2 *hl = c->hulls.v + top;
      guint nhl = _pl_convex_hull (pts, fnl + 1, hl);
      memcpy (pts, c->hulls.v + fh + fnl + 1, fnr * sizeof (PlVec2));
      pts[fnr] = r;
      PlVec2 *hr = hl + nhl + 1;
      guint nhr = _pl_convex_hull (pts, fnr + 1, hr);
      c->n_sequences++;
      PlVec2 line[2];
      c->scratch.v = pl_array_reserve (c->scratch.v, &c->scratch.cap, 4 * (nhl + nhr) + 16, sizeof (PlVec2));
      if (!_pl_stab_separable_hulls (hl, nhl, hr, nhr, line))
        {
          c->n_rejected++;
          continue;
        }
      c->L.v[c->L.n++] = l;
      c->R.v[c->R.n++] = r;
      guint n = c->L.n - base;
      pl_bitset_set (cells, other);
      const PlCell *oc = &s->cells.v[other];
      for (guint k = 0; k < oc->objects.n; k++)
        {
          guint o = oc->objects.v[k];
          if (o >= objects->n_bits || pl_bitset_get (objects, o))
            continue;
          c->n_object_tests++;
          if (object_seen (c, base, n, hl, nhl, hr, nhr, line, &c->bound[o * (OCTAGON + 4)], c->bound_n[o]))
            pl_bitset_set (objects, o);
        }
      /* Frame layout: H(L) at top, one spare, H(R), one spare. */
      push_frame (c, other, base, TRUE, top, nhl, nhr);
    }
}

PlPvs *
pl_pvs_compute (const PlScene *scene, PlPvsProgress progress, gpointer user_data,
                GCancellable *cancellable, GError **error)
{
  g_return_val_if_fail (scene != NULL, NULL);
  gint64 t0 = g_get_monotonic_time ();
  PlPvs *pvs = g_new0 (PlPvs, 1);
  pvs->n_cells = scene->cells.n;
  pvs->n_objects = scene->objects.n;
  pvs->revision = scene->revision;
  pvs->cells = g_new0 (PlBitset, MAX (pvs->n_cells, 1u));
  pvs->objects = g_new0 (PlBitset, MAX (pvs->n_cells, 1u));
  for (guint i = 0; i < pvs->n_cells; i++)
    {
      pl_bitset_init (&pvs->cells[i], pvs->n_cells);
      pl_bitset_init (&pvs->objects[i], pvs->n_objects);
    }

  Ctx c;
  ctx_init (&c, scene);
  for (guint i = 0; i < pvs->n_cells; i++)
    {
      if (g_cancellable_set_error_if_cancelled (cancellable, error))
        {
          ctx_clear (&c);
          pl_pvs_free (pvs);
          return NULL;
        }
      compute_source (&c, i, &pvs->cells[i], &pvs->objects[i]);
      if (progress)
        progress ((double) (i + 1) / pvs->n_cells, user_data);
    }
  g_debug ("PVS of %u cells: %" G_GUINT64_FORMAT " sequences tested, %" G_GUINT64_FORMAT
           " not stabbable, %" G_GUINT64_FORMAT " object tests", pvs->n_cells, c.n_sequences, c.n_rejected,
           c.n_object_tests);
  ctx_clear (&c);
  pvs->ns = (guint64) (g_get_monotonic_time () - t0) * 1000;
  return pvs;
}

void
pl_pvs_free (PlPvs *pvs)
{
  if (pvs == NULL)
    return;
  for (guint i = 0; i < pvs->n_cells; i++)
    {
      pl_bitset_clear (&pvs->cells[i]);
      pl_bitset_clear (&pvs->objects[i]);
    }
  g_free (pvs->cells);
  g_free (pvs->objects);
  g_free (pvs);
}

const PlBitset *
pl_pvs_cells (const PlPvs *pvs, guint cell)
{
  g_return_val_if_fail (pvs != NULL && cell < pvs->n_cells, NULL);
  return &pvs->cells[cell];
}

const PlBitset *
pl_pvs_objects (const PlPvs *pvs, guint cell)
{
  g_return_val_if_fail (pvs != NULL && cell < pvs->n_cells, NULL);
  return &pvs->objects[cell];
}

gsize
pl_pvs_memory_bytes (const PlPvs *pvs)
{
  gsize n = sizeof *pvs + 2 * (gsize) MAX (pvs->n_cells, 1u) * sizeof (PlBitset);
  for (guint i = 0; i < pvs->n_cells; i++)
    n += pl_bitset_bytes (&pvs->cells[i]) + pl_bitset_bytes (&pvs->objects[i]);
  return n;
}

guint64
pl_pvs_compute_ns (const PlPvs *pvs)
{
  return pvs->ns;
}

guint64
pl_pvs_revision (const PlPvs *pvs)
{
  return pvs->revision;
}

gboolean
pl_pvs_is_stale (const PlPvs *pvs, const PlScene *scene)
{
  return pvs->revision != scene->revision || pvs->n_cells != scene->cells.n ||
         pvs->n_objects != scene->objects.n;
}
