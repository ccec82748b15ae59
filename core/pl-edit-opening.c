/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "pl-edit-opening"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-edit-opening.h"
#include "pl-geom.h"

G_DEFINE_QUARK (pl-edit-opening-error-quark, pl_edit_opening_error)

/* The narrowest opening worth cutting, and the clearance kept under a wall's top. */
#define MIN_WIDTH   0.5
#define TOP_CLEAR   0.05
#define MIN_HEIGHT  0.3

void
pl_opening_spec_init (PlOpeningSpec *spec, PlOpeningKind kind)
{
  spec->kind = kind;
  if (kind == PL_OPENING_DOOR)
    {
      spec->width = 0.9;
      spec->sill = 0.0;
      spec->head = 2.1;
    }
  else
    {
      spec->width = 1.2;
      spec->sill = 0.9;
      spec->head = 2.1;
    }
}

static double
wall_length (const PlWall *w)
{
  return hypot (w->b.x - w->a.x, w->b.y - w->a.y);
}

/* The point `t` metres from a along the wall; the ends are returned exactly. */
static PlVec2
wall_point (const PlWall *w, double len, double t)
{
  if (t <= 0)
    return w->a;
  if (t >= len)
    return w->b;
  return pl_vec2_lerp (w->a, w->b, t / len);
}

/* Clips the wall's centre line to the convex CCW cell polygon; an edge the
 * line runs along counts as inside when the line is within PL_OPENING_TOL of
 * it (the line lies on the boundary). Writes [*t0, *t1] in metres from a;
 * FALSE when nothing is left. */
static gboolean
clip_to_cell (const PlWall *w, double len, const PlCell *c, double *t0, double *t1)
{
  PlVec2 u = pl_vec2_scale (pl_vec2_sub (w->b, w->a), 1.0 / len);
  double lo = 0, hi = len;
  for (guint k = 0; k < c->polygon.n; k++)
    {
      PlVec2 e0 = c->polygon.v[k], e1 = c->polygon.v[(k + 1) % c->polygon.n];
      PlVec2 e = pl_vec2_sub (e1, e0);
      double el = hypot (e.x, e.y);
      if (!(el > 0))
        continue;
      PlVec2 nin = pl_vec2 (-e.y / el, e.x / el);
      double c0 = pl_vec2_dot (nin, pl_vec2_sub (w->a, e0));
      double k1 = pl_vec2_dot (nin, u);
      /* An edge along the wall: the line must lie on it or inside. Crossing
       * edges cut exactly where they cross, so the ends of the shared part
       * fall on the cell's corners. */
      if (fabs (k1) < 1e-12)
        {
          if (c0 < -PL_OPENING_TOL)
            return FALSE;
          continue;
        }
      double t = -c0 / k1;
      if (k1 > 0)
        lo = MAX (lo, t);
      else
        hi = MIN (hi, t);
    }
  *t0 = lo;
  *t1 = hi;
  return hi - lo > PL_OPENING_TOL;
}

/* The cell on one side of the wall at distance t: probed just off the
 * centre line, then off the wall's face. */
static gint
cell_beside (const PlScene *scene, const PlWall *w, double len, double t, double side)
{
  PlVec2 f = wall_point (w, len, t);
  PlVec2 n = pl_vec2 (-(w->b.y - w->a.y) / len, (w->b.x - w->a.x) / len);
  const double offsets[2] = { 0.01, w->thickness / 2 + 0.01 };
  for (guint i = 0; i < 2; i++)
    {
      guint cell;
      PlVec2 q = pl_vec2_add (f, pl_vec2_scale (n, side * offsets[i]));
      if (pl_scene_locate (scene, w->storey, q, &cell, 1) > 0)
        return (gint) cell;
    }
  return -1;
}

/* TRUE when [s, s + width] keeps a jamb from every other opening of the wall. */
static gboolean
clear_of_openings (const PlScene *scene, guint wall, double s, double width)
{
  for (guint i = 0; i < scene->openings.n; i++)
    {
      const PlOpening *o = &scene->openings.v[i];
      if (o->wall != wall)
        continue;
      if (s < o->offset + o->width + PL_OPENING_JAMB - PL_OPENING_TOL &&
          o->offset < s + width + PL_OPENING_JAMB - PL_OPENING_TOL)
        return FALSE;
    }
  return TRUE;
}

/* The start of a free place for the opening nearest to `start` in
 * [lo, hi - width]: the wanted place, or just beside one of the openings. */
static gboolean
fit_opening (const PlScene *scene, guint wall, double lo, double hi, double width, double *start)
{
  double want = CLAMP (*start, lo, hi - width), best = want, best_d = G_MAXDOUBLE;
  if (clear_of_openings (scene, wall, want, width))
    {
      *start = want;
      return TRUE;
    }
  for (guint i = 0; i < scene->openings.n; i++)
    {
      const PlOpening *o = &scene->openings.v[i];
      if (o->wall != wall)
        continue;
      const double candidates[2] = { o->offset + o->width + PL_OPENING_JAMB,
                                     o->offset - PL_OPENING_JAMB - width };
      for (guint k = 0; k < 2; k++)
        {
          double s = candidates[k];
          if (s < lo - PL_OPENING_TOL || s > hi - width + PL_OPENING_TOL)
            continue;
          s = CLAMP (s, lo, hi - width);
          if (fabs (s - want) < best_d && clear_of_openings (scene, wall, s, width))
            {
              best = s;
              best_d = fabs (s - want);
            }
        }
    }
  *start = best;
  return best_d < G_MAXDOUBLE;
}

/* TRUE when the closed segment ab lies on one edge of the cell. Exact, as the
 * validator decides it. */
static gboolean
on_cell_edge (const PlCell *c, PlVec2 a, PlVec2 b)
{
  for (guint k = 0; k < c->polygon.n; k++)
    {
      PlVec2 e0 = c->polygon.v[k], e1 = c->polygon.v[(k + 1) % c->polygon.n];
      if (pl_point_on_segment (e0, e1, a) && pl_point_on_segment (e0, e1, b))
        return TRUE;
    }
  return FALSE;
}

/* The portal the cut would make must lie exactly on an edge of both cells
 * (docs/scene-format.md); a wall beside the boundary rather than on it, or a
 * slanted one whose rounded points leave the edge, cannot be cut. */
static gboolean
portal_fits (const PlScene *scene, const PlOpeningCut *cut, GError **error)
{
  PlOpeningResult r;
  gboolean ok = TRUE;
  pl_edit_opening_build (scene, cut, &r);
  if (r.portal >= 0)
    {
      const PlPortal *p = &r.portals.v[r.portal];
      for (guint k = 0; k < 2 && ok; k++)
        if (!on_cell_edge (&scene->cells.v[p->cell[k]], p->a, p->b))
          {
            g_set_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_CELL,
                         "walls[%u]: the wall does not lie on the boundary of cells[%u]",
                         cut->wall, p->cell[k]);
            ok = FALSE;
          }
    }
  pl_opening_result_clear (&r);
  return ok;
}

static gint
pick_wall (const PlScene *scene, guint storey, PlVec2 point, double pick_radius)
{
  gint best = -1;
  double best_d2 = G_MAXDOUBLE;
  for (guint i = 0; i < scene->walls.n; i++)
    {
      const PlWall *w = &scene->walls.v[i];
      if (w->storey != storey || !(wall_length (w) > PL_OPENING_TOL))
        continue;
      double r = MAX (w->thickness / 2, pick_radius);
      double d2 = pl_point_segment_dist2 (w->a, w->b, point);
      if (d2 <= r * r && d2 < best_d2)
        {
          best = (gint) i;
          best_d2 = d2;
        }
    }
  return best;
}

gboolean
pl_edit_opening_plan (const PlScene *scene, guint storey, PlVec2 point, const PlOpeningSpec *spec,
                      double pick_radius, PlOpeningCut *cut, GError **error)
{
  memset (cut, 0, sizeof *cut);
  gint wi = storey < scene->storeys.n ? pick_wall (scene, storey, point, pick_radius) : -1;
  if (wi < 0)
    {
      g_set_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_WALL,
                   "no wall at (%.2f, %.2f)", point.x, point.y);
      return FALSE;
    }
  const PlWall *w = &scene->walls.v[wi];
  double len = wall_length (w);
  PlVec2 u = pl_vec2_scale (pl_vec2_sub (w->b, w->a), 1.0 / len);
  double t = CLAMP (pl_vec2_dot (pl_vec2_sub (point, w->a), u), 0.0, len);

  cut->wall = (guint) wi;
  cut->cells[0] = cell_beside (scene, w, len, t, +1);
  cut->cells[1] = cell_beside (scene, w, len, t, -1);
  if (cut->cells[0] < 0 && cut->cells[1] < 0)
    {
      g_set_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_CELL,
                   "walls[%d]: no cell on either side at (%.2f, %.2f)", wi, point.x, point.y);
      return FALSE;
    }

  double lo = 0, hi = len;
  for (guint s = 0; s < 2; s++)
    {
      double a, b;
      if (cut->cells[s] < 0)
        continue;
      if (!clip_to_cell (w, len, &scene->cells.v[cut->cells[s]], &a, &b))
        a = b = t;
      lo = MAX (lo, a);
      hi = MIN (hi, b);
    }
  cut->span[0] = lo;
  cut->span[1] = hi;

  double width = MIN (spec->width, hi - lo - 2 * PL_OPENING_JAMB);
  if (!(width >= MIN_WIDTH))
    {
      g_set_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_ROOM,
                   "walls[%d]: only %.2f m shared by the cells there, too short for an opening",
                   wi, MAX (hi - lo, 0.0));
      return FALSE;
    }
  double start = t - width / 2;
  if (!fit_opening (scene, cut->wall, lo + PL_OPENING_JAMB, hi - PL_OPENING_JAMB, width, &start))
    {
      g_set_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_NO_ROOM,
                   "walls[%d]: no room for another opening between the others", wi);
      return FALSE;
    }

  double head = MIN (spec->head, w->height - TOP_CLEAR);
  double sill = spec->kind == PL_OPENING_DOOR ? 0.0 : MAX (spec->sill, 0.0);
  if (!(head - sill >= MIN_HEIGHT))
    {
      g_set_error (error, PL_EDIT_OPENING_ERROR, PL_EDIT_OPENING_ERROR_TOO_LOW,
                   "walls[%d]: %.2f m high, too low for an opening", wi, w->height);
      return FALSE;
    }

  PlOpening *o = &cut->opening;
  o->kind = spec->kind;
  o->wall = cut->wall;
  o->offset = start;
  o->width = width;
  o->sill = sill;
  o->head = head;
  /* A new door is cut to pass through: it starts open. */
  o->open = spec->kind == PL_OPENING_DOOR;
  o->hinge = PL_HINGE_START;
  o->swing = 1;
  return portal_fits (scene, cut, error);
}

/* TRUE when an existing opening of the wall crosses the point t. */
static gboolean
opening_straddles (const PlScene *scene, guint wall, double t)
{
  for (guint i = 0; i < scene->openings.n; i++)
    {
      const PlOpening *o = &scene->openings.v[i];
      if (o->wall == wall && o->offset < t - PL_OPENING_TOL && o->offset + o->width > t + PL_OPENING_TOL)
        return TRUE;
    }
  return FALSE;
}

#define COPY_ALL(dst, src) G_STMT_START { \
    for (guint i_ = 0; i_ < (src).n; i_++) PL_ARRAY_APPEND ((dst), (src).v[i_]); \
  } G_STMT_END

void
pl_edit_opening_build (const PlScene *scene, const PlOpeningCut *cut, PlOpeningResult *out)
{
  memset (out, 0, sizeof *out);
  COPY_ALL (out->walls, scene->walls);
  COPY_ALL (out->openings, scene->openings);
  COPY_ALL (out->portals, scene->portals);

  const PlWall w = scene->walls.v[cut->wall];
  double len = wall_length (&w);
  /* Piece boundaries along the original wall: 0, the split points, len. */
  double bounds[4];
  guint n_bounds = 0;
  bounds[n_bounds++] = 0;
  for (guint s = 0; s < 2; s++)
    {
      double t = cut->span[s];
      if (t > PL_OPENING_TOL && t < len - PL_OPENING_TOL && !opening_straddles (scene, cut->wall, t))
        bounds[n_bounds++] = t;
    }
  bounds[n_bounds++] = len;

  /* Piece k is [bounds[k], bounds[k+1]]: the first keeps the wall's index. */
  guint n_pieces = n_bounds - 1;
  guint piece_wall[3];
  for (guint k = 0; k < n_pieces; k++)
    {
      PlWall piece = w;
      piece.a = wall_point (&w, len, bounds[k]);
      piece.b = wall_point (&w, len, bounds[k + 1]);
      if (k == 0)
        {
          out->walls.v[cut->wall] = piece;
          piece_wall[k] = cut->wall;
        }
      else
        {
          PL_ARRAY_APPEND (out->walls, piece);
          piece_wall[k] = out->walls.n - 1;
        }
    }
  out->n_split = n_pieces - 1;

  /* Every opening of the wall, the new one included, onto its piece. */
  PL_ARRAY_APPEND (out->openings, cut->opening);
  out->opening = out->openings.n - 1;
  for (guint i = 0; i < out->openings.n; i++)
    {
      PlOpening *o = &out->openings.v[i];
      if (o->wall != cut->wall)
        continue;
      guint k = 0;
      while (k + 1 < n_pieces && o->offset >= bounds[k + 1] - PL_OPENING_TOL)
        k++;
      o->wall = piece_wall[k];
      o->offset = MAX (o->offset - bounds[k], 0.0);
    }

  out->portal = -1;
  if (cut->cells[0] >= 0 && cut->cells[1] >= 0 && cut->cells[0] != cut->cells[1])
    {
      const PlOpening *o = &out->openings.v[out->opening];
      const PlWall *pw = &out->walls.v[o->wall];
      PlVec2 d = pl_vec2_sub (pw->b, pw->a);
      double plen = sqrt (pl_vec2_dot (d, d));
      /* The same construction as pl_scene_opening_segment(). */
      PlPortal p = { 0 };
      p.kind = o->kind == PL_OPENING_DOOR ? PL_PORTAL_DOOR : PL_PORTAL_WINDOW;
      p.cell[0] = (guint) cut->cells[0];
      p.cell[1] = (guint) cut->cells[1];
      p.a = pl_vec2_lerp (pw->a, pw->b, o->offset / plen);
      p.b = pl_vec2_lerp (pw->a, pw->b, (o->offset + o->width) / plen);
      p.opening = (gint) out->opening;
      PL_ARRAY_APPEND (out->portals, p);
      out->portal = (gint) out->portals.n - 1;
    }
}

void
pl_opening_result_clear (PlOpeningResult *r)
{
  PL_ARRAY_CLEAR (r->walls);
  PL_ARRAY_CLEAR (r->openings);
  PL_ARRAY_CLEAR (r->portals);
}

PlCommand *
pl_edit_opening_command (const PlScene *scene, const PlOpeningCut *cut)
{
  PlOpeningResult r;
  pl_edit_opening_build (scene, cut, &r);
  PlCommand *c = pl_command_new_topology (scene, PL_COMMAND_CUT_OPENING,
                                          r.walls.v, r.walls.n, r.openings.v, r.openings.n,
                                          r.portals.v, r.portals.n);
  pl_opening_result_clear (&r);
  return c;
}
