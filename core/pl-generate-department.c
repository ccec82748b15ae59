/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The "department" preset: two storeys of a university department at the
 * scale of the paper's data set (47 rectangular cells, about 104,102
 * triangles with furniture).
 *
 * Both storeys share one floor plate, 56 m by 13.25 m: a row of rooms to the
 * south (5.5 m deep), a 2.25 m corridor, a row of rooms to the north, laid
 * out on a 3.5 m module along x. The west end is a large open area over the
 * full depth (the lobby below, the common room above); the stairwell sits
 * beside it in the south row on both storeys. The first floor's corridor is
 * the long straight one of the paper's Figure 9: 45.5 m, split in two cells
 * by an open portal, lined with the doors of twenty offices. */
#define G_LOG_DOMAIN "pl-generate"
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-generate-private.h"

#define MODULE       3.5
#define PLATE_W      56.0
#define ROW_S_Y1     5.5      /* south rooms: y in [0, 5.5] */
#define ROW_N_Y0     7.75     /* corridor: [5.5, 7.75]; north rooms: [7.75, 13.25] */
#define PLATE_D      13.25
#define STOREY_H     3.0      /* floor to ceiling */
#define SLAB         0.5      /* ceiling void and slab: 3.5 m floor to floor */

typedef enum { ROW_S, ROW_N, ROW_C, ROW_FULL } Row;

typedef struct {
  const char *name;
  PlCellKind  kind;
  PlRoomUse   use;
  Row         row;
  double      x0, x1;
} CellSpec;

#define M(i) ((i) * MODULE)

static const CellSpec ground[] = {
  { "Lobby",                  PL_CELL_OPEN_AREA, PL_USE_LOBBY,     ROW_FULL, M (0),  M (3) },
  { "Corridor G west",        PL_CELL_CORRIDOR,  PL_USE_CORRIDOR,  ROW_C,    M (3),  M (8) },
  { "Corridor G middle",      PL_CELL_CORRIDOR,  PL_USE_CORRIDOR,  ROW_C,    M (8),  M (12) },
  { "Corridor G east",        PL_CELL_CORRIDOR,  PL_USE_CORRIDOR,  ROW_C,    M (12), M (16) },
  { "Stairwell G",            PL_CELL_STAIRWELL, PL_USE_STAIRWELL, ROW_S,    M (3),  M (4) },
  { "Toilets G.02",           PL_CELL_ROOM,      PL_USE_TOILET,    ROW_S,    M (4),  M (5) },
  { "Lecture room G.03",      PL_CELL_ROOM,      PL_USE_LECTURE,   ROW_S,    M (5),  M (10) },
  { "Seminar room G.04",      PL_CELL_ROOM,      PL_USE_SEMINAR,   ROW_S,    M (10), M (12) },
  { "Store G.05",             PL_CELL_ROOM,      PL_USE_STORE,     ROW_S,    M (12), M (13) },
  { "Computer lab G.06",      PL_CELL_ROOM,      PL_USE_LAB,       ROW_S,    M (13), M (16) },
  { "Computer lab G.11",      PL_CELL_ROOM,      PL_USE_LAB,       ROW_N,    M (3),  M (6) },
  { "Store G.12",             PL_CELL_ROOM,      PL_USE_STORE,     ROW_N,    M (6),  M (7) },
  { "Seminar room G.13",      PL_CELL_ROOM,      PL_USE_SEMINAR,   ROW_N,    M (7),  M (9) },
  { "Department office G.14", PL_CELL_ROOM,      PL_USE_OFFICE,    ROW_N,    M (9),  M (10) },
  { "Office G.15",            PL_CELL_ROOM,      PL_USE_OFFICE,    ROW_N,    M (10), M (11) },
  { "Hardware lab G.16",      PL_CELL_ROOM,      PL_USE_WORKSHOP,  ROW_N,    M (11), M (13) },
  { "Toilets G.17",           PL_CELL_ROOM,      PL_USE_TOILET,    ROW_N,    M (13), M (14) },
  { "Office G.18",            PL_CELL_ROOM,      PL_USE_OFFICE,    ROW_N,    M (14), M (15) },
  { "Office G.19",            PL_CELL_ROOM,      PL_USE_OFFICE,    ROW_N,    M (15), M (16) },
};

static const CellSpec first_fixed[] = {
  { "Common room",            PL_CELL_OPEN_AREA, PL_USE_COMMON,    ROW_FULL, M (0),  M (3) },
  { "Corridor 1 west",        PL_CELL_CORRIDOR,  PL_USE_CORRIDOR,  ROW_C,    M (3),  M (9) },
  { "Corridor 1 east",        PL_CELL_CORRIDOR,  PL_USE_CORRIDOR,  ROW_C,    M (9),  M (16) },
  { "Stairwell 1",            PL_CELL_STAIRWELL, PL_USE_STAIRWELL, ROW_S,    M (3),  M (4) },
  { "Toilets 1.02",           PL_CELL_ROOM,      PL_USE_TOILET,    ROW_S,    M (4),  M (5) },
};
/* Then offices 1.03 .. 1.13 in south modules 5..15, the graphics lab, offices
 * 1.22 .. 1.30 in north modules 5..13, the meeting room and office 1.32. */

typedef struct {
  PlPlan   plan;
  PlRng    rng;
  PlScene *scene;
  guint    first_cell[2];     /* first plan cell of each storey */
  guint    n_cells[2];
  guint    stair[2];          /* stairwell cell per storey */
} Dept;

static void
add_spec (Dept *d, guint storey, const CellSpec *c)
{
  double y0 = 0, y1 = PLATE_D;
  switch (c->row)
    {
    case ROW_S: y0 = 0; y1 = ROW_S_Y1; break;
    case ROW_C: y0 = ROW_S_Y1; y1 = ROW_N_Y0; break;
    case ROW_N: y0 = ROW_N_Y0; y1 = PLATE_D; break;
    case ROW_FULL: break;
    }
  guint i = pl_plan_add_cell (&d->plan, c->name, c->kind, c->use, storey, c->x0, y0, c->x1, y1);
  if (c->use == PL_USE_STAIRWELL)
    d->stair[storey] = i;
}

static void
add_storey_cells (Dept *d, guint storey)
{
  d->first_cell[storey] = d->plan.cells.n;
  if (storey == 0)
    {
      for (guint i = 0; i < G_N_ELEMENTS (ground); i++)
        add_spec (d, 0, &ground[i]);
    }
  else
    {
      char name[64];
      for (guint i = 0; i < G_N_ELEMENTS (first_fixed); i++)
        add_spec (d, 1, &first_fixed[i]);
      for (guint m = 5; m < 16; m++)
        {
          g_snprintf (name, sizeof name, "Office 1.%02u", m - 2);
          CellSpec c = { name, PL_CELL_ROOM, PL_USE_OFFICE, ROW_S, M (m), M (m + 1) };
          add_spec (d, 1, &c);
        }
      CellSpec lab = { "Graphics lab 1.21", PL_CELL_ROOM, PL_USE_LAB, ROW_N, M (3), M (5) };
      add_spec (d, 1, &lab);
      for (guint m = 5; m < 14; m++)
        {
          g_snprintf (name, sizeof name, "Office 1.%02u", m + 17);
          CellSpec c = { name, PL_CELL_ROOM, PL_USE_OFFICE, ROW_N, M (m), M (m + 1) };
          add_spec (d, 1, &c);
        }
      CellSpec meet = { "Meeting room 1.31", PL_CELL_ROOM, PL_USE_MEETING, ROW_N, M (14), M (15) };
      CellSpec last = { "Office 1.32", PL_CELL_ROOM, PL_USE_OFFICE, ROW_N, M (15), M (16) };
      add_spec (d, 1, &meet);
      add_spec (d, 1, &last);
    }
  d->n_cells[storey] = d->plan.cells.n - d->first_cell[storey];
}

/* The corridor cell of `storey` whose x range holds [x0, x1]. */
static guint
corridor_at (const Dept *d, guint storey, double x0, double x1)
{
  for (guint i = d->first_cell[storey]; i < d->first_cell[storey] + d->n_cells[storey]; i++)
    {
      const PlPlanCell *c = &d->plan.cells.v[i];
      if (c->use == PL_USE_CORRIDOR && c->rect.min.x <= x0 && c->rect.max.x >= x1)
        return i;
    }
  g_assert_not_reached ();
}

/* Probability that a room's door is closed, by use: offices about one in
 * four, store rooms and toilets nearly always, teaching rooms rarely. */
static double
closed_chance (PlRoomUse use)
{
  switch (use)
    {
    case PL_USE_OFFICE: return 0.25;
    case PL_USE_STORE: return 0.9;
    case PL_USE_TOILET: return 0.85;
    case PL_USE_STAIRWELL: return 0.0;
    default: return 0.1;
    }
}

/* Doors and corridor windows of one row room. Doors sit 0.35 m from a room
 * corner with the hinge on that side, so an open leaf rests against the side
 * wall; rooms two modules wide or more get a door at each end. */
static void
room_doors (Dept *d, guint cell, guint ordinal)
{
  PlPlan *plan = &d->plan;
  const PlPlanCell *c = &plan->cells.v[cell];
  if (c->use == PL_USE_STAIRWELL)
    return;
  double x0 = c->rect.min.x, x1 = c->rect.max.x;
  double w = x1 - x0;
  gboolean teaching = c->use == PL_USE_LAB || c->use == PL_USE_WORKSHOP || c->use == PL_USE_SEMINAR || c->use == PL_USE_LECTURE ||
                      c->use == PL_USE_MEETING;
  double dw = teaching ? 1.0 : 0.9;
  gboolean two = w >= 2 * MODULE - 1e-9 && teaching;
  /* Alternate the door end along a row so neighbouring doors pair up. */
  gboolean west_end = two || ordinal % 2 == 0;
  double doors[2][2];
  guint nd = 0;
  if (west_end)
    doors[nd][0] = x0 + 0.35, doors[nd++][1] = 1;
  if (two || !west_end)
    doors[nd][0] = x1 - 0.35 - dw, doors[nd++][1] = 0;
  for (guint k = 0; k < nd; k++)
    {
      double lo = doors[k][0];
      guint corr = corridor_at (d, c->storey, lo, lo + dw);
      gboolean open = !pl_rng_chance (&d->rng, closed_chance (c->use));
      pl_plan_add_door (plan, cell, corr, lo, dw, open, doors[k][1] != 0, TRUE);
    }
  /* Labs show their work to the corridor: a window in every module that
   * holds no door. */
  if (c->use == PL_USE_LAB || c->use == PL_USE_WORKSHOP)
    for (double mx = x0; mx + MODULE <= x1 + 1e-9; mx += MODULE)
      {
        double lo = mx + (MODULE - 2.0) / 2, hi = lo + 2.0;
        gboolean clash = FALSE;
        for (guint k = 0; k < nd; k++)
          clash |= lo < doors[k][0] + dw + 0.2 && doors[k][0] < hi + 0.2;
        if (clash)
          continue;
        guint corr = corridor_at (d, c->storey, lo, hi);
        pl_plan_add_window (plan, cell, corr, 0, lo, 2.0, 1.0, PL_GEN_DOOR_HEAD);
      }
  /* About one office in three has a narrow glazed panel beside its door. */
  if (c->use == PL_USE_OFFICE && pl_rng_chance (&d->rng, 0.35))
    {
      double lo = west_end ? doors[0][0] + dw + 0.2 : doors[0][0] - 0.2 - 0.6;
      guint corr = corridor_at (d, c->storey, lo, lo + 0.6);
      pl_plan_add_window (plan, cell, corr, 0, lo, 0.6, 0.9, PL_GEN_DOOR_HEAD);
    }
}

/* Exterior windows along side `side` of cell `cell`, one centred in every
 * module-sized bay, skipping bays that `avoid_lo .. avoid_hi` touches. */
static void
exterior_windows (Dept *d, guint cell, PlSide side, double width, double sill, double head,
                  double avoid_lo, double avoid_hi)
{
  const PlPlanCell *c = &d->plan.cells.v[cell];
  gboolean along_x = side == PL_SIDE_S || side == PL_SIDE_N;
  double lo = along_x ? c->rect.min.x : c->rect.min.y;
  double hi = along_x ? c->rect.max.x : c->rect.max.y;
  guint bays = MAX (1u, (guint) floor ((hi - lo) / MODULE + 0.25));
  double bay = (hi - lo) / bays;
  for (guint k = 0; k < bays; k++)
    {
      double wlo = lo + bay * k + (bay - width) / 2;
      if (wlo < avoid_hi + 0.3 && avoid_lo < wlo + width + 0.3)
        continue;
      pl_plan_add_window (&d->plan, cell, PL_PLAN_EXTERIOR, side, wlo, width, sill, head);
    }
}

static void
add_links (Dept *d, guint storey)
{
  PlPlan *plan = &d->plan;
  guint first = d->first_cell[storey], n = d->n_cells[storey];
  guint ordinal[2] = { 0, 0 };
  guint corridors[4] = { 0 }, nc = 0, open_area = G_MAXUINT;
  for (guint i = first; i < first + n; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      if (c->use == PL_USE_CORRIDOR)
        corridors[nc++] = i;
      else if (c->kind == PL_CELL_OPEN_AREA)
        open_area = i;
    }
  /* The open area opens onto the corridor; corridor cells onto each other. */
  pl_plan_add_link (plan, PL_LINK_OPEN, open_area, corridors[0]);
  for (guint k = 0; k + 1 < nc; k++)
    pl_plan_add_link (plan, PL_LINK_OPEN, corridors[k], corridors[k + 1]);

  for (guint i = first; i < first + n; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      if (c->kind == PL_CELL_ROOM)
        {
          gboolean south = c->rect.min.y == 0;
          room_doors (d, i, ordinal[south]++);
        }
    }

  /* The stairwell: on the ground floor its door is in the west half, beside
   * the flight's foot; upstairs in the east half, at the flight's head. */
  guint st = d->stair[storey];
  const PlPlanCell *sc = &plan->cells.v[st];
  guint corr = corridor_at (d, storey, sc->rect.min.x, sc->rect.max.x);
  PlBox2 flight;
  pl_stairs_flight (&sc->rect, PL_SIDE_S, &flight);
  if (storey == 0)
    pl_plan_add_door (plan, st, corr, sc->rect.min.x + 0.35, 1.0, TRUE, TRUE, TRUE);
  else
    /* Over the stair void the leaf opens into the corridor. */
    pl_plan_add_door (plan, st, corr, (flight.min.x + flight.max.x) / 2 - 0.5, 1.0, TRUE, TRUE, FALSE);

  /* Glazing between the open area and the lab beside it. */
  for (guint i = first; i < first + n; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      if (c->use == PL_USE_LAB && c->rect.min.x == M (3) && c->rect.min.y == ROW_N_Y0)
        pl_plan_add_window (plan, i, open_area, 0, ROW_N_Y0 + 1.25, 3.0, 1.0, PL_GEN_DOOR_HEAD);
    }

  /* The outside: windows in every bay; the lobby's entrance doors. */
  for (guint i = first; i < first + n; i++)
    {
      const PlPlanCell *c = &plan->cells.v[i];
      double sill = PL_GEN_WINDOW_SILL, head = PL_GEN_WINDOW_HEAD, width = 1.8;
      if (c->use == PL_USE_TOILET || c->use == PL_USE_STORE)
        sill = 1.6, width = 1.0;
      if (c->use == PL_USE_STAIRWELL)
        sill = 1.2, head = 2.6, width = 1.2;
      if (c->use == PL_USE_CORRIDOR)
        width = 1.2;
      if (c->rect.min.y == 0)
        exterior_windows (d, i, PL_SIDE_S, width, sill, head, 1, -1);
      if (c->rect.max.y == PLATE_D)
        exterior_windows (d, i, PL_SIDE_N, width, sill, head, 1, -1);
      if (c->rect.max.x == PLATE_W)
        exterior_windows (d, i, PL_SIDE_E, width, sill, head, 1, -1);
      if (c->rect.min.x == 0)
        {
          double door_lo = ROW_S_Y1 + 0.05;
          if (c->use == PL_USE_LOBBY)
            {
              /* A pair of entrance doors on the corridor's axis. */
              pl_plan_add_door (plan, i, PL_PLAN_EXTERIOR, door_lo, 1.0, FALSE, TRUE, TRUE);
              plan->links.v[plan->links.n - 1].side = PL_SIDE_W;
              pl_plan_add_door (plan, i, PL_PLAN_EXTERIOR, door_lo + 1.15, 1.0, FALSE, FALSE, TRUE);
              plan->links.v[plan->links.n - 1].side = PL_SIDE_W;
            }
          exterior_windows (d, i, PL_SIDE_W, width, sill, head, door_lo - 0.5, door_lo + 2.65);
        }
    }
}

PlScene *
_pl_generate_department (const PlGenerateOptions *options, PlCatalog *catalog, GError **error)
{
  Dept d = { 0 };
  pl_plan_init (&d.plan);
  pl_rng_init (&d.rng, options->seed ? options->seed : 1);
  g_autoptr (PlScene) s = pl_scene_new (catalog);
  d.scene = s;
  g_free (s->name);
  s->name = g_strdup ("department");
  pl_scene_add_storey (s, "Ground floor", 0.0, STOREY_H);
  pl_scene_add_storey (s, "First floor", STOREY_H + SLAB, STOREY_H);

  for (guint st = 0; st < 2; st++)
    add_storey_cells (&d, st);
  for (guint st = 0; st < 2; st++)
    add_links (&d, st);

  PlFurnisher f;
  gboolean ok = pl_plan_build (&d.plan, s, error) && pl_furnisher_init (&f, s, &d.rng, error);
  if (ok)
    {
      pl_scene_add_portal (s, PL_PORTAL_STAIR, d.stair[0], d.stair[1], pl_vec2 (0, 0), pl_vec2 (0, 0), -1);
      pl_plan_add_lights (&d.plan, s);
      ok = pl_furnish_stairs (&f, &d.plan, d.stair[0], PL_SIDE_S);
      if (!ok)
        g_set_error (error, PL_GENERATE_ERROR, PL_GENERATE_ERROR_SIZE, "the stairwell is too small for its stairs");
    }
  if (ok)
    for (guint i = 0; i < d.plan.cells.n; i++)
      pl_furnish_cell (&f, &d.plan, i);
  pl_plan_clear (&d.plan);
  if (!ok)
    return NULL;
  pl_scene_finish (s);
  return g_steal_pointer (&s);
}
