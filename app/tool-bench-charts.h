/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench-charts.h: what the chart runs of `portolan-tool bench --svg`
 * share (tool-bench-charts.c: the driver, Figure 8, time against error;
 * tool-bench-charts-fig7.c: the non-culling speedups;
 * tool-bench-charts-sweep.c: the culling-percentage sweep of Figures
 * 10-12 and the methods' points of time against error). The charts
 * themselves are built by tool-bench-figures.c from the figures these runs
 * measure.
 *
 * Figure 7, the sweeps and the time-vs-error points are extra runs, on at
 * most BENCH_CHART_FRAMES frames spread over the tour's frames, each run
 * interleaved frame by frame (every configuration, percentage or method in
 * turn on one frame, then the next frame), so a change of the shared
 * machine's load weighs on all of them alike and every point of a chart is
 * measured on the same views at the same time. */
#pragma once

#include <glib.h>
#include <cjson/cJSON.h>

#include "tool-bench-render.h"
#include "tool-bench-figures.h"

G_BEGIN_DECLS

#define BENCH_CHART_FRAMES 200

/* One --svg run: the frames it measures on and where its figures go. */
typedef struct {
  BenchCtx *ctx;
  guint    *sub;          /* n_sub indices into ctx->views, spread over the tour */
  guint     n_sub;
  cJSON    *json;         /* the figures behind the charts (ctx->chart_json) */
  GString  *text;         /* the same for the text report (ctx->chart_text) */
} BenchCharts;

/* Writes `chart` as NAME.svg and NAME.png into the --svg folder at
 * BENCH_CHART_W × BENCH_CHART_H; FALSE (the error printed) on failure. */
gboolean bench_charts_save   (const BenchCharts *c, const PlChart *chart, const char *name);

/* Figure 7 (tool-bench-charts-fig7.c): the interleaved run of the
 * non-culling configurations with method none, and DV with the tour's
 * options beside them; adds "figure7" to c->json and its lines to c->text.
 * Leaves the renderer on the tour's options. */
gboolean bench_charts_fig7   (BenchCharts *c);

/* Figures 10-12 (tool-bench-charts-sweep.c): the interleaved sweep at both
 * levels and every method's mean frame on the same frames. Fills pts (per
 * level, per percentage) and methods (per method, BENCH_N_METHODS; only
 * frame_ms and excess_triangles), adds "sweep" to c->json and its lines to
 * c->text, and writes the three sweep charts. */
gboolean bench_charts_sweeps (BenchCharts *c, BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1],
                              BenchSweepPoint *methods);

G_END_DECLS
