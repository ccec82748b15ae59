/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench-charts-sweep.c: Figures 10-12 of `portolan-tool bench --svg`,
 * the paper's random culling-percentage sweep, and on the same frames each
 * method's mean frame for the time-against-error chart.
 *
 * The sweep, as in the paper: for p = 0, 10, ..., 100%, a random p% of the
 * objects (then of the triangles) is subject to the culling test and the
 * rest goes straight to rendering. The random choice is a permutation drawn
 * once (seed 1), so the tested objects at p are a subset of those at a
 * higher p and the curves are not noise. Our cullers have no "test only
 * these" switch, so the culler runs in full and the untested share is added
 * back; the computation time therefore counts the full test at every p (for
 * DV, microseconds), plus the renderer's CPU work, which follows what is
 * drawn: the paper's computation time also held back-face culling and data
 * traversal. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <math.h>

#include "tool-bench-charts.h"

/* A random permutation's ranks: rank[i] < k selects k of the n items. */
static guint *
random_ranks (guint n, guint32 seed)
{
  guint *order = g_new (guint, MAX (n, 1u)), *rank = g_new (guint, MAX (n, 1u));
  for (guint i = 0; i < n; i++)
    order[i] = i;
  GRand *r = g_rand_new_with_seed (seed);
  for (guint i = n; i > 1; i--)
    {
      guint j = (guint) g_rand_int_range (r, 0, (gint32) i);
      guint t = order[i - 1];
      order[i - 1] = order[j];
      order[j] = t;
    }
  g_rand_free (r);
  for (guint i = 0; i < n; i++)
    rank[order[i]] = i;
  g_free (order);
  return rank;
}

static void
mark_ranges (PlBitset *mark, const PlBitset *which, const PlRange *ranges, guint n)
{
  for (guint i = 0; i < MIN (n, which->n_bits); i++)
    if (pl_bitset_get (which, i))
      for (guint t = ranges[i].first; t < ranges[i].first + ranges[i].count; t++)
        pl_bitset_set (mark, t);
}

/* The triangles a set draws, by the renderer's rules (pl-renderer.h). */
static void
mark_drawn (const PlModel *m, const PlVisibleSet *set, PlBitset *mark)
{
  pl_bitset_reset (mark);
  if (!set->polygon_level)
    {
      mark_ranges (mark, &set->cells, m->cell_tris, m->n_cells);
      mark_ranges (mark, &set->doors, m->door_tris, m->n_openings);
    }
  mark_ranges (mark, &set->objects, m->object_tris, m->n_objects);
  for (guint i = 0; i < set->polygons.n; i++)
    if (set->polygons.v[i] < mark->n_bits)
      pl_bitset_set (mark, set->polygons.v[i]);
}

typedef struct {
  PlVisibleSet obj, poly, out, method;
  PlBitset     drawn_obj, drawn_poly;
  guint       *object_rank, *triangle_rank;
} SweepScratch;

/* The set of one sweep frame at `k` tested items; returns the cull time. */
static guint64
sweep_set (BenchCtx *ctx, gboolean polygon, guint k, guint view, SweepScratch *w)
{
  const PlModel *m = ctx->model;
  pl_culler_run (ctx->culler, PL_CULL_DV_OBJECT, &ctx->views[view], &w->obj, NULL);
  if (!polygon)
    {
      /* Objects outside the tested share are drawn untested. */
      PlVisibleSet *o = &w->obj;
      for (guint i = 0; i < m->n_objects; i++)
        if (w->object_rank[i] >= k)
          pl_bitset_set (&o->objects, i);
      return o->stats.ns;
    }
  pl_culler_run (ctx->culler, PL_CULL_DV_POLYGON, &ctx->views[view], &w->poly, NULL);
  mark_drawn (m, &w->obj, &w->drawn_obj);
  mark_drawn (m, &w->poly, &w->drawn_poly);
  PlVisibleSet *o = &w->out;
  pl_visible_set_reset (o);
  o->method = PL_CULL_DV_POLYGON;
  o->polygon_level = TRUE;
  /* A triangle object-level DV draws is kept when it is untested or when
   * the polygon-level test keeps it. */
  for (guint t = pl_bitset_next_set (&w->drawn_obj, 0); t < w->drawn_obj.n_bits;
       t = pl_bitset_next_set (&w->drawn_obj, t + 1))
    if (w->triangle_rank[t] >= k || pl_bitset_get (&w->drawn_poly, t))
      PL_ARRAY_APPEND (o->polygons, t);
  /* dv-polygon does the object-level traversal itself. */
  return w->poly.stats.ns;
}

/* One sweep frame: the set at `k` tested items, drawn; adds to the sums. */
static void
sweep_frame (BenchCtx *ctx, gboolean polygon, guint k, guint v, SweepScratch *w, double sums[4], guint *excess_n)
{
  BenchFrame f;
  const PlVisibleSet *drawn_set = polygon ? &w->out : &w->obj;
  guint64 cull = sweep_set (ctx, polygon, k, v, w);
  bench_draw_frame (ctx, v, drawn_set, &f);
  sums[0] += (double) cull + (double) f.render_cpu_ns;              /* computation */
  sums[1] += (double) f.render_ns - (double) f.render_cpu_ns;       /* rendering */
  sums[2] += (double) cull + (double) f.render_ns;                  /* frame */
  if (ctx->oracle_tris != NULL && ctx->oracle_tris[v].n > 0)
    {
      sums[3] += (double) pl_renderer_count_triangles (ctx->model, drawn_set) / ctx->oracle_tris[v].n;
      (*excess_n)++;
    }
}

/* One frame of a method for the time-against-error chart. */
static void
method_frame (BenchCtx *ctx, guint m, guint v, SweepScratch *w, double sums[2], guint *excess_n)
{
  BenchFrame f;
  bench_method_set (ctx, m, v, &w->method);
  guint64 cull = w->method.stats.ns;
  bench_draw_frame (ctx, v, &w->method, &f);
  sums[0] += (double) cull + (double) f.render_ns;
  if (ctx->oracle_tris != NULL && ctx->oracle_tris[v].n > 0)
    {
      sums[1] += (double) pl_renderer_count_triangles (ctx->model, &w->method) / ctx->oracle_tris[v].n;
      (*excess_n)++;
    }
}

/* Both levels and every percentage, and every method for the
 * time-against-error chart, interleaved frame by frame (see bench_charts_fig7()):
 * every point of that chart is measured on the same frames at the same
 * time. */
static void
sweep_run (BenchCharts *c, SweepScratch *w, BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1], BenchSweepPoint *methods)
{
  BenchCtx *ctx = c->ctx;
  enum { S = BENCH_SWEEP_STEPS + 1 };
  double sums[2][S][4] = { { { 0 } } };
  guint excess_n[2][S] = { { 0 } }, k[2][S];
  for (guint level = 0; level < 2; level++)
    for (guint s = 0; s < S; s++)
      {
        guint n_items = level ? ctx->total_triangles : ctx->model->n_objects;
        k[level][s] = (guint) llround ((double) n_items * s / BENCH_SWEEP_STEPS);
      }
  double warm[4], msums[BENCH_N_METHODS][2] = { { 0 } };
  guint warm_n = 0, mexcess_n[BENCH_N_METHODS] = { 0 };
  for (guint level = 0; level < 2; level++)
    sweep_frame (ctx, level, k[level][0], c->sub[0], w, warm, &warm_n);
  guint per_frame = 2 * S + BENCH_N_METHODS;
  BenchProgress p;
  bench_progress_begin (&p, ctx, "figures 10-12 and time against error", c->n_sub * per_frame);
  for (guint i = 0; i < c->n_sub; i++)
    {
      for (guint level = 0; level < 2; level++)
        for (guint s = 0; s < S; s++)
          {
            sweep_frame (ctx, level, k[level][s], c->sub[i], w, sums[level][s], &excess_n[level][s]);
            bench_progress_step (&p, i * per_frame + level * S + s + 1);
          }
      for (guint m = 0; m < BENCH_N_METHODS; m++)
        if (ctx->use[m])
          method_frame (ctx, m, c->sub[i], w, msums[m], &mexcess_n[m]);
      bench_progress_step (&p, (i + 1) * per_frame);
    }
  bench_progress_end (&p);
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    methods[m] = (BenchSweepPoint) { NAN, NAN, NAN, msums[m][0] / MAX (c->n_sub, 1u) / 1e6, NAN,
                                     mexcess_n[m] ? msums[m][1] / mexcess_n[m] : NAN };
  double n = MAX (c->n_sub, 1u);
  for (guint level = 0; level < 2; level++)
    for (guint s = 0; s < S; s++)
      {
        const double *m = sums[level][s];
        pts[level][s] = (BenchSweepPoint) { 100.0 * s / BENCH_SWEEP_STEPS, m[0] / n / 1e6, m[1] / n / 1e6,
                                            m[2] / n / 1e6, m[2] > 0 ? c->n_sub / (m[2] / 1e9) : 0,
                                            excess_n[level][s] ? m[3] / excess_n[level][s] : NAN };
      }
}

gboolean
bench_charts_sweeps (BenchCharts *c, BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1], BenchSweepPoint *methods)
{
  BenchCtx *ctx = c->ctx;
  SweepScratch w = { 0 };
  pl_visible_set_init (&w.obj, ctx->scene);
  pl_visible_set_init (&w.poly, ctx->scene);
  pl_visible_set_init (&w.out, ctx->scene);
  pl_visible_set_init (&w.method, ctx->scene);
  pl_bitset_init (&w.drawn_obj, ctx->total_triangles);
  pl_bitset_init (&w.drawn_poly, ctx->total_triangles);
  w.object_rank = random_ranks (ctx->model->n_objects, 1);
  w.triangle_rank = random_ranks (ctx->total_triangles, 1);
  sweep_run (c, &w, pts, methods);
  g_free (w.object_rank);
  g_free (w.triangle_rank);
  pl_bitset_clear (&w.drawn_obj);
  pl_bitset_clear (&w.drawn_poly);
  pl_visible_set_clear (&w.obj);
  pl_visible_set_clear (&w.poly);
  pl_visible_set_clear (&w.out);
  pl_visible_set_clear (&w.method);

  cJSON *j = cJSON_AddObjectToObject (c->json, "sweep");
  for (guint level = 0; level < 2; level++)
    {
      cJSON *a = cJSON_AddArrayToObject (j, level ? "polygon" : "object");
      g_string_append_printf (c->text, "Figure %s sweep (%u frames): %% tested, computation ms, rendering ms, "
                              "frame ms, fps, excess triangles\n", level ? "11 (polygon-level)" : "10 (object-level)",
                              c->n_sub);
      for (guint s = 0; s <= BENCH_SWEEP_STEPS; s++)
        {
          const BenchSweepPoint *p = &pts[level][s];
          cJSON *o = cJSON_CreateObject ();
          cJSON_AddNumberToObject (o, "pct", p->pct);
          cJSON_AddNumberToObject (o, "computation_ms", p->computation_ms);
          cJSON_AddNumberToObject (o, "rendering_ms", p->rendering_ms);
          cJSON_AddNumberToObject (o, "frame_ms", p->frame_ms);
          cJSON_AddNumberToObject (o, "fps", p->fps);
          if (isfinite (p->excess_triangles))
            cJSON_AddNumberToObject (o, "excess_triangles", p->excess_triangles);
          cJSON_AddItemToArray (a, o);
          g_string_append_printf (c->text, "  %5.0f%% %8.3f %8.3f %8.3f %8.1f %8.2f\n", p->pct, p->computation_ms,
                                  p->rendering_ms, p->frame_ms, p->fps, p->excess_triangles);
        }
    }
  g_autoptr (PlChart) objects = bench_figure_sweep_times (pts[0], FALSE);
  g_autoptr (PlChart) polygons = bench_figure_sweep_times (pts[1], TRUE);
  g_autoptr (PlChart) fps = bench_figure_sweep_fps ((const BenchSweepPoint (*)[BENCH_SWEEP_STEPS + 1]) pts);
  return bench_charts_save (c, objects, "fig10-object-sweep") && bench_charts_save (c, polygons, "fig11-polygon-sweep")
         && bench_charts_save (c, fps, "fig12-sweep-fps");
}
