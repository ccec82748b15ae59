/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The department's walkthrough: "department-tour", 1409 frames.
 *
 * A visitor enters the lobby, looks into a computer lab and the lecture
 * room, climbs the stairs, stops at the head of the first floor's long
 * corridor to look down it (the paper's Figure 9: twenty-odd cells visible
 * through open office doors), walks its length looking into offices and the
 * meeting room, and ends in the common room. The route is derived from the
 * scene (cells by name, doors and the staircase by geometry), so it follows
 * the generated building: it enters rooms only through open doors, keeps to
 * the walkways the furnisher leaves clear, and walks at 1.2 m/s with the
 * view turning to follow the walk. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-generate-private.h"
#include "pl-catalog.h"

#define TOUR_FRAMES  1409
#define TOUR_FOV     (G_PI / 3)
#define WALK_SPEED   1.2          /* m/s */
#define TURN_SPEED   (G_PI / 2)   /* rad/s, turning on the spot */
#define DOOR_STEP    0.9          /* how far past a doorway the visitor steps */

typedef struct {
  const PlScene *s;
  PlPath  *path;
  double   t;
  PlVec3   eye;
  double   yaw;
} Walker;

/* Keys store yaw in (-pi, pi]; sampling turns the shorter way between keys. */
static void
key (Walker *w)
{
  pl_path_add_key (w->path, w->t, w->eye, remainder (w->yaw, 2 * G_PI), 0.0);
}

/* Turns on the spot to `yaw` (the shorter way), in steps of at most a
 * quarter turn so interpolation between keys cannot take the long way. */
static void
turn_to (Walker *w, double yaw)
{
  double d = remainder (yaw - w->yaw, 2 * G_PI);
  if (fabs (d) < 1e-6)
    return;
  guint steps = (guint) ceil (fabs (d) / (G_PI / 2));
  double base = w->yaw;
  for (guint k = 1; k <= steps; k++)
    {
      w->yaw = base + d * k / steps;
      w->t += fabs (d) / steps / TURN_SPEED;
      key (w);
    }
  w->yaw = remainder (w->yaw, 2 * G_PI);
}

/* Walks in a straight line to (x, y, z), first turning to face the way. */
static void
walk_to (Walker *w, double x, double y, double z)
{
  double dx = x - w->eye.x, dy = y - w->eye.y, dz = z - w->eye.z;
  double len = sqrt (dx * dx + dy * dy + dz * dz);
  if (len < 1e-6)
    return;
  if (hypot (dx, dy) > 1e-6)
    turn_to (w, atan2 (dy, dx));
  w->eye = pl_vec3 (x, y, z);
  w->t += len / WALK_SPEED;
  key (w);
}

static void
pause_for (Walker *w, double seconds)
{
  w->t += seconds;
  key (w);
}

/* Looks `spread` to either side of `yaw` and back, pausing at each end. */
static void
look_around (Walker *w, double yaw, double spread)
{
  turn_to (w, yaw);
  pause_for (w, 0.6);
  turn_to (w, yaw + spread);
  pause_for (w, 0.6);
  turn_to (w, yaw - spread);
  pause_for (w, 0.6);
  turn_to (w, yaw);
}

static guint
find_cell (const PlScene *s, const char *name)
{
  for (guint i = 0; i < s->cells.n; i++)
    if (strcmp (s->cells.v[i].name, name) == 0)
      return i;
  return G_MAXUINT;
}

static double
cell_mid_y (const PlScene *s, guint c)
{
  return (s->cells.v[c].bounds.min.y + s->cells.v[c].bounds.max.y) / 2;
}

/* The first open door between cells a and b: its midpoint and the unit
 * normal pointing into a. */
static gboolean
open_door (const PlScene *s, guint a, guint b, PlVec2 *mid, PlVec2 *into_a)
{
  for (guint k = 0; k < s->cells.v[a].portals.n; k++)
    {
      guint p = s->cells.v[a].portals.v[k];
      const PlPortal *po = &s->portals.v[p];
      if (po->kind != PL_PORTAL_DOOR || pl_portal_other (po, a) != b || !pl_scene_portal_passable (s, p))
        continue;
      *mid = pl_vec2_lerp (po->a, po->b, 0.5);
      PlVec2 d = pl_vec2_sub (po->b, po->a);
      double len = sqrt (pl_vec2_dot (d, d));
      PlVec2 n = pl_vec2 (-d.y / len, d.x / len);
      const PlBox2 *r = &s->cells.v[a].bounds;
      PlVec2 c = pl_vec2 ((r->min.x + r->max.x) / 2, (r->min.y + r->max.y) / 2);
      *into_a = pl_vec2_dot (n, pl_vec2_sub (c, *mid)) >= 0 ? n : pl_vec2_scale (n, -1);
      return TRUE;
    }
  return FALSE;
}

/* From the corridor's centre line (y = line) opposite the door of `room`,
 * steps into the room, looks round and comes back out. Rooms whose doors
 * are all closed are passed by. */
static gboolean
visit (Walker *w, guint room, guint corridor, double line, double z)
{
  PlVec2 mid, in;
  if (room == G_MAXUINT || !open_door (w->s, room, corridor, &mid, &in))
    return FALSE;
  walk_to (w, mid.x, line, z);
  walk_to (w, mid.x + in.x * DOOR_STEP, mid.y + in.y * DOOR_STEP, z);
  look_around (w, atan2 (in.y, in.x), 0.9);
  walk_to (w, mid.x, line, z);
  return TRUE;
}

/* The first room named `prefix`..., east of x_min, north or south of the
 * corridors, with an open door onto one of `corridors`; *via is that one. */
static guint
open_room (const PlScene *s, const char *prefix, const guint corridors[2], double x_min, gboolean north,
           guint *via)
{
  PlVec2 mid, in;
  double line = cell_mid_y (s, corridors[0]);
  for (guint i = 0; i < s->cells.n; i++)
    {
      const PlCell *c = &s->cells.v[i];
      if (!g_str_has_prefix (c->name, prefix) || c->bounds.min.x < x_min || (c->bounds.min.y > line) != north)
        continue;
      for (guint k = 0; k < 2; k++)
        if (open_door (s, i, corridors[k], &mid, &in))
          {
            *via = corridors[k];
            return i;
          }
    }
  return G_MAXUINT;
}

/* The staircase standing in `cell`: foot and head of its flight (plan
 * points at the ends of its run), and the height it climbs. */
static gboolean
find_flight (const PlScene *s, guint cell, PlVec2 *foot, PlVec2 *head, double *rise)
{
  guint stair_type;
  if (!pl_catalog_lookup (s->catalog, "staircase", &stair_type))
    return FALSE;
  const PlCell *c = &s->cells.v[cell];
  for (guint k = 0; k < c->objects.n; k++)
    {
      const PlObject *o = &s->objects.v[c->objects.v[k]];
      if (o->type != stair_type)
        continue;
      const PlFurnitureType *t = pl_catalog_get (s->catalog, stair_type);
      double half = t->half_extent.y * o->scale.y;
      /* Stairs stand in quarter turns: the axis the flight runs along is
       * exact, so the route (and the file) never depends on libm's last bit. */
      PlVec2 front = pl_vec2 (round (-sin (o->yaw)), round (cos (o->yaw)));
      if (!pl_stairs_rise_forward (t))
        front = pl_vec2_scale (front, -1);
      PlVec2 ctr = pl_vec2 (o->position.x, o->position.y);
      *head = pl_vec2_add (ctr, pl_vec2_scale (front, half));
      *foot = pl_vec2_sub (ctr, pl_vec2_scale (front, half));
      *rise = t->height * o->scale.z;
      return TRUE;
    }
  return FALSE;
}

PlPath *
pl_generate_tour (const PlScene *s)
{
  g_return_val_if_fail (s != NULL, NULL);
  guint lobby = find_cell (s, "Lobby"), cgw = find_cell (s, "Corridor G west");
  guint lab = find_cell (s, "Computer lab G.11"), lecture = find_cell (s, "Lecture room G.03");
  guint sw0 = find_cell (s, "Stairwell G"), sw1 = find_cell (s, "Stairwell 1");
  guint c1w = find_cell (s, "Corridor 1 west"), c1e = find_cell (s, "Corridor 1 east");
  guint common = find_cell (s, "Common room"), meeting = find_cell (s, "Meeting room 1.31");
  if (lobby == G_MAXUINT || cgw == G_MAXUINT || sw0 == G_MAXUINT || sw1 == G_MAXUINT ||
      c1w == G_MAXUINT || c1e == G_MAXUINT || common == G_MAXUINT || s->storeys.n < 2)
    return NULL;
  PlVec2 foot, head, d0_mid, d0_in, d1_mid, d1_in;
  double rise;
  if (!find_flight (s, sw0, &foot, &head, &rise) || !open_door (s, sw0, cgw, &d0_mid, &d0_in) ||
      !open_door (s, sw1, c1w, &d1_mid, &d1_in))
    return NULL;

  Walker w = { s, pl_path_new ("department-tour", TOUR_FOV, TOUR_FRAMES), 0, { 0 }, 0 };
  double z0 = pl_scene_floor_z (s, 0) + PL_GEN_EYE_HEIGHT, z1 = pl_scene_floor_z (s, 1) + PL_GEN_EYE_HEIGHT;
  double line0 = cell_mid_y (s, cgw), line1 = cell_mid_y (s, c1w);
  const PlBox2 *lb = &s->cells.v[lobby].bounds;

  /* Ground floor: in from the entrance, a look round the lobby. */
  w.eye = pl_vec3 (lb->min.x + 1.5, line0, z0);
  key (&w);
  pause_for (&w, 1.0);
  look_around (&w, 0, 0.8);
  walk_to (&w, lb->max.x - 1.0, line0, z0);
  visit (&w, lab, cgw, line0, z0);
  visit (&w, lecture, cgw, line0, z0);

  /* Up the stairs: through the door, down the lane beside the flight,
   * round its foot and up, the eye rising with the steps. */
  PlVec2 dir = pl_vec2_sub (head, foot);
  double run = sqrt (pl_vec2_dot (dir, dir));
  dir = pl_vec2_scale (dir, 1.0 / run);
  PlVec2 before = pl_vec2_sub (foot, pl_vec2_scale (dir, 0.35));
  walk_to (&w, d0_mid.x, line0, z0);
  walk_to (&w, d0_mid.x + d0_in.x * 0.6, d0_mid.y + d0_in.y * 0.6, z0);
  /* The lane runs parallel to the flight from the door to level with its foot. */
  double lane = pl_vec2_dot (pl_vec2_sub (d0_mid, before), pl_vec2 (-dir.y, dir.x));
  PlVec2 turn = pl_vec2_add (before, pl_vec2_scale (pl_vec2 (-dir.y, dir.x), lane));
  walk_to (&w, turn.x, turn.y, z0);
  walk_to (&w, before.x, before.y, z0);
  walk_to (&w, foot.x, foot.y, z0);
  walk_to (&w, head.x, head.y, z0 + rise);
  /* First floor: out onto the corridor and a long look down it. */
  walk_to (&w, d1_mid.x, d1_mid.y, z1);
  walk_to (&w, d1_mid.x, line1, z1);
  turn_to (&w, 0);
  pause_for (&w, 3.0);

  /* Along the corridor, into an office on either side and the meeting room. */
  const guint corridors[2] = { c1w, c1e };
  guint via = c1w;
  guint south = open_room (s, "Office 1.", corridors, w.eye.x + 8, FALSE, &via);
  visit (&w, south, via, line1, z1);
  guint north = open_room (s, "Office 1.", corridors, w.eye.x + 6, TRUE, &via);
  visit (&w, north, via, line1, z1);
  visit (&w, meeting, c1e, line1, z1);
  const PlBox2 *cb = &s->cells.v[c1e].bounds;
  walk_to (&w, cb->max.x - 1.5, line1, z1);
  look_around (&w, 0, 0.5);

  /* Back the whole length of the corridor to the common room. */
  const PlBox2 *rb = &s->cells.v[common].bounds;
  walk_to (&w, rb->max.x - 1.0, line1, z1);
  walk_to (&w, rb->min.x + 3.0, line1, z1);
  look_around (&w, G_PI, 1.2);
  pause_for (&w, 1.0);
  return w.path;
}
