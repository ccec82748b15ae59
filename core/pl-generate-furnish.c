/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Furnishing: the placement engine shared by every room recipe.
 *
 * A room is furnished on a plan of axis-aligned rectangles: the usable floor
 * (the cell less the wall thickness), keep-out zones (door swings and the
 * approach to every doorway, walkways through corridors and open areas), and
 * the footprints already placed. Every piece is turned by a multiple of 90°,
 * so its footprint is a rectangle too and "no overlap" is exact. Pieces keep
 * PL_FURNISH_GAP from each other and from walls. The recipes are in
 * pl-generate-recipes.c. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pl-generate-furnish.h"

/* The catalog name of each kind; a kind the catalog lacks falls back to
 * another (PL_FT_N: none, the piece is left out) or, when required, makes
 * generation fail. */
static const struct {
  const char     *name;
  PlFurnitureKind fallback;
  gboolean        required;
} kinds[PL_FT_N] = {
  [PL_FT_DESK]           = { "desk", PL_FT_N, TRUE },
  [PL_FT_OFFICE_CHAIR]   = { "office-chair", PL_FT_CHAIR, FALSE },
  [PL_FT_CHAIR]          = { "chair", PL_FT_N, TRUE },
  [PL_FT_TABLE]          = { "table", PL_FT_DESK, FALSE },
  [PL_FT_BOOKSHELF]      = { "bookshelf", PL_FT_N, TRUE },
  [PL_FT_FILING_CABINET] = { "filing-cabinet", PL_FT_N, FALSE },
  [PL_FT_SOFA]           = { "sofa", PL_FT_N, FALSE },
  [PL_FT_ARMCHAIR]       = { "armchair", PL_FT_CHAIR, FALSE },
  [PL_FT_COFFEE_TABLE]   = { "coffee-table", PL_FT_N, FALSE },
  [PL_FT_COMPUTER]       = { "computer", PL_FT_N, FALSE },
  [PL_FT_PLANT]          = { "plant", PL_FT_N, FALSE },
  [PL_FT_FLOOR_LAMP]     = { "floor-lamp", PL_FT_N, FALSE },
  [PL_FT_WHITEBOARD]     = { "whiteboard", PL_FT_N, FALSE },
  [PL_FT_LOCKER]         = { "locker", PL_FT_FILING_CABINET, FALSE },
  [PL_FT_BIN]            = { "bin", PL_FT_N, FALSE },
  [PL_FT_CABINET]        = { "cabinet", PL_FT_FILING_CABINET, FALSE },
  [PL_FT_LAB_BENCH]      = { "lab-bench", PL_FT_DESK, FALSE },
  [PL_FT_STAIRCASE]      = { "staircase", PL_FT_N, TRUE },
  [PL_FT_PRINTER]        = { "printer", PL_FT_N, FALSE },
  [PL_FT_COAT_RACK]      = { "coat-rack", PL_FT_N, FALSE },
};

gboolean
pl_furnisher_init (PlFurnisher *f, PlScene *scene, PlRng *rng, GError **error)
{
  memset (f, 0, sizeof *f);
  f->scene = scene;
  f->rng = rng;
  for (guint k = 0; k < PL_FT_N; k++)
    {
      if (!pl_catalog_lookup (scene->catalog, kinds[k].name, &f->types[k]))
        f->types[k] = G_MAXUINT;
      if (f->types[k] == G_MAXUINT && kinds[k].required)
        {
          g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_PRESET,
                       "the furniture catalog has no “%s”", kinds[k].name);
          return FALSE;
        }
    }
  /* Fallbacks resolve after every kind has been looked up (chains end at a
   * required kind or at nothing). */
  for (guint k = 0; k < PL_FT_N; k++)
    {
      PlFurnitureKind fb = kinds[k].fallback;
      while (f->types[k] == G_MAXUINT && fb != PL_FT_N)
        {
          f->types[k] = f->types[fb];
          fb = kinds[fb].fallback;
        }
    }
  return TRUE;
}

/* ---- rectangles and the room state ----------------------------------- */

static inline gboolean
rect_overlap (const Rect *a, const Rect *b, double gap)
{
  return a->x0 < b->x1 + gap && b->x0 < a->x1 + gap && a->y0 < b->y1 + gap && b->y0 < a->y1 + gap;
}

/* Centres and half sizes do not add up exactly in floating point: a piece
 * computed to touch the usable floor's edge may miss it by an ulp. */
#define FIT_EPS 1e-9

static inline gboolean
rect_inside (const Rect *a, const Rect *outer)
{
  return a->x0 >= outer->x0 - FIT_EPS && a->x1 <= outer->x1 + FIT_EPS &&
         a->y0 >= outer->y0 - FIT_EPS && a->y1 <= outer->y1 + FIT_EPS;
}

const PlFurnitureType *
room_type (const Room *r, PlFurnitureKind kind)
{
  guint t = r->f->types[kind];
  return t == G_MAXUINT ? NULL : pl_catalog_get (r->f->scene->catalog, t);
}

/* World half sizes of a piece turned by rot quarter turns. */
void
room_half (const PlFurnitureType *t, guint rot, double *hx, double *hy)
{
  *hx = rot % 2 ? t->half_extent.y : t->half_extent.x;
  *hy = rot % 2 ? t->half_extent.x : t->half_extent.y;
}

/* Local +y (the front) after rot quarter turns counter-clockwise. */
PlVec2
rot_front (guint rot)
{
  static const double fx[4] = { 0, -1, 0, 1 }, fy[4] = { 1, 0, -1, 0 };
  return pl_vec2 (fx[rot % 4], fy[rot % 4]);
}

static double
rot_yaw (guint rot)
{
  static const double yaw[4] = { 0, G_PI / 2, G_PI, -G_PI / 2 };
  return yaw[rot % 4];
}

void
room_block (Room *r, Rect rect)
{
  PL_ARRAY_APPEND (r->blocked, rect);
}

gboolean
room_full (const Room *r)
{
  return r->added >= r->quota;
}

gboolean
room_free (const Room *r, const Rect *rect, double gap)
{
  if (!rect_inside (rect, &r->inner))
    return FALSE;
  for (guint i = 0; i < r->blocked.n; i++)
    if (rect_overlap (rect, &r->blocked.v[i], i < r->n_keepout ? 0 : gap))
      return FALSE;
  return TRUE;
}

gint
room_place (Room *r, PlFurnitureKind kind, double cx, double cy, guint rot)
{
  const PlFurnitureType *t = room_type (r, kind);
  if (t == NULL || room_full (r))
    return -1;
  double hx, hy;
  room_half (t, rot, &hx, &hy);
  Rect rect = { cx - hx, cy - hy, cx + hx, cy + hy };
  if (!room_free (r, &rect, PL_FURNISH_GAP))
    return -1;
  room_block (r, rect);
  r->added++;
  guint o = pl_scene_add_object (r->f->scene, r->f->types[kind], r->storey,
                                 pl_vec3 (cx, cy, r->floor_z), rot_yaw (rot), pl_vec3 (1, 1, 1));
  PlPlaced *p = PL_ARRAY_PUSH (r->placed);
  *p = (PlPlaced) { o, kind, rot, rect, 0 };
  p->support = -1;
  return (gint) (r->placed.n - 1);
}

gint
room_place_on (Room *r, guint support, PlFurnitureKind kind, double u, double v, guint turn)
{
  const PlFurnitureType *t = room_type (r, kind);
  if (t == NULL || room_full (r) || support >= r->placed.n)
    return -1;
  PlPlaced *sp = &r->placed.v[support];
  const PlFurnitureType *st = room_type (r, sp->kind);
  if (st->top_height <= 0)
    return -1;
  /* In the support's frame: the piece must lie on its top surface. */
  double hx = turn % 2 ? t->half_extent.y : t->half_extent.x;
  double hy = turn % 2 ? t->half_extent.x : t->half_extent.y;
  double lx = u * (st->top_half_extent.x - hx), ly = v * (st->top_half_extent.y - hy);
  if (hx > st->top_half_extent.x || hy > st->top_half_extent.y || sp->n_on >= 2)
    return -1;
  double cs = round (cos (rot_yaw (sp->rot))), sn = round (sin (rot_yaw (sp->rot)));
  double cx = (sp->rect.x0 + sp->rect.x1) / 2 + lx * cs - ly * sn;
  double cy = (sp->rect.y0 + sp->rect.y1) / 2 + lx * sn + ly * cs;
  guint rot = (sp->rot + turn) % 4;
  double wx, wy;
  room_half (t, rot, &wx, &wy);
  Rect rect = { cx - wx, cy - wy, cx + wx, cy + wy };
  /* Two pieces on one top keep apart like pieces on the floor. */
  if (sp->n_on == 1 && rect_overlap (&rect, &sp->on_rect, PL_FURNISH_GAP))
    return -1;
  sp->on_rect = rect;
  sp->n_on++;
  r->added++;
  double z = r->floor_z + st->top_height;
  guint o = pl_scene_add_object (r->f->scene, r->f->types[kind], r->storey, pl_vec3 (cx, cy, z),
                                 rot_yaw (rot), pl_vec3 (1, 1, 1));
  PlPlaced *p = PL_ARRAY_PUSH (r->placed);
  *p = (PlPlaced) { o, kind, rot, rect, 0 };
  p->on_top = TRUE;
  p->support = (gint) support;
  return (gint) (r->placed.n - 1);
}

/* The wall band of side `side`: pieces there have their back to the wall
 * and face into the room. */
guint
side_rot (PlSide side)
{
  static const guint rot[4] = { 0, 1, 2, 3 };   /* S: face +y, E: -x, N: -y, W: +x */
  return rot[side];
}

static int
interval_cmp (const void *pa, const void *pb)
{
  const double *a = pa, *b = pb;
  return a[0] < b[0] ? -1 : a[0] > b[0];
}

gint
room_place_wall (Room *r, PlFurnitureKind kind, PlSide side, WallPolicy policy, double target)
{
  const PlFurnitureType *t = room_type (r, kind);
  if (t == NULL || room_full (r))
    return -1;
  guint rot = side_rot (side);
  double hx, hy;
  room_half (t, rot, &hx, &hy);
  gboolean along_x = side == PL_SIDE_S || side == PL_SIDE_N;
  double half_along = along_x ? hx : hy, depth = 2 * (along_x ? hy : hx);
  const Rect *in = &r->inner;
  Rect band;
  switch (side)
    {
    case PL_SIDE_S: band = (Rect) { in->x0, in->y0, in->x1, in->y0 + depth }; break;
    case PL_SIDE_N: band = (Rect) { in->x0, in->y1 - depth, in->x1, in->y1 }; break;
    case PL_SIDE_W: band = (Rect) { in->x0, in->y0, in->x0 + depth, in->y1 }; break;
    default:        band = (Rect) { in->x1 - depth, in->y0, in->x1, in->y1 }; break;
    }
  if (band.x1 > in->x1 || band.y1 > in->y1 || band.x0 < in->x0 || band.y0 < in->y0)
    return -1;
  double lo = along_x ? band.x0 : band.y0, hi = along_x ? band.x1 : band.y1;

  /* Blocked spans along the wall: everything overlapping the band, and for
   * pieces taller than a window's sill, the windows of this side. */
  guint cap = r->blocked.n + r->windows.n + 1;
  if (r->scratch_cap < 2 * cap)
    {
      r->scratch_cap = 2 * cap;
      r->scratch = g_renew (double, r->scratch, 2 * r->scratch_cap);
    }
  double (*iv)[2] = (double (*)[2]) r->scratch;
  double (*free_spans)[2] = iv + cap;
  guint n = 0;
  for (guint i = 0; i < r->blocked.n; i++)
    {
      double gap = i < r->n_keepout ? 0 : PL_FURNISH_GAP;
      const Rect *b = &r->blocked.v[i];
      if (rect_overlap (&band, b, gap))
        {
          iv[n][0] = (along_x ? b->x0 : b->y0) - gap;
          iv[n][1] = (along_x ? b->x1 : b->y1) + gap;
          n++;
        }
    }
  for (guint i = 0; i < r->windows.n; i++)
    {
      const PlAperture *w = &r->windows.v[i];
      /* A piece may rise a hand's breadth above a sill (a bench's rear
       * rail, a sofa's back) but not stand in front of the glass. */
      if (w->side == side && t->height > w->sill + 0.15)
        {
          iv[n][0] = w->lo - 0.1;
          iv[n][1] = w->hi + 0.1;
          n++;
        }
    }
  qsort (iv, n, sizeof iv[0], interval_cmp);

  /* Free spans long enough for the piece; choose a centre by policy. */
  double best = NAN, best_score = G_MAXDOUBLE;
  guint n_free = 0;
  double cur = lo;
  for (guint i = 0; i <= n; i++)
    {
      double next = i < n ? iv[i][0] : hi;
      if (next - cur >= 2 * half_along)
        {
          free_spans[n_free][0] = cur + half_along;
          free_spans[n_free][1] = next - half_along;
          n_free++;
        }
      if (i < n)
        cur = MAX (cur, iv[i][1]);
    }
  if (n_free == 0)
    return -1;
  if (policy == WALL_RANDOM)
    {
      double total = 0;
      for (guint k = 0; k < n_free; k++)
        total += free_spans[k][1] - free_spans[k][0] + 0.01;
      double pick = pl_rng_uniform (r->f->rng) * total;
      for (guint k = 0; k < n_free; k++)
        {
          double len = free_spans[k][1] - free_spans[k][0] + 0.01;
          if (pick <= len || k == n_free - 1)
            {
              best = free_spans[k][0] + MIN (pick, len - 0.01);
              break;
            }
          pick -= len;
        }
    }
  else
    for (guint k = 0; k < n_free; k++)
      {
        double a = free_spans[k][0], b = free_spans[k][1];
        double c = policy == WALL_LOW ? a : policy == WALL_HIGH ? b : CLAMP (target, a, b);
        double score = policy == WALL_LOW ? c : policy == WALL_HIGH ? -c : fabs (c - target);
        if (score < best_score)
          best_score = score, best = c;
      }
  /* Snap to the centimetre so files stay readable; stay inside the span. */
  double snapped = round (best * 100) / 100;
  double cx, cy;
  double wall_c = along_x ? (band.y0 + band.y1) / 2 : (band.x0 + band.x1) / 2;
  cx = along_x ? snapped : wall_c;
  cy = along_x ? wall_c : snapped;
  gint got = room_place (r, kind, cx, cy, rot);
  if (got < 0 && snapped != best)
    got = room_place (r, kind, along_x ? best : wall_c, along_x ? wall_c : best, rot);
  return got;
}

/* The side of a piece's footprint its front faces. */
static PlSide
front_side (guint rot)
{
  static const PlSide side[4] = { PL_SIDE_N, PL_SIDE_W, PL_SIDE_S, PL_SIDE_E };
  return side[rot % 4];
}

gint
room_place_beside (Room *r, guint anchor, PlFurnitureKind kind, PlSide dir, double along,
                   double gap, gboolean facing)
{
  if (anchor >= r->placed.n)
    return -1;
  const PlFurnitureType *t = room_type (r, kind);
  if (t == NULL)
    return -1;
  /* A piece on the anchor's south side faces north (+y) to face it, which
   * is the rotation of a piece against a south wall. */
  guint rot = facing ? side_rot (dir) : (side_rot (dir) + 2) % 4;
  double hx, hy;
  room_half (t, rot, &hx, &hy);
  const Rect *a = &r->placed.v[anchor].rect;
  double acx = (a->x0 + a->x1) / 2, acy = (a->y0 + a->y1) / 2;
  double cx, cy;
  switch (dir)
    {
    case PL_SIDE_S: cx = acx + along; cy = a->y0 - gap - hy; break;
    case PL_SIDE_N: cx = acx + along; cy = a->y1 + gap + hy; break;
    case PL_SIDE_W: cx = a->x0 - gap - hx; cy = acy + along; break;
    default:        cx = a->x1 + gap + hx; cy = acy + along; break;
    }
  return room_place (r, kind, round (cx * 100) / 100, round (cy * 100) / 100, rot);
}

gint
room_place_front (Room *r, guint anchor, PlFurnitureKind kind, double along, double gap, gboolean facing)
{
  if (anchor >= r->placed.n)
    return -1;
  return room_place_beside (r, anchor, kind, front_side (r->placed.v[anchor].rot), along, gap, facing);
}

/* ---- room set-up ------------------------------------------------------ */

static Rect
strip_into (const PlBox2 *cell, PlSide side, double lo, double hi, double depth)
{
  switch (side)
    {
    case PL_SIDE_S: return (Rect) { lo, cell->min.y, hi, cell->min.y + depth };
    case PL_SIDE_N: return (Rect) { lo, cell->max.y - depth, hi, cell->max.y };
    case PL_SIDE_W: return (Rect) { cell->min.x, lo, cell->min.x + depth, hi };
    default:        return (Rect) { cell->max.x - depth, lo, cell->max.x, hi };
    }
}

void
room_begin (Room *r, PlFurnisher *f, const PlPlan *plan, guint cell)
{
  memset (r, 0, sizeof *r);
  r->f = f;
  r->plan = plan;
  r->cell = cell;
  r->pc = &plan->cells.v[cell];
  r->storey = r->pc->storey;
  r->floor_z = pl_scene_floor_z (f->scene, r->storey);
  r->quota = r->pc->quota;
  const PlBox2 *b = &r->pc->rect;
  const double *in = plan->inset[cell];
  r->inner = (Rect) { b->min.x + in[PL_SIDE_W] + PL_FURNISH_GAP, b->min.y + in[PL_SIDE_S] + PL_FURNISH_GAP,
                      b->max.x - in[PL_SIDE_E] - PL_FURNISH_GAP, b->max.y - in[PL_SIDE_N] - PL_FURNISH_GAP };
  double w = b->max.x - b->min.x, d = b->max.y - b->min.y;
  double glazing[4] = { 0 };
  for (guint k = plan->aperture_start[cell]; k < plan->aperture_start[cell + 1]; k++)
    {
      const PlAperture *ap = &plan->apertures.v[k];
      gboolean along_x = ap->side == PL_SIDE_S || ap->side == PL_SIDE_N;
      double across = along_x ? d : w;
      if (ap->kind == PL_LINK_WINDOW)
        {
          PL_ARRAY_APPEND (r->windows, *ap);
          if (ap->portal == G_MAXUINT)
            glazing[ap->side] += ap->hi - ap->lo;
          continue;
        }
      if (!r->has_door && ap->kind == PL_LINK_DOOR)
        {
          r->has_door = TRUE;
          r->door_side = ap->side;
          r->door_at = (ap->lo + ap->hi) / 2;
        }
      /* Doorways stay clear: the leaf's swing and a step beyond it, or in
       * corridors and open areas the whole way across. */
      double depth = ap->swings_in ? MAX (ap->hi - ap->lo + 0.35, 1.4) : 1.4;
      if (r->pc->kind == PL_CELL_CORRIDOR)
        depth = MAX (depth, 1.2);
      if (r->pc->kind == PL_CELL_OPEN_AREA)
        depth = across;
      room_block (r, strip_into (b, ap->side, ap->lo - 0.3, ap->hi + 0.3, MIN (depth, across)));
    }
  /* Walkways: a corridor's middle, 0.9 m wide, along its length. */
  if (r->pc->kind == PL_CELL_CORRIDOR)
    {
      if (w >= d)
        room_block (r, (Rect) { b->min.x, (b->min.y + b->max.y) / 2 - 0.45, b->max.x, (b->min.y + b->max.y) / 2 + 0.45 });
      else
        room_block (r, (Rect) { (b->min.x + b->max.x) / 2 - 0.45, b->min.y, (b->min.x + b->max.x) / 2 + 0.45, b->max.y });
    }
  r->n_keepout = r->blocked.n;
  double best = 0;
  for (guint s = 0; s < 4; s++)
    if (glazing[s] > best)
      {
        best = glazing[s];
        r->has_window = TRUE;
        r->window_side = (PlSide) s;
      }
}

void
room_end (Room *r)
{
  PL_ARRAY_CLEAR (r->blocked);
  PL_ARRAY_CLEAR (r->windows);
  PL_ARRAY_CLEAR (r->placed);
  g_clear_pointer (&r->scratch, g_free);
}

guint
pl_furnish_cell (PlFurnisher *f, const PlPlan *plan, guint cell)
{
  const PlPlanCell *pc = &plan->cells.v[cell];
  /* A stairwell holds its flight only (pl_furnish_stairs()). */
  if (pc->use == PL_USE_STAIRWELL || pc->quota == 0)
    return 0;
  Room r;
  room_begin (&r, f, plan, cell);
  recipe_furnish (&r);
  guint added = r.added;
  room_end (&r);
  return added;
}

/* ---- stairs ----------------------------------------------------------- */

/* The staircase mesh rises along local +y or -y; which one is read from the
 * mesh itself (where its vertices are higher on average). */
gboolean
pl_stairs_rise_forward (const PlFurnitureType *t)
{
  double front = 0, back = 0;
  guint nf = 0, nb = 0;
  for (guint i = 0; i < t->mesh.vertices.n; i++)
    {
      const float *p = t->mesh.vertices.v[i].position;
      if (p[1] > 0)
        front += p[2], nf++;
      else if (p[1] < 0)
        back += p[2], nb++;
    }
  return (nf ? front / nf : 0) >= (nb ? back / nb : 0);
}

void
pl_stairs_flight (const PlBox2 *cell, PlSide entry, PlBox2 *flight)
{
  gboolean along_y = entry == PL_SIDE_S || entry == PL_SIDE_N;
  double run_lo = along_y ? cell->min.y : cell->min.x, run_hi = along_y ? cell->max.y : cell->max.x;
  double cross_hi = along_y ? cell->max.x : cell->max.y;
  double len = MIN (PL_STAIRS_RUN, run_hi - run_lo - PL_STAIRS_LANDING - PL_STAIRS_CLEAR);
  double c0 = cross_hi - PL_STAIRS_CLEAR - PL_STAIRS_WIDTH, c1 = cross_hi - PL_STAIRS_CLEAR;
  double r0, r1;
  if (entry == PL_SIDE_S || entry == PL_SIDE_W)
    r1 = run_hi - PL_STAIRS_CLEAR, r0 = r1 - len;
  else
    r0 = run_lo + PL_STAIRS_CLEAR, r1 = r0 + len;
  flight->min = along_y ? pl_vec2 (c0, r0) : pl_vec2 (r0, c0);
  flight->max = along_y ? pl_vec2 (c1, r1) : pl_vec2 (r1, c1);
}

/* Climbs from the entry side to the far side and reaches the next storey's
 * floor: the catalog's staircase scaled to the flight and to the floor-to-
 * floor height. */
gboolean
pl_furnish_stairs (PlFurnisher *f, const PlPlan *plan, guint below, PlSide entry)
{
  const PlPlanCell *pc = &plan->cells.v[below];
  guint st = pc->storey;
  g_return_val_if_fail (st + 1 < f->scene->storeys.n, FALSE);
  const PlFurnitureType *t = pl_catalog_get (f->scene->catalog, f->types[PL_FT_STAIRCASE]);
  PlBox2 fl;
  pl_stairs_flight (&pc->rect, entry, &fl);
  double run = entry == PL_SIDE_S || entry == PL_SIDE_N ? fl.max.y - fl.min.y : fl.max.x - fl.min.x;
  if (run < 2.0)
    return FALSE;
  /* Turn the flight so it climbs away from the entry side: a piece with
   * rot r faces rot_front (r); a mesh rising forward must face away from
   * the entry, one rising backward towards it. */
  static const guint away[4] = { 0, 1, 2, 3 };   /* entry S: face +y (rot 0), E: -x, N: -y, W: +x */
  guint rot = away[entry];
  if (!pl_stairs_rise_forward (t))
    rot = (rot + 2) % 4;
  double width = PL_STAIRS_WIDTH;
  double rise = pl_scene_floor_z (f->scene, st + 1) - pl_scene_floor_z (f->scene, st);
  PlVec3 scale = pl_vec3 (width / (2 * t->half_extent.x), run / (2 * t->half_extent.y), rise / t->height);
  PlVec2 c = pl_vec2 ((fl.min.x + fl.max.x) / 2, (fl.min.y + fl.max.y) / 2);
  static const double yaw[4] = { 0, G_PI / 2, G_PI, -G_PI / 2 };
  pl_scene_add_object (f->scene, f->types[PL_FT_STAIRCASE], st, pl_vec3 (c.x, c.y, pl_scene_floor_z (f->scene, st)),
                       yaw[rot], scale);
  return TRUE;
}
