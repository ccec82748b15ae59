/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench-figures.c: the benchmark's charts from plain figures (see
 * tool-bench-figures.h); no renderer, no timing. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <math.h>

#include "tool-bench-figures.h"

static void
add_curves (PlChart *chart, const BenchCurve *curves, guint n_curves)
{
  for (guint c = 0; c < n_curves; c++)
    {
      guint s = pl_chart_add_series (chart, curves[c].name, PL_CHART_LINES);
      for (guint i = 0; i < curves[c].n; i++)
        pl_chart_add_point (chart, s, curves[c].x[i], curves[c].y[i]);
    }
}

PlChart *
bench_figure_culling (const BenchCurve *curves, guint n_curves)
{
  PlChart *chart = pl_chart_new ("Figure 8: frame rate along the path per culling method");
  pl_chart_set_axis (chart, PL_CHART_X, "path frame", PL_CHART_LINEAR);
  pl_chart_set_axis (chart, PL_CHART_Y, "frames per second", PL_CHART_LOG);
  double top = 0;
  for (guint c = 0; c < n_curves; c++)
    for (guint i = 0; i < curves[c].n; i++)
      if (isfinite (curves[c].y[i]))
        top = MAX (top, curves[c].y[i]);
  /* Head room for the legend (top right) above the curves. */
  pl_chart_set_range (chart, PL_CHART_Y, NAN, top > 0 ? top * 6 : NAN);
  add_curves (chart, curves, n_curves);
  return chart;
}

PlChart *
bench_figure_non_culling (const BenchCurve *curves, guint n_curves)
{
  PlChart *chart = pl_chart_new ("Figure 7: non-culling speedups along the path (no culling)");
  pl_chart_set_axis (chart, PL_CHART_X, "path frame", PL_CHART_LINEAR);
  pl_chart_set_axis (chart, PL_CHART_Y, "frames per second", PL_CHART_LINEAR);
  pl_chart_set_range (chart, PL_CHART_Y, 0, NAN);
  add_curves (chart, curves, n_curves);
  return chart;
}

PlChart *
bench_figure_sweep_times (const BenchSweepPoint pts[BENCH_SWEEP_STEPS + 1], gboolean polygon)
{
  PlChart *chart = pl_chart_new (polygon ? "Figure 11: object-level DV followed by polygon-level DV"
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
  return chart;
}

PlChart *
bench_figure_sweep_fps (const BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1])
{
  PlChart *chart = pl_chart_new ("Figure 12: frame rate against the culling percentage");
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
  return chart;
}

static void
set_color (PlChart *chart, guint series, guint32 hex)
{
  PlRgba c = pl_rgba_from_hex (hex, 1);
  pl_chart_series_set_color (chart, series, &c);
}

PlChart *
bench_figure_time_vs_error (const BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1], const BenchSweepPoint *methods,
                            const char *const *names, guint n_methods, int box, int circle)
{
  PlChart *chart = pl_chart_new ("Run time against error (one interleaved run, the same frames)");
  pl_chart_set_axis (chart, PL_CHART_X, "excess: drawn / visible triangles (mean over frames)", PL_CHART_LOG);
  pl_chart_set_axis (chart, PL_CHART_Y, "ms per frame (mean)", PL_CHART_LOG);
  for (guint m = 0; m < n_methods; m++)
    if (names[m] != NULL)
      {
        guint s = pl_chart_add_series (chart, names[m], PL_CHART_POINTS);
        pl_chart_add_point (chart, s, methods[m].excess_triangles, methods[m].frame_ms);
      }
  if (box >= 0 && circle >= 0 && (guint) box < n_methods && (guint) circle < n_methods && names[box] != NULL &&
      names[circle] != NULL)
    {
      guint s = pl_chart_add_series (chart, "knob: box → circle bounds (VFC)", PL_CHART_LINES);
      set_color (chart, s, 0x3d3846);
      pl_chart_add_point (chart, s, methods[box].excess_triangles, methods[box].frame_ms);
      pl_chart_add_point (chart, s, methods[circle].excess_triangles, methods[circle].frame_ms);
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
  for (guint m = 0; m < n_methods; m++)
    if (names[m] != NULL && isfinite (methods[m].excess_triangles))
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
  return chart;
}
