/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Room recipes: what furniture a room of each use gets and where it goes.
 *
 * Recipes speak in terms of the room's own sides (the door side, the window
 * side, the two side walls), so they work for any room size and orientation.
 * Desks go under windows with a chair in front and a computer on top;
 * shelves and cabinets stand against side walls clear of windows; teaching
 * rooms face a whiteboard; lounges group sofas around a coffee table. When
 * the plan gives a room a quota (the grid preset), the recipe stops at it,
 * and a room with space left over is filled with workstations and wall
 * pieces until the quota is met. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-generate-furnish.h"

static inline PlSide opposite (PlSide s) { return (PlSide) ((s + 2) % 4); }
static inline gboolean along_x (PlSide s) { return s == PL_SIDE_S || s == PL_SIDE_N; }

/* The two sides perpendicular to `s`, low coordinate first. */
static void
side_walls (PlSide s, PlSide *a, PlSide *b)
{
  *a = along_x (s) ? PL_SIDE_W : PL_SIDE_S;
  *b = along_x (s) ? PL_SIDE_E : PL_SIDE_N;
}

/* The inner coordinate of side `end` (y for S/N, x for W/E). */
static double
edge_coord (const Room *r, PlSide end)
{
  switch (end)
    {
    case PL_SIDE_S: return r->inner.y0;
    case PL_SIDE_N: return r->inner.y1;
    case PL_SIDE_W: return r->inner.x0;
    default:        return r->inner.x1;
    }
}

/* The middle of side `s` along its length. */
static double
side_mid (const Room *r, PlSide s)
{
  return along_x (s) ? (r->inner.x0 + r->inner.x1) / 2 : (r->inner.y0 + r->inner.y1) / 2;
}

static double
jitter (Room *r, double amount)
{
  return (pl_rng_uniform (r->f->rng) * 2 - 1) * amount;
}

static PlSide
door_side (const Room *r)
{
  return r->has_door ? r->door_side : PL_SIDE_S;
}

/* The side for desks: the glazed one, else the one facing the door. */
static PlSide
work_side (const Room *r)
{
  PlSide door = door_side (r);
  return r->has_window && r->window_side != door ? r->window_side : opposite (door);
}

/* Undo support for groups that only make sense whole. */
typedef struct { guint placed, blocked, added, objects; } Mark;

static Mark
room_mark (const Room *r)
{
  return (Mark) { r->placed.n, r->blocked.n, r->added, r->f->scene->objects.n };
}

static void
room_rollback (Room *r, Mark m)
{
  /* Supports that stay lose the pieces dropped from their tops. */
  for (guint j = m.placed; j < r->placed.n; j++)
    {
      gint sup = r->placed.v[j].support;
      if (sup >= 0 && (guint) sup < m.placed)
        r->placed.v[sup].n_on--;
    }
  r->placed.n = m.placed;
  r->blocked.n = m.blocked;
  r->added = m.added;
  /* Objects are not finished yet: dropping the tail frees nothing. */
  r->f->scene->objects.n = m.objects;
}

/* A desk against a wall with its seat in front and a computer on its top. */
static gint
workstation_at_wall (Room *r, PlFurnitureKind desk_kind, PlFurnitureKind seat, PlSide side, WallPolicy policy,
                     double target)
{
  gint desk = room_place_wall (r, desk_kind, side, policy, target);
  if (desk < 0)
    return -1;
  room_place_front (r, desk, seat, jitter (r, 0.15), 0.12, TRUE);
  room_place_on (r, desk, PL_FT_COMPUTER, jitter (r, 0.4), -1, 0);
  return desk;
}

/* A plant or lamp in some corner of the room. */
static void
corner_piece (Room *r, PlFurnitureKind kind)
{
  PlSide sides[4] = { PL_SIDE_S, PL_SIDE_E, PL_SIDE_N, PL_SIDE_W };
  guint start = pl_rng_below (r->f->rng, 4);
  for (guint k = 0; k < 4; k++)
    {
      PlSide s = sides[(start + k) % 4];
      if (room_place_wall (r, kind, s, k % 2 ? WALL_HIGH : WALL_LOW, 0) >= 0)
        return;
    }
}

/* A piece against side `side` beside the first free spot towards `toward`. */
static gint
wall_piece_at (Room *r, PlFurnitureKind kind, PlSide side, PlSide toward)
{
  return room_place_wall (r, kind, side, WALL_NEAR, edge_coord (r, toward));
}

/* A printer on a low cabinet against side `side`. */
static void
printer_station (Room *r, PlSide side)
{
  gint cab = room_place_wall (r, PL_FT_CABINET, side, WALL_NEAR, side_mid (r, side));
  if (cab >= 0)
    room_place_on (r, cab, PL_FT_PRINTER, 0, 0, 0);
}

/* An office: the workstation under the window, a bookshelf on a side wall,
 * and most offices one or two more pieces of their occupant's choosing. */
static void
office (Room *r)
{
  PlSide door = door_side (r), work = work_side (r), s1, s2;
  side_walls (work, &s1, &s2);
  gint desk = workstation_at_wall (r, PL_FT_DESK, PL_FT_OFFICE_CHAIR, work, WALL_NEAR, side_mid (r, work) + jitter (r, 0.4));
  if (desk < 0)
    desk = workstation_at_wall (r, PL_FT_DESK, PL_FT_OFFICE_CHAIR, s1, WALL_NEAR, edge_coord (r, work));
  gboolean swap = pl_rng_chance (r->f->rng, 0.5);
  PlSide a = swap ? s2 : s1, b = swap ? s1 : s2;
  /* Most occupants keep a bookshelf, the others a filing cabinet. */
  wall_piece_at (r, pl_rng_chance (r->f->rng, 0.85) ? PL_FT_BOOKSHELF : PL_FT_FILING_CABINET, a, work);
  /* The extras: each office draws up to two, distinct. */
  static const struct { PlFurnitureKind kind; double weight; } extras[] = {
    { PL_FT_FILING_CABINET, 3 }, { PL_FT_PLANT, 2 }, { PL_FT_CHAIR, 2 }, { PL_FT_BOOKSHELF, 1.5 },
    { PL_FT_BIN, 2 }, { PL_FT_COAT_RACK, 1 }, { PL_FT_WHITEBOARD, 0.7 }, { PL_FT_FLOOR_LAMP, 0.5 },
  };
  guint n_extra = pl_rng_chance (r->f->rng, 0.6) ? 0 : pl_rng_chance (r->f->rng, 0.8) ? 1 : 2;
  guint used = 0;
  for (guint k = 0; k < n_extra; k++)
    {
      double total = 0;
      for (guint i = 0; i < G_N_ELEMENTS (extras); i++)
        total += used & (1u << i) ? 0 : extras[i].weight;
      double pick = pl_rng_uniform (r->f->rng) * total;
      guint i = 0;
      for (; i + 1 < G_N_ELEMENTS (extras); i++)
        {
          double w = used & (1u << i) ? 0 : extras[i].weight;
          if (pick < w)
            break;
          pick -= w;
        }
      used |= 1u << i;
      switch (extras[i].kind)
        {
        case PL_FT_PLANT:
        case PL_FT_FLOOR_LAMP:
          corner_piece (r, extras[i].kind);
          break;
        case PL_FT_BIN:
          if (desk < 0 || room_place_beside (r, desk, PL_FT_BIN, along_x (work) ? PL_SIDE_E : PL_SIDE_N, 0, 0.05, FALSE) < 0)
            corner_piece (r, PL_FT_BIN);
          break;
        case PL_FT_CHAIR:
          /* A visitor's chair against the other side wall. */
          room_place_wall (r, PL_FT_CHAIR, b, WALL_NEAR, side_mid (r, b));
          break;
        case PL_FT_COAT_RACK:
          wall_piece_at (r, PL_FT_COAT_RACK, b, door);
          break;
        default:
          wall_piece_at (r, extras[i].kind, b, work);
          break;
        }
    }
}

/* A lab: a row of workstations along the work side, spaced for elbow room,
 * with plain chairs (students come and go), a whiteboard and a printer on
 * the side walls; a hardware lab has benches. */
static void
lab (Room *r, gboolean hardware)
{
  PlSide work = work_side (r), s1, s2;
  side_walls (work, &s1, &s2);
  PlFurnitureKind desk = hardware ? PL_FT_LAB_BENCH : PL_FT_DESK;
  double len = along_x (work) ? r->inner.x1 - r->inner.x0 : r->inner.y1 - r->inner.y0;
  double lo = along_x (work) ? r->inner.x0 : r->inner.y0;
  guint n = (guint) MAX (1.0, floor (len / (hardware ? 3.0 : 2.5)));
  for (guint k = 0; k < n; k++)
    workstation_at_wall (r, desk, PL_FT_CHAIR, work, WALL_NEAR, lo + len * (k + 0.5) / n);
  room_place_wall (r, PL_FT_WHITEBOARD, s1, WALL_NEAR, side_mid (r, s1));
  printer_station (r, s2);
  if (hardware)
    {
      wall_piece_at (r, PL_FT_LOCKER, s2, work);
      wall_piece_at (r, PL_FT_CABINET, opposite (work), s2);
    }
  corner_piece (r, PL_FT_BIN);
}

/* Tables pushed together keep the placement gap between them. */
#define JOINT (PL_FURNISH_GAP + 0.01)

/* Tables joined end to end along the room's long axis, chairs around them. */
static void
table_group (Room *r, guint max_tables, double shift, gboolean end_chairs)
{
  const PlFurnitureType *t = room_type (r, PL_FT_TABLE);
  const PlFurnitureType *ch = room_type (r, PL_FT_CHAIR);
  double w = r->inner.x1 - r->inner.x0, d = r->inner.y1 - r->inner.y0;
  gboolean long_x = w >= d;
  guint rot = long_x ? 0 : 1;
  double tl = 2 * t->half_extent.x, tw = 2 * t->half_extent.y;
  double room_long = long_x ? w : d;
  double chair = 2 * ch->half_extent.y + 0.2;
  guint n = MIN (max_tables, (guint) MAX (0.0, floor ((room_long - 2 * chair - 0.9) / (tl + JOINT))));
  if (n == 0 || (long_x ? d : w) < tw + 2 * chair + 0.4)
    return;
  double cx = (r->inner.x0 + r->inner.x1) / 2 + (long_x ? shift : 0);
  double cy = (r->inner.y0 + r->inner.y1) / 2 + (long_x ? 0 : shift);
  double total = n * tl + (n - 1) * JOINT;
  gint first = -1, last = -1;
  for (guint k = 0; k < n; k++)
    {
      double off = -total / 2 + tl / 2 + k * (tl + JOINT);
      gint got = room_place (r, PL_FT_TABLE, round ((cx + (long_x ? off : 0)) * 100) / 100,
                             round ((cy + (long_x ? 0 : off)) * 100) / 100, rot);
      if (got < 0)
        continue;
      if (first < 0)
        first = got;
      last = got;
      guint per_side = MAX (1u, (guint) floor (tl / (2 * ch->half_extent.x + 0.25)));
      for (guint side = 0; side < 2; side++)
        for (guint c = 0; c < per_side; c++)
          {
            double along = -tl / 2 + tl * (c + 0.5) / per_side;
            PlSide dir = long_x ? (side ? PL_SIDE_N : PL_SIDE_S) : (side ? PL_SIDE_E : PL_SIDE_W);
            room_place_beside (r, got, PL_FT_CHAIR, dir, along, 0.08, TRUE);
          }
    }
  if (end_chairs && first >= 0)
    {
      room_place_beside (r, first, PL_FT_CHAIR, long_x ? PL_SIDE_W : PL_SIDE_S, 0, 0.1, TRUE);
      room_place_beside (r, last, PL_FT_CHAIR, long_x ? PL_SIDE_E : PL_SIDE_N, 0, 0.1, TRUE);
    }
}

static void
seminar (Room *r)
{
  PlSide work = work_side (r), s1, s2;
  side_walls (work, &s1, &s2);
  room_place_wall (r, PL_FT_WHITEBOARD, s1, WALL_NEAR, side_mid (r, s1));
  table_group (r, 2, 0.3, TRUE);
  corner_piece (r, PL_FT_PLANT);
}

static void
meeting (Room *r)
{
  PlSide work = work_side (r), s1, s2;
  side_walls (work, &s1, &s2);
  table_group (r, 1, 0, TRUE);
  room_place_wall (r, PL_FT_WHITEBOARD, s1, WALL_NEAR, side_mid (r, s1));
  corner_piece (r, PL_FT_PLANT);
}

/* Rows of desks with chairs behind them, facing two whiteboards on the
 * front wall (the low end of the long axis) and a lectern; an aisle is kept
 * along the door side. */
static void
lecture (Room *r)
{
  double w = r->inner.x1 - r->inner.x0, d = r->inner.y1 - r->inner.y0;
  gboolean long_x = w >= d;
  PlSide front = long_x ? PL_SIDE_W : PL_SIDE_S;
  PlSide door = door_side (r);
  room_place_wall (r, PL_FT_WHITEBOARD, front, WALL_NEAR, side_mid (r, front) - 1.0);
  room_place_wall (r, PL_FT_WHITEBOARD, front, WALL_NEAR, side_mid (r, front) + 1.0);
  const PlFurnitureType *t = room_type (r, PL_FT_DESK);
  const PlFurnitureType *ch = room_type (r, PL_FT_CHAIR);
  /* The lecturer's desk 1 m out from the front wall, facing the rows, and
   * the chair behind it. */
  double front_c = (long_x ? r->inner.x0 : r->inner.y0) + 1.0 + t->half_extent.y;
  gint lec = room_place (r, PL_FT_DESK, long_x ? front_c : side_mid (r, front),
                         long_x ? side_mid (r, front) : front_c, long_x ? 3 : 0);
  if (lec >= 0)
    {
      room_place_on (r, lec, PL_FT_COMPUTER, 0.6, -1, 2);
      room_place_beside (r, lec, PL_FT_OFFICE_CHAIR, front, 0, 0.1, TRUE);
    }
  /* Desk rows: long side across the room, two seats each. */
  guint rot = long_x ? 1 : 0;
  double tl = 2 * t->half_extent.x, tw = 2 * t->half_extent.y, cd = 2 * ch->half_extent.y;
  double pitch = tw + cd + 0.9;
  double across_lo = long_x ? r->inner.y0 : r->inner.x0, across_hi = long_x ? r->inner.y1 : r->inner.x1;
  if (door == (long_x ? PL_SIDE_N : PL_SIDE_E))
    across_hi -= 1.2;
  else
    across_lo += 1.2;
  guint per_row = (guint) floor ((across_hi - across_lo + 0.02) / (tl + 0.02));
  double row_w = per_row * tl + (per_row - 1) * 0.02;
  double start = (long_x ? r->inner.x0 : r->inner.y0) + 3.2;
  double end = long_x ? r->inner.x1 : r->inner.y1;
  for (double p = start; p + tw + cd + 0.3 <= end; p += pitch)
    for (guint k = 0; k < per_row; k++)
      {
        double a = (across_lo + across_hi) / 2 - row_w / 2 + tl / 2 + k * (tl + 0.02);
        double c = p + tw / 2;
        gint tab = room_place (r, PL_FT_DESK, round ((long_x ? c : a) * 100) / 100,
                               round ((long_x ? a : c) * 100) / 100, rot);
        if (tab < 0)
          continue;
        for (guint seat = 0; seat < 2; seat++)
          room_place_beside (r, tab, PL_FT_CHAIR, long_x ? PL_SIDE_E : PL_SIDE_N,
                             (seat ? 0.25 : -0.25) * tl, 0.08, TRUE);
      }
  corner_piece (r, PL_FT_PLANT);
  corner_piece (r, PL_FT_BIN);
}

/* Toilets: the sanitary fittings are part of the building, not furniture;
 * a cabinet for supplies and a bin. */
static void
toilet (Room *r)
{
  PlSide door = door_side (r), s1, s2;
  side_walls (door, &s1, &s2);
  wall_piece_at (r, PL_FT_CABINET, s2, opposite (door));
  corner_piece (r, PL_FT_BIN);
}

static void
store (Room *r)
{
  PlSide door = door_side (r), s1, s2;
  side_walls (door, &s1, &s2);
  room_place_wall (r, PL_FT_BOOKSHELF, s1, WALL_LOW, 0);
  wall_piece_at (r, PL_FT_FILING_CABINET, s2, door);
}

/* A sofa against some wall and two armchairs facing it across a coffee
 * table (or across the gap where one would stand); all or nothing. */
static gboolean
lounge_group (Room *r, PlSide side, double target)
{
  Mark m = room_mark (r);
  gint sofa = room_place_wall (r, PL_FT_SOFA, side, WALL_NEAR, target);
  if (sofa < 0)
    return FALSE;
  gboolean table = room_place_front (r, sofa, PL_FT_COFFEE_TABLE, 0, 0.4, FALSE) >= 0;
  guint chairs = 0;
  double gap = 1.2;
  if (table)
    gap += 2 * room_type (r, PL_FT_COFFEE_TABLE)->half_extent.y + 0.4;
  for (guint k = 0; k < 2; k++)
    chairs += room_place_front (r, sofa, PL_FT_ARMCHAIR, k ? 0.55 : -0.55, gap, TRUE) >= 0;
  if (chairs == 0)
    {
      room_rollback (r, m);
      return FALSE;
    }
  return TRUE;
}

static guint
gcd (guint a, guint b)
{
  while (b)
    {
      guint t = a % b;
      a = b;
      b = t;
    }
  return a;
}

/* A table with chairs around it, free-standing at the first free spot of a
 * shuffled lattice; at least two chairs or nothing. */
static gboolean
dining_group (Room *r)
{
  const PlFurnitureType *t = room_type (r, PL_FT_TABLE);
  double hx = t->half_extent.x + 0.7, hy = t->half_extent.y + 0.7;
  guint nx = (guint) MAX (0.0, floor ((r->inner.x1 - r->inner.x0 - 2 * hx) / 0.25)) + 1;
  guint ny = (guint) MAX (0.0, floor ((r->inner.y1 - r->inner.y0 - 2 * hy) / 0.25)) + 1;
  if (r->inner.x1 - r->inner.x0 < 2 * hx || r->inner.y1 - r->inner.y0 < 2 * hy)
    return FALSE;
  guint n = nx * ny, start = pl_rng_below (r->f->rng, n);
  /* A stride coprime with n visits every lattice point once, spread out. */
  guint stride = 7919 % n ? 7919 % n : 1;
  while (gcd (stride, n) != 1)
    stride--;
  for (guint k = 0; k < n; k++)
    {
      guint i = (start + k * (guint64) stride) % n;
      double cx = r->inner.x0 + hx + (i % nx) * 0.25, cy = r->inner.y0 + hy + (i / nx) * 0.25;
      Rect zone = { cx - hx, cy - hy, cx + hx, cy + hy };
      if (!room_free (r, &zone, PL_FURNISH_GAP))
        continue;
      Mark m = room_mark (r);
      gint tab = room_place (r, PL_FT_TABLE, cx, cy, 0);
      if (tab < 0)
        continue;
      guint chairs = 0;
      for (guint s = 0; s < 4; s++)
        chairs += room_place_beside (r, tab, PL_FT_CHAIR, (PlSide) s, 0, 0.08, TRUE) >= 0;
      if (chairs >= 2)
        return TRUE;
      room_rollback (r, m);
    }
  return FALSE;
}

static void
open_area (Room *r, gboolean lobby)
{
  const PlSide all[4] = { PL_SIDE_S, PL_SIDE_N, PL_SIDE_W, PL_SIDE_E };
  if (lobby)
    {
      /* Reception: a desk facing the entrance, its chair between it and the
       * back wall. */
      PlSide back = r->has_door ? opposite (r->door_side) : PL_SIDE_E;
      gint chair = room_place_wall (r, PL_FT_OFFICE_CHAIR, back, WALL_NEAR, edge_coord (r, PL_SIDE_S) + 2.2);
      if (chair >= 0)
        {
          gint desk = room_place_front (r, chair, PL_FT_DESK, 0, 0.1, TRUE);
          if (desk >= 0)
            room_place_on (r, desk, PL_FT_COMPUTER, 0.5, 1, 2);
        }
    }
  /* A lounge on a long wall, then tables with chairs (the common room),
   * plants in corners, shelves or notice boards on the walls. */
  guint lounges = 0;
  for (guint k = 0; k < 4 && lounges < 1; k++)
    lounges += lounge_group (r, all[k], along_x (all[k]) ? (r->inner.x0 + r->inner.x1) / 2
                                                       : (r->inner.y0 + r->inner.y1) / 2);
  for (guint k = 0; k < (lobby ? 0u : 2u); k++)
    dining_group (r);
  for (guint k = 0; k < 2; k++)
    corner_piece (r, PL_FT_PLANT);
  room_place_wall (r, lobby ? PL_FT_WHITEBOARD : PL_FT_BOOKSHELF, PL_SIDE_E, WALL_RANDOM, 0);
  if (!lobby)
    room_place_wall (r, PL_FT_CABINET, PL_SIDE_E, WALL_RANDOM, 0);
  else
    room_place_wall (r, PL_FT_COAT_RACK, PL_SIDE_W, WALL_RANDOM, 0);
  corner_piece (r, PL_FT_BIN);
}

/* Lockers, cabinets, bins and plants spaced along the walls. */
static void
corridor (Room *r)
{
  double w = r->inner.x1 - r->inner.x0, d = r->inner.y1 - r->inner.y0;
  gboolean long_x = w >= d;
  double len = MAX (w, d);
  PlSide walls[2] = { long_x ? PL_SIDE_S : PL_SIDE_W, long_x ? PL_SIDE_N : PL_SIDE_E };
  const PlFurnitureKind cycle[4] = { PL_FT_LOCKER, PL_FT_BIN, PL_FT_PLANT, PL_FT_CABINET };
  guint n = (guint) floor (len / PL_CORRIDOR_SPACING);
  for (guint k = 0; k < n; k++)
    room_place_wall (r, cycle[k % 4], walls[pl_rng_below (r->f->rng, 2)], WALL_RANDOM, 0);
}

/* Fills a room with a quota left over: a lattice of workstations facing the
 * work side, then pieces along the walls, until the quota is met or nothing
 * more fits. */
static void
fill_quota (Room *r)
{
  if (r->quota == G_MAXUINT || room_full (r))
    return;
  const PlFurnitureType *desk = room_type (r, PL_FT_DESK);
  const PlFurnitureType *ch = room_type (r, PL_FT_CHAIR);
  PlSide work = work_side (r);
  guint rot = side_rot (work);
  double dl = 2 * desk->half_extent.x + 0.06, dd = 2 * desk->half_extent.y;
  double row = dd + 2 * ch->half_extent.y + 1.0;
  gboolean ax = along_x (work);
  double a0 = ax ? r->inner.x0 : r->inner.y0, a1 = ax ? r->inner.x1 : r->inner.y1;
  double b0 = ax ? r->inner.y0 : r->inner.x0, b1 = ax ? r->inner.y1 : r->inner.x1;
  /* Rows start from the work side and step away from it. */
  gboolean from_low = work == PL_SIDE_S || work == PL_SIDE_W;
  for (double b = 1.2 + dd / 2; b + dd / 2 + 1.2 <= b1 - b0 && !room_full (r); b += row)
    for (double a = a0 + 0.6 + dl / 2; a + dl / 2 + 0.6 <= a1 && !room_full (r); a += dl)
      {
        double cb = from_low ? b0 + b : b1 - b;
        double cx = round ((ax ? a : cb) * 100) / 100, cy = round ((ax ? cb : a) * 100) / 100;
        gint d = room_place (r, PL_FT_DESK, cx, cy, rot);
        if (d < 0)
          continue;
        room_place_front (r, d, PL_FT_OFFICE_CHAIR, 0, 0.12, TRUE);
        room_place_on (r, d, PL_FT_COMPUTER, 0, -1, 0);
      }
  const PlFurnitureKind cycle[6] = { PL_FT_BOOKSHELF, PL_FT_FILING_CABINET, PL_FT_PLANT, PL_FT_CHAIR,
                                     PL_FT_BIN, PL_FT_CABINET };
  guint fails = 0;
  for (guint k = 0; !room_full (r) && fails < 12; k++)
    {
      PlSide s = (PlSide) pl_rng_below (r->f->rng, 4);
      if (room_place_wall (r, cycle[k % 6], s, WALL_RANDOM, 0) < 0)
        fails++;
      else
        fails = 0;
    }
}

void
recipe_furnish (Room *r)
{
  switch (r->pc->use)
    {
    case PL_USE_OFFICE:   office (r); break;
    case PL_USE_LAB:      lab (r, FALSE); break;
    case PL_USE_WORKSHOP: lab (r, TRUE); break;
    case PL_USE_SEMINAR:  seminar (r); break;
    case PL_USE_LECTURE:  lecture (r); break;
    case PL_USE_MEETING:  meeting (r); break;
    case PL_USE_TOILET:   toilet (r); break;
    case PL_USE_STORE:    store (r); break;
    case PL_USE_COMMON:   open_area (r, FALSE); break;
    case PL_USE_LOBBY:    open_area (r, TRUE); break;
    case PL_USE_CORRIDOR: corridor (r); break;
    case PL_USE_STAIRWELL: break;
    }
  if (r->pc->use != PL_USE_CORRIDOR)
    fill_quota (r);
}
