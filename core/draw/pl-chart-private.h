/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-chart-private.h: the chart's struct, shared by pl-chart.c (data,
 * ranges, layout) and pl-chart-draw.c (drawing, SVG and PNG files). */
#pragma once

#include "pl-chart.h"
#include "pl-types.h"
#include "pl-array.h"

G_BEGIN_DECLS

#define MAX_TICKS 64

typedef struct {
  char        *name;
  PlChartMarks marks;
  PlRgba       color;
  PL_ARRAY (PlVec2) points;
} Series;

typedef struct {
  char        *label;
  PlChartScale scale;
  double       fixed_min, fixed_max;   /* NAN: automatic */
} Axis;

struct _PlChart {
  char    *title;
  Axis     axis[2];
  gboolean compact;
  PlRgba   fg, grid;
  PlRgba   bg;
  gboolean has_bg;
  PL_ARRAY (Series) series;
};

typedef struct {
  double min, max;          /* the axis range (values) */
  double ticks[MAX_TICKS];
  guint  n_ticks;
  int    decimals;          /* for linear tick labels */
} AxisRange;

typedef struct {
  double title, label, tick, legend;   /* font sizes */
  double pad;
} Fonts;

void   _pl_chart_axis_range   (const PlChart *c, PlChartAxis which, AxisRange *r);
void   _pl_chart_tick_label   (const PlChart *c, PlChartAxis which, const AxisRange *r, double v,
                               char *buf, gsize len);
void   _pl_chart_fonts        (const PlChart *c, Fonts *f);
/* Sans at `size`, hinting off (the same metrics on every surface). */
void   _pl_chart_set_font     (cairo_t *cr, double size, gboolean bold);
double _pl_chart_text_width   (cairo_t *cr, const char *s);
double _pl_chart_line_height  (cairo_t *cr);
void   _pl_chart_layout_with  (const PlChart *c, cairo_t *cr, double width, double height,
                               const AxisRange *xr, const AxisRange *yr, PlChartLayout *out);

static inline gboolean
_pl_chart_has_text (const char *s)
{
  return s != NULL && s[0] != '\0';
}

G_END_DECLS
