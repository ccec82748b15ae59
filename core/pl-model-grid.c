/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-model-grid.c: the model builder's uniform grid over 2D boxes (walls,
 * cells), to find the pieces a wall or cell can touch without testing all. */
#define G_LOG_DOMAIN "pl-model"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pl-model-private.h"

/* ---- uniform grid ------------------------------------------------------ */

static guint
grid_index (double x, double lo, double inv, guint n)
{
  double f = floor ((x - lo) * inv);
  return f <= 0 ? 0 : f >= n - 1 ? n - 1 : (guint) f;
}

/* Only finite, non-empty boxes go into a grid (a degenerate cell has none). */
static gboolean
box_usable (const PlBox2 *b)
{
  return isfinite (b->min.x) && isfinite (b->min.y) && isfinite (b->max.x) && isfinite (b->max.y) &&
         b->min.x <= b->max.x && b->min.y <= b->max.y &&
         b->max.x - b->min.x < G_MAXDOUBLE && b->max.y - b->min.y < G_MAXDOUBLE;
}

void
_pl_model_grid_init (PlModelGrid *g, const PlBox2 *boxes, const gboolean *keep, guint n)
{
  memset (g, 0, sizeof *g);
  g->bounds = pl_box2_empty ();
  guint count = 0;
  for (guint i = 0; i < n; i++)
    if ((keep == NULL || keep[i]) && box_usable (&boxes[i]))
      {
        pl_box2_add (&g->bounds, boxes[i].min);
        pl_box2_add (&g->bounds, boxes[i].max);
        count++;
      }
  if (count == 0)
    {
      g->start = g_new0 (guint, 1);
      return;
    }
  /* About one item per bucket, square buckets. */
  double w = MAX (g->bounds.max.x - g->bounds.min.x, 1e-6);
  double h = MAX (g->bounds.max.y - g->bounds.min.y, 1e-6);
  double side = sqrt (w * h / count);
  g->nx = (guint) CLAMP (ceil (w / side), 1.0, 4096.0);
  g->ny = (guint) CLAMP (ceil (h / side), 1.0, 4096.0);
  g->inv_w = g->nx / w;
  g->inv_h = g->ny / h;

  guint nb = g->nx * g->ny;
  g->start = g_new0 (guint, nb + 1);
  for (int pass = 0; pass < 2; pass++)
    {
      for (guint i = 0; i < n; i++)
        {
          if ((keep != NULL && !keep[i]) || !box_usable (&boxes[i]))
            continue;
          guint x0 = grid_index (boxes[i].min.x, g->bounds.min.x, g->inv_w, g->nx);
          guint x1 = grid_index (boxes[i].max.x, g->bounds.min.x, g->inv_w, g->nx);
          guint y0 = grid_index (boxes[i].min.y, g->bounds.min.y, g->inv_h, g->ny);
          guint y1 = grid_index (boxes[i].max.y, g->bounds.min.y, g->inv_h, g->ny);
          for (guint y = y0; y <= y1; y++)
            for (guint x = x0; x <= x1; x++)
              {
                if (pass == 0)
                  g->start[y * g->nx + x + 1]++;
                else
                  g->items[g->start[y * g->nx + x]++] = i;
              }
        }
      if (pass == 0)
        {
          for (guint k = 0; k < nb; k++)
            g->start[k + 1] += g->start[k];
          g->items = g_new (guint, MAX (g->start[nb], 1u));
        }
      else
        {
          /* The fill advanced every start to the next bucket's: shift back. */
          memmove (&g->start[1], &g->start[0], nb * sizeof (guint));
          g->start[0] = 0;
        }
    }
}

void
_pl_model_grid_clear (PlModelGrid *g)
{
  g_clear_pointer (&g->start, g_free);
  g_clear_pointer (&g->items, g_free);
}

static int
cmp_guint (gconstpointer a, gconstpointer b)
{
  guint x = *(const guint *) a, y = *(const guint *) b;
  return x < y ? -1 : x > y;
}

void
_pl_model_grid_query (PlModelBuilder *b, const PlModelGrid *g, guint *stamp, const PlBox2 *box)
{
  guint mark = b->candidates.n;
  if (g->nx == 0 || !pl_box2_overlaps (box, &g->bounds))
    return;
  if (++b->stamp_now == 0)
    b->stamp_now = 1;
  guint x0 = grid_index (box->min.x, g->bounds.min.x, g->inv_w, g->nx);
  guint x1 = grid_index (box->max.x, g->bounds.min.x, g->inv_w, g->nx);
  guint y0 = grid_index (box->min.y, g->bounds.min.y, g->inv_h, g->ny);
  guint y1 = grid_index (box->max.y, g->bounds.min.y, g->inv_h, g->ny);
  for (guint y = y0; y <= y1; y++)
    for (guint x = x0; x <= x1; x++)
      {
        guint k = y * g->nx + x;
        for (guint j = g->start[k]; j < g->start[k + 1]; j++)
          {
            guint item = g->items[j];
            if (stamp[item] == b->stamp_now)
              continue;
            stamp[item] = b->stamp_now;
            PL_ARRAY_APPEND (b->candidates, item);
          }
      }
  guint *v = &b->candidates.v[mark], n = b->candidates.n - mark;
  if (n > 16)
    qsort (v, n, sizeof (guint), cmp_guint);
  else
    for (guint i = 1; i < n; i++)
      {
        guint x = v[i], j = i;
        for (; j > 0 && v[j - 1] > x; j--)
          v[j] = v[j - 1];
        v[j] = x;
      }
}
