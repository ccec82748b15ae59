/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-chart-draw.c: drawing a chart — grid, axes, ticks, labels, series,
 * legend — and writing it as SVG or PNG. */
#define G_LOG_DOMAIN "pl-draw"
#include "config.h"

#include <math.h>
#include <gio/gio.h>
#include <cairo.h>
#if CAIRO_HAS_SVG_SURFACE
#include <cairo-svg.h>
#endif

#include "pl-chart-private.h"

static void
set_color (cairo_t *cr, const PlRgba *c)
{
  cairo_set_source_rgba (cr, c->r, c->g, c->b, c->a);
}

/* Lines of odd pixel width sit on pixel centres. */
static double
crisp (double v)
{
  return floor (v) + 0.5;
}

static void
marker (cairo_t *cr, guint shape, double x, double y, double r)
{
  cairo_new_sub_path (cr);
  switch (shape % 4)
    {
    case 0:
      cairo_arc (cr, x, y, r, 0, 2 * G_PI);
      break;
    case 1:
      cairo_rectangle (cr, x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r);
      break;
    case 2:
      cairo_move_to (cr, x, y - r * 1.15);
      cairo_line_to (cr, x + r, y + r * 0.7);
      cairo_line_to (cr, x - r, y + r * 0.7);
      cairo_close_path (cr);
      break;
    default:
      cairo_move_to (cr, x, y - r * 1.2);
      cairo_line_to (cr, x + r * 1.2, y);
      cairo_line_to (cr, x, y + r * 1.2);
      cairo_line_to (cr, x - r * 1.2, y);
      cairo_close_path (cr);
      break;
    }
}

static void
draw_axes (const PlChart *c, cairo_t *cr, const PlChartLayout *l, const AxisRange *xr, const AxisRange *yr,
           const Fonts *f)
{
  char buf[64];
  double x0 = l->x, y0 = l->y, x1 = l->x + l->width, y1 = l->y + l->height;

  /* Grid at the ticks. */
  cairo_set_line_width (cr, 1);
  set_color (cr, &c->grid);
  for (guint i = 0; i < xr->n_ticks; i++)
    {
      double sx, sy;
      if (!pl_chart_map (c, l, xr->ticks[i], c->axis[PL_CHART_Y].scale == PL_CHART_LOG ? l->y_min : 0, &sx, &sy))
        continue;
      cairo_move_to (cr, crisp (sx), y0);
      cairo_line_to (cr, crisp (sx), y1);
    }
  for (guint i = 0; i < yr->n_ticks; i++)
    {
      double sx, sy;
      if (!pl_chart_map (c, l, c->axis[PL_CHART_X].scale == PL_CHART_LOG ? l->x_min : 0, yr->ticks[i], &sx, &sy))
        continue;
      cairo_move_to (cr, x0, crisp (sy));
      cairo_line_to (cr, x1, crisp (sy));
    }
  cairo_stroke (cr);

  /* Axis lines. */
  set_color (cr, &c->fg);
  cairo_move_to (cr, crisp (x0), y0);
  cairo_line_to (cr, crisp (x0), crisp (y1));
  cairo_line_to (cr, x1, crisp (y1));
  cairo_stroke (cr);

  /* Ticks and their labels. */
  _pl_chart_set_font (cr, f->tick, FALSE);
  cairo_font_extents_t fe;
  cairo_font_extents (cr, &fe);
  for (guint i = 0; i < xr->n_ticks; i++)
    {
      double sx, sy;
      if (!pl_chart_map (c, l, xr->ticks[i], c->axis[PL_CHART_Y].scale == PL_CHART_LOG ? l->y_min : 0, &sx, &sy))
        continue;
      cairo_move_to (cr, crisp (sx), y1);
      cairo_line_to (cr, crisp (sx), y1 + 4);
      cairo_stroke (cr);
      _pl_chart_tick_label (c, PL_CHART_X, xr, xr->ticks[i], buf, sizeof buf);
      cairo_move_to (cr, sx - _pl_chart_text_width (cr, buf) / 2, y1 + 4 + fe.ascent);
      cairo_show_text (cr, buf);
    }
  for (guint i = 0; i < yr->n_ticks; i++)
    {
      double sx, sy;
      if (!pl_chart_map (c, l, c->axis[PL_CHART_X].scale == PL_CHART_LOG ? l->x_min : 0, yr->ticks[i], &sx, &sy))
        continue;
      cairo_move_to (cr, x0 - 4, crisp (sy));
      cairo_line_to (cr, x0, crisp (sy));
      cairo_stroke (cr);
      _pl_chart_tick_label (c, PL_CHART_Y, yr, yr->ticks[i], buf, sizeof buf);
      cairo_move_to (cr, x0 - 6 - _pl_chart_text_width (cr, buf), sy + (fe.ascent - fe.descent) / 2);
      cairo_show_text (cr, buf);
    }
  double tick_h = fe.ascent + fe.descent;

  /* Axis labels: x centred below, y turned up along the left edge. */
  _pl_chart_set_font (cr, f->label, FALSE);
  cairo_font_extents (cr, &fe);
  const char *xl = c->axis[PL_CHART_X].label, *yl = c->axis[PL_CHART_Y].label;
  if (_pl_chart_has_text (xl))
    {
      cairo_move_to (cr, x0 + l->width / 2 - _pl_chart_text_width (cr, xl) / 2, y1 + 4 + tick_h + f->pad / 2 + fe.ascent);
      cairo_show_text (cr, xl);
    }
  if (_pl_chart_has_text (yl) && !c->compact)
    {
      cairo_save (cr);
      cairo_translate (cr, f->pad + fe.ascent, y0 + l->height / 2 + _pl_chart_text_width (cr, yl) / 2);
      cairo_rotate (cr, -G_PI / 2);
      cairo_move_to (cr, 0, 0);
      cairo_show_text (cr, yl);
      cairo_restore (cr);
    }
}

static void
draw_series (const PlChart *c, cairo_t *cr, const PlChartLayout *l)
{
  double lw = c->compact ? 1.5 : 2, r = c->compact ? 2.5 : 3.5;
  cairo_save (cr);
  cairo_rectangle (cr, l->x - r, l->y - r, l->width + 2 * r, l->height + 2 * r);
  cairo_clip (cr);
  cairo_set_line_join (cr, CAIRO_LINE_JOIN_ROUND);
  for (guint i = 0; i < c->series.n; i++)
    {
      const Series *s = &c->series.v[i];
      set_color (cr, &s->color);
      if (s->marks != PL_CHART_POINTS)
        {
          gboolean pen = FALSE;
          cairo_new_path (cr);
          for (guint k = 0; k < s->points.n; k++)
            {
              double sx, sy;
              if (!pl_chart_map (c, l, s->points.v[k].x, s->points.v[k].y, &sx, &sy))
                {
                  pen = FALSE;
                  continue;
                }
              if (pen)
                cairo_line_to (cr, sx, sy);
              else
                cairo_move_to (cr, sx, sy);
              pen = TRUE;
            }
          cairo_set_line_width (cr, lw);
          cairo_stroke (cr);
        }
      if (s->marks != PL_CHART_LINES)
        {
          cairo_new_path (cr);
          for (guint k = 0; k < s->points.n; k++)
            {
              double sx, sy;
              if (pl_chart_map (c, l, s->points.v[k].x, s->points.v[k].y, &sx, &sy))
                marker (cr, i, sx, sy, r);
            }
          cairo_fill (cr);
        }
    }
  cairo_restore (cr);
}

static void
legend_sample (const PlChart *c, cairo_t *cr, guint i, double x, double y, double w)
{
  const Series *s = &c->series.v[i];
  set_color (cr, &s->color);
  if (s->marks != PL_CHART_POINTS)
    {
      cairo_set_line_width (cr, c->compact ? 1.5 : 2);
      cairo_move_to (cr, x, y);
      cairo_line_to (cr, x + w, y);
      cairo_stroke (cr);
    }
  if (s->marks != PL_CHART_LINES)
    {
      marker (cr, i, x + w / 2, y, c->compact ? 2.5 : 3.5);
      cairo_fill (cr);
    }
}

/* How much of the data a box would hide: points inside it, and points of
 * lines sampled between them. */
static guint
covered (const PlChart *c, const PlChartLayout *l, double bx, double by, double bw, double bh)
{
  guint n = 0;
  for (guint i = 0; i < c->series.n; i++)
    {
      const Series *s = &c->series.v[i];
      double px = NAN, py = NAN;
      for (guint k = 0; k < s->points.n; k++)
        {
          double sx, sy;
          if (!pl_chart_map (c, l, s->points.v[k].x, s->points.v[k].y, &sx, &sy))
            {
              px = NAN;
              continue;
            }
          int steps = s->marks != PL_CHART_POINTS && isfinite (px) ? 8 : 1;
          for (int j = 1; j <= steps; j++)
            {
              double x = steps > 1 ? px + (sx - px) * j / steps : sx, y = steps > 1 ? py + (sy - py) * j / steps : sy;
              n += x >= bx && x <= bx + bw && y >= by && y <= by + bh;
            }
          px = sx;
          py = sy;
        }
    }
  return n;
}

/* The plot corner where the legend hides the least data (top right first). */
static void
legend_corner (const PlChart *c, const PlChartLayout *l, double bw, double bh, double *bx, double *by)
{
  const double xs[2] = { l->x + l->width - bw - 8, l->x + 8 }, ys[2] = { l->y + 8, l->y + l->height - bh - 8 };
  guint best = G_MAXUINT;
  for (int j = 0; j < 2; j++)
    for (int i = 0; i < 2; i++)
      {
        guint n = covered (c, l, xs[i], ys[j], bw, bh);
        if (n < best)
          {
            best = n;
            *bx = xs[i];
            *by = ys[j];
          }
      }
}

/* Compact: one line above the plot. Otherwise a box in the corner of the
 * plot where it hides the least, one series a row. */
static void
draw_legend (const PlChart *c, cairo_t *cr, const PlChartLayout *l, const Fonts *f)
{
  const char *unit = c->axis[PL_CHART_Y].label;
  if (c->series.n == 0 && !(c->compact && _pl_chart_has_text (unit)))
    return;
  _pl_chart_set_font (cr, f->legend, FALSE);
  cairo_font_extents_t fe;
  cairo_font_extents (cr, &fe);
  double sample = c->compact ? 12 : 22, gap = c->compact ? 4 : 6;
  if (c->compact)
    {
      double x = l->x, y = l->y - 2 - fe.descent - (fe.ascent - fe.descent) / 2;
      if (_pl_chart_has_text (unit))
        {
          set_color (cr, &c->fg);
          cairo_move_to (cr, x, y + (fe.ascent - fe.descent) / 2);
          cairo_show_text (cr, unit);
          x += _pl_chart_text_width (cr, unit) + 3 * gap;
        }
      for (guint i = 0; i < c->series.n; i++)
        {
          legend_sample (c, cr, i, x, y, sample);
          x += sample + gap;
          set_color (cr, &c->fg);
          cairo_move_to (cr, x, y + (fe.ascent - fe.descent) / 2);
          cairo_show_text (cr, c->series.v[i].name);
          x += _pl_chart_text_width (cr, c->series.v[i].name) + 3 * gap;
        }
      return;
    }
  double widest = 0, row = fe.ascent + fe.descent + 4;
  for (guint i = 0; i < c->series.n; i++)
    widest = MAX (widest, _pl_chart_text_width (cr, c->series.v[i].name));
  double bw = gap + sample + gap + widest + gap, bh = gap + row * c->series.n + gap - 4;
  double bx = l->x, by = l->y;
  legend_corner (c, l, bw, bh, &bx, &by);
  cairo_rectangle (cr, crisp (bx), crisp (by), floor (bw), floor (bh));
  PlRgba back = c->has_bg ? c->bg : pl_rgba_from_hex (0xffffff, 1);
  cairo_set_source_rgba (cr, back.r, back.g, back.b, 0.9);
  cairo_fill_preserve (cr);
  set_color (cr, &c->grid);
  cairo_set_line_width (cr, 1);
  cairo_stroke (cr);
  for (guint i = 0; i < c->series.n; i++)
    {
      double y = by + gap + row * i + (fe.ascent + fe.descent) / 2;
      legend_sample (c, cr, i, bx + gap, y, sample);
      set_color (cr, &c->fg);
      cairo_move_to (cr, bx + gap + sample + gap, y + (fe.ascent - fe.descent) / 2);
      cairo_show_text (cr, c->series.v[i].name);
    }
}

void
pl_chart_draw (const PlChart *c, cairo_t *cr, double width, double height)
{
  cairo_save (cr);
  AxisRange xr, yr;
  _pl_chart_axis_range (c, PL_CHART_X, &xr);
  _pl_chart_axis_range (c, PL_CHART_Y, &yr);
  PlChartLayout l;
  _pl_chart_layout_with (c, cr, width, height, &xr, &yr, &l);
  Fonts f;
  _pl_chart_fonts (c, &f);

  if (c->has_bg)
    {
      set_color (cr, &c->bg);
      cairo_rectangle (cr, 0, 0, width, height);
      cairo_fill (cr);
    }
  if (!c->compact && _pl_chart_has_text (c->title))
    {
      _pl_chart_set_font (cr, f.title, TRUE);
      cairo_font_extents_t fe;
      cairo_font_extents (cr, &fe);
      set_color (cr, &c->fg);
      cairo_move_to (cr, width / 2 - _pl_chart_text_width (cr, c->title) / 2, f.pad + fe.ascent);
      cairo_show_text (cr, c->title);
    }
  draw_axes (c, cr, &l, &xr, &yr, &f);
  draw_series (c, cr, &l);
  draw_legend (c, cr, &l, &f);
  cairo_restore (cr);
}

static gboolean
cairo_ok (cairo_status_t status, const char *path, GError **error)
{
  if (status == CAIRO_STATUS_SUCCESS)
    return TRUE;
  g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, "%s: %s", path, cairo_status_to_string (status));
  return FALSE;
}

gboolean
pl_chart_save_svg (const PlChart *c, const char *path, double width, double height, GError **error)
{
#if CAIRO_HAS_SVG_SURFACE
  cairo_surface_t *surface = cairo_svg_surface_create (path, width, height);
  cairo_t *cr = cairo_create (surface);
  pl_chart_draw (c, cr, width, height);
  cairo_status_t status = cairo_status (cr);
  cairo_destroy (cr);
  cairo_surface_finish (surface);
  if (status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_status (surface);
  cairo_surface_destroy (surface);
  return cairo_ok (status, path, error);
#else
  g_set_error (error, G_IO_ERROR, G_IO_ERROR_NOT_SUPPORTED, "%s: cairo was built without SVG support", path);
  return FALSE;
#endif
}

gboolean
pl_chart_save_png (const PlChart *c, const char *path, int width, int height, GError **error)
{
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, MAX (width, 1), MAX (height, 1));
  cairo_t *cr = cairo_create (surface);
  if (!c->has_bg)
    {
      cairo_set_source_rgb (cr, 1, 1, 1);
      cairo_paint (cr);
    }
  pl_chart_draw (c, cr, width, height);
  cairo_status_t status = cairo_status (cr);
  cairo_destroy (cr);
  if (status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_write_to_png (surface, path);
  cairo_surface_destroy (surface);
  return cairo_ok (status, path, error);
}
