/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-chart: line and scatter charts written as SVG and PNG. */
#define G_LOG_DOMAIN "test-chart"
#include "config.h"

#include <math.h>
#include <string.h>
#include <glib/gstdio.h>

#include "pl-chart.h"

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

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/chart/svg", test_svg);
  g_test_add_func ("/chart/png", test_png);
  g_test_add_func ("/chart/ranges", test_ranges);
  return g_test_run ();
}
