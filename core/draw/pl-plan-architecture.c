/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-architecture.c: the built layers of the plan — portals, walls with
 * their openings left clear, windows, doors and furniture footprints. Each
 * layer gathers every part of one colour into one path. */
#define G_LOG_DOMAIN "pl-draw"
#include "config.h"

#include <math.h>

#include "pl-plan-private.h"
#include "pl-catalog.h"

void
_pl_plan_polygon_path (cairo_t *cr, const PlVec2 *v, guint n)
{
  if (n == 0)
    return;
  cairo_move_to (cr, v[0].x, v[0].y);
  for (guint i = 1; i < n; i++)
    cairo_line_to (cr, v[i].x, v[i].y);
  cairo_close_path (cr);
}

void
_pl_plan_sync_openings (PlPlanPainter *p, const PlScene *s)
{
  if (p->scene == s && p->revision == s->revision && p->n_walls == s->walls.n && p->n_openings == s->openings.n &&
      p->wall_open_start != NULL)
    return;
  g_free (p->wall_open_start);
  g_free (p->wall_open);
  p->scene = s;
  p->revision = s->revision;
  p->n_walls = s->walls.n;
  p->n_openings = s->openings.n;
  p->wall_open_start = g_new0 (guint, s->walls.n + 1);
  p->wall_open = g_new (guint, MAX (s->openings.n, 1u));
  for (guint o = 0; o < s->openings.n; o++)
    if (s->openings.v[o].wall < s->walls.n)
      p->wall_open_start[s->openings.v[o].wall + 1]++;
  for (guint w = 0; w < s->walls.n; w++)
    p->wall_open_start[w + 1] += p->wall_open_start[w];
  g_autofree guint *fill = g_memdup2 (p->wall_open_start, (s->walls.n + 1) * sizeof (guint));
  for (guint o = 0; o < s->openings.n; o++)
    if (s->openings.v[o].wall < s->walls.n)
      p->wall_open[fill[s->openings.v[o].wall]++] = o;
  /* A wall carries a handful of openings: insertion sort by offset. */
  for (guint w = 0; w < s->walls.n; w++)
    for (guint k = p->wall_open_start[w] + 1; k < p->wall_open_start[w + 1]; k++)
      {
        guint o = p->wall_open[k], j = k;
        for (; j > p->wall_open_start[w] && s->openings.v[p->wall_open[j - 1]].offset > s->openings.v[o].offset; j--)
          p->wall_open[j] = p->wall_open[j - 1];
        p->wall_open[j] = o;
      }
}

/* ---- walls ---- */

typedef struct {
  PlVec2 a, d, n;       /* start, unit direction, unit normal (left of a→b) */
  double len, half;     /* length, half thickness */
} WallFrame;

static gboolean
wall_frame (const PlWall *w, WallFrame *f)
{
  PlVec2 d = pl_vec2_sub (w->b, w->a);
  f->len = sqrt (pl_vec2_dot (d, d));
  if (!(f->len > 0))
    return FALSE;
  f->a = w->a;
  f->d = pl_vec2_scale (d, 1 / f->len);
  f->n = pl_vec2 (-f->d.y, f->d.x);
  f->half = w->thickness / 2;
  return TRUE;
}

static inline PlVec2
wall_point (const WallFrame *f, double u, double v)
{
  return pl_vec2 (f->a.x + f->d.x * u + f->n.x * v, f->a.y + f->d.y * u + f->n.y * v);
}

static void
wall_rect (cairo_t *cr, const WallFrame *f, double u0, double u1, double v0, double v1)
{
  PlVec2 q[4] = { wall_point (f, u0, v0), wall_point (f, u1, v0), wall_point (f, u1, v1), wall_point (f, u0, v1) };
  _pl_plan_polygon_path (cr, q, 4);
}

/* `reach`: how far (metres) what is drawn for the wall reaches out of its
 * centre line beyond half its thickness (a door leaf swung open). */
static gboolean
wall_visible (const PlPlanPainter *p, const PlWall *w, double reach)
{
  PlBox2 b = pl_box2_empty ();
  pl_box2_add (&b, w->a);
  pl_box2_add (&b, w->b);
  double h = w->thickness / 2 + reach + 2 * p->px;
  b.min.x -= h; b.min.y -= h; b.max.x += h; b.max.y += h;
  return _pl_plan_in_clip (p, &b);
}

/* The solid stretches of each wall: its length less its openings, each end
 * pushed out by half the thickness so that corners close. */
void
_pl_plan_draw_walls (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  cairo_new_path (cr);
  for (guint w = 0; w < s->walls.n; w++)
    {
      const PlWall *wall = &s->walls.v[w];
      WallFrame fr;
      if (wall->storey != f->storey || !wall_visible (p, wall, 0) || !wall_frame (wall, &fr))
        continue;
      /* A wall drawn thinner than a pixel and a half disappears at low zoom. */
      double half = MAX (fr.half, 0.75 * p->px);
      double u = -fr.half;
      for (guint k = p->wall_open_start[w]; k < p->wall_open_start[w + 1]; k++)
        {
          const PlOpening *op = &s->openings.v[p->wall_open[k]];
          double u0 = CLAMP (op->offset, 0, fr.len), u1 = CLAMP (op->offset + op->width, u0, fr.len);
          if (u0 > u)
            wall_rect (cr, &fr, u, u0, -half, half);
          u = MAX (u, u1);
        }
      if (fr.len + fr.half > u)
        wall_rect (cr, &fr, u, fr.len + fr.half, -half, half);
    }
  cairo_set_fill_rule (cr, CAIRO_FILL_RULE_WINDING);
  _pl_plan_set_color (cr, &p->style.wall);
  cairo_fill (cr);
}

/* ---- openings ---- */

gboolean
pl_plan_door_leaf (const PlScene *s, guint opening, PlVec2 *hinge, PlVec2 *free_end, PlVec2 *closed_end)
{
  if (opening >= s->openings.n)
    return FALSE;
  const PlOpening *op = &s->openings.v[opening];
  WallFrame fr;
  if (op->kind != PL_OPENING_DOOR || op->wall >= s->walls.n || !wall_frame (&s->walls.v[op->wall], &fr))
    return FALSE;
  double u0 = CLAMP (op->offset, 0, fr.len), u1 = CLAMP (op->offset + op->width, u0, fr.len);
  double e = op->hinge == PL_HINGE_END ? -1 : 1, sw = op->swing < 0 ? -1 : 1, width = u1 - u0;
  /* As the model builds it: hinged at one jamb on the face of the swing
   * side, lying along the wall when closed, turned 90° when open. */
  double uh = op->hinge == PL_HINGE_END ? u1 : u0;
  PlVec2 h = wall_point (&fr, uh, sw * fr.half);
  PlVec2 closed = wall_point (&fr, uh + e * width, sw * fr.half);
  PlVec2 open = pl_vec2_add (h, pl_vec2_scale (fr.n, sw * width));
  if (hinge)
    *hinge = h;
  if (closed_end)
    *closed_end = closed;
  if (free_end)
    *free_end = op->open ? open : closed;
  return TRUE;
}

static void
door_arc (cairo_t *cr, PlVec2 h, PlVec2 from, PlVec2 to)
{
  PlVec2 a = pl_vec2_sub (from, h), b = pl_vec2_sub (to, h);
  double r = sqrt (pl_vec2_dot (a, a));
  double a0 = atan2 (a.y, a.x), a1 = atan2 (b.y, b.x);
  cairo_new_sub_path (cr);
  if (pl_vec2_cross (a, b) >= 0)
    cairo_arc (cr, h.x, h.y, r, a0, a1 < a0 ? a1 + 2 * G_PI : a1);
  else
    cairo_arc_negative (cr, h.x, h.y, r, a0, a1 > a0 ? a1 - 2 * G_PI : a1);
}

typedef enum { PASS_WINDOW_FILL, PASS_WINDOW_LINES, PASS_OPEN_LEAF, PASS_ARC, PASS_CLOSED_LEAF, N_PASSES } OpeningPass;

/* Windows: the gap filled pale with two glazing lines; doors: the leaf, and
 * for an open door the arc it swung through. */
void
_pl_plan_draw_openings (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  const PlPlanStyle *st = &p->style;
  for (int pass = 0; pass < N_PASSES; pass++)
    {
      cairo_new_path (cr);
      gboolean any = FALSE;
      for (guint o = 0; o < s->openings.n; o++)
        {
          const PlOpening *op = &s->openings.v[o];
          if (op->wall >= s->walls.n)
            continue;
          const PlWall *wall = &s->walls.v[op->wall];
          WallFrame fr;
          if (wall->storey != f->storey || !wall_visible (p, wall, op->width) || !wall_frame (wall, &fr))
            continue;
          double u0 = CLAMP (op->offset, 0, fr.len), u1 = CLAMP (op->offset + op->width, u0, fr.len);
          gboolean window = op->kind == PL_OPENING_WINDOW;
          PlVec2 h, free_end, closed_end;
          switch (pass)
            {
            case PASS_WINDOW_FILL:
              if (!window)
                continue;
              wall_rect (cr, &fr, u0, u1, -fr.half, fr.half);
              break;
            case PASS_WINDOW_LINES:
              if (!window)
                continue;
              for (int side = -1; side <= 1; side += 2)
                {
                  PlVec2 a = wall_point (&fr, u0, side * fr.half / 3), b = wall_point (&fr, u1, side * fr.half / 3);
                  cairo_move_to (cr, a.x, a.y);
                  cairo_line_to (cr, b.x, b.y);
                }
              break;
            case PASS_OPEN_LEAF:
            case PASS_ARC:
            case PASS_CLOSED_LEAF:
              if (window || !pl_plan_door_leaf (s, o, &h, &free_end, &closed_end) ||
                  (pass == PASS_CLOSED_LEAF) == op->open)
                continue;
              if (pass == PASS_ARC)
                door_arc (cr, h, closed_end, free_end);
              else
                {
                  cairo_move_to (cr, h.x, h.y);
                  cairo_line_to (cr, free_end.x, free_end.y);
                }
              break;
            }
          any = TRUE;
        }
      if (!any)
        continue;
      switch (pass)
        {
        case PASS_WINDOW_FILL:
          cairo_set_source_rgba (cr, st->window.r, st->window.g, st->window.b, 0.25 * st->window.a);
          cairo_fill (cr);
          break;
        case PASS_WINDOW_LINES:
          _pl_plan_set_color (cr, &st->window);
          _pl_plan_set_width (p, cr, 1.2);
          cairo_stroke (cr);
          break;
        case PASS_OPEN_LEAF:
          _pl_plan_set_color (cr, &st->door_leaf);
          _pl_plan_set_width (p, cr, 2.0);
          cairo_stroke (cr);
          break;
        case PASS_ARC:
          _pl_plan_set_color (cr, &st->door_arc);
          _pl_plan_set_width (p, cr, 1.0);
          cairo_stroke (cr);
          break;
        case PASS_CLOSED_LEAF:
          _pl_plan_set_color (cr, &st->door_closed);
          _pl_plan_set_width (p, cr, 3.0);
          cairo_stroke (cr);
          break;
        }
    }
}

/* ---- portals ---- */

/* Passable portals in one colour, blocked ones (closed doors) in another.
 * Stair portals have no segment; the stairwell hatching shows them. */
void
_pl_plan_draw_portals (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  for (int passable = 0; passable <= 1; passable++)
    {
      cairo_new_path (cr);
      gboolean any = FALSE;
      for (guint i = 0; i < s->portals.n; i++)
        {
          const PlPortal *po = &s->portals.v[i];
          if (po->kind == PL_PORTAL_STAIR || po->cell[0] >= s->cells.n ||
              s->cells.v[po->cell[0]].storey != f->storey || pl_scene_portal_passable (s, i) != passable)
            continue;
          PlBox2 b = pl_box2_empty ();
          pl_box2_add (&b, po->a);
          pl_box2_add (&b, po->b);
          if (!_pl_plan_in_clip (p, &b))
            continue;
          cairo_move_to (cr, po->a.x, po->a.y);
          cairo_line_to (cr, po->b.x, po->b.y);
          any = TRUE;
        }
      if (!any)
        continue;
      _pl_plan_set_color (cr, passable ? &p->style.portal_open : &p->style.portal_blocked);
      _pl_plan_set_width (p, cr, 1.5);
      double dash[2] = { 4 * p->px, 3 * p->px };
      cairo_set_dash (cr, dash, 2, 0);
      cairo_stroke (cr);
      cairo_set_dash (cr, NULL, 0, 0);
    }
}

/* ---- furniture ---- */

static const PlRgba *
object_fill (const PlPlanStyle *st, PlPlanMark m)
{
  switch (m)
    {
    case PL_PLAN_MARK_VISIBLE: return &st->object_visible;
    case PL_PLAN_MARK_PVS: return &st->object_pvs;
    case PL_PLAN_MARK_CULLED: return &st->object_culled;
    case PL_PLAN_MARK_NEUTRAL: default: return &st->object_neutral;
    }
}

static gboolean
object_visible (const PlPlanPainter *p, const PlObject *o)
{
  PlBox2 b = { { o->box.min.x, o->box.min.y }, { o->box.max.x, o->box.max.y } };
  return _pl_plan_in_clip (p, &b);
}

/* Footprints filled by culling state (one fill per state), outlined in one
 * stroke. Pieces are drawn from the lowest base up, so what rests on a desk
 * shows on top of it; the order is by index within one height. */
void
_pl_plan_draw_objects (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f)
{
  const PlScene *s = f->scene;
  guint n = s->objects.n;
  p->marks.n = 0;
  p->marks.v = pl_array_reserve (p->marks.v, &p->marks.cap, MAX (n, 1u), 1);
  p->marks.n = n;
  gboolean raised = FALSE;
  double floor_z = f->storey < s->storeys.n ? pl_scene_floor_z (s, f->storey) : 0;
  for (guint i = 0; i < n; i++)
    {
      const PlObject *o = &s->objects.v[i];
      gboolean on = o->storey == f->storey && object_visible (p, o);
      p->marks.v[i] = on ? (guint8) (pl_plan_object_mark (f, i) + 1) : 0;
      raised |= on && o->position.z > floor_z + 0.01;
    }
  /* Two layers: on the floor, then raised (resting on other pieces). */
  for (int layer = 0; layer < (raised ? 2 : 1); layer++)
    {
      for (PlPlanMark m = PL_PLAN_MARK_NEUTRAL; m <= PL_PLAN_MARK_CULLED; m++)
        {
          cairo_new_path (cr);
          gboolean any = FALSE;
          for (guint i = 0; i < n; i++)
            {
              const PlObject *o = &s->objects.v[i];
              if (p->marks.v[i] != m + 1 || (o->position.z > floor_z + 0.01) != (layer == 1))
                continue;
              _pl_plan_polygon_path (cr, o->footprint, 4);
              any = TRUE;
            }
          if (any)
            {
              _pl_plan_set_color (cr, object_fill (&p->style, m));
              cairo_fill (cr);
            }
        }
      cairo_new_path (cr);
      for (guint i = 0; i < n; i++)
        if (p->marks.v[i] && (s->objects.v[i].position.z > floor_z + 0.01) == (layer == 1))
          _pl_plan_polygon_path (cr, s->objects.v[i].footprint, 4);
      _pl_plan_set_color (cr, &p->style.object_outline);
      _pl_plan_set_width (p, cr, 1.0);
      cairo_stroke (cr);
    }
}
