/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-chart.c: the chart's data, its axis ranges and ticks, and its layout.
 * Drawing and files are in pl-chart-draw.c. */
#define G_LOG_DOMAIN "pl-draw"
#include "config.h"

#include <math.h>
#include <string.h>
#include <gio/gio.h>
#include <cairo.h>

#include "pl-chart-private.h"

/* GNOME palette: blue, orange, green, red, purple, brown, yellow, dark. */
static const guint32 palette[] = { 0x3584e4, 0xff7800, 0x2ec27e, 0xe01b24, 0x9141ac, 0x986a44, 0xe5a50a, 0x3d3846 };

PlChart *
pl_chart_new (const char *title)
{
  PlChart *c = g_new0 (PlChart, 1);
  c->title = g_strdup (title ? title : "");
  for (int a = 0; a < 2; a++)
    {
      c->axis[a].label = g_strdup ("");
      c->axis[a].fixed_min = c->axis[a].fixed_max = NAN;
    }
  c->fg = pl_rgba_from_hex (0x241f31, 1);
  c->grid = pl_rgba_from_hex (0xdeddda, 1);
  c->bg = pl_rgba_from_hex (0xffffff, 1);
  c->has_bg = TRUE;
  return c;
}

void
pl_chart_free (PlChart *c)
{
  if (c == NULL)
    return;
  for (guint i = 0; i < c->series.n; i++)
    {
      g_free (c->series.v[i].name);
      PL_ARRAY_CLEAR (c->series.v[i].points);
    }
  PL_ARRAY_CLEAR (c->series);
  g_free (c->axis[0].label);
  g_free (c->axis[1].label);
  g_free (c->title);
  g_free (c);
}

void
pl_chart_set_title (PlChart *c, const char *title)
{
  g_free (c->title);
  c->title = g_strdup (title ? title : "");
}

void
pl_chart_set_axis (PlChart *c, PlChartAxis axis, const char *label, PlChartScale scale)
{
  g_free (c->axis[axis].label);
  c->axis[axis].label = g_strdup (label ? label : "");
  c->axis[axis].scale = scale;
}

void
pl_chart_set_range (PlChart *c, PlChartAxis axis, double min, double max)
{
  c->axis[axis].fixed_min = min;
  c->axis[axis].fixed_max = max;
}

void
pl_chart_set_compact (PlChart *c, gboolean compact)
{
  c->compact = compact;
}

void
pl_chart_set_colors (PlChart *c, const PlRgba *fg, const PlRgba *bg, const PlRgba *grid)
{
  if (fg)
    c->fg = *fg;
  if (grid)
    c->grid = *grid;
  c->has_bg = bg != NULL;
  if (bg)
    c->bg = *bg;
}

guint
pl_chart_add_series (PlChart *c, const char *name, PlChartMarks marks)
{
  Series *s = PL_ARRAY_PUSH (c->series);
  s->name = g_strdup (name ? name : "");
  s->marks = marks;
  s->color = pl_rgba_from_hex (palette[(c->series.n - 1) % G_N_ELEMENTS (palette)], 1);
  return c->series.n - 1;
}

void
pl_chart_series_set_color (PlChart *c, guint series, const PlRgba *color)
{
  g_return_if_fail (series < c->series.n);
  c->series.v[series].color = *color;
}

guint pl_chart_n_series (const PlChart *c) { return c->series.n; }

void
pl_chart_add_point (PlChart *c, guint series, double x, double y)
{
  g_return_if_fail (series < c->series.n);
  PL_ARRAY_APPEND (c->series.v[series].points, pl_vec2 (x, y));
}

void
pl_chart_clear_points (PlChart *c, guint series)
{
  g_return_if_fail (series < c->series.n);
  c->series.v[series].points.n = 0;
}

guint
pl_chart_n_points (const PlChart *c, guint series)
{
  g_return_val_if_fail (series < c->series.n, 0);
  return c->series.v[series].points.n;
}

/* ---- ranges and ticks ---- */

static gboolean
usable (const Axis *a, double v)
{
  return isfinite (v) && (a->scale == PL_CHART_LINEAR || v > 0);
}

/* 1, 2 or 5 times a power of ten, near range / target. */
static double
nice_step (double range, int target)
{
  double raw = range / target;
  double mag = pow (10, floor (log10 (raw)));
  double norm = raw / mag;
  return (norm < 1.5 ? 1 : norm < 3 ? 2 : norm < 7 ? 5 : 10) * mag;
}

void
_pl_chart_axis_range (const PlChart *c, PlChartAxis which, AxisRange *r)
{
  const Axis *a = &c->axis[which];
  double lo = G_MAXDOUBLE, hi = -G_MAXDOUBLE;
  for (guint i = 0; i < c->series.n; i++)
    for (guint k = 0; k < c->series.v[i].points.n; k++)
      {
        PlVec2 p = c->series.v[i].points.v[k];
        double v = which == PL_CHART_X ? p.x : p.y;
        if (usable (a, v) && usable (&c->axis[!which], which == PL_CHART_X ? p.y : p.x))
          {
            lo = MIN (lo, v);
            hi = MAX (hi, v);
          }
      }
  if (lo > hi)
    lo = hi = a->scale == PL_CHART_LOG ? 1 : 0;
  /* Values of the measured kind (times, counts) read best from zero. */
  if (which == PL_CHART_Y && a->scale == PL_CHART_LINEAR && lo >= 0)
    lo = 0;
  if (usable (a, a->fixed_min))
    lo = a->fixed_min;
  if (usable (a, a->fixed_max))
    hi = a->fixed_max;
  int target = c->compact ? 3 : 6;
  r->n_ticks = 0;
  r->decimals = 0;

  if (a->scale == PL_CHART_LOG)
    {
      double l0 = floor (log10 (lo)), l1 = ceil (log10 (hi));
      if (l1 <= l0)
        l1 = l0 + 1;
      if (!usable (a, a->fixed_min))
        lo = pow (10, l0);
      if (!usable (a, a->fixed_max))
        hi = pow (10, l1);
      guint every = (guint) MAX (1.0, ceil ((l1 - l0) / (target * 1.5)));
      for (double e = l0; e <= l1 && r->n_ticks < MAX_TICKS; e += every)
        {
          double v = pow (10, e);
          if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9))
            r->ticks[r->n_ticks++] = v;
        }
      r->min = lo;
      r->max = hi;
      return;
    }

  if (hi - lo <= 0)
    {
      double pad = fabs (lo) > 0 ? fabs (lo) * 0.1 : 1;
      hi = lo + pad;
      if (which == PL_CHART_X || lo < 0)
        lo -= pad;
    }
  double step = nice_step (hi - lo, target);
  /* y: round the ends out to ticks; x: keep the data's own extent. */
  if (which == PL_CHART_Y)
    {
      if (!usable (a, a->fixed_min))
        lo = floor (lo / step + 1e-9) * step;
      if (!usable (a, a->fixed_max))
        hi = ceil (hi / step - 1e-9) * step;
    }
  r->min = lo;
  r->max = hi;
  r->decimals = (int) MAX (0.0, -floor (log10 (step) + 1e-9));
  for (double t = ceil (lo / step - 1e-9) * step; t <= hi + step * 1e-9 && r->n_ticks < MAX_TICKS; t += step)
    r->ticks[r->n_ticks++] = fabs (t) < step * 1e-9 ? 0 : t;
}

void
_pl_chart_tick_label (const PlChart *c, PlChartAxis which, const AxisRange *r, double v, char *buf, gsize len)
{
  if (c->axis[which].scale == PL_CHART_LOG)
    {
      if (v >= 1 && v < 1e7)
        g_ascii_formatd (buf, len, "%.0f", v);
      else if (v >= 1e-3 && v < 1)
        g_ascii_formatd (buf, len, "%g", v);
      else
        g_ascii_formatd (buf, len, "%.0e", v);
      return;
    }
  if (fabs (v) >= 1e7)
    {
      g_ascii_formatd (buf, len, "%.1e", v);
      return;
    }
  char fmt[16];
  g_snprintf (fmt, sizeof fmt, "%%.%df", MIN (r->decimals, 6));
  g_ascii_formatd (buf, len, fmt, v);
}

/* ---- layout ---- */

void
_pl_chart_fonts (const PlChart *c, Fonts *f)
{
  if (c->compact)
    *f = (Fonts) { 0, 9, 9, 9, 4 };
  else
    *f = (Fonts) { 15, 12, 11, 11, 10 };
}

void
_pl_chart_set_font (cairo_t *cr, double size, gboolean bold)
{
  cairo_select_font_face (cr, "Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size (cr, size);
  cairo_font_options_t *o = cairo_font_options_create ();
  cairo_font_options_set_hint_metrics (o, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style (o, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options (cr, o);
  cairo_font_options_destroy (o);
}

double
_pl_chart_text_width (cairo_t *cr, const char *s)
{
  cairo_text_extents_t e;
  cairo_text_extents (cr, s, &e);
  return e.x_advance;
}

double
_pl_chart_line_height (cairo_t *cr)
{
  cairo_font_extents_t e;
  cairo_font_extents (cr, &e);
  return e.ascent + e.descent;
}


/* Layout from the ranges: the margins hold the title, the axis labels, the
 * tick labels and (compact) the legend line. */
void
_pl_chart_layout_with (const PlChart *c, cairo_t *cr, double width, double height, const AxisRange *xr,
             const AxisRange *yr, PlChartLayout *out)
{
  Fonts f;
  _pl_chart_fonts (c, &f);
  cairo_save (cr);
  double top = f.pad, left = f.pad, bottom = f.pad, right = f.pad;
  if (!c->compact && _pl_chart_has_text (c->title))
    {
      _pl_chart_set_font (cr, f.title, TRUE);
      top += _pl_chart_line_height (cr) + f.pad;
    }
  if (c->compact && (c->series.n > 0 || _pl_chart_has_text (c->axis[PL_CHART_Y].label)))
    {
      _pl_chart_set_font (cr, f.legend, FALSE);
      top += _pl_chart_line_height (cr) + 2;
    }
  _pl_chart_set_font (cr, f.label, FALSE);
  double lh = _pl_chart_line_height (cr);
  /* Compact charts name the y unit at the start of the legend line. */
  if (_pl_chart_has_text (c->axis[PL_CHART_Y].label) && !c->compact)
    left += lh + f.pad / 2;
  if (_pl_chart_has_text (c->axis[PL_CHART_X].label))
    bottom += lh + f.pad / 2;
  _pl_chart_set_font (cr, f.tick, FALSE);
  double th = _pl_chart_line_height (cr), widest = 0;
  char buf[64];
  for (guint i = 0; i < yr->n_ticks; i++)
    {
      _pl_chart_tick_label (c, PL_CHART_Y, yr, yr->ticks[i], buf, sizeof buf);
      widest = MAX (widest, _pl_chart_text_width (cr, buf));
    }
  left += widest + 4;
  bottom += th + 4;
  if (xr->n_ticks > 0)
    {
      _pl_chart_tick_label (c, PL_CHART_X, xr, xr->ticks[xr->n_ticks - 1], buf, sizeof buf);
      right = MAX (right, _pl_chart_text_width (cr, buf) / 2 + 2);
    }
  /* Half a tick label above the top tick so its label stays inside. */
  top = MAX (top, th / 2 + 2);
  cairo_restore (cr);
  out->x = left;
  out->y = top;
  out->width = MAX (width - left - right, 1);
  out->height = MAX (height - top - bottom, 1);
  out->x_min = xr->min;
  out->x_max = xr->max;
  out->y_min = yr->min;
  out->y_max = yr->max;
}

void
pl_chart_layout (const PlChart *c, cairo_t *cr, double width, double height, PlChartLayout *out)
{
  AxisRange xr, yr;
  _pl_chart_axis_range (c, PL_CHART_X, &xr);
  _pl_chart_axis_range (c, PL_CHART_Y, &yr);
  _pl_chart_layout_with (c, cr, width, height, &xr, &yr, out);
}

static double
axis_fraction (const Axis *a, double min, double max, double v)
{
  if (a->scale == PL_CHART_LOG)
    return (log10 (v) - log10 (min)) / (log10 (max) - log10 (min));
  return (v - min) / (max - min);
}

gboolean
pl_chart_map (const PlChart *c, const PlChartLayout *l, double x, double y, double *sx, double *sy)
{
  if (!usable (&c->axis[PL_CHART_X], x) || !usable (&c->axis[PL_CHART_Y], y))
    return FALSE;
  *sx = l->x + axis_fraction (&c->axis[PL_CHART_X], l->x_min, l->x_max, x) * l->width;
  *sy = l->y + l->height - axis_fraction (&c->axis[PL_CHART_Y], l->y_min, l->y_max, y) * l->height;
  return TRUE;
}
