/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench-figures.h: the charts of `portolan-tool bench --svg`, built
 * from plain figures. Measuring them (tool-bench-charts*.c) needs the
 * renderer; drawing them does not, so tests build these charts from fixed
 * data. Each builder returns a new chart (free with pl_chart_free()) whose
 * titles, axes, series, colours and fixed ranges are those of the
 * published figure; the caller saves it at BENCH_CHART_W × BENCH_CHART_H. */
#pragma once

#include <glib.h>

#include "pl-chart.h"

G_BEGIN_DECLS

#define BENCH_CHART_W     880
#define BENCH_CHART_H     540
#define BENCH_SWEEP_STEPS 10      /* 0, 10, ..., 100% */

/* One point of a sweep (Figures 10-12), or one method's mean frame for the
 * time-against-error chart (only frame_ms and excess_triangles are used
 * there). Times in milliseconds per frame; excess_triangles is drawn /
 * visible triangles, NAN when there was no pixel reference. */
typedef struct {
  double pct, computation_ms, rendering_ms, frame_ms, fps, excess_triangles;
} BenchSweepPoint;

/* One curve along the path: n points (x[i], y[i]); a non-finite y is left
 * out of the curve (and breaks it). Arrays are read, not kept. */
typedef struct {
  const char   *name;
  guint         n;
  const double *x, *y;
} BenchCurve;

/* Figure 8: frames per second along the path per culling method, on a
 * logarithmic axis whose top is 6× the highest finite value (room for the
 * legend); automatic when there is none. */
PlChart *bench_figure_culling      (const BenchCurve *curves, guint n_curves);

/* Figure 7: frames per second along the path per non-culling
 * configuration (method none), on a linear axis from 0. */
PlChart *bench_figure_non_culling  (const BenchCurve *curves, guint n_curves);

/* Figure 10 (object level, polygon FALSE) or 11 (polygon level): total
 * frame, rendering and computation time against the percentage tested,
 * from BENCH_SWEEP_STEPS + 1 points. */
PlChart *bench_figure_sweep_times  (const BenchSweepPoint pts[BENCH_SWEEP_STEPS + 1], gboolean polygon);

/* Figure 12: frames per second against the percentage tested, one curve
 * per level (pts[0] object level, pts[1] polygon level). */
PlChart *bench_figure_sweep_fps    (const BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1]);

/* Run time against error: one point per method that ran (names[m] not
 * NULL; methods[m] its mean frame), the box → circle VFC knob when both
 * `box` and `circle` (indices into the arrays, -1: none) ran, and the two
 * sweep knobs from pts. Both axes logarithmic, with head room for the
 * legend: x from half the lowest method excess to 4× the highest excess,
 * y up to 12× the highest frame time (over methods and sweep points with
 * a finite excess); automatic where there is no such value. */
PlChart *bench_figure_time_vs_error (const BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1],
                                     const BenchSweepPoint *methods, const char *const *names, guint n_methods,
                                     int box, int circle);

G_END_DECLS
