/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-cull-private.h: the culler's internals, shared by pl-cull.c (culler,
 * dispatch, visible sets), pl-vfc.c (none, vfc, pvs+vfc), pl-dv.c (dynamic
 * visibility) and pl-dv-trace.c (the trace). */
#pragma once

#include "pl-cull.h"
#include "pl-dv.h"
#include "pl-pvs.h"
#include "pl-wedge.h"

G_BEGIN_DECLS

/* A portal as seen from one of its cells, packed for the traversal. */
typedef struct {
  guint    portal;
  guint    other;        /* the neighbour across it */
  PlVec2   a, b;         /* segment (unused for stairs) */
  gboolean stair;        /* narrow to the polygon of cell `footprint` instead */
  guint    footprint;
} PlCullPortal;

/* A wall's solid, slightly enlarged: points q with
 * -slack <= (q - a) . dir <= len + slack and |(q - a) x dir| <= half. */
typedef struct {
  guint  storey;
  PlVec2 a, dir;         /* dir: unit direction a -> b */
  double len, half, slack;
} PlCullWall;

/* One expanded (or skipped) visit of a cell during a DV traversal. */
typedef struct {
  guint   cell;
  gint    next;          /* next expanded visit of the same cell, -1 */
  gint    step;          /* trace step, -1 without a trace */
  PlWedge wedge;
} PlDvVisit;

typedef struct {
  guint visit;
  guint k;               /* next entry of the cell's portal list to examine */
  gint  portal_in;       /* portal crossed to get here, -1 at a start cell */
  guint depth;           /* portals crossed from the eye's cell */
} PlDvFrame;

/* An object that straddles the wedge of a visit (dv-polygon). */
typedef struct {
  guint visit;
  gint  next;            /* next record of the same object, -1 */
} PlDvPartial;

/* A wedge a part was seen with and the bounds of the cell it was seen in. */
typedef struct {
  const PlWedge *wedge;
  const PlBox2  *cell_bounds;
} PlDvSeen;

enum { PL_OBJ_NONE, PL_OBJ_PARTIAL, PL_OBJ_WHOLE };

struct _PlCuller {
  const PlScene *scene;
  const PlModel *model;
  gboolean       model_ok;       /* model matches the scene's cells, openings, objects */
  const PlPvs   *pvs;

  /* Derived from the scene; rebuilt by _pl_culler_sync() when its revision or
   * its entity counts move. */
  gboolean       derived;
  guint64        revision;
  guint          n_cells, n_objects, n_openings, n_portals;
  guint         *cell_portal_start;   /* n_cells + 1 */
  PlCullPortal  *cell_portals;
  guint         *cell_door_start;     /* n_cells + 1 */
  guint         *cell_doors;          /* door openings adjacent to each cell */
  guint         *door_cells;          /* 2 per opening; G_MAXUINT where none */
  PlBox2         grid_bounds;         /* locate index over every cell's bounds */
  guint          grid_nx, grid_ny;
  double         grid_sx, grid_sy;    /* buckets per metre */
  guint         *grid_start;          /* nx * ny + 1 */
  guint         *grid_items;
  /* Wall solids (centre line +- half thickness), bucketed on the same grid,
   * each with the cells its solid meets (pl-cull-locate.c). */
  PlCullWall    *walls;
  guint          n_walls;
  guint         *wall_grid_start, *wall_grid_items;
  guint         *wall_cell_start, *wall_cells;
  PL_ARRAY (guint) eye_walls;         /* per frame: walls (any storey) whose solid holds the eye */

  /* Scratch, sized by _pl_culler_sync(); a warm frame allocates nothing. */
  guint         *eye_cells;
  guint          stamp;
  guint         *cell_stamp;          /* == stamp: cell_head and the cell's marks are valid */
  gint          *cell_head;
  guint         *obj_stamp;           /* == stamp: obj_state and obj_partial are valid */
  guint8        *obj_state;
  gint          *obj_partial;
  guint         *door_stamp;
  guint8        *portal_on_path;
  PL_ARRAY (PlDvVisit)   visits;
  PL_ARRAY (PlDvFrame)   stack;
  PL_ARRAY (guint)       visited_cells;
  PL_ARRAY (guint)       accepted_objects;
  PL_ARRAY (guint)       partial_objects;
  PL_ARRAY (PlDvPartial) partials;
  PL_ARRAY (guint)       step_whole;    /* objects of the current step, for the trace */
  PL_ARRAY (guint)       step_partial;
  PL_ARRAY (guint)       step_rejected;
  PL_ARRAY (guint)       drawn_doors;
  PL_ARRAY (PlDvSeen)    wedge_list; /* polygon level: the wedges a part was seen with */
};

/* Brings derived data and scratch up to date with the scene. */
void   _pl_culler_sync         (PlCuller *c);
/* Builds the locate grid and the wall solids (pl-cull-locate.c). */
void   _pl_culler_build_locate (PlCuller *c);
/* The cells a view starts in: those of view->storey containing the eye
 * (boundary included) and, when the eye's plan position lies inside a wall's
 * solid, every cell that solid meets: on view->storey only, or on every
 * storey with `all_storeys` (see pl-cull-locate.c). Also fills c->eye_walls
 * with every wall, of any storey, whose solid holds the eye. Returns 0 (and
 * no walls) when the eye is in no cell. `cells` has room for every cell. */
guint  _pl_culler_eye_cells    (PlCuller *c, const PlView *view, gboolean all_storeys, guint *cells);
/* TRUE when wall w's solid meets `cell`. */
gboolean _pl_culler_wall_meets (const PlCuller *c, guint wall, guint cell);
/* Cells of `storey` containing q (boundary included), ascending; returns the count. */
guint  _pl_culler_locate       (PlCuller *c, guint storey, PlVec2 q, guint *cells);
/* The same, writing at most `max` cells. */
guint  _pl_culler_locate_max   (PlCuller *c, guint storey, PlVec2 q, guint *cells, guint max);
/* Advances the per-frame stamp (clearing the stamp arrays on wrap-around). */
void   _pl_culler_next_stamp   (PlCuller *c);

/* Triangle counts of one part (0 without a matching model). */
guint  _pl_culler_cell_tris    (const PlCuller *c, guint cell);
guint  _pl_culler_object_tris  (const PlCuller *c, guint object);
guint  _pl_culler_door_tris    (const PlCuller *c, guint opening);

/* none, vfc-box, vfc-circle: fills `out` (already reset). */
void   _pl_vfc_run             (PlCuller *c, PlCullMethod method, const PlWedge *wedge, PlVisibleSet *out);
/* pvs+vfc with the PVS of eye_cells[0 .. n). */
void   _pl_vfc_run_pvs         (PlCuller *c, const PlWedge *wedge, const guint *eye_cells, guint n,
                                PlVisibleSet *out);
/* dv-object / dv-polygon from eye_cells[0 .. n) (n >= 1). */
void   _pl_dv_run              (PlCuller *c, gboolean polygon_level, const PlView *view,
                                const PlWedge *wedge, const guint *eye_cells, guint n,
                                PlVisibleSet *out, PlDvTrace *trace);

/* Trace recording (pl-dv-trace.c). */
void   _pl_dv_trace_begin      (PlDvTrace *t, PlCullMethod method, const PlWedge *view_wedge);
guint  _pl_dv_trace_add_step   (PlDvTrace *t, gint parent, guint depth, guint cell, gint portal,
                                gboolean through_wall, const PlWedge *wedge, gint covered_by);
/* Records the objects tested in `step`: whole[0..nw) and partial[0..np)
 * accepted (in that order), rejected[0..nr) rejected. */
void   _pl_dv_trace_set_objects (PlDvTrace *t, guint step, const guint *whole, guint nw,
                                 const guint *partial, guint np, const guint *rejected, guint nr);

G_END_DECLS
