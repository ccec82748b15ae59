/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-chart.h: small line and scatter charts drawn with cairo, written as
 * SVG or PNG (benchmark figures) or drawn into a widget (live plots).
 *
 * A chart has a title, two axes (linear or logarithmic, each with a label,
 * ticks at 1-2-5 steps or at decades, and an automatic or fixed range) and
 * any number of series, each a list of points drawn as lines, markers or
 * both, named in a legend. Non-finite points are skipped and break a line;
 * on a logarithmic axis so are points <= 0. Text uses cairo's toy font API
 * ("Sans") with hinting off, so the layout is the same on every surface. */
#pragma once

#include <cairo.h>

#include "pl-color.h"

G_BEGIN_DECLS

typedef enum {
  PL_CHART_LINES,
  PL_CHART_POINTS,
  PL_CHART_LINES_POINTS,
} PlChartMarks;

typedef enum {
  PL_CHART_X,
  PL_CHART_Y,
} PlChartAxis;

typedef enum {
  PL_CHART_LINEAR,
  PL_CHART_LOG,
} PlChartScale;

/* Where the data go inside width × height, and the ranges they span (for a
 * logarithmic axis the range is of the values, not of their logarithms). */
typedef struct {
  double x, y, width, height;   /* the plot area, in surface units */
  double x_min, x_max, y_min, y_max;
} PlChartLayout;

typedef struct _PlChart PlChart;

/* `title` may be NULL or "" (no title line). Strings are copied. */
PlChart *pl_chart_new           (const char *title);
void     pl_chart_free          (PlChart *chart);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlChart, pl_chart_free)

void     pl_chart_set_title     (PlChart *chart, const char *title);
void     pl_chart_set_axis      (PlChart *chart, PlChartAxis axis, const char *label, PlChartScale scale);
/* A fixed range; NAN for either end keeps that end automatic. */
void     pl_chart_set_range     (PlChart *chart, PlChartAxis axis, double min, double max);
/* Compact charts (live plots) have smaller text, fewer ticks and the legend
 * on one line above the plot, led by the y axis label (the unit). */
void     pl_chart_set_compact   (PlChart *chart, gboolean compact);
/* Foreground (text, axes), background (NULL: transparent) and grid colours. */
void     pl_chart_set_colors    (PlChart *chart, const PlRgba *fg, const PlRgba *bg, const PlRgba *grid);

/* Adds a series and returns its index; it gets the next palette colour. */
guint    pl_chart_add_series    (PlChart *chart, const char *name, PlChartMarks marks);
void     pl_chart_series_set_color (PlChart *chart, guint series, const PlRgba *color);
guint    pl_chart_n_series      (const PlChart *chart);
void     pl_chart_add_point     (PlChart *chart, guint series, double x, double y);
/* Empties a series, keeping its memory. */
void     pl_chart_clear_points  (PlChart *chart, guint series);
guint    pl_chart_n_points      (const PlChart *chart, guint series);

/* The layout of a width × height drawing (text measured with cr). */
void     pl_chart_layout        (const PlChart *chart, cairo_t *cr, double width, double height,
                                 PlChartLayout *out);
/* A data point's position in the layout; FALSE for a point that cannot be
 * shown (non-finite, or <= 0 on a logarithmic axis). */
gboolean pl_chart_map           (const PlChart *chart, const PlChartLayout *layout, double x, double y,
                                 double *sx, double *sy);

/* Draws into cr at (0, 0) over width × height; cr's state is restored. */
void     pl_chart_draw          (const PlChart *chart, cairo_t *cr, double width, double height);
gboolean pl_chart_save_svg      (const PlChart *chart, const char *path, double width, double height,
                                 GError **error);
/* A PNG of width × height pixels (the background drawn opaque: white when
 * none is set). */
gboolean pl_chart_save_png      (const PlChart *chart, const char *path, int width, int height,
                                 GError **error);

G_END_DECLS
