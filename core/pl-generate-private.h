/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-generate-private.h: internals shared by the building generators.
 *
 * pl-generate.c         dispatch, the private PRNG, the plan builder (cells,
 *                       walls, openings, portals, lights from rectangles)
 * pl-generate-furnish.c furnishing a room by its use, shared by both presets
 * pl-generate-department.c, pl-generate-grid.c  the presets
 * pl-tour.c             the department's walkthrough
 *
 * Presets describe a building as a PlPlan: axis-aligned rectangular cells that
 * tile each storey's floor plate, and links (doors, windows, open boundaries)
 * between neighbouring cells or from a cell to the outside. The plan builder
 * derives the walls from the cell boundaries, so walls always lie on them. */
#pragma once

#include "pl-generate.h"
#include "pl-catalog.h"

G_BEGIN_DECLS

/* xoshiro256** seeded through splitmix64: the same seed gives the same stream
 * on every machine. Only integer arithmetic feeds it. */
typedef struct { guint64 s[4]; } PlRng;

void     pl_rng_init    (PlRng *r, guint64 seed);
guint64  pl_rng_next    (PlRng *r);
/* Uniform in [0, 1), 53 random bits. */
double   pl_rng_uniform (PlRng *r);
/* Uniform integer in [0, n); n > 0. Unbiased (rejection). */
guint    pl_rng_below   (PlRng *r, guint n);
/* TRUE with probability p. */
gboolean pl_rng_chance  (PlRng *r, double p);

#define PL_PLAN_EXTERIOR G_MAXUINT

/* Sides of a rectangle, counter-clockwise from the south. */
typedef enum { PL_SIDE_S, PL_SIDE_E, PL_SIDE_N, PL_SIDE_W } PlSide;

/* What a cell is used for: decides its furnishing. */
typedef enum {
  PL_USE_OFFICE,
  PL_USE_LAB,
  PL_USE_WORKSHOP,      /* hardware lab: benches */
  PL_USE_SEMINAR,
  PL_USE_LECTURE,
  PL_USE_MEETING,
  PL_USE_TOILET,
  PL_USE_STORE,
  PL_USE_COMMON,
  PL_USE_LOBBY,
  PL_USE_CORRIDOR,
  PL_USE_STAIRWELL,
} PlRoomUse;

typedef struct {
  char      *name;
  PlCellKind kind;
  PlRoomUse  use;
  guint      storey;
  PlBox2     rect;
  guint      quota;     /* objects wanted; G_MAXUINT lets the recipe decide */
} PlPlanCell;

typedef enum { PL_LINK_DOOR, PL_LINK_WINDOW, PL_LINK_OPEN } PlLinkKind;

/* A door or window between cells a and b (b may be PL_PLAN_EXTERIOR, then
 * `side` names the edge of a it is on), or an open boundary (the whole shared
 * edge, no wall). lo is the absolute coordinate (x on a horizontal boundary,
 * y on a vertical one) of the opening's low end. */
typedef struct {
  PlLinkKind kind;
  guint      a, b;
  PlSide     side;
  double     lo, width;
  double     sill, head;
  gboolean   open;
  gboolean   hinge_low;     /* hinge at the low-coordinate end */
  gboolean   swing_into_a;  /* the leaf opens into cell a (else into b) */
} PlPlanLink;

/* An opening or open boundary as seen from one cell, for the furnisher. */
typedef struct {
  PlSide     side;
  double     lo, hi;
  PlLinkKind kind;
  gboolean   swings_in;     /* a door leaf opening into this cell */
  gboolean   walkable;      /* a door (open or closed) or an open boundary */
  double     sill;          /* windows: sill height */
  guint      portal;        /* portal index, or G_MAXUINT for exterior openings */
} PlAperture;

typedef struct {
  PL_ARRAY (PlPlanCell) cells;
  PL_ARRAY (PlPlanLink) links;
  /* Filled by pl_plan_build(): per cell, its apertures (CSR: aperture_start
   * has one entry per cell plus one) and per side the half thickness of the
   * thickest wall on that side. */
  PL_ARRAY (PlAperture) apertures;
  guint  *aperture_start;
  double (*inset)[4];
} PlPlan;

/* Wall thicknesses and opening heights used by both presets (metres). */
#define PL_GEN_EXTERIOR_WALL 0.30
#define PL_GEN_INTERIOR_WALL 0.15
#define PL_GEN_DOOR_HEAD     2.10
#define PL_GEN_WINDOW_SILL   0.90
#define PL_GEN_WINDOW_HEAD   2.30
#define PL_GEN_EYE_HEIGHT    1.60
/* Corridors get one piece (locker, bin, plant, cabinet) per this length. */
#define PL_CORRIDOR_SPACING  9.0

void     pl_plan_init        (PlPlan *plan);
void     pl_plan_clear       (PlPlan *plan);
/* Adds a cell (name copied); returns its index, which is also its scene index. */
guint    pl_plan_add_cell    (PlPlan *plan, const char *name, PlCellKind kind, PlRoomUse use,
                              guint storey, double x0, double y0, double x1, double y1);
PlPlanLink *pl_plan_add_link (PlPlan *plan, PlLinkKind kind, guint a, guint b);
/* Door helpers: an interior door from cell a to b starting at lo. */
void     pl_plan_add_door    (PlPlan *plan, guint a, guint b, double lo, double width,
                              gboolean open, gboolean hinge_low, gboolean swing_into_a);
void     pl_plan_add_window  (PlPlan *plan, guint a, guint b, PlSide side, double lo, double width,
                              double sill, double head);
/* The shared boundary of two cells' rectangles: TRUE when they share an edge
 * of positive length; *horizontal tells the boundary's direction, [*lo, *hi]
 * its extent and *coord its line. */
gboolean pl_plan_shared_edge (const PlPlan *plan, guint a, guint b, gboolean *horizontal,
                              double *coord, double *lo, double *hi);

/* Turns the plan into the scene's cells, walls, openings and portals (in a
 * deterministic order: boundaries sorted by storey, direction, line, start),
 * then fills the plan's apertures and insets. The scene's storeys must exist.
 * Fails when a link does not fit on its boundary. */
gboolean pl_plan_build       (PlPlan *plan, PlScene *scene, GError **error);
/* Ceiling lights, about one per 13.5 m^2, in every cell. */
void     pl_plan_add_lights  (const PlPlan *plan, PlScene *scene);

/* Catalog types the furnisher uses, looked up once by name. */
typedef enum {
  PL_FT_DESK, PL_FT_OFFICE_CHAIR, PL_FT_CHAIR, PL_FT_TABLE, PL_FT_BOOKSHELF,
  PL_FT_FILING_CABINET, PL_FT_SOFA, PL_FT_ARMCHAIR, PL_FT_COFFEE_TABLE, PL_FT_COMPUTER,
  PL_FT_PLANT, PL_FT_FLOOR_LAMP, PL_FT_WHITEBOARD, PL_FT_LOCKER,
  PL_FT_BIN, PL_FT_CABINET, PL_FT_LAB_BENCH, PL_FT_STAIRCASE, PL_FT_PRINTER, PL_FT_COAT_RACK,
  PL_FT_N
} PlFurnitureKind;

typedef struct {
  PlScene  *scene;
  PlRng    *rng;
  guint     types[PL_FT_N];   /* catalog index, G_MAXUINT when the catalog lacks it */
} PlFurnisher;

/* Resolves the furniture types. Fails when the catalog lacks one of the
 * types every building needs (desk, chair, staircase, ...). */
gboolean pl_furnisher_init   (PlFurnisher *f, PlScene *scene, PlRng *rng, GError **error);
/* Furnishes plan cell `cell` by its use; returns the number of objects added.
 * Pieces stand on the floor against walls or in the room, never overlapping
 * each other, walls, door swings or walkways; a few stand on desk tops. */
guint    pl_furnish_cell     (PlFurnisher *f, const PlPlan *plan, guint cell);
/* Straight flights of stairs: PL_STAIRS_WIDTH wide, at most PL_STAIRS_RUN
 * long, PL_STAIRS_CLEAR from the walls, leaving at least PL_STAIRS_LANDING
 * of floor at the foot. */
#define PL_STAIRS_WIDTH   1.2
#define PL_STAIRS_RUN     4.5
#define PL_STAIRS_CLEAR   0.2
#define PL_STAIRS_LANDING 0.8
/* The footprint of the flight in a stairwell whose foot is at side `entry`:
 * along the high-coordinate wall across the run (the east wall for entries
 * from the south or north, the north wall otherwise), its head at the side
 * opposite the entry. Doors belong in the other half at the foot, and over
 * the head on the storey above. */
void     pl_stairs_flight    (const PlBox2 *cell, PlSide entry, PlBox2 *flight);
/* TRUE when the staircase mesh climbs towards its local +y (its front). */
gboolean pl_stairs_rise_forward (const PlFurnitureType *t);
/* Puts a straight-run staircase in stairwell cell `below` that climbs from
 * its storey's floor to the next storey's floor, rising away from side
 * `entry`. Returns FALSE when the cell is too small. */
gboolean pl_furnish_stairs   (PlFurnisher *f, const PlPlan *plan, guint below, PlSide entry);

/* The presets. */
PlScene *_pl_generate_department (const PlGenerateOptions *options, PlCatalog *catalog, GError **error);
PlScene *_pl_generate_grid       (const PlGenerateOptions *options, PlCatalog *catalog, GError **error);

G_END_DECLS
