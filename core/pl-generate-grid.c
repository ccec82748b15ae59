/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The "grid" preset: rooms and corridors at any size, for scale work.
 *
 * A storey is a stack of blocks along y. Each block is a corridor with a row
 * of rooms on either side, the corridor split into cells at most four rooms
 * long by open portals; a spine corridor along the west side joins the
 * blocks' corridors. Every storey has the same plan; storey s climbs to s+1
 * by a stairwell taking the place of south room s of the first block.
 * Rooms get doors onto the corridor (about one in four closed), exterior
 * windows, and furniture from the department's recipes up to a quota of
 * objects per room, proportional to its floor area. Every step is linear in
 * the number of cells and objects. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-generate-private.h"

#define ROOM_W     3.5      /* module: width of a one-module room */
#define ROOM_D     5.0
#define CORRIDOR_W 2.25
#define SPINE_W    2.5
#define SEGMENT    4        /* modules per corridor cell at most */
#define STOREY_H   3.0
#define FLOOR_TO_FLOOR 3.5
#define MAX_CELLS  2000000u
#define MAX_OBJECTS 20000000u
/* Furnishing a room costs time quadratic in its pieces: rooms stay below this. */
#define MAX_PER_ROOM 1000u

typedef struct {
  guint modules;            /* corridor length in modules */
  guint segments;           /* corridor cells */
  guint south, north;       /* rooms on each side */
} Block;

static guint
segments_for (guint modules)
{
  return (modules + SEGMENT - 1) / SEGMENT;
}

/* The shortest corridor whose block holds m cells: 1 spine cell, the
 * corridor cells and 2 to 2L rooms. */
static void
block_for (guint m, Block *b)
{
  guint L = 1;
  while (2 * L + segments_for (L) + 1 < m)
    L++;
  guint rooms = m - segments_for (L) - 1;
  b->modules = L;
  b->segments = segments_for (L);
  b->south = (rooms + 1) / 2;
  b->north = rooms - b->south;
}

/* Width in modules of room k of n sharing L modules: as even as possible,
 * wider rooms first. */
static guint
room_modules (guint L, guint n, guint k)
{
  return L / n + (k < L % n);
}

typedef struct {
  PlPlan   plan;
  PlRng    rng;
  guint    n_blocks;
  Block   *blocks;
  double   room_w, room_d;
  double  *block_y;         /* y of each block's south edge */
  guint    storeys;
} Grid;

static double
block_height (const Grid *g)
{
  return 2 * g->room_d + CORRIDOR_W;
}

static double
module_x (const Grid *g, guint i)
{
  return SPINE_W + i * g->room_w;
}

static PlRoomUse
pick_use (Grid *g, guint modules)
{
  double u = pl_rng_uniform (&g->rng);
  /* Rooms enlarged for a dense quota are open-plan offices and labs. */
  if (g->room_w > ROOM_W)
    return u < 0.7 ? PL_USE_OFFICE : PL_USE_LAB;
  if (modules >= 2)
    return u < 0.35 ? PL_USE_LAB : u < 0.6 ? PL_USE_SEMINAR : u < 0.7 ? PL_USE_WORKSHOP : PL_USE_OFFICE;
  return u < 0.65 ? PL_USE_OFFICE : u < 0.77 ? PL_USE_LAB : u < 0.85 ? PL_USE_MEETING
       : u < 0.93 ? PL_USE_STORE : PL_USE_TOILET;
}

static const char *
use_name (PlRoomUse use)
{
  switch (use)
    {
    case PL_USE_OFFICE: return "Office";
    case PL_USE_LAB: return "Lab";
    case PL_USE_WORKSHOP: return "Workshop";
    case PL_USE_SEMINAR: return "Seminar room";
    case PL_USE_MEETING: return "Meeting room";
    case PL_USE_STORE: return "Store";
    case PL_USE_TOILET: return "Toilets";
    default: return "Room";
    }
}

static void
room_glazing (Grid *g, guint c, guint b, guint side, guint m, guint w, PlRoomUse use)
{
  PlPlan *plan = &g->plan;
  const PlBox2 *r = &plan->cells.v[c].rect;
  /* The outer side is exterior beyond the neighbouring block's end. */
  double ext_lo = r->min.x;
  if (side == 0 && b > 0)
    ext_lo = MAX (ext_lo, module_x (g, g->blocks[b - 1].modules));
  if (side == 1 && b + 1 < g->n_blocks)
    ext_lo = MAX (ext_lo, module_x (g, g->blocks[b + 1].modules));
  double sill = use == PL_USE_TOILET || use == PL_USE_STORE ? 1.6 : PL_GEN_WINDOW_SILL;
  for (guint k = 0; k < w; k++)
    {
      double lo = module_x (g, m + k) + (g->room_w - 1.8) / 2;
      if (lo >= ext_lo + 0.1)
        pl_plan_add_window (plan, c, PL_PLAN_EXTERIOR, side ? PL_SIDE_N : PL_SIDE_S, lo, 1.8, sill,
                            PL_GEN_WINDOW_HEAD);
    }
  if (r->max.x == module_x (g, g->blocks[b].modules))
    pl_plan_add_window (plan, c, PL_PLAN_EXTERIOR, PL_SIDE_E, r->min.y + (g->room_d - 1.8) / 2, 1.8, sill,
                        PL_GEN_WINDOW_HEAD);
}

/* The corridor cell of block b (first_corr: its first cell) over module i. */
static guint
corridor_cell (guint first_corr, guint module)
{
  return first_corr + module / SEGMENT;
}

/* Room k of side `side` (0 south, 1 north) of block b, w modules from
 * module m, with its doors and windows. */
static void
add_room (Grid *g, guint st, guint b, guint side, guint k, guint m, guint w, guint first_corr,
          gboolean head, gboolean foot, guint *stair_below, guint *stair_above)
{
  PlPlan *plan = &g->plan;
  char name[96];
  double yc0 = g->block_y[b] + g->room_d, yc1 = yc0 + CORRIDOR_W;
  double x0 = module_x (g, m), x1 = module_x (g, m + w);
  double ry0 = side ? yc1 : g->block_y[b], ry1 = side ? yc1 + g->room_d : yc0;
  PlRoomUse use = head || foot ? PL_USE_STAIRWELL : pick_use (g, w);
  g_snprintf (name, sizeof name, "S%u %s %u.%u.%u", st, use == PL_USE_STAIRWELL ? "Stairwell" : use_name (use),
              b, side, k);
  guint c = pl_plan_add_cell (plan, name, use == PL_USE_STAIRWELL ? PL_CELL_STAIRWELL : PL_CELL_ROOM, use, st,
                              x0, ry0, x1, ry1);
  if (use == PL_USE_STAIRWELL)
    {
      /* The foot's door is beside the flight's foot (the west end), the
       * head's over the flight's head, opening into the corridor. */
      PlBox2 flight;
      pl_stairs_flight (&plan->cells.v[c].rect, PL_SIDE_S, &flight);
      double lo = head ? (flight.min.x + flight.max.x) / 2 - 0.5 : x0 + 0.35;
      pl_plan_add_door (plan, c, corridor_cell (first_corr, head ? m + w - 1 : m), lo, 1.0, TRUE, TRUE, !head);
      if (head)
        stair_above[st - 1] = c;
      else
        stair_below[st] = c;
      return;
    }
  /* One door at the end nearer the spine for even rooms, the far end for
   * odd ones, so doors pair up; wide rooms get both. */
  gboolean closed = pl_rng_chance (&g->rng, 0.25);
  gboolean west = w >= 2 || k % 2 == 0;
  if (west)
    pl_plan_add_door (plan, c, corridor_cell (first_corr, m), x0 + 0.35, 0.9, !closed, TRUE, TRUE);
  if (w >= 2 || !west)
    pl_plan_add_door (plan, c, corridor_cell (first_corr, m + w - 1), x1 - 0.35 - 0.9, 0.9,
                      w >= 2 ? !pl_rng_chance (&g->rng, 0.1) : !closed, FALSE, TRUE);
  if ((use == PL_USE_LAB || use == PL_USE_WORKSHOP) && w >= 2)
    pl_plan_add_window (plan, c, corridor_cell (first_corr, m), 0, x0 + 1.6, MIN (1.5, g->room_w - 1.8),
                        1.0, PL_GEN_DOOR_HEAD);
  room_glazing (g, c, b, side, m, w, use);
}

/* One storey's cells and links. Every storey has the same plan; only the
 * rooms' uses and door states differ. On storey st, south room st - 1 of the
 * first block is the head of the flight from below and south room st the
 * foot of the flight up; their cells are recorded in stair_above and
 * stair_below (indexed by the lower storey). */
static void
add_storey (Grid *g, guint st, guint *stair_below, guint *stair_above)
{
  PlPlan *plan = &g->plan;
  char name[96];
  guint prev_spine = G_MAXUINT;
  for (guint b = 0; b < g->n_blocks; b++)
    {
      const Block *bl = &g->blocks[b];
      double y0 = g->block_y[b], yc0 = y0 + g->room_d, yc1 = yc0 + CORRIDOR_W, y1 = yc1 + g->room_d;
      g_snprintf (name, sizeof name, "S%u spine %u", st, b);
      guint spine = pl_plan_add_cell (plan, name, PL_CELL_CORRIDOR, PL_USE_CORRIDOR, st, 0, y0, SPINE_W, y1);
      if (prev_spine != G_MAXUINT)
        pl_plan_add_link (plan, PL_LINK_OPEN, prev_spine, spine);
      prev_spine = spine;
      pl_plan_add_window (plan, spine, PL_PLAN_EXTERIOR, PL_SIDE_W, y0 + g->room_d / 2 - 0.6, 1.2,
                          PL_GEN_WINDOW_SILL, PL_GEN_WINDOW_HEAD);
      guint first_corr = plan->cells.n;
      for (guint k = 0; k < bl->segments; k++)
        {
          guint m0 = k * SEGMENT, m1 = MIN (bl->modules, m0 + SEGMENT);
          g_snprintf (name, sizeof name, "S%u corridor %u.%u", st, b, k);
          guint c = pl_plan_add_cell (plan, name, PL_CELL_CORRIDOR, PL_USE_CORRIDOR, st,
                                      module_x (g, m0), yc0, module_x (g, m1), yc1);
          pl_plan_add_link (plan, PL_LINK_OPEN, k == 0 ? spine : c - 1, c);
        }
      pl_plan_add_window (plan, plan->cells.n - 1, PL_PLAN_EXTERIOR, PL_SIDE_E, yc0 + (CORRIDOR_W - 1.2) / 2, 1.2,
                          PL_GEN_WINDOW_SILL, PL_GEN_WINDOW_HEAD);
      for (guint side = 0; side < 2; side++)
        {
          guint n = side ? bl->north : bl->south;
          guint m = 0;
          for (guint k = 0; k < n; k++)
            {
              guint w = room_modules (bl->modules, n, k);
              gboolean head = b == 0 && side == 0 && k + 1 == st;
              gboolean foot = b == 0 && side == 0 && k == st && st + 1 < g->storeys;
              add_room (g, st, b, side, k, m, w, first_corr, head, foot, stair_below, stair_above);
              m += w;
            }
        }
    }
}

/* Objects per room the recipes reach in a base-size room; denser quotas get
 * proportionally larger rooms. */
#define BASE_DENSITY 10.0

static double
quarter (double x)
{
  return round (x * 4) / 4;
}

/* Splits `total` over the rooms in proportion to their floor area, in exact
 * integer arithmetic (areas in quarter-metre units), so quotas never depend
 * on rounding and add up to total. */
static void
assign_quotas (PlPlan *plan, guint64 total)
{
  guint64 area_sum = 0;
  for (guint i = 0; i < plan->cells.n; i++)
    {
      PlPlanCell *c = &plan->cells.v[i];
      if (c->kind == PL_CELL_ROOM)
        area_sum += (guint64) llround ((c->rect.max.x - c->rect.min.x) * 4) *
                    (guint64) llround ((c->rect.max.y - c->rect.min.y) * 4);
    }
  guint64 cum = 0, given = 0;
  for (guint i = 0; i < plan->cells.n; i++)
    {
      PlPlanCell *c = &plan->cells.v[i];
      if (c->kind != PL_CELL_ROOM)
        continue;
      cum += (guint64) llround ((c->rect.max.x - c->rect.min.x) * 4) *
             (guint64) llround ((c->rect.max.y - c->rect.min.y) * 4);
      guint64 upto = area_sum ? total * cum / area_sum : 0;
      c->quota = (guint) (upto - given);
      given = upto;
    }
}

PlScene *
_pl_generate_grid (const PlGenerateOptions *options, PlCatalog *catalog, GError **error)
{
  guint storeys = options->storeys ? options->storeys : 1;
  guint cells = options->cells ? options->cells : 100;
  if (storeys > 64 || cells / storeys < 4 || cells > MAX_CELLS || options->objects > MAX_OBJECTS)
    {
      g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE,
                   "grid: %u cells on %u storeys with %u objects is out of range "
                   "(4 to %u cells, at least 4 per storey, at most 64 storeys and %u objects)",
                   cells, storeys, options->objects, MAX_CELLS, MAX_OBJECTS);
      return NULL;
    }
  Grid g = { 0 };
  pl_plan_init (&g.plan);
  pl_rng_init (&g.rng, options->seed ? options->seed : 1);
  g.storeys = storeys;

  /* Blocks of about k rooms a side, as many as make the plan roughly square. */
  guint per = cells / storeys;
  double bh = 2 * ROOM_D + CORRIDOR_W;
  guint k = MAX (1u, (guint) lround (sqrt (per * bh / (2.25 * ROOM_W))));
  guint ck = 2 * k + segments_for (k) + 1;
  g.n_blocks = MAX (1u, per / ck);
  g.blocks = g_new0 (Block, g.n_blocks);
  guint rooms = 0;
  for (guint b = 0; b < g.n_blocks; b++)
    {
      block_for (per / g.n_blocks + (b < per % g.n_blocks), &g.blocks[b]);
      rooms += g.blocks[b].south + g.blocks[b].north;
    }
  if (storeys > 1 && g.blocks[0].south < storeys - 1)
    {
      g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE,
                   "grid: %u cells per storey leave too few rooms for %u stairwells", per, storeys - 1);
      g_free (g.blocks);
      return NULL;
    }
  guint64 furnished = (guint64) rooms * storeys - (storeys - 1) * 2;
  guint64 wanted = options->objects ? options->objects : (guint64) (BASE_DENSITY * furnished);
  if (wanted > MAX_PER_ROOM * furnished)
    {
      g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE,
                   "grid: %" G_GUINT64_FORMAT " objects in %" G_GUINT64_FORMAT " rooms is more than %u a room",
                   wanted, furnished, MAX_PER_ROOM);
      g_free (g.blocks);
      return NULL;
    }
  double per_room = (double) wanted / MAX (furnished, (guint64) 1);
  double s = per_room > BASE_DENSITY ? sqrt (per_room / BASE_DENSITY) : 1.0;
  g.room_w = quarter (ROOM_W * s);
  g.room_d = quarter (ROOM_D * s);
  g.block_y = g_new (double, g.n_blocks);
  for (guint b = 0; b < g.n_blocks; b++)
    g.block_y[b] = b * block_height (&g);

  g_autoptr (PlScene) scene = pl_scene_new (catalog);
  g_free (scene->name);
  scene->name = g_strdup ("grid");
  char name[32];
  for (guint st = 0; st < storeys; st++)
    {
      g_snprintf (name, sizeof name, "Storey %u", st);
      pl_scene_add_storey (scene, name, st * FLOOR_TO_FLOOR, STOREY_H);
    }
  guint *stair_below = g_new0 (guint, storeys), *stair_above = g_new0 (guint, storeys);
  for (guint st = 0; st < storeys; st++)
    add_storey (&g, st, stair_below, stair_above);

  /* Corridors get a piece every PL_CORRIDOR_SPACING of their length (their recipe), first
   * out of the total; rooms share the rest. */
  guint64 corridor_total = 0;
  for (guint i = 0; i < g.plan.cells.n; i++)
    {
      const PlPlanCell *c = &g.plan.cells.v[i];
      if (c->use == PL_USE_CORRIDOR)
        corridor_total += (guint64) floor (MAX (c->rect.max.x - c->rect.min.x, c->rect.max.y - c->rect.min.y) / PL_CORRIDOR_SPACING);
    }
  corridor_total = MIN (corridor_total, wanted / 10);
  assign_quotas (&g.plan, wanted - corridor_total);
  guint64 corridor_left = corridor_total;
  for (guint i = 0; i < g.plan.cells.n; i++)
    {
      PlPlanCell *c = &g.plan.cells.v[i];
      if (c->use != PL_USE_CORRIDOR)
        continue;
      guint n = (guint) floor (MAX (c->rect.max.x - c->rect.min.x, c->rect.max.y - c->rect.min.y) / PL_CORRIDOR_SPACING);
      c->quota = (guint) MIN ((guint64) n, corridor_left);
      corridor_left -= c->quota;
    }

  PlFurnisher f;
  gboolean ok = pl_plan_build (&g.plan, scene, error) && pl_furnisher_init (&f, scene, &g.rng, error);
  if (ok)
    {
      for (guint st = 0; st + 1 < storeys; st++)
        pl_scene_add_portal (scene, PL_PORTAL_STAIR, stair_below[st], stair_above[st],
                             pl_vec2 (0, 0), pl_vec2 (0, 0), -1);
      pl_plan_add_lights (&g.plan, scene);
      for (guint st = 0; st + 1 < storeys && ok; st++)
        ok = pl_furnish_stairs (&f, &g.plan, stair_below[st], PL_SIDE_S);
      if (!ok)
        g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE, "grid: a stairwell is too small for its stairs");
    }
  if (ok)
    for (guint i = 0; i < g.plan.cells.n; i++)
      pl_furnish_cell (&f, &g.plan, i);
  g_free (stair_below);
  g_free (stair_above);
  g_free (g.blocks);
  g_free (g.block_y);
  pl_plan_clear (&g.plan);
  if (!ok)
    return NULL;
  pl_scene_finish (scene);
  return g_steal_pointer (&scene);
}
