/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The plan builder: from rectangular cells and the links between them to
 * the scene's cells, walls, openings, portals and lights.
 *
 * Walls come from the cell boundaries: every maximal piece of a boundary
 * line with the same cell on either side (or a cell and the outside) is one
 * wall, so walls are trimmed at cell corners and their centre lines lie on
 * the shared edges (paper §3). A link on such a piece becomes an opening in
 * its wall and, between two cells, a portal whose segment is the opening's
 * (pl_scene_opening_segment()); an open link replaces the wall by an open
 * portal over the whole piece. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pl-generate-private.h"

/* ---- plan ------------------------------------------------------------- */

void
pl_plan_init (PlPlan *plan)
{
  memset (plan, 0, sizeof *plan);
}

void
pl_plan_clear (PlPlan *plan)
{
  for (guint i = 0; i < plan->cells.n; i++)
    g_free (plan->cells.v[i].name);
  PL_ARRAY_CLEAR (plan->cells);
  PL_ARRAY_CLEAR (plan->links);
  PL_ARRAY_CLEAR (plan->apertures);
  g_clear_pointer (&plan->aperture_start, g_free);
  g_clear_pointer (&plan->inset, g_free);
}

guint
pl_plan_add_cell (PlPlan *plan, const char *name, PlCellKind kind, PlRoomUse use,
                  guint storey, double x0, double y0, double x1, double y1)
{
  PlPlanCell *c = PL_ARRAY_PUSH (plan->cells);
  c->name = g_strdup (name);
  c->kind = kind;
  c->use = use;
  c->storey = storey;
  c->rect.min = pl_vec2 (x0, y0);
  c->rect.max = pl_vec2 (x1, y1);
  c->quota = G_MAXUINT;
  return plan->cells.n - 1;
}

PlPlanLink *
pl_plan_add_link (PlPlan *plan, PlLinkKind kind, guint a, guint b)
{
  PlPlanLink *l = PL_ARRAY_PUSH (plan->links);
  l->kind = kind;
  l->a = a;
  l->b = b;
  return l;
}

void
pl_plan_add_door (PlPlan *plan, guint a, guint b, double lo, double width,
                  gboolean open, gboolean hinge_low, gboolean swing_into_a)
{
  PlPlanLink *l = pl_plan_add_link (plan, PL_LINK_DOOR, a, b);
  l->lo = lo;
  l->width = width;
  l->sill = 0;
  l->head = PL_GEN_DOOR_HEAD;
  l->open = open;
  l->hinge_low = hinge_low;
  l->swing_into_a = swing_into_a;
}

void
pl_plan_add_window (PlPlan *plan, guint a, guint b, PlSide side, double lo, double width,
                    double sill, double head)
{
  PlPlanLink *l = pl_plan_add_link (plan, PL_LINK_WINDOW, a, b);
  l->side = side;
  l->lo = lo;
  l->width = width;
  l->sill = sill;
  l->head = head;
  l->open = TRUE;
}

gboolean
pl_plan_shared_edge (const PlPlan *plan, guint a, guint b, gboolean *horizontal,
                     double *coord, double *lo, double *hi)
{
  const PlBox2 *ra = &plan->cells.v[a].rect, *rb = &plan->cells.v[b].rect;
  if (plan->cells.v[a].storey != plan->cells.v[b].storey)
    return FALSE;
  if (ra->max.y == rb->min.y || ra->min.y == rb->max.y)
    {
      *horizontal = TRUE;
      *coord = ra->max.y == rb->min.y ? ra->max.y : ra->min.y;
      *lo = MAX (ra->min.x, rb->min.x);
      *hi = MIN (ra->max.x, rb->max.x);
      return *hi > *lo;
    }
  if (ra->max.x == rb->min.x || ra->min.x == rb->max.x)
    {
      *horizontal = FALSE;
      *coord = ra->max.x == rb->min.x ? ra->max.x : ra->min.x;
      *lo = MAX (ra->min.y, rb->min.y);
      *hi = MIN (ra->max.y, rb->max.y);
      return *hi > *lo;
    }
  return FALSE;
}

/* One edge of a cell rectangle on a boundary line. Horizontal lines (y = c)
 * have their "positive" side to the north, vertical ones (x = c) to the east. */
typedef struct {
  guint    storey;
  guint    vertical;
  double   c, lo, hi;
  guint    cell;
  gboolean pos;           /* the cell lies on the positive side of the line */
} Edge;

/* A maximal piece of a boundary line with the same cell on either side. */
typedef struct {
  guint  storey;
  guint  vertical;
  double c, lo, hi;
  guint  neg, pos;        /* cells, PL_PLAN_EXTERIOR when outside */
} Boundary;

typedef PL_ARRAY (Boundary) BoundaryArray;

static int
edge_cmp (const void *pa, const void *pb)
{
  const Edge *a = pa, *b = pb;
  if (a->storey != b->storey)
    return a->storey < b->storey ? -1 : 1;
  if (a->vertical != b->vertical)
    return a->vertical < b->vertical ? -1 : 1;
  if (a->c != b->c)
    return a->c < b->c ? -1 : 1;
  if (a->lo != b->lo)
    return a->lo < b->lo ? -1 : 1;
  return a->pos - b->pos;
}

static int
double_cmp (const void *pa, const void *pb)
{
  double a = *(const double *) pa, b = *(const double *) pb;
  return a < b ? -1 : a > b;
}

/* Splits one line's edges (sorted by lo) into boundaries. Edges on one side
 * never overlap because cells tile the plate. */
static void
line_boundaries (const Edge *e, guint n, BoundaryArray *out, double *scratch)
{
  guint m = 0;
  for (guint i = 0; i < n; i++)
    {
      scratch[m++] = e[i].lo;
      scratch[m++] = e[i].hi;
    }
  qsort (scratch, m, sizeof (double), double_cmp);
  guint u = 0;
  for (guint i = 0; i < m; i++)
    if (u == 0 || scratch[i] != scratch[u - 1])
      scratch[u++] = scratch[i];
  guint pn = 0, pp = 0;   /* cursors into the negative and positive edges */
  for (guint k = 0; k + 1 < u; k++)
    {
      double lo = scratch[k], hi = scratch[k + 1];
      guint neg = PL_PLAN_EXTERIOR, pos = PL_PLAN_EXTERIOR;
      while (pn < n && (e[pn].pos || e[pn].hi <= lo))
        pn++;
      while (pp < n && (!e[pp].pos || e[pp].hi <= lo))
        pp++;
      if (pn < n && e[pn].lo <= lo && e[pn].hi >= hi)
        neg = e[pn].cell;
      if (pp < n && e[pp].lo <= lo && e[pp].hi >= hi)
        pos = e[pp].cell;
      if (neg == PL_PLAN_EXTERIOR && pos == PL_PLAN_EXTERIOR)
        continue;
      Boundary *last = out->n ? &out->v[out->n - 1] : NULL;
      if (last && last->storey == e[0].storey && last->vertical == e[0].vertical &&
          last->c == e[0].c && last->hi == lo && last->neg == neg && last->pos == pos)
        {
          last->hi = hi;
          continue;
        }
      Boundary *b = PL_ARRAY_PUSH (*out);
      *b = (Boundary) { e[0].storey, e[0].vertical, e[0].c, lo, hi, neg, pos };
    }
}

static guint64
pair_key (guint a, guint b)
{
  return ((guint64) MIN (a, b) << 32) | MAX (a, b);
}

/* Key of the exterior part of side `side` of cell `cell`. */
static guint64
exterior_key (guint cell, PlSide side)
{
  return ((guint64) cell << 32) | (G_GUINT64_CONSTANT (0xfffffff0) + side);
}

/* The side of cell `cell` that a boundary is on. */
static PlSide
boundary_side (const Boundary *b, guint cell)
{
  if (b->vertical)
    return cell == b->pos ? PL_SIDE_W : PL_SIDE_E;
  return cell == b->pos ? PL_SIDE_S : PL_SIDE_N;
}

typedef struct {
  PlPlan   *plan;
  PlScene  *scene;
  PL_ARRAY (PlAperture) aps;
  guint    *ap_cell;       /* owner cell of each entry of aps */
  guint     ap_cap;
} BuildCtx;

static void
ctx_aperture (BuildCtx *b, guint cell, PlAperture ap)
{
  if (cell == PL_PLAN_EXTERIOR)
    return;
  if (b->aps.n >= b->ap_cap)
    {
      b->ap_cap = MAX (64u, b->ap_cap * 2);
      b->ap_cell = g_renew (guint, b->ap_cell, b->ap_cap);
    }
  b->ap_cell[b->aps.n] = cell;
  PL_ARRAY_APPEND (b->aps, ap);
}

/* Orders a boundary's links by position (then by link order); boundaries
 * carry a handful of links, so insertion sort. */
static void
sort_links (guint *links, guint n, const PlPlanLink *all)
{
  for (guint i = 1; i < n; i++)
    {
      guint x = links[i], j = i;
      while (j > 0 && (all[links[j - 1]].lo > all[x].lo ||
                       (all[links[j - 1]].lo == all[x].lo && links[j - 1] > x)))
        {
          links[j] = links[j - 1];
          j--;
        }
      links[j] = x;
    }
}

/* Emits the wall, openings and portals of one boundary. `links` are the
 * indices of the plan links on it. */
static gboolean
build_boundary (BuildCtx *b, const Boundary *bd, guint *links, guint n_links, GError **error)
{
  PlPlan *plan = b->plan;
  PlScene *s = b->scene;
  gboolean exterior = bd->neg == PL_PLAN_EXTERIOR || bd->pos == PL_PLAN_EXTERIOR;
  PlVec2 a = bd->vertical ? pl_vec2 (bd->c, bd->lo) : pl_vec2 (bd->lo, bd->c);
  PlVec2 e = bd->vertical ? pl_vec2 (bd->c, bd->hi) : pl_vec2 (bd->hi, bd->c);

  for (guint k = 0; k < n_links; k++)
    if (plan->links.v[links[k]].kind == PL_LINK_OPEN)
      {
        if (exterior)
          {
            g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE,
                         "an open boundary must join two cells");
            return FALSE;
          }
        guint portal = pl_scene_add_portal (s, PL_PORTAL_OPEN, bd->neg, bd->pos, a, e, -1);
        for (guint side = 0; side < 2; side++)
          {
            guint cell = side ? bd->pos : bd->neg;
            PlAperture ap = { boundary_side (bd, cell), bd->lo, bd->hi, PL_LINK_OPEN, FALSE, TRUE, 0, portal };
            ctx_aperture (b, cell, ap);
          }
        return TRUE;
      }

  guint storey = bd->storey;
  double height = s->storeys.v[storey].height;
  guint wall = pl_scene_add_wall (s, storey, a, e, exterior ? PL_GEN_EXTERIOR_WALL : PL_GEN_INTERIOR_WALL, height);
  sort_links (links, n_links, plan->links.v);
  double prev_hi = bd->lo;
  for (guint k = 0; k < n_links; k++)
    {
      const PlPlanLink *l = &plan->links.v[links[k]];
      /* Openings keep 0.1 m of wall from each end and from each other. */
      if (l->lo < prev_hi + 0.1 || l->lo + l->width > bd->hi - 0.1 || l->width <= 0 || l->head > height)
        {
          g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE,
                       "an opening at %g (width %g) does not fit on the boundary %g..%g of “%s”",
                       l->lo, l->width, bd->lo, bd->hi, plan->cells.v[l->a].name);
          return FALSE;
        }
      prev_hi = l->lo + l->width;
      PlOpening op = {
        .kind = l->kind == PL_LINK_DOOR ? PL_OPENING_DOOR : PL_OPENING_WINDOW,
        .wall = wall,
        .offset = l->lo - bd->lo,
        .width = l->width,
        .sill = l->sill,
        .head = l->head,
        .open = l->kind == PL_LINK_DOOR ? l->open : TRUE,
        .hinge = l->hinge_low ? PL_HINGE_START : PL_HINGE_END,
        .swing = 1,
      };
      guint swing_cell = l->swing_into_a ? l->a : l->b;
      if (l->kind == PL_LINK_DOOR)
        {
          /* Left of a→b is the north for horizontal walls, the west (the
           * negative side) for vertical ones. */
          gboolean left = bd->vertical ? swing_cell == bd->neg : swing_cell == bd->pos;
          op.swing = left ? 1 : -1;
        }
      guint opening = pl_scene_add_opening (s, &op);
      guint portal = G_MAXUINT;
      if (!exterior)
        {
          PlVec2 pa, pb;
          pl_scene_opening_segment (s, opening, &pa, &pb);
          portal = pl_scene_add_portal (s, l->kind == PL_LINK_DOOR ? PL_PORTAL_DOOR : PL_PORTAL_WINDOW,
                                        bd->neg, bd->pos, pa, pb, (gint) opening);
        }
      for (guint side = 0; side < 2; side++)
        {
          guint cell = side ? bd->pos : bd->neg;
          PlAperture ap = { 0, l->lo, l->lo + l->width, l->kind,
                            l->kind == PL_LINK_DOOR && cell == swing_cell,
                            l->kind == PL_LINK_DOOR, l->sill, portal };
          if (cell == PL_PLAN_EXTERIOR)
            continue;
          ap.side = boundary_side (bd, cell);
          ctx_aperture (b, cell, ap);
        }
    }
  for (guint side = 0; side < 2; side++)
    {
      guint cell = side ? bd->pos : bd->neg;
      if (cell == PL_PLAN_EXTERIOR)
        continue;
      double *inset = &plan->inset[cell][boundary_side (bd, cell)];
      *inset = MAX (*inset, s->walls.v[wall].thickness / 2);
    }
  return TRUE;
}

/* Finds the boundary a link lies on: the unique boundary of the pair, or for
 * exterior links the exterior piece of the side that contains it. */
static gboolean
link_boundary (GHashTable *by_key, const Boundary *bds, const PlPlanLink *l, guint *out)
{
  gboolean ext = l->b == PL_PLAN_EXTERIOR;
  guint64 key = ext ? exterior_key (l->a, l->side) : pair_key (l->a, l->b);
  gpointer v;
  if (!g_hash_table_lookup_extended (by_key, &key, NULL, &v))
    return FALSE;
  /* The value is the first boundary with this key; exterior sides may have
   * several pieces, stored consecutively in boundary order. */
  for (guint i = GPOINTER_TO_UINT (v); ; i++)
    {
      const Boundary *bd = &bds[i];
      guint cell = bd->neg == PL_PLAN_EXTERIOR ? bd->pos : bd->neg;
      gboolean match = ext ? ((bd->neg == PL_PLAN_EXTERIOR || bd->pos == PL_PLAN_EXTERIOR) &&
                              cell == l->a && boundary_side (bd, l->a) == l->side)
                           : pair_key (bd->neg, bd->pos) == key;
      if (!match)
        return FALSE;
      if (l->kind == PL_LINK_OPEN || (l->lo >= bd->lo && l->lo + l->width <= bd->hi))
        {
          *out = i;
          return TRUE;
        }
    }
}

gboolean
pl_plan_build (PlPlan *plan, PlScene *scene, GError **error)
{
  guint nc = plan->cells.n;
  for (guint i = 0; i < nc; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      PlVec2 poly[4] = { c->rect.min, pl_vec2 (c->rect.max.x, c->rect.min.y), c->rect.max,
                         pl_vec2 (c->rect.min.x, c->rect.max.y) };
      pl_scene_add_cell (scene, c->name, c->kind, c->storey, poly, 4);
    }

  Edge *edges = g_new (Edge, (gsize) nc * 4);
  for (guint i = 0; i < nc; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      const PlBox2 *r = &c->rect;
      edges[4 * i + 0] = (Edge) { c->storey, 0, r->min.y, r->min.x, r->max.x, i, TRUE };
      edges[4 * i + 1] = (Edge) { c->storey, 0, r->max.y, r->min.x, r->max.x, i, FALSE };
      edges[4 * i + 2] = (Edge) { c->storey, 1, r->min.x, r->min.y, r->max.y, i, TRUE };
      edges[4 * i + 3] = (Edge) { c->storey, 1, r->max.x, r->min.y, r->max.y, i, FALSE };
    }
  qsort (edges, (gsize) nc * 4, sizeof (Edge), edge_cmp);
  BoundaryArray bds = { 0 };
  double *scratch = g_new (double, (gsize) nc * 8 + 2);
  for (guint i = 0; i < nc * 4;)
    {
      guint j = i + 1;
      while (j < nc * 4 && edges[j].storey == edges[i].storey && edges[j].vertical == edges[i].vertical &&
             edges[j].c == edges[i].c)
        j++;
      line_boundaries (&edges[i], j - i, &bds, scratch);
      i = j;
    }
  g_free (scratch);
  g_free (edges);

  /* Boundaries by cell pair (and exterior side): first index of each key. */
  g_autoptr (GHashTable) by_key = g_hash_table_new_full (g_int64_hash, g_int64_equal, g_free, NULL);
  for (guint i = 0; i < bds.n; i++)
    {
      const Boundary *bd = &bds.v[i];
      guint64 key;
      if (bd->neg == PL_PLAN_EXTERIOR || bd->pos == PL_PLAN_EXTERIOR)
        {
          guint cell = bd->neg == PL_PLAN_EXTERIOR ? bd->pos : bd->neg;
          key = exterior_key (cell, boundary_side (bd, cell));
        }
      else
        key = pair_key (bd->neg, bd->pos);
      if (!g_hash_table_contains (by_key, &key))
        g_hash_table_insert (by_key, g_memdup2 (&key, sizeof key), GUINT_TO_POINTER (i));
    }

  /* Links grouped by boundary (CSR), in link order. */
  guint nl = plan->links.n;
  guint *link_bd = g_new (guint, MAX (nl, 1u));
  guint *start = g_new0 (guint, bds.n + 1);
  gboolean ok = TRUE;
  for (guint k = 0; k < nl && ok; k++)
    {
      const PlPlanLink *l = &plan->links.v[k];
      if (!link_boundary (by_key, bds.v, l, &link_bd[k]))
        {
          g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE,
                       "link %u from “%s” lies on no boundary of that cell", k, plan->cells.v[l->a].name);
          ok = FALSE;
          break;
        }
      start[link_bd[k] + 1]++;
    }
  guint *by_bd = NULL;
  if (ok)
    {
      for (guint i = 0; i < bds.n; i++)
        start[i + 1] += start[i];
      by_bd = g_new (guint, MAX (nl, 1u));
      guint *fill = g_memdup2 (start, (bds.n + 1) * sizeof (guint));
      for (guint k = 0; k < nl; k++)
        by_bd[fill[link_bd[k]]++] = k;
      g_free (fill);
    }

  g_free (plan->inset);
  plan->inset = g_malloc0_n (MAX (nc, 1u), sizeof (double[4]));
  BuildCtx b = { plan, scene, { 0 }, NULL, 0 };
  for (guint i = 0; ok && i < bds.n; i++)
    ok = build_boundary (&b, &bds.v[i], &by_bd[start[i]], start[i + 1] - start[i], error);

  /* Apertures grouped by cell, stable (boundary order within a cell). */
  if (ok)
    {
      g_free (plan->aperture_start);
      plan->aperture_start = g_new0 (guint, nc + 1);
      for (guint k = 0; k < b.aps.n; k++)
        plan->aperture_start[b.ap_cell[k] + 1]++;
      for (guint i = 0; i < nc; i++)
        plan->aperture_start[i + 1] += plan->aperture_start[i];
      PL_ARRAY_CLEAR (plan->apertures);
      plan->apertures.v = g_new (PlAperture, MAX (b.aps.n, 1u));
      plan->apertures.n = plan->apertures.cap = b.aps.n;
      guint *fill = g_memdup2 (plan->aperture_start, (nc + 1) * sizeof (guint));
      for (guint k = 0; k < b.aps.n; k++)
        plan->apertures.v[fill[b.ap_cell[k]]++] = b.aps.v[k];
      g_free (fill);
    }
  g_free (b.ap_cell);
  PL_ARRAY_CLEAR (b.aps);
  g_free (by_bd);
  g_free (start);
  g_free (link_bd);
  PL_ARRAY_CLEAR (bds);
  return ok;
}

void
pl_plan_add_lights (const PlPlan *plan, PlScene *scene)
{
  for (guint i = 0; i < plan->cells.n; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      double w = c->rect.max.x - c->rect.min.x, d = c->rect.max.y - c->rect.min.y;
      /* About one light per 13.5 m^2, laid out on a grid that follows the
       * cell's aspect (a corridor gets a single row). */
      guint n = MAX (1u, (guint) lround (w * d / 13.5));
      guint nx = MAX (1u, (guint) lround (sqrt (n * w / d)));
      guint ny = MAX (1u, (guint) lround ((double) n / nx));
      double z = pl_scene_ceiling_z (scene, c->storey) - 0.05;
      for (guint iy = 0; iy < ny; iy++)
        for (guint ix = 0; ix < nx; ix++)
          pl_scene_add_light (scene, c->storey,
                              pl_vec3 (c->rect.min.x + w * (ix + 0.5) / nx, c->rect.min.y + d * (iy + 0.5) / ny, z),
                              1.0);
    }
}
