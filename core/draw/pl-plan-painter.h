/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-painter.h: the plan of one storey drawn with cairo, as the plan
 * view, the teaching mode and `portolan-tool plan` show it.
 *
 * What is drawn, bottom to top: the cells, filled by what the culler found
 * (drawn, in the PVS of the eye's cell only, culled; or neutral without a
 * culling result); stairwells hatched; the narrowing wedges of a dynamic
 * visibility trace as translucent sectors, each clipped to the cell it
 * entered (paper Figure 5), or — in the PVS overlay — the plain view
 * frustum over the whole plan (Figure 6); portals (passable or blocked);
 * walls at their real thickness with the openings left clear; windows;
 * doors with their leaves, open (swung with the swing arc) or closed (in
 * the wall line); furniture footprints filled by their culling state; a
 * highlighted trace step (its portal sequence, its wedge, its cell); the
 * selection; the viewer with its frustum; optionally the cells' names.
 *
 * The painter only reads the scene and the culling results. Everything
 * outside the cairo clip is skipped, and parts of one colour go into one
 * path, so a frame of the department is a few dozen fills and strokes.
 * Line widths are in device pixels whatever the zoom; walls and furniture
 * are drawn at their size in metres. */
#pragma once

#include <cairo.h>

#include "pl-types.h"
#include "pl-scene.h"
#include "pl-model.h"
#include "pl-cull.h"
#include "pl-dv.h"
#include "pl-pvs.h"
#include "pl-color.h"

G_BEGIN_DECLS

/* ---- the view transform ---- */

/* Screen pixels (x right, y down) ↔ plan metres (x east, y north): the world
 * point `center` is at the middle of the width × height viewport, `scale`
 * pixels per metre. */
typedef struct {
  PlVec2 center;
  double scale;
  double width, height;
} PlPlanTransform;

/* Zoom limits, pixels per metre. */
#define PL_PLAN_MIN_SCALE 0.5
#define PL_PLAN_MAX_SCALE 2000.0

void   pl_plan_transform_init      (PlPlanTransform *t, double width, double height);
/* Makes `box` fit inside the viewport less `margin` pixels on every side,
 * centred. An empty or degenerate box keeps the scale and centres on it. */
void   pl_plan_transform_fit       (PlPlanTransform *t, const PlBox2 *box, double margin);
/* Changes the viewport size, keeping the centre and the scale. */
void   pl_plan_transform_resize    (PlPlanTransform *t, double width, double height);
PlVec2 pl_plan_transform_to_screen (const PlPlanTransform *t, PlVec2 world);
PlVec2 pl_plan_transform_to_world  (const PlPlanTransform *t, PlVec2 screen);
/* Multiplies the scale by `factor` (clamped to the zoom limits) keeping the
 * world point under the screen point `anchor` where it is. */
void   pl_plan_transform_zoom_at   (PlPlanTransform *t, PlVec2 anchor, double factor);
/* Moves the plan by (dx, dy) screen pixels. */
void   pl_plan_transform_pan       (PlPlanTransform *t, double dx, double dy);
/* The world box the viewport shows. */
void   pl_plan_transform_world_box (const PlPlanTransform *t, PlBox2 *out);
/* Sets cr's matrix to world → device (multiplied onto the current one). */
void   pl_plan_transform_apply     (const PlPlanTransform *t, cairo_t *cr);

/* ---- colours ---- */

typedef struct {
  PlRgba background;       /* outside every cell */
  PlRgba cell_neutral;     /* no culling result */
  PlRgba cell_visible;     /* visited and drawn */
  PlRgba cell_pvs;         /* in the PVS of the eye's cell, not drawn */
  PlRgba cell_culled;
  PlRgba cell_outline;
  PlRgba stair_hatch;
  PlRgba wall;
  PlRgba window;
  PlRgba door_leaf;        /* open doors */
  PlRgba door_closed;      /* closed doors: leaf in the wall line */
  PlRgba door_arc;
  PlRgba portal_open;      /* passable portals */
  PlRgba portal_blocked;   /* closed doors */
  PlRgba object_neutral;
  PlRgba object_visible;
  PlRgba object_pvs;
  PlRgba object_culled;
  PlRgba object_outline;
  PlRgba wedge;            /* DV sectors (translucent) */
  PlRgba wedge_edge;
  PlRgba frustum;          /* the plain view frustum (PVS overlay, and near the eye) */
  PlRgba highlight;        /* the highlighted trace step */
  PlRgba selection;
  PlRgba viewer;
  PlRgba label;
} PlPlanStyle;

/* The light (Adwaita-like) or dark palette. */
void pl_plan_style_init (PlPlanStyle *style, gboolean dark);

/* ---- what is drawn ---- */

typedef enum {
  PL_PLAN_OVERLAY_DV,      /* the DV trace's wedges (Figure 5) */
  PL_PLAN_OVERLAY_PVS,     /* the PVS + view frustum result: the plain frustum (Figure 6) */
} PlPlanOverlay;

typedef enum {
  PL_PLAN_SHOW_WEDGES  = 1 << 0,  /* the trace's sectors (DV overlay) or the frustum (PVS overlay) */
  PL_PLAN_SHOW_PORTALS = 1 << 1,
  PL_PLAN_SHOW_LABELS  = 1 << 2,  /* cell names, where they fit */
  PL_PLAN_SHOW_VIEWER  = 1 << 3,
  PL_PLAN_SHOW_DEFAULT = PL_PLAN_SHOW_WEDGES | PL_PLAN_SHOW_PORTALS | PL_PLAN_SHOW_LABELS | PL_PLAN_SHOW_VIEWER,
} PlPlanShow;

/* A culling state, of a cell or an object. */
typedef enum {
  PL_PLAN_MARK_NEUTRAL,    /* no culling result given */
  PL_PLAN_MARK_VISIBLE,    /* drawn by the culler (for cells: visited) */
  PL_PLAN_MARK_PVS,        /* in the PVS of the eye's cell but not drawn */
  PL_PLAN_MARK_CULLED,
} PlPlanMark;

/* One frame of the plan. Every pointer is borrowed and may be NULL unless
 * said otherwise; bitsets must be sized for `scene` (a mismatched one is
 * ignored). */
typedef struct {
  const PlScene      *scene;      /* required, finished */
  const PlModel      *model;      /* to tell the objects of a polygon-level set; NULL: whole objects only */
  guint               storey;
  const PlView       *view;       /* the viewer; NULL: none drawn */
  const PlVisibleSet *set;        /* what the culler drew; NULL: everything neutral */
  const PlBitset     *pvs_cells;  /* the PVS of the eye's cell(s) (pl_plan_pvs_of_view()) */
  const PlBitset     *pvs_objects;
  const PlDvTrace    *trace;      /* DV overlay: its steps' wedges */
  gint                highlight_step;  /* a step of `trace` to highlight, -1 none */
  gint                selected_object; /* -1 none */
  PlPlanOverlay       overlay;
  PlPlanShow          show;
} PlPlanFrame;

/* Zeroes the frame and sets highlight_step and selected_object to -1, the
 * DV overlay and PL_PLAN_SHOW_DEFAULT. */
void       pl_plan_frame_init  (PlPlanFrame *frame, const PlScene *scene, guint storey);

/* The state a cell or an object is drawn in (objects of a polygon-level set
 * count as drawn when any of their triangles is listed: that needs
 * frame->model; without it only whole objects count). */
PlPlanMark pl_plan_cell_mark   (const PlPlanFrame *frame, guint cell);
PlPlanMark pl_plan_object_mark (const PlPlanFrame *frame, guint object);

/* The union of the PVS of every cell containing the eye, into `cells` and
 * `objects` (initialised or resized here for the scene; clear them with
 * pl_bitset_clear()). FALSE (both left empty) when there is no PVS, it was
 * computed for another set of cells or objects, or the eye is in no cell. */
gboolean   pl_plan_pvs_of_view (const PlPvs *pvs, const PlScene *scene, const PlView *view,
                                PlBitset *cells, PlBitset *objects);

/* The bounds of every cell of a storey (empty when it has none). */
void       pl_plan_storey_bounds (const PlScene *scene, guint storey, PlBox2 *out);

typedef struct _PlPlanPainter PlPlanPainter;

/* A painter keeps its style and scratch memory between frames. */
PlPlanPainter *pl_plan_painter_new       (void);
void           pl_plan_painter_free      (PlPlanPainter *painter);
void           pl_plan_painter_set_style (PlPlanPainter *painter, const PlPlanStyle *style);
const PlPlanStyle *pl_plan_painter_get_style (const PlPlanPainter *painter);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlPlanPainter, pl_plan_painter_free)

/* Draws `frame` into cr through `t` (the whole viewport is painted: the
 * background first). cr's state is saved and restored; only what lies in
 * cr's clip is drawn. The same as pl_plan_painter_draw_layers() with
 * PL_PLAN_LAYERS_ALL. */
void           pl_plan_painter_draw      (PlPlanPainter *painter, cairo_t *cr, const PlPlanTransform *t,
                                          const PlPlanFrame *frame);

/* The painter's layers, bottom to top. A caller that keeps some of them
 * (the plan view caches the ones that change only with the scene, the
 * zoom or the culling marks) draws the others alone and composites them in
 * this order: the result equals pl_plan_painter_draw() up to rounding. */
typedef enum {
  PL_PLAN_LAYER_CELLS  = 1 << 0,  /* the background, cells by culling state, stairwells, cell outlines */
  PL_PLAN_LAYER_SIGHT  = 1 << 1,  /* DV's wedges or the PVS overlay's frustum (PL_PLAN_SHOW_WEDGES) */
  PL_PLAN_LAYER_BUILT  = 1 << 2,  /* portals, walls, windows, doors, furniture by culling state */
  PL_PLAN_LAYER_MARKS  = 1 << 3,  /* the highlighted trace step, the selection, the cells' names */
  PL_PLAN_LAYER_VIEWER = 1 << 4,  /* the viewer and its frustum */
  PL_PLAN_LAYERS_ALL   = 0x1f,
} PlPlanLayers;

/* Draws only `layers` of `frame` (the background comes with
 * PL_PLAN_LAYER_CELLS; without it what is drawn goes over cr's content).
 * State, clip and skipping as pl_plan_painter_draw(). */
void           pl_plan_painter_draw_layers (PlPlanPainter *painter, cairo_t *cr, const PlPlanTransform *t,
                                            const PlPlanFrame *frame, PlPlanLayers layers);

/* ---- picking (plan view clicks) ---- */

/* The object of `storey` whose footprint contains `p`, the highest one
 * (largest base height, then the last in the list) when several do: a lamp
 * on a desk is picked before the desk. -1 when none. */
gint     pl_plan_pick_object  (const PlScene *scene, guint storey, PlVec2 p);

/* The door of `storey` nearest to `p` within `radius` metres of its opening
 * segment or of its leaf as drawn (open or closed). -1 when none. */
gint     pl_plan_pick_door    (const PlScene *scene, guint storey, PlVec2 p, double radius);

/* Where a door's leaf is drawn: its hinge, the free end of the leaf in its
 * current state, and the free end when closed (the arc of an open door runs
 * from `closed_end` to `free_end` about `hinge`). FALSE for windows and
 * openings on no wall. */
gboolean pl_plan_door_leaf    (const PlScene *scene, guint opening, PlVec2 *hinge, PlVec2 *free_end,
                               PlVec2 *closed_end);

G_END_DECLS
