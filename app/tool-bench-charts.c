/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool bench --svg DIR: one chart per figure of the paper's §6,
 * drawn with the chart painter (core/draw) as SVG and PNG.
 *
 *  fig7-non-culling     frame rate along the path with no culling, for the
 *                       non-culling speedups alone (software vertex colours,
 *                       shared-vertex indexed meshes, back-face culling) and
 *                       all together, against none of them;
 *  fig8-culling         frame rate along the path per culling method (the
 *                       timed tours themselves);
 *  fig10-object-sweep   the paper's random culling-percentage test at object
 *                       level: computation, rendering and frame time against
 *                       the percentage of objects culled;
 *  fig11-polygon-sweep  the same at polygon level, after object-level DV;
 *  fig12-sweep-fps      frame rate against both percentages;
 *  time-vs-error        time per frame against excess (drawn / visible
 *                       triangles), one point per method, with the tightness
 *                       knobs as curves.
 *
 * Figure 7, the sweeps and the time-vs-error points are extra runs, on at
 * most BENCH_CHART_FRAMES frames spread over the tour's frames, each run
 * interleaved frame by frame (every configuration, percentage or method in
 * turn on one frame, then the next frame), so a change of the shared
 * machine's load weighs on all of them alike and every point of a chart is
 * measured on the same views at the same time.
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

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <glib/gstdio.h>

#include "tool-common.h"
#include "tool-bench-render.h"
#include "pl-chart.h"

#define BENCH_CHART_FRAMES 200
#define BENCH_SWEEP_STEPS  10      /* 0, 10, ..., 100% */
#define BENCH_CHART_W 880
#define BENCH_CHART_H 540

typedef struct {
  BenchCtx *ctx;
  guint    *sub;          /* indices into ctx->views */
  guint     n_sub;
  cJSON    *json;
  GString  *text;
} Charts;

static gboolean
save_chart (const Charts *c, PlChart *chart, const char *name)
{
  g_autoptr (GError) error = NULL;
  g_autofree char *svg = g_strdup_printf ("%s/%s.svg", c->ctx->args->svg_dir, name);
  g_autofree char *png = g_strdup_printf ("%s/%s.png", c->ctx->args->svg_dir, name);
  if (!pl_chart_save_svg (chart, svg, BENCH_CHART_W, BENCH_CHART_H, &error)
      || !pl_chart_save_png (chart, png, BENCH_CHART_W, BENCH_CHART_H, &error))
    {
      g_printerr ("portolan-tool bench: chart %s: %s\n", name, error->message);
      return FALSE;
    }
  return TRUE;
}

/* ---- Figure 8: the timed tours ---- */

static gboolean
chart_fig8 (const Charts *c)
{
  const BenchCtx *ctx = c->ctx;
  g_autoptr (PlChart) chart = pl_chart_new ("Figure 8: frame rate along the path per culling method");
  pl_chart_set_axis (chart, PL_CHART_X, "path frame", PL_CHART_LINEAR);
  pl_chart_set_axis (chart, PL_CHART_Y, "frames per second", PL_CHART_LOG);
  double top = 0;
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      if (!ctx->use[m])
        continue;
      for (guint i = 0; i < ctx->n_frames; i++)
        top = MAX (top, ctx->frames[m][i].frame_ns > 0 ? 1e9 / ctx->frames[m][i].frame_ns : 0);
    }
  /* Head room for the legend (top right) above the curves. */
  pl_chart_set_range (chart, PL_CHART_Y, NAN, top > 0 ? top * 6 : NAN);
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      if (!ctx->use[m])
        continue;
      guint s = pl_chart_add_series (chart, bench_method_name (m), PL_CHART_LINES);
      for (guint i = 0; i < ctx->n_frames; i++)
        {
          const BenchFrame *f = &ctx->frames[m][i];
          pl_chart_add_point (chart, s, f->path_frame, f->frame_ns > 0 ? 1e9 / f->frame_ns : NAN);
        }
    }
  return save_chart (c, chart, "fig8-culling");
}

/* ---- Figure 7: non-culling speedups, method none ---- */

typedef struct {
  const char    *name;
  PlLightingPath lighting;
  PlGeometryMode geometry;
  gboolean       backface;
} Fig7Config;

static const Fig7Config fig7_configs[] = {
  { "no speedup (shader lighting, separate triangles)", PL_LIGHTING_HW, PL_GEOMETRY_SEPARATE, FALSE },
  { "software vertex colours", PL_LIGHTING_SW, PL_GEOMETRY_SEPARATE, FALSE },
  { "indexed meshes (shared vertices)", PL_LIGHTING_HW, PL_GEOMETRY_INDEXED, FALSE },
  { "back-face culling", PL_LIGHTING_HW, PL_GEOMETRY_SEPARATE, TRUE },
  { "all three (software lighting)", PL_LIGHTING_SW, PL_GEOMETRY_INDEXED, TRUE },
  { "indexed + back-face culling (shader lighting)", PL_LIGHTING_HW, PL_GEOMETRY_INDEXED, TRUE },
};

/* The configurations are interleaved frame by frame, so that a change of
 * the machine's load (it is shared) weighs on all of them alike. */
static gboolean
chart_fig7 (Charts *c)
{
  BenchCtx *ctx = c->ctx;
  enum { N = G_N_ELEMENTS (fig7_configs) };
  g_autoptr (PlChart) chart = pl_chart_new ("Figure 7: non-culling speedups along the path (no culling)");
  pl_chart_set_axis (chart, PL_CHART_X, "path frame", PL_CHART_LINEAR);
  pl_chart_set_axis (chart, PL_CHART_Y, "frames per second", PL_CHART_LINEAR);
  pl_chart_set_range (chart, PL_CHART_Y, 0, NAN);
  PlRenderOptions opt[N];
  guint series[N];
  double total_ns[N] = { 0 };
  BenchFrame f;
  for (guint k = 0; k < N; k++)
    {
      opt[k] = ctx->options;
      opt[k].lighting = fig7_configs[k].lighting;
      opt[k].geometry = fig7_configs[k].geometry;
      opt[k].backface_cull = fig7_configs[k].backface;
      series[k] = pl_chart_add_series (chart, fig7_configs[k].name, PL_CHART_LINES);
      /* Warm: the first separate or software frame builds its buffers. */
      pl_renderer_set_options (ctx->renderer, &opt[k]);
      for (guint w = 0; w < 3; w++)
        bench_draw_frame (ctx, c->sub[w * (c->n_sub - 1) / 2], NULL, &f);
    }
  /* The paper's closing comparison (§6: "about 20 frames per second with
   * every speedup against about 1 with none"): DV with the tour's options,
   * in the same interleaved loop, against the first configuration. */
  static const PlCullMethod dv[2] = { PL_CULL_DV_OBJECT, PL_CULL_DV_POLYGON };
  double dv_ns[2] = { 0 };
  PlVisibleSet set;
  pl_visible_set_init (&set, ctx->scene);
  BenchProgress p;
  bench_progress_begin (&p, ctx, "figure 7, non-culling speedups", c->n_sub * (N + 2));
  for (guint i = 0; i < c->n_sub; i++)
    {
      for (guint k = 0; k < N; k++)
        {
          pl_renderer_set_options (ctx->renderer, &opt[k]);
          bench_draw_frame (ctx, c->sub[i], NULL, &f);
          total_ns[k] += (double) f.render_ns;
          pl_chart_add_point (chart, series[k], ctx->path_frames[c->sub[i]], 1e9 / MAX (f.render_ns, 1u));
          bench_progress_step (&p, i * (N + 2) + k + 1);
        }
      pl_renderer_set_options (ctx->renderer, &ctx->options);
      for (guint d = 0; d < 2; d++)
        if (ctx->use[dv[d]])
          {
            guint64 t0 = tool_now_ns ();
            bench_method_set (ctx, dv[d], c->sub[i], &set);
            guint64 cull = tool_now_ns () - t0;
            bench_draw_frame (ctx, c->sub[i], &set, &f);
            dv_ns[d] += (double) (cull + f.render_ns);
          }
      bench_progress_step (&p, (i + 1) * (N + 2));
    }
  bench_progress_end (&p);
  pl_visible_set_clear (&set);
  pl_renderer_set_options (ctx->renderer, &ctx->options);

  cJSON *j = cJSON_AddObjectToObject (c->json, "figure7");
  g_string_append_printf (c->text, "Figure 7 (method none, %u frames): mean fps per configuration\n", c->n_sub);
  for (guint k = 0; k < N; k++)
    {
      double fps = c->n_sub / (total_ns[k] / 1e9), base = c->n_sub / (total_ns[0] / 1e9);
      cJSON_AddNumberToObject (j, fig7_configs[k].name, fps);
      g_string_append_printf (c->text, "  %-50s %7.2f fps  (x%.2f)\n", fig7_configs[k].name, fps, fps / base);
    }
  for (guint d = 0; d < 2; d++)
    if (ctx->use[dv[d]])
      {
        double fps = c->n_sub / (dv_ns[d] / 1e9), base = c->n_sub / (total_ns[0] / 1e9);
        g_autofree char *name = g_strdup_printf ("%s with the tour's options", pl_cull_method_name (dv[d]));
        cJSON_AddNumberToObject (j, name, fps);
        g_string_append_printf (c->text, "  %-50s %7.2f fps  (x%.2f; paper: about 20x with every speedup)\n", name,
                                fps, fps / base);
      }
  return save_chart (c, chart, "fig7-non-culling");
}

/* ---- Figures 10-12: the random culling-percentage sweep ---- */

typedef struct {
  double pct, computation_ms, rendering_ms, frame_ms, fps, excess_triangles;
} SweepPoint;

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
 * time-against-error chart, interleaved frame by frame (see chart_fig7()):
 * every point of that chart is measured on the same frames at the same
 * time. */
static void
sweep_run (Charts *c, SweepScratch *w, SweepPoint pts[2][BENCH_SWEEP_STEPS + 1], SweepPoint *methods)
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
    methods[m] = (SweepPoint) { NAN, NAN, NAN, msums[m][0] / MAX (c->n_sub, 1u) / 1e6, NAN,
                                mexcess_n[m] ? msums[m][1] / mexcess_n[m] : NAN };
  double n = MAX (c->n_sub, 1u);
  for (guint level = 0; level < 2; level++)
    for (guint s = 0; s < S; s++)
      {
        const double *m = sums[level][s];
        pts[level][s] = (SweepPoint) { 100.0 * s / BENCH_SWEEP_STEPS, m[0] / n / 1e6, m[1] / n / 1e6, m[2] / n / 1e6,
                                       m[2] > 0 ? c->n_sub / (m[2] / 1e9) : 0,
                                       excess_n[level][s] ? m[3] / excess_n[level][s] : NAN };
      }
}

static gboolean
chart_sweep_times (const Charts *c, const SweepPoint *pts, gboolean polygon)
{
  g_autoptr (PlChart) chart = pl_chart_new (polygon ? "Figure 11: object-level DV followed by polygon-level DV"
                                                    : "Figure 10: object-level DV");
  pl_chart_set_axis (chart, PL_CHART_X, polygon ? "triangles culled by polygon-level DV (% tested)"
                                                : "objects culled by DV (% tested)", PL_CHART_LINEAR);
  pl_chart_set_axis (chart, PL_CHART_Y, "ms per frame (mean)", PL_CHART_LINEAR);
  pl_chart_set_range (chart, PL_CHART_Y, 0, NAN);
  guint total = pl_chart_add_series (chart, "total frame time", PL_CHART_LINES_POINTS);
  guint rend = pl_chart_add_series (chart, "rendering time", PL_CHART_LINES_POINTS);
  guint comp = pl_chart_add_series (chart, "computation time (culling + renderer CPU)", PL_CHART_LINES_POINTS);
  for (guint s = 0; s <= BENCH_SWEEP_STEPS; s++)
    {
      pl_chart_add_point (chart, total, pts[s].pct, pts[s].frame_ms);
      pl_chart_add_point (chart, rend, pts[s].pct, pts[s].rendering_ms);
      pl_chart_add_point (chart, comp, pts[s].pct, pts[s].computation_ms);
    }
  return save_chart (c, chart, polygon ? "fig11-polygon-sweep" : "fig10-object-sweep");
}

static gboolean
chart_sweeps (Charts *c, SweepPoint pts[2][BENCH_SWEEP_STEPS + 1], SweepPoint *methods)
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
          const SweepPoint *p = &pts[level][s];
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
  if (!chart_sweep_times (c, pts[0], FALSE) || !chart_sweep_times (c, pts[1], TRUE))
    return FALSE;
  g_autoptr (PlChart) chart = pl_chart_new ("Figure 12: frame rate against the culling percentage");
  pl_chart_set_axis (chart, PL_CHART_X, "% of objects (triangles) tested by DV", PL_CHART_LINEAR);
  pl_chart_set_axis (chart, PL_CHART_Y, "frames per second (mean)", PL_CHART_LINEAR);
  pl_chart_set_range (chart, PL_CHART_Y, 0, NAN);
  for (guint level = 0; level < 2; level++)
    {
      guint s = pl_chart_add_series (chart, level ? "polygon-level DV after object-level DV" : "object-level DV",
                                     PL_CHART_LINES_POINTS);
      for (guint k = 0; k <= BENCH_SWEEP_STEPS; k++)
        pl_chart_add_point (chart, s, pts[level][k].pct, pts[level][k].fps);
    }
  return save_chart (c, chart, "fig12-sweep-fps");
}

/* ---- run time against error ---- */

static void
set_color (PlChart *chart, guint series, guint32 hex)
{
  PlRgba c = pl_rgba_from_hex (hex, 1);
  pl_chart_series_set_color (chart, series, &c);
}

static gboolean
chart_error (Charts *c, SweepPoint pts[2][BENCH_SWEEP_STEPS + 1], const SweepPoint *methods)
{
  const BenchCtx *ctx = c->ctx;
  g_autoptr (PlChart) chart = pl_chart_new ("Run time against error (one interleaved run, the same frames)");
  pl_chart_set_axis (chart, PL_CHART_X, "excess: drawn / visible triangles (mean over frames)", PL_CHART_LOG);
  pl_chart_set_axis (chart, PL_CHART_Y, "ms per frame (mean)", PL_CHART_LOG);
  cJSON *j = cJSON_AddObjectToObject (c->json, "time_vs_error");
  g_string_append_printf (c->text, "Time against error (%u frames, interleaved): ms per frame, excess triangles\n",
                          c->n_sub);
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      if (!ctx->use[m])
        continue;
      guint s = pl_chart_add_series (chart, bench_method_name (m), PL_CHART_POINTS);
      pl_chart_add_point (chart, s, methods[m].excess_triangles, methods[m].frame_ms);
      cJSON *o = cJSON_AddObjectToObject (j, bench_method_name (m));
      cJSON_AddNumberToObject (o, "frame_ms", methods[m].frame_ms);
      if (isfinite (methods[m].excess_triangles))
        cJSON_AddNumberToObject (o, "excess_triangles", methods[m].excess_triangles);
      g_string_append_printf (c->text, "  %-10s %8.3f %9.2f\n", bench_method_name (m), methods[m].frame_ms,
                              methods[m].excess_triangles);
    }
  if (ctx->use[PL_CULL_VFC_BOX] && ctx->use[PL_CULL_VFC_CIRCLE])
    {
      guint s = pl_chart_add_series (chart, "knob: box → circle bounds (VFC)", PL_CHART_LINES);
      set_color (chart, s, 0x3d3846);
      pl_chart_add_point (chart, s, methods[PL_CULL_VFC_BOX].excess_triangles, methods[PL_CULL_VFC_BOX].frame_ms);
      pl_chart_add_point (chart, s, methods[PL_CULL_VFC_CIRCLE].excess_triangles,
                          methods[PL_CULL_VFC_CIRCLE].frame_ms);
    }
  static const char *const knob[2] = { "knob: objects tested by DV, 0 → 100%",
                                       "knob: object → polygon level, triangles tested 0 → 100%" };
  static const guint32 knob_color[2] = { 0x77767b, 0xc061cb };
  for (guint level = 0; level < 2; level++)
    {
      guint s = pl_chart_add_series (chart, knob[level], PL_CHART_LINES_POINTS);
      set_color (chart, s, knob_color[level]);
      for (guint k = 0; k <= BENCH_SWEEP_STEPS; k++)
        pl_chart_add_point (chart, s, pts[level][k].excess_triangles, pts[level][k].frame_ms);
    }
  /* Head room for the legend (top right): it would cover `none` otherwise. */
  double x_top = 0, y_top = 0, x_low = G_MAXDOUBLE;
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    if (ctx->use[m] && isfinite (methods[m].excess_triangles))
      {
        x_top = MAX (x_top, methods[m].excess_triangles), y_top = MAX (y_top, methods[m].frame_ms);
        x_low = MIN (x_low, methods[m].excess_triangles);
      }
  for (guint level = 0; level < 2; level++)
    for (guint k = 0; k <= BENCH_SWEEP_STEPS; k++)
      if (isfinite (pts[level][k].excess_triangles))
        x_top = MAX (x_top, pts[level][k].excess_triangles), y_top = MAX (y_top, pts[level][k].frame_ms);
  /* ... and room left of the oracle, which sits at excess 1. */
  if (x_top > 0)
    pl_chart_set_range (chart, PL_CHART_X, x_low > 0 && x_low < G_MAXDOUBLE ? x_low / 2 : NAN, x_top * 4);
  if (y_top > 0)
    pl_chart_set_range (chart, PL_CHART_Y, NAN, y_top * 12);
  return save_chart (c, chart, "time-vs-error");
}

gboolean
bench_write_charts (BenchCtx *ctx)
{
  const char *dir = ctx->args->svg_dir;
  if (g_mkdir_with_parents (dir, 0755) != 0)
    {
      g_printerr ("portolan-tool bench: cannot create %s: %s\n", dir, g_strerror (errno));
      return FALSE;
    }
  Charts c = { ctx, NULL, MIN (ctx->n_frames, (guint) BENCH_CHART_FRAMES), cJSON_CreateObject (), g_string_new (NULL) };
  if (c.n_sub == 0)
    return TRUE;
  c.sub = g_new (guint, c.n_sub);
  for (guint i = 0; i < c.n_sub; i++)
    c.sub[i] = c.n_sub > 1 ? (guint) ((guint64) i * (ctx->n_frames - 1) / (c.n_sub - 1)) : 0;
  cJSON_AddNumberToObject (c.json, "frames", c.n_sub);
  SweepPoint pts[2][BENCH_SWEEP_STEPS + 1], methods[BENCH_N_METHODS];
  gboolean ok = chart_fig8 (&c) && chart_fig7 (&c) && chart_sweeps (&c, pts, methods)
                && chart_error (&c, pts, methods);
  g_free (c.sub);
  ctx->chart_json = c.json;
  ctx->chart_text = c.text;
  return ok;
}
