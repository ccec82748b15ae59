/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-chart: line and scatter charts written as SVG and PNG. */
#define G_LOG_DOMAIN "test-chart"
#include "config.h"

#include <math.h>
#include <string.h>
#include <glib/gstdio.h>

#include "pl-chart.h"
#include "tool-bench-figures.h"

static char *
tmp_dir (void)
{
  g_autoptr (GError) error = NULL;
  char *dir = g_dir_make_tmp ("pl-chart-XXXXXX", &error);
  g_assert_no_error (error);
  return dir;
}

static PlChart *
sample_chart (void)
{
  PlChart *c = pl_chart_new ("DV cost against building size");
  pl_chart_set_axis (c, PL_CHART_X, "cells", PL_CHART_LOG);
  pl_chart_set_axis (c, PL_CHART_Y, "µs per frame", PL_CHART_LINEAR);
  guint dv = pl_chart_add_series (c, "dv-object", PL_CHART_LINES_POINTS);
  guint pvs = pl_chart_add_series (c, "pvs precompute", PL_CHART_POINTS);
  const double cells[] = { 100, 1000, 10000 };
  const double dv_us[] = { 2.1, 2.4, 2.2 }, pvs_us[] = { 0.5, 6, 40 };
  for (guint i = 0; i < 3; i++)
    {
      pl_chart_add_point (c, dv, cells[i], dv_us[i]);
      pl_chart_add_point (c, pvs, cells[i], pvs_us[i]);
    }
  return c;
}

/* The same layout as the chart's own drawing (hinting is off, so any
 * surface measures the same text). */
static void
layout_of (const PlChart *c, double w, double h, PlChartLayout *l)
{
  cairo_surface_t *s = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t *cr = cairo_create (s);
  pl_chart_layout (c, cr, w, h, l);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
}

/* Every "M x y" that starts a path in the SVG. */
static GArray *
svg_path_starts (const char *svg)
{
  GArray *starts = g_array_new (FALSE, FALSE, sizeof (double) * 2);
  for (const char *p = strstr (svg, " d=\""); p != NULL; p = strstr (p + 1, " d=\""))
    {
      const char *q = p + 4;
      while (*q == ' ')
        q++;
      if (*q != 'M')
        continue;
      char *end;
      double xy[2];
      xy[0] = g_ascii_strtod (q + 1, &end);
      xy[1] = g_ascii_strtod (end, &end);
      g_array_append_vals (starts, xy, 1);
    }
  return starts;
}

static void
test_svg (void)
{
  g_autoptr (PlChart) c = sample_chart ();
  g_autofree char *dir = tmp_dir ();
  g_autofree char *path = g_build_filename (dir, "chart.svg", NULL);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_chart_save_svg (c, path, 640, 400, &error));
  g_assert_no_error (error);
  g_assert_true (g_file_test (path, G_FILE_TEST_IS_REGULAR));
  g_autofree char *svg = NULL;
  g_assert_true (g_file_get_contents (path, &svg, NULL, NULL));
  g_assert_nonnull (strstr (svg, "<svg"));

  /* The dv-object line starts at its first point's place on the plot. */
  PlChartLayout l;
  layout_of (c, 640, 400, &l);
  g_assert_cmpfloat (l.x_min, <=, 100);
  g_assert_cmpfloat (l.x_max, >=, 10000);
  double sx, sy;
  g_assert_true (pl_chart_map (c, &l, 100, 2.1, &sx, &sy));
  g_assert_true (sx >= l.x && sx <= l.x + l.width && sy >= l.y && sy <= l.y + l.height);
  g_autoptr (GArray) starts = svg_path_starts (svg);
  gboolean found = FALSE;
  for (guint i = 0; i < starts->len; i++)
    {
      const double *xy = &g_array_index (starts, double, 2 * i);
      found |= fabs (xy[0] - sx) < 0.05 && fabs (xy[1] - sy) < 0.05;
    }
  g_assert_true (found);
  /* And it is drawn in its colour: the first palette entry, #3584e4. */
  g_assert_nonnull (strstr (svg, "rgb(20.784314%,51.764706%,89.411765%)"));
  g_unlink (path);
  g_rmdir (dir);
}

/* The blue series' pixels are where its points map; an empty region of the
 * plot is background. */
static void
test_png (void)
{
  g_autoptr (PlChart) c = pl_chart_new ("Frame time");
  pl_chart_set_axis (c, PL_CHART_X, "frame", PL_CHART_LINEAR);
  pl_chart_set_axis (c, PL_CHART_Y, "ms", PL_CHART_LINEAR);
  guint s = pl_chart_add_series (c, "flat", PL_CHART_LINES);
  for (int i = 0; i <= 100; i++)
    pl_chart_add_point (c, s, i, 5);
  guint t = pl_chart_add_series (c, "gap", PL_CHART_LINES);
  pl_chart_add_point (c, t, 0, 10);
  pl_chart_add_point (c, t, 50, NAN);   /* breaks the line */
  pl_chart_add_point (c, t, 100, 10);
  pl_chart_set_range (c, PL_CHART_Y, NAN, 12);

  g_autofree char *dir = tmp_dir ();
  g_autofree char *path = g_build_filename (dir, "chart.png", NULL);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_chart_save_png (c, path, 500, 300, &error));
  g_assert_no_error (error);
  cairo_surface_t *img = cairo_image_surface_create_from_png (path);
  g_assert_cmpint (cairo_surface_status (img), ==, CAIRO_STATUS_SUCCESS);
  g_assert_cmpint (cairo_image_surface_get_width (img), ==, 500);
  const guint8 *data = cairo_image_surface_get_data (img);
  int stride = cairo_image_surface_get_stride (img);

  PlChartLayout l;
  layout_of (c, 500, 300, &l);
  g_assert_cmpfloat (l.y_max, ==, 12);
  g_assert_cmpfloat (l.y_min, ==, 0);
  double sx, sy;
  /* On the flat line at x = 30 (clear of the legend box, top right). */
  g_assert_true (pl_chart_map (c, &l, 30, 5, &sx, &sy));
  guint32 px = *(const guint32 *) (data + (int) sy * stride + 4 * (int) sx);
  int r = (px >> 16) & 0xff, g = (px >> 8) & 0xff, b = px & 0xff;
  g_assert_cmpint (b, >, 180);
  g_assert_cmpint (r, <, 120);
  g_assert_cmpint (g, <, 170);
  /* The broken series leaves the middle empty: background (white or grid). */
  g_assert_true (pl_chart_map (c, &l, 50, 10, &sx, &sy));
  px = *(const guint32 *) (data + (int) sy * stride + 4 * ((int) sx + 3));
  g_assert_cmpint ((px >> 16) & 0xff, >, 200);
  /* The opaque background in a corner. */
  px = *(const guint32 *) (data + 2 * stride + 4 * 2);
  g_assert_cmpuint (px & 0xffffff, ==, 0xffffff);
  cairo_surface_destroy (img);
  g_unlink (path);
  g_rmdir (dir);

  /* An unwritable place is an error. */
  g_autofree char *bad = g_build_filename (dir, "no", "chart.png", NULL);
  g_assert_false (pl_chart_save_png (c, bad, 100, 100, &error));
  g_assert_nonnull (error);
}

/* Ranges: automatic y starts at zero for non-negative data; log axes span
 * whole decades and skip points <= 0; fixed ends are kept. */
static void
test_ranges (void)
{
  g_autoptr (PlChart) c = pl_chart_new (NULL);
  guint s = pl_chart_add_series (c, "a", PL_CHART_POINTS);
  pl_chart_add_point (c, s, 3, 41);
  pl_chart_add_point (c, s, 9, 97);
  PlChartLayout l;
  layout_of (c, 300, 200, &l);
  g_assert_cmpfloat (l.y_min, ==, 0);
  g_assert_cmpfloat (l.y_max, >=, 97);
  g_assert_cmpfloat (l.y_max, <=, 120);
  g_assert_cmpfloat (l.x_min, ==, 3);
  g_assert_cmpfloat (l.x_max, ==, 9);

  pl_chart_set_axis (c, PL_CHART_Y, NULL, PL_CHART_LOG);
  pl_chart_add_point (c, s, 5, 0);          /* not on a log axis */
  layout_of (c, 300, 200, &l);
  g_assert_cmpfloat (l.y_min, ==, 10);
  g_assert_cmpfloat (l.y_max, ==, 100);
  double sx, sy;
  g_assert_false (pl_chart_map (c, &l, 5, 0, &sx, &sy));
  g_assert_true (pl_chart_map (c, &l, 3, 10, &sx, &sy));
  g_assert_cmpfloat_with_epsilon (sy, l.y + l.height, 1e-9);

  pl_chart_set_axis (c, PL_CHART_Y, NULL, PL_CHART_LINEAR);
  pl_chart_set_range (c, PL_CHART_Y, -5, 50);
  layout_of (c, 300, 200, &l);
  g_assert_cmpfloat (l.y_min, ==, -5);
  g_assert_cmpfloat (l.y_max, ==, 50);

  /* An empty chart still lays out and draws. */
  g_autoptr (PlChart) e = pl_chart_new ("empty");
  layout_of (e, 120, 80, &l);
  g_assert_cmpfloat (l.width, >, 0);
  g_assert_cmpfloat (l.x_max, >, l.x_min);
  cairo_surface_t *img = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, 120, 80);
  cairo_t *cr = cairo_create (img);
  pl_chart_set_compact (e, TRUE);
  pl_chart_draw (e, cr, 120, 80);
  g_assert_cmpint (cairo_status (cr), ==, CAIRO_STATUS_SUCCESS);
  cairo_destroy (cr);
  cairo_surface_destroy (img);
}

/* ---- the benchmark's figures (app/tool-bench-figures.c), from fixed data ---- */

/* Whether some path of the chart's SVG at BENCH_CHART_W × BENCH_CHART_H
 * starts where data point (x, y) maps: its series is drawn from there. */
static gboolean
figure_starts_at (const PlChart *c, double x, double y)
{
  g_autofree char *dir = tmp_dir ();
  g_autofree char *path = g_build_filename (dir, "figure.svg", NULL);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_chart_save_svg (c, path, BENCH_CHART_W, BENCH_CHART_H, &error));
  g_assert_no_error (error);
  g_autofree char *svg = NULL;
  g_assert_true (g_file_get_contents (path, &svg, NULL, NULL));
  g_unlink (path);
  g_rmdir (dir);
  PlChartLayout l;
  layout_of (c, BENCH_CHART_W, BENCH_CHART_H, &l);
  double sx, sy;
  g_assert_true (pl_chart_map (c, &l, x, y, &sx, &sy));
  g_autoptr (GArray) starts = svg_path_starts (svg);
  for (guint i = 0; i < starts->len; i++)
    {
      const double *xy = &g_array_index (starts, double, 2 * i);
      if (fabs (xy[0] - sx) < 0.05 && fabs (xy[1] - sy) < 0.05)
        return TRUE;
    }
  return FALSE;
}

/* A sweep whose figures grow with the percentage tested (level 1 slower
 * and tighter than level 0), and excess falling from `excess0`. */
static void
fixed_sweep (BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1], double excess0)
{
  for (guint level = 0; level < 2; level++)
    for (guint s = 0; s <= BENCH_SWEEP_STEPS; s++)
      {
        double pct = 100.0 * s / BENCH_SWEEP_STEPS;
        double comp = 0.2 + 0.01 * pct * (level + 1), rend = 9.0 - 0.08 * pct / (level + 1);
        pts[level][s] = (BenchSweepPoint) { pct, comp, rend, comp + rend, 1e3 / (comp + rend),
                                            isfinite (excess0) ? excess0 / (1 + 0.1 * pct * (level + 1)) : NAN };
      }
}

/* Figures 7 and 8: one series per curve with every point; Figure 8's log
 * axis ends at 6× the fastest finite frame rate (a lost frame is NAN),
 * Figure 7's starts at 0. */
static void
test_bench_tours (void)
{
  const double x[4] = { 0, 10, 20, 30 };
  const double none[4] = { 2.5, NAN, 2.0, 3.0 }, dv[4] = { 40, 55, 16, 31 }, oracle[4] = { 60, 70, 20, 44 };
  const BenchCurve curves[3] = { { "none", 4, x, none }, { "dv-object", 4, x, dv }, { "oracle", 4, x, oracle } };
  g_autoptr (PlChart) fig8 = bench_figure_culling (curves, 3);
  g_assert_cmpuint (pl_chart_n_series (fig8), ==, 3);
  for (guint i = 0; i < 3; i++)
    g_assert_cmpuint (pl_chart_n_points (fig8, i), ==, 4);
  PlChartLayout l;
  layout_of (fig8, BENCH_CHART_W, BENCH_CHART_H, &l);
  g_assert_cmpfloat (l.y_max, ==, 70 * 6);
  g_assert_cmpfloat (l.y_min, <=, 2.0);
  g_assert_true (figure_starts_at (fig8, 0, 40));
  g_assert_true (figure_starts_at (fig8, 20, 2.0));   /* none resumes after its lost frame */

  g_autoptr (PlChart) fig7 = bench_figure_non_culling (curves, 2);
  g_assert_cmpuint (pl_chart_n_series (fig7), ==, 2);
  layout_of (fig7, BENCH_CHART_W, BENCH_CHART_H, &l);
  g_assert_cmpfloat (l.y_min, ==, 0);
  g_assert_cmpfloat (l.y_max, >=, 55);
  g_assert_true (figure_starts_at (fig7, 0, 40));

  /* No finite frame rate: Figure 8's axis stays automatic. */
  const double lost[1] = { NAN };
  const BenchCurve empty = { "none", 1, x, lost };
  g_autoptr (PlChart) blank = bench_figure_culling (&empty, 1);
  layout_of (blank, BENCH_CHART_W, BENCH_CHART_H, &l);
  g_assert_true (isfinite (l.y_max));
  g_assert_cmpfloat (l.y_max, !=, 6 * 70);
}

/* Figures 10-12: three series of every step at each level, two in
 * Figure 12, each drawn from its 0% point. */
static void
test_bench_sweeps (void)
{
  BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1];
  fixed_sweep (pts, 40);
  for (guint level = 0; level < 2; level++)
    {
      g_autoptr (PlChart) c = bench_figure_sweep_times (pts[level], level);
      g_assert_cmpuint (pl_chart_n_series (c), ==, 3);
      for (guint s = 0; s < 3; s++)
        g_assert_cmpuint (pl_chart_n_points (c, s), ==, BENCH_SWEEP_STEPS + 1);
      PlChartLayout l;
      layout_of (c, BENCH_CHART_W, BENCH_CHART_H, &l);
      g_assert_cmpfloat (l.y_min, ==, 0);
      g_assert_cmpfloat (l.x_min, <=, 0);
      g_assert_cmpfloat (l.x_max, >=, 100);
      g_assert_true (figure_starts_at (c, 0, pts[level][0].frame_ms));
      g_assert_true (figure_starts_at (c, 0, pts[level][0].rendering_ms));
      g_assert_true (figure_starts_at (c, 0, pts[level][0].computation_ms));
    }
  g_autoptr (PlChart) fps = bench_figure_sweep_fps ((const BenchSweepPoint (*)[BENCH_SWEEP_STEPS + 1]) pts);
  g_assert_cmpuint (pl_chart_n_series (fps), ==, 2);
  g_assert_true (figure_starts_at (fps, 0, pts[1][0].fps));
}

/* Time against error: a point per method that ran, the box → circle knob
 * only when both ran, the two sweep knobs; the ranges leave room for the
 * legend and left of the lowest excess. Without a pixel reference (excess
 * NAN everywhere) the ranges stay automatic. */
static void
test_bench_time_vs_error (void)
{
  BenchSweepPoint pts[2][BENCH_SWEEP_STEPS + 1];
  fixed_sweep (pts, 40);
  enum { NONE, BOX, CIRCLE, PVS, DVO, DVP, ORACLE, N };
  const double excess[N] = { 60, 9, 7, 5, 3, 2, 1 }, ms[N] = { 400, 60, 55, 20, 8, 9, 5 };
  BenchSweepPoint methods[N];
  for (guint m = 0; m < N; m++)
    methods[m] = (BenchSweepPoint) { NAN, NAN, NAN, ms[m], NAN, excess[m] };
  const char *names[N] = { "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon", "oracle" };
  const BenchSweepPoint (*sweep)[BENCH_SWEEP_STEPS + 1] = (const BenchSweepPoint (*)[BENCH_SWEEP_STEPS + 1]) pts;

  g_autoptr (PlChart) all = bench_figure_time_vs_error (sweep, methods, names, N, BOX, CIRCLE);
  g_assert_cmpuint (pl_chart_n_series (all), ==, N + 1 + 2);
  g_assert_cmpuint (pl_chart_n_points (all, N), ==, 2);                       /* the VFC knob */
  g_assert_cmpuint (pl_chart_n_points (all, N + 1), ==, BENCH_SWEEP_STEPS + 1);
  PlChartLayout l;
  layout_of (all, BENCH_CHART_W, BENCH_CHART_H, &l);
  g_assert_cmpfloat (l.x_min, ==, 1.0 / 2);    /* half the oracle's excess */
  g_assert_cmpfloat (l.x_max, ==, 60 * 4);     /* none's excess, the highest */
  g_assert_cmpfloat (l.y_max, ==, 400 * 12);
  g_assert_true (figure_starts_at (all, pts[0][0].excess_triangles, pts[0][0].frame_ms));

  /* Without vfc-circle, no VFC knob; none not run: the ranges follow the rest. */
  names[CIRCLE] = NULL;
  names[NONE] = NULL;
  g_autoptr (PlChart) some = bench_figure_time_vs_error (sweep, methods, names, N, BOX, CIRCLE);
  g_assert_cmpuint (pl_chart_n_series (some), ==, N - 2 + 2);
  layout_of (some, BENCH_CHART_W, BENCH_CHART_H, &l);
  g_assert_cmpfloat (l.x_max, ==, 40 * 4);     /* the sweep's 0% excess is now the highest */
  g_assert_cmpfloat (l.y_max, ==, 60 * 12);

  /* No pixel reference. */
  fixed_sweep (pts, NAN);
  for (guint m = 0; m < N; m++)
    methods[m].excess_triangles = NAN;
  names[CIRCLE] = "vfc-circle";
  g_autoptr (PlChart) blind = bench_figure_time_vs_error (sweep, methods, names, N, BOX, CIRCLE);
  g_assert_cmpuint (pl_chart_n_series (blind), ==, N - 1 + 1 + 2);
  layout_of (blind, BENCH_CHART_W, BENCH_CHART_H, &l);
  g_assert_cmpfloat (l.y_max, !=, 60 * 12);
  g_assert_cmpfloat (l.x_max, !=, 40 * 4);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/chart/svg", test_svg);
  g_test_add_func ("/chart/png", test_png);
  g_test_add_func ("/chart/ranges", test_ranges);
  g_test_add_func ("/chart/bench/tours", test_bench_tours);
  g_test_add_func ("/chart/bench/sweeps", test_bench_sweeps);
  g_test_add_func ("/chart/bench/time-vs-error", test_bench_time_vs_error);
  return g_test_run ();
}
