/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool bench --svg DIR: one chart per figure of the paper's §6,
 * drawn with the chart painter (core/draw) as SVG and PNG.
 *
 *  fig7-non-culling     frame rate along the path with no culling, for the
 *                       non-culling speedups alone (software vertex colours,
 *                       shared-vertex indexed meshes, back-face culling) and
 *                       all together, against none of them
 *                       (tool-bench-charts-fig7.c);
 *  fig8-culling         frame rate along the path per culling method (the
 *                       timed tours themselves);
 *  fig10-object-sweep   the paper's random culling-percentage test at object
 *                       level: computation, rendering and frame time against
 *                       the percentage of objects culled
 *                       (tool-bench-charts-sweep.c);
 *  fig11-polygon-sweep  the same at polygon level, after object-level DV;
 *  fig12-sweep-fps      frame rate against both percentages;
 *  time-vs-error        time per frame against excess (drawn / visible
 *                       triangles), one point per method, with the tightness
 *                       knobs as curves.
 *
 * This file runs them in turn (see tool-bench-charts.h for how the extra
 * runs are interleaved) and holds the two charts that need no run of their
 * own. The charts are built from the measured figures by
 * tool-bench-figures.c. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <errno.h>
#include <math.h>
#include <glib/gstdio.h>

#include "tool-bench-charts.h"

gboolean
bench_charts_save (const BenchCharts *c, const PlChart *chart, const char *name)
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
chart_fig8 (const BenchCharts *c)
{
  const BenchCtx *ctx = c->ctx;
  guint n = MAX (ctx->n_frames, 1u), n_curves = 0;
  g_autofree double *x = g_new (double, (gsize) BENCH_N_METHODS * n);
  g_autofree double *fps = g_new (double, (gsize) BENCH_N_METHODS * n);
  BenchCurve curves[BENCH_N_METHODS];
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      if (!ctx->use[m])
        continue;
      double *xm = x + (gsize) n_curves * n, *ym = fps + (gsize) n_curves * n;
      for (guint i = 0; i < ctx->n_frames; i++)
        {
          const BenchFrame *f = &ctx->frames[m][i];
          xm[i] = f->path_frame;
          ym[i] = f->frame_ns > 0 ? 1e9 / f->frame_ns : NAN;
        }
      curves[n_curves++] = (BenchCurve) { bench_method_name (m), ctx->n_frames, xm, ym };
    }
  g_autoptr (PlChart) chart = bench_figure_culling (curves, n_curves);
  return bench_charts_save (c, chart, "fig8-culling");
}

/* ---- run time against error ---- */

static gboolean
chart_error (BenchCharts *c, BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1], const BenchSweepPoint *methods)
{
  const BenchCtx *ctx = c->ctx;
  const char *names[BENCH_N_METHODS];
  cJSON *j = cJSON_AddObjectToObject (c->json, "time_vs_error");
  g_string_append_printf (c->text, "Time against error (%u frames, interleaved): ms per frame, excess triangles\n",
                          c->n_sub);
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      names[m] = ctx->use[m] ? bench_method_name (m) : NULL;
      if (!ctx->use[m])
        continue;
      cJSON *o = cJSON_AddObjectToObject (j, bench_method_name (m));
      cJSON_AddNumberToObject (o, "frame_ms", methods[m].frame_ms);
      if (isfinite (methods[m].excess_triangles))
        cJSON_AddNumberToObject (o, "excess_triangles", methods[m].excess_triangles);
      g_string_append_printf (c->text, "  %-10s %8.3f %9.2f\n", bench_method_name (m), methods[m].frame_ms,
                              methods[m].excess_triangles);
    }
  g_autoptr (PlChart) chart = bench_figure_time_vs_error ((const BenchSweepPoint (*)[BENCH_SWEEP_STEPS + 1]) pts,
                                                          methods, names, BENCH_N_METHODS, PL_CULL_VFC_BOX,
                                                          PL_CULL_VFC_CIRCLE);
  return bench_charts_save (c, chart, "time-vs-error");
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
  BenchCharts c = { ctx, NULL, MIN (ctx->n_frames, (guint) BENCH_CHART_FRAMES), cJSON_CreateObject (),
                    g_string_new (NULL) };
  if (c.n_sub == 0)
    return TRUE;
  c.sub = g_new (guint, c.n_sub);
  for (guint i = 0; i < c.n_sub; i++)
    c.sub[i] = c.n_sub > 1 ? (guint) ((guint64) i * (ctx->n_frames - 1) / (c.n_sub - 1)) : 0;
  cJSON_AddNumberToObject (c.json, "frames", c.n_sub);
  BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1], methods[BENCH_N_METHODS];
  gboolean ok = chart_fig8 (&c) && bench_charts_fig7 (&c) && bench_charts_sweeps (&c, pts, methods)
                && chart_error (&c, pts, methods);
  g_free (c.sub);
  ctx->chart_json = c.json;
  ctx->chart_text = c.text;
  return ok;
}
