/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-painter.c: the plan painter — cells by culling state, the sight
 * layers (DV wedges, the PVS overlay's frustum, a highlighted trace step),
 * the selection, the viewer and the cells' names. The built layers are in
 * pl-plan-architecture.c. */
#define G_LOG_DOMAIN "pl-draw"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-plan-private.h"
#include "pl-geom.h"
#include "pl-wedge.h"

PlPlanPainter *
pl_plan_painter_new (void)
{
  PlPlanPainter *p = g_new0 (PlPlanPainter, 1);
  pl_plan_style_init (&p->style, FALSE);
  return p;
}

void
pl_plan_painter_free (PlPlanPainter *p)
{
  if (p == NULL)
    return;
  g_free (p->wall_open_start);
  g_free (p->wall_open);
  PL_ARRAY_CLEAR (p->marks);
  PL_ARRAY_CLEAR (p->poly);
  PL_ARRAY_CLEAR (p->poly2);
  g_free (p);
}

void
pl_plan_painter_set_style (PlPlanPainter *p, const PlPlanStyle *style)
{
  p->style = *style;
}

const PlPlanStyle *
pl_plan_painter_get_style (const PlPlanPainter *p)
{
  return &p->style;
}

/* ---- clipping helpers ---- */

/* poly ← in[0..n) clipped to wedge w (both bounds; a full wedge keeps all).
 * Returns the vertex count; 0 when nothing of the polygon is inside. */
static guint
clip_to_wedge (PlPlanPainter *p, const PlWedge *w, const PlVec2 *in, guint n)
{
  p->poly.v = pl_array_reserve (p->poly.v, &p->poly.cap, n + 4, sizeof (PlVec2));
  p->poly2.v = pl_array_reserve (p->poly2.v, &p->poly2.cap, n + 4, sizeof (PlVec2));
  if (w->full)
    {
      memcpy (p->poly.v, in, n * sizeof (PlVec2));
      return n;
    }
  /* Inside is left of apex→right_pt and left of left_pt→apex (below pi). */
  guint m = pl_clip_halfplane (in, n, w->apex, w->right_pt, p->poly2.v);
  if (m < 3)
    return 0;
  return pl_clip_halfplane (p->poly2.v, m, w->left_pt, w->apex, p->poly.v);
}

/* The parameter range [t0, t1] of the ray o + t d (t >= 0) inside the convex
 * CCW polygon v[0..n) (Cyrus–Beck). FALSE when the ray misses it. */
static gboolean
ray_in_convex (PlVec2 o, PlVec2 d, const PlVec2 *v, guint n, double *t0, double *t1)
{
  double lo = 0, hi = G_MAXDOUBLE;
  for (guint k = 0; k < n; k++)
    {
      PlVec2 e = pl_vec2_sub (v[(k + 1) % n], v[k]);
      double num = pl_vec2_cross (e, pl_vec2_sub (o, v[k]));   /* >= 0: o inside this edge */
      double den = pl_vec2_cross (e, d);
      if (den == 0)
        {
          if (num < 0)
            return FALSE;
          continue;
        }
      double t = -num / den;
      if (den > 0)
        lo = MAX (lo, t);
      else
        hi = MIN (hi, t);
      if (lo > hi)
        return FALSE;
    }
  *t0 = lo;
  *t1 = hi;
  return hi < G_MAXDOUBLE;
}

/* Adds the part of the bound ray (apex towards pt) inside the cell polygon. */
static void
bound_segment (cairo_t *cr, PlVec2 apex, PlVec2 pt, const PlCell *cell)
{
  PlVec2 d = pl_vec2_sub (pt, apex);
  double t0, t1;
  if (!ray_in_convex (apex, d, cell->polygon.v, cell->polygon.n, &t0, &t1) || !(t1 > t0))
    return;
  PlVec2 a = pl_vec2_add (apex, pl_vec2_scale (d, t0)), b = pl_vec2_add (apex, pl_vec2_scale (d, t1));
  cairo_move_to (cr, a.x, a.y);
  cairo_line_to (cr, b.x, b.y);
}

static void
box_polygon (const PlBox2 *b, PlVec2 q[4])
{
  q[0] = b->min;
  q[1] = pl_vec2 (b->max.x, b->min.y);
  q[2] = b->max;
  q[3] = pl_vec2 (b->min.x, b->max.y);
}

/* ---- cells ---- */

static const PlRgba *
cell_fill (const PlPlanStyle *st, PlPlanMark m)
{
  switch (m)
    {
    case PL_PLAN_MARK_VISIBLE: return &st->cell_visible;
    case PL_PLAN_MARK_PVS: return &st->cell_pvs;
    case PL_PLAN_MARK_CULLED: return &st->cell_culled;
    case PL_PLAN_MARK_NEUTRAL: default: return &st->cell_neutral;
    }
}

static gboolean
cell_on (const PlPlanPainter *p, const PlPlanFrame *f, const PlCell *c)
{
  return c->storey == f->storey && c->polygon.n >= 3 && _pl_plan_in_clip (p, &c->bounds);
}

static void
draw_cells (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  guint n = s->cells.n;
  p->marks.v = pl_array_reserve (p->marks.v, &p->marks.cap, MAX (n, 1u), 1);
  p->marks.n = n;
  for (guint i = 0; i < n; i++)
    p->marks.v[i] = cell_on (p, f, &s->cells.v[i]) ? (guint8) (pl_plan_cell_mark (f, i) + 1) : 0;
  for (PlPlanMark m = PL_PLAN_MARK_NEUTRAL; m <= PL_PLAN_MARK_CULLED; m++)
    {
      cairo_new_path (cr);
      gboolean any = FALSE;
      for (guint i = 0; i < n; i++)
        if (p->marks.v[i] == m + 1)
          {
            _pl_plan_polygon_path (cr, s->cells.v[i].polygon.v, s->cells.v[i].polygon.n);
            any = TRUE;
          }
      if (any)
        {
          _pl_plan_set_color (cr, cell_fill (&p->style, m));
          cairo_fill (cr);
        }
    }

  /* Stairwells: treads across the longer side, every 0.3 m. */
  cairo_save (cr);
  cairo_new_path (cr);
  PlBox2 all = pl_box2_empty ();
  for (guint i = 0; i < n; i++)
    if (p->marks.v[i] && s->cells.v[i].kind == PL_CELL_STAIRWELL)
      {
        const PlCell *c = &s->cells.v[i];
        _pl_plan_polygon_path (cr, c->polygon.v, c->polygon.n);
        pl_box2_add (&all, c->bounds.min);
        pl_box2_add (&all, c->bounds.max);
      }
  if (all.min.x <= all.max.x)
    {
      cairo_clip (cr);
      gboolean along_x = all.max.x - all.min.x >= all.max.y - all.min.y;
      double lo = along_x ? all.min.x : all.min.y, hi = along_x ? all.max.x : all.max.y;
      for (double t = lo + 0.15; t < hi; t += 0.3)
        {
          if (along_x)
            {
              cairo_move_to (cr, t, all.min.y);
              cairo_line_to (cr, t, all.max.y);
            }
          else
            {
              cairo_move_to (cr, all.min.x, t);
              cairo_line_to (cr, all.max.x, t);
            }
        }
      _pl_plan_set_color (cr, &p->style.stair_hatch);
      _pl_plan_set_width (p, cr, 1.0);
      cairo_stroke (cr);
    }
  cairo_restore (cr);

  cairo_new_path (cr);
  for (guint i = 0; i < n; i++)
    if (p->marks.v[i])
      _pl_plan_polygon_path (cr, s->cells.v[i].polygon.v, s->cells.v[i].polygon.n);
  _pl_plan_set_color (cr, &p->style.cell_outline);
  _pl_plan_set_width (p, cr, 0.75);
  cairo_stroke (cr);
}

/* ---- sight ---- */

/* Figure 5: every expanded step's wedge inside the cell it entered, filled
 * as one union, with the bounds that narrowed it drawn across each cell. */
static void
draw_dv_wedges (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  const PlDvTrace *t = f->trace;
  guint n = pl_dv_trace_n_steps (t);
  cairo_new_path (cr);
  for (guint i = 0; i < n; i++)
    {
      const PlDvStep *st = pl_dv_trace_get_step (t, i);
      if (st->covered_by >= 0 || st->cell >= s->cells.n || !cell_on (p, f, &s->cells.v[st->cell]) || st->wedge.ray)
        continue;
      const PlCell *c = &s->cells.v[st->cell];
      guint m = clip_to_wedge (p, &st->wedge, c->polygon.v, c->polygon.n);
      if (m >= 3)
        _pl_plan_polygon_path (cr, p->poly.v, m);
    }
  cairo_set_fill_rule (cr, CAIRO_FILL_RULE_WINDING);
  _pl_plan_set_color (cr, &p->style.wedge);
  cairo_fill (cr);

  cairo_new_path (cr);
  for (guint i = 0; i < n; i++)
    {
      const PlDvStep *st = pl_dv_trace_get_step (t, i);
      if (st->covered_by >= 0 || st->cell >= s->cells.n || !cell_on (p, f, &s->cells.v[st->cell]) || st->wedge.full)
        continue;
      bound_segment (cr, st->wedge.apex, st->wedge.right_pt, &s->cells.v[st->cell]);
      bound_segment (cr, st->wedge.apex, st->wedge.left_pt, &s->cells.v[st->cell]);
    }
  _pl_plan_set_color (cr, &p->style.wedge_edge);
  _pl_plan_set_width (p, cr, 1.0);
  cairo_stroke (cr);
}

/* Figure 6: the view frustum alone, as view frustum culling sees it: over
 * every cell of the storey, walls or not. */
static void
draw_frustum (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f, const PlWedge *w, const PlRgba *fill)
{
  const PlScene *s = f->scene;
  cairo_new_path (cr);
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      if (!cell_on (p, f, c) || !pl_wedge_meets_box (w, &c->bounds))
        continue;
      guint m = clip_to_wedge (p, w, c->polygon.v, c->polygon.n);
      if (m >= 3)
        _pl_plan_polygon_path (cr, p->poly.v, m);
    }
  cairo_set_fill_rule (cr, CAIRO_FILL_RULE_WINDING);
  _pl_plan_set_color (cr, fill);
  cairo_fill (cr);
}

/* A trace step: the wedge from the eye to the far side of its cell, the cell
 * part stronger, the bounds as lines, the portal sequence as thick strokes
 * and the cell outlined. */
static void
draw_highlight (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  const PlDvTrace *t = f->trace;
  if (f->highlight_step < 0 || (guint) f->highlight_step >= pl_dv_trace_n_steps (t))
    return;
  const PlDvStep *st = pl_dv_trace_get_step (t, (guint) f->highlight_step);
  const PlRgba *hl = &p->style.highlight;
  const PlCell *c = st->cell < s->cells.n ? &s->cells.v[st->cell] : NULL;
  gboolean here = c != NULL && c->storey == f->storey && c->polygon.n >= 3;

  if (here)
    {
      /* The sector from the eye up to the cell's far side. */
      PlBox2 reach = c->bounds;
      pl_box2_add (&reach, st->wedge.apex);
      PlVec2 q[4];
      box_polygon (&reach, q);
      guint m = clip_to_wedge (p, &st->wedge, q, 4);
      if (m >= 3)
        {
          cairo_new_path (cr);
          _pl_plan_polygon_path (cr, p->poly.v, m);
          cairo_set_source_rgba (cr, hl->r, hl->g, hl->b, 0.10);
          cairo_fill (cr);
        }
      m = clip_to_wedge (p, &st->wedge, c->polygon.v, c->polygon.n);
      if (m >= 3)
        {
          cairo_new_path (cr);
          _pl_plan_polygon_path (cr, p->poly.v, m);
          cairo_set_source_rgba (cr, hl->r, hl->g, hl->b, 0.30);
          cairo_fill (cr);
        }
      if (!st->wedge.full)
        {
          cairo_new_path (cr);
          PlVec2 bounds[2] = { st->wedge.right_pt, st->wedge.left_pt };
          for (int k = 0; k < 2; k++)
            {
              PlVec2 d = pl_vec2_sub (bounds[k], st->wedge.apex);
              double t0, t1;
              if (ray_in_convex (st->wedge.apex, d, c->polygon.v, c->polygon.n, &t0, &t1))
                {
                  PlVec2 e = pl_vec2_add (st->wedge.apex, pl_vec2_scale (d, t1));
                  cairo_move_to (cr, st->wedge.apex.x, st->wedge.apex.y);
                  cairo_line_to (cr, e.x, e.y);
                }
            }
          _pl_plan_set_color (cr, hl);
          _pl_plan_set_width (p, cr, 1.25);
          cairo_stroke (cr);
        }
    }

  guint seq[256];
  guint len = MIN (pl_dv_trace_portal_sequence (t, (guint) f->highlight_step, seq, G_N_ELEMENTS (seq)),
                   (guint) G_N_ELEMENTS (seq));
  cairo_new_path (cr);
  for (guint k = 0; k < len; k++)
    {
      const PlPortal *po = seq[k] < s->portals.n ? &s->portals.v[seq[k]] : NULL;
      if (po == NULL || po->kind == PL_PORTAL_STAIR || s->cells.v[po->cell[0]].storey != f->storey)
        continue;
      cairo_move_to (cr, po->a.x, po->a.y);
      cairo_line_to (cr, po->b.x, po->b.y);
    }
  _pl_plan_set_color (cr, hl);
  _pl_plan_set_width (p, cr, 4.0);
  cairo_set_line_cap (cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke (cr);
  cairo_set_line_cap (cr, CAIRO_LINE_CAP_BUTT);

  if (here)
    {
      cairo_new_path (cr);
      _pl_plan_polygon_path (cr, c->polygon.v, c->polygon.n);
      _pl_plan_set_width (p, cr, 2.0);
      double dash[2] = { 6 * p->px, 4 * p->px };
      cairo_set_dash (cr, dash, 2, 0);
      cairo_stroke (cr);
      cairo_set_dash (cr, NULL, 0, 0);
    }
}

static void
draw_selection (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  if (f->selected_object < 0 || (guint) f->selected_object >= s->objects.n)
    return;
  const PlObject *o = &s->objects.v[f->selected_object];
  if (o->storey != f->storey)
    return;
  cairo_new_path (cr);
  _pl_plan_polygon_path (cr, o->footprint, 4);
  const PlRgba *c = &p->style.selection;
  cairo_set_source_rgba (cr, c->r, c->g, c->b, 0.25);
  cairo_fill_preserve (cr);
  _pl_plan_set_color (cr, c);
  _pl_plan_set_width (p, cr, 2.5);
  cairo_set_line_join (cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke (cr);
  cairo_set_line_join (cr, CAIRO_LINE_JOIN_MITER);
}

/* The eye as a disc with a white rim, the frustum's bounds for a short
 * distance, and a tint between them. */
static void
draw_viewer (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlView *v = f->view;
  if (v->storey != f->storey)
    return;
  PlWedge w;
  pl_wedge_from_view (v, &w);
  PlVec2 eye = pl_vec2 (v->eye.x, v->eye.y);
  double reach = MAX (2.0, 60 * p->px);
  const PlRgba *c = &p->style.viewer;
  if (!w.full)
    {
      PlVec2 r = pl_vec2_scale (w.right, reach / MAX (w.right_len, 1e-300));
      PlVec2 l = pl_vec2_scale (w.left, reach / MAX (w.left_len, 1e-300));
      double a0 = atan2 (r.y, r.x), a1 = atan2 (l.y, l.x);
      if (a1 < a0)
        a1 += 2 * G_PI;
      cairo_new_path (cr);
      cairo_move_to (cr, eye.x, eye.y);
      cairo_arc (cr, eye.x, eye.y, reach, a0, a1);
      cairo_close_path (cr);
      cairo_set_source_rgba (cr, c->r, c->g, c->b, 0.18);
      cairo_fill (cr);
      cairo_new_path (cr);
      cairo_move_to (cr, eye.x + r.x, eye.y + r.y);
      cairo_line_to (cr, eye.x, eye.y);
      cairo_line_to (cr, eye.x + l.x, eye.y + l.y);
      _pl_plan_set_color (cr, c);
      _pl_plan_set_width (p, cr, 1.5);
      cairo_stroke (cr);
    }
  double rad = 6 * p->px;
  cairo_new_path (cr);
  cairo_arc (cr, eye.x, eye.y, rad, 0, 2 * G_PI);
  _pl_plan_set_color (cr, c);
  cairo_fill_preserve (cr);
  cairo_set_source_rgb (cr, 1, 1, 1);
  _pl_plan_set_width (p, cr, 2.0);
  cairo_stroke (cr);
  /* The direction of sight. */
  cairo_new_path (cr);
  cairo_move_to (cr, eye.x, eye.y);
  cairo_line_to (cr, eye.x + cos (v->yaw) * 14 * p->px, eye.y + sin (v->yaw) * 14 * p->px);
  _pl_plan_set_color (cr, c);
  _pl_plan_set_width (p, cr, 2.5);
  cairo_set_line_cap (cr, CAIRO_LINE_CAP_ROUND);
  cairo_stroke (cr);
  cairo_set_line_cap (cr, CAIRO_LINE_CAP_BUTT);
}

/* Cell names near the top of each cell, in pixels (never mirrored), where
 * they fit; each on a pale plate so it reads over furniture. Plates are one
 * fill, the text glyph runs from the font cache (a stroked outline halo
 * would cost more than the rest of the plan). */
static void
draw_labels (PlPlanPainter *p, cairo_t *cr, const PlPlanTransform *t, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  cairo_save (cr);
  cairo_set_matrix (cr, &p->base);
  cairo_select_font_face (cr, "Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size (cr, 11);
  p->poly.n = 0;
  for (guint pass = 0; pass < 2; pass++)
    {
      cairo_new_path (cr);
      for (guint i = 0; i < s->cells.n; i++)
        {
          const PlCell *c = &s->cells.v[i];
          if (!cell_on (p, f, c) || c->name == NULL || c->name[0] == '\0')
            continue;
          double w = (c->bounds.max.x - c->bounds.min.x) * t->scale, h = (c->bounds.max.y - c->bounds.min.y) * t->scale;
          if (h < 20)
            continue;
          cairo_text_extents_t ext;
          cairo_text_extents (cr, c->name, &ext);
          if (ext.width + 10 > w)
            continue;
          PlVec2 top = pl_plan_transform_to_screen (t, pl_vec2 ((c->bounds.min.x + c->bounds.max.x) / 2, c->bounds.max.y));
          double x = top.x - ext.width / 2, y = top.y + 5;
          if (pass == 0)
            cairo_rectangle (cr, floor (x - 3), floor (y), ceil (ext.width + 6), ceil (ext.height + 4));
          else
            {
              cairo_move_to (cr, x - ext.x_bearing, y + 2 - ext.y_bearing);
              cairo_show_text (cr, c->name);
            }
        }
      if (pass == 0)
        {
          const PlRgba *plate = &p->style.cell_neutral;
          cairo_set_source_rgba (cr, plate->r, plate->g, plate->b, 0.75);
          cairo_fill (cr);
          _pl_plan_set_color (cr, &p->style.label);
        }
    }
  cairo_restore (cr);
}

void
pl_plan_painter_draw (PlPlanPainter *p, cairo_t *cr, const PlPlanTransform *t, const PlPlanFrame *f)
{
  pl_plan_painter_draw_layers (p, cr, t, f, PL_PLAN_LAYERS_ALL);
}

void
pl_plan_painter_draw_layers (PlPlanPainter *p, cairo_t *cr, const PlPlanTransform *t, const PlPlanFrame *f,
                             PlPlanLayers layers)
{
  g_return_if_fail (f->scene != NULL);
  const PlScene *s = f->scene;
  cairo_save (cr);
  cairo_get_matrix (cr, &p->base);
  if (layers & PL_PLAN_LAYER_CELLS)
    {
      _pl_plan_set_color (cr, &p->style.background);
      cairo_paint (cr);
    }

  pl_plan_transform_apply (t, cr);
  p->px = 1 / t->scale;
  double x0, y0, x1, y1;
  cairo_clip_extents (cr, &x0, &y0, &x1, &y1);
  double grow = 8 * p->px;
  p->clip.min = pl_vec2 (MIN (x0, x1) - grow, MIN (y0, y1) - grow);
  p->clip.max = pl_vec2 (MAX (x0, x1) + grow, MAX (y0, y1) + grow);
  cairo_set_line_join (cr, CAIRO_LINE_JOIN_MITER);
  _pl_plan_sync_openings (p, s);

  if (layers & PL_PLAN_LAYER_CELLS)
    draw_cells (p, cr, f);
  if ((layers & PL_PLAN_LAYER_SIGHT) && (f->show & PL_PLAN_SHOW_WEDGES))
    {
      if (f->overlay == PL_PLAN_OVERLAY_DV && f->trace != NULL)
        draw_dv_wedges (p, cr, f);
      else if (f->overlay == PL_PLAN_OVERLAY_PVS && f->view != NULL && f->view->storey == f->storey)
        {
          PlWedge w;
          pl_wedge_from_view (f->view, &w);
          draw_frustum (p, cr, f, &w, &p->style.frustum);
        }
    }
  if (layers & PL_PLAN_LAYER_BUILT)
    {
      if (f->show & PL_PLAN_SHOW_PORTALS)
        _pl_plan_draw_portals (p, cr, f);
      _pl_plan_draw_walls (p, cr, f);
      _pl_plan_draw_openings (p, cr, f);
      _pl_plan_draw_objects (p, cr, f);
    }
  if (layers & PL_PLAN_LAYER_MARKS)
    {
      if (f->trace != NULL)
        draw_highlight (p, cr, f);
      draw_selection (p, cr, f);
      if (f->show & PL_PLAN_SHOW_LABELS)
        draw_labels (p, cr, t, f);
    }
  if ((layers & PL_PLAN_LAYER_VIEWER) && (f->show & PL_PLAN_SHOW_VIEWER) && f->view != NULL)
    draw_viewer (p, cr, f);
  cairo_restore (cr);
}
