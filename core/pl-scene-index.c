/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-scene-index"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pl-scene-index.h"
#include "pl-geom.h"

/* One storey's buckets: cells of bucket k are items[start[k] .. start[k+1]),
 * ascending. */
typedef struct {
  PlBox2  bounds;
  guint   nx, ny;
  double  bw, bh;         /* bucket size */
  guint  *start;
  guint  *items;
} StoreyGrid;

struct _PlCellIndex {
  const PlScene *scene;
  guint       n_storeys;
  StoreyGrid *grids;
  guint      *stamp;      /* per cell: last query that listed it */
  guint       stamp_now;
  PL_ARRAY (guint) out;
};

static void
bucket_range (const StoreyGrid *g, const PlBox2 *box, guint *x0, guint *y0, guint *x1, guint *y1)
{
  double fx0 = floor ((box->min.x - g->bounds.min.x) / g->bw);
  double fy0 = floor ((box->min.y - g->bounds.min.y) / g->bh);
  double fx1 = floor ((box->max.x - g->bounds.min.x) / g->bw);
  double fy1 = floor ((box->max.y - g->bounds.min.y) / g->bh);
  *x0 = (guint) CLAMP (fx0, 0.0, (double) (g->nx - 1));
  *y0 = (guint) CLAMP (fy0, 0.0, (double) (g->ny - 1));
  *x1 = (guint) CLAMP (fx1, 0.0, (double) (g->nx - 1));
  *y1 = (guint) CLAMP (fy1, 0.0, (double) (g->ny - 1));
}

/* Buckets about the size of an average cell, at most about four per cell, so
 * a cell touches a few buckets and a bucket holds a few cells. */
static void
grid_build (StoreyGrid *g, const PlScene *s, guint storey)
{
  guint n = 0;
  double area = 0;
  g->bounds = pl_box2_empty ();
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      if (c->storey != storey || c->bounds.min.x > c->bounds.max.x)
        continue;
      n++;
      pl_box2_add (&g->bounds, c->bounds.min);
      pl_box2_add (&g->bounds, c->bounds.max);
      area += (c->bounds.max.x - c->bounds.min.x) * (c->bounds.max.y - c->bounds.min.y);
    }
  if (n == 0)
    {
      g->bounds = (PlBox2) { { 0, 0 }, { 1, 1 } };
      area = 1;
    }
  double w = MAX (g->bounds.max.x - g->bounds.min.x, 1e-9);
  double h = MAX (g->bounds.max.y - g->bounds.min.y, 1e-9);
  double side = sqrt (MAX (area, 1e-18) / MAX (n, 1u));
  g->nx = (guint) CLAMP (ceil (w / side), 1.0, 4096.0);
  g->ny = (guint) CLAMP (ceil (h / side), 1.0, 4096.0);
  g->bw = w / g->nx;
  g->bh = h / g->ny;
  guint nb = g->nx * g->ny;
  g->start = g_new0 (guint, nb + 1);
  for (int pass = 0; pass < 2; pass++)
    {
      guint *fill = pass ? g_memdup2 (g->start, (nb + 1) * sizeof (guint)) : NULL;
      for (guint i = 0; i < s->cells.n; i++)
        {
          const PlCell *c = &s->cells.v[i];
          if (c->storey != storey || c->bounds.min.x > c->bounds.max.x)
            continue;
          guint x0, y0, x1, y1;
          bucket_range (g, &c->bounds, &x0, &y0, &x1, &y1);
          for (guint y = y0; y <= y1; y++)
            for (guint x = x0; x <= x1; x++)
              {
                if (pass == 0)
                  g->start[y * g->nx + x + 1]++;
                else
                  g->items[fill[y * g->nx + x]++] = i;
              }
        }
      if (pass == 0)
        {
          for (guint k = 0; k < nb; k++)
            g->start[k + 1] += g->start[k];
          g->items = g_new (guint, MAX (g->start[nb], 1u));
        }
      g_free (fill);
    }
}

PlCellIndex *
pl_cell_index_new (const PlScene *s)
{
  PlCellIndex *idx = g_new0 (PlCellIndex, 1);
  idx->scene = s;
  idx->n_storeys = s->storeys.n;
  for (guint i = 0; i < s->cells.n; i++)
    idx->n_storeys = MAX (idx->n_storeys, s->cells.v[i].storey + 1);
  idx->grids = g_new0 (StoreyGrid, MAX (idx->n_storeys, 1u));
  for (guint st = 0; st < idx->n_storeys; st++)
    grid_build (&idx->grids[st], s, st);
  idx->stamp = g_new0 (guint, MAX (s->cells.n, 1u));
  return idx;
}

void
pl_cell_index_free (PlCellIndex *idx)
{
  if (idx == NULL)
    return;
  for (guint st = 0; st < idx->n_storeys; st++)
    {
      g_free (idx->grids[st].start);
      g_free (idx->grids[st].items);
    }
  g_free (idx->grids);
  g_free (idx->stamp);
  PL_ARRAY_CLEAR (idx->out);
  g_free (idx);
}

static int
uint_cmp (const void *pa, const void *pb)
{
  guint a = *(const guint *) pa, b = *(const guint *) pb;
  return a < b ? -1 : a > b;
}

guint
pl_cell_index_query (PlCellIndex *idx, guint storey, const PlBox2 *box, const guint **cells)
{
  idx->out.n = 0;
  *cells = idx->out.v;
  if (storey >= idx->n_storeys)
    return 0;
  const StoreyGrid *g = &idx->grids[storey];
  if (box->max.x < g->bounds.min.x || box->min.x > g->bounds.max.x ||
      box->max.y < g->bounds.min.y || box->min.y > g->bounds.max.y)
    return 0;
  if (++idx->stamp_now == 0)
    {
      /* The stamp wrapped: forget every mark. */
      memset (idx->stamp, 0, MAX (idx->scene->cells.n, 1u) * sizeof (guint));
      idx->stamp_now = 1;
    }
  guint x0, y0, x1, y1;
  bucket_range (g, box, &x0, &y0, &x1, &y1);
  for (guint y = y0; y <= y1; y++)
    for (guint x = x0; x <= x1; x++)
      {
        guint k = y * g->nx + x;
        for (guint j = g->start[k]; j < g->start[k + 1]; j++)
          {
            guint c = g->items[j];
            if (idx->stamp[c] == idx->stamp_now)
              continue;
            idx->stamp[c] = idx->stamp_now;
            if (pl_box2_overlaps (&idx->scene->cells.v[c].bounds, box))
              PL_ARRAY_APPEND (idx->out, c);
          }
      }
  qsort (idx->out.v, idx->out.n, sizeof (guint), uint_cmp);
  *cells = idx->out.v;
  return idx->out.n;
}
