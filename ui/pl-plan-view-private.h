/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-view-private.h: the plan view's struct, shared by pl-plan-view.c
 * (results, drawing, properties), pl-plan-view-controls.c (the controls over
 * the plan) and pl-plan-view-input.c (pointer and keys). */
#pragma once

#include "pl-plan-view.h"
#include "pl-frame-ring.h"

G_BEGIN_DECLS

typedef enum {
  PLAN_DRAG_NONE,
  PLAN_DRAG_PAN,
  PLAN_DRAG_OBJECT,     /* moving furniture */
  PLAN_DRAG_CLICK,      /* pressed; becomes a pan once it moves */
} PlanDragMode;

/* One cached layer of the plan (pl-plan-view-cache.c) and what it was
 * drawn for. */
typedef struct {
  cairo_surface_t      *surface;   /* ARGB32 of the painted area, device pixels; NULL: none */
  const PlScene        *scene;     /* NULL: invalidated */
  guint64               revision;
  guint                 storey;
  PlPlanShow            show;
  gint                  selected;
  int                   scale;
  cairo_rectangle_int_t area;
  PlPlanTransform       t;
  PlPlanStyle           style;
  GByteArray           *marks;     /* culling marks, a byte per cell or object */
  guint                 builds;    /* times painted */
} PlPlanLayerCache;

typedef struct {
  gboolean          enabled;
  PlPlanLayerCache  under;         /* background and cells */
  PlPlanLayerCache  over;          /* portals, walls, doors, furniture, selection, names */
  GByteArray       *scratch;
  PlFrameRing      *ring;          /* the frames' images */
} PlPlanCache;

struct _PlPlanView {
  GtkWidget       parent_instance;

  PlDocument     *doc;
  PlGlView       *gl_view;
  PlPlanPainter  *painter;
  gboolean        dark;

  PlPlanTransform t;
  gboolean        fitted;          /* fitted to the current scene once it had a size */
  gboolean        auto_fit;        /* refit on resize: the user has not panned or zoomed since */
  PlCullMethod    method;
  PlPlanOverlay   overlay;
  char           *tool;
  guint           storey;
  gint            viewer_storey;   /* the viewer's storey last seen, -1 before */

  /* Live results, recomputed when drawn after the camera or the scene changed. */
  gboolean        stale;
  gboolean        have_view;
  PlView          view;
  PlVisibleSet    set;
  PlVisibleSet    dv_set;          /* DV's own set when the method is not DV (for its wedges) */
  PlDvTrace      *trace;
  PlBitset        pvs_cells, pvs_objects;
  gboolean        have_pvs;

  /* Teaching mode (borrowed from the teaching panel). */
  const PlDvTrace    *shown_trace;
  PlView              shown_view;
  const PlVisibleSet *shown_set;
  gint                shown_step;

  PlPlanCache     cache;

  /* The last drawing. */
  PlPlanFrame     last_frame;
  gboolean        have_last;
  double          last_draw_us;
  guint           draw_count;

  /* Controls over the plan. */
  GtkWidget      *storey_dropdown;
  GtkStringList  *storey_names;
  gboolean        filling_storeys;
  guint           sync_source;     /* idle bringing the controls up to date */
  GtkWidget      *legend;
  GtkWidget      *legend_pvs;      /* the "In the PVS only" entry */
  GtkWidget      *legend_wedge;
  GtkWidget      *legend_frustum;

  /* Input. */
  PlanDragMode    drag_mode;
  PlPlanTransform drag_start;
  gint            drag_object;
  gint            press_door;
  PlVec2          grab_offset;     /* object centre minus the pointer, metres */
  PlVec2          press_world;
  guint           merge_serial;
  double          pointer_x, pointer_y;
  gboolean        have_pointer;
  double          zoom_start_scale;
};

/* Results out of date: recompute on the next draw. */
void  _pl_plan_view_invalidate   (PlPlanView *self);
PlScene *_pl_plan_view_scene     (PlPlanView *self);
/* Zooms by `factor` around widget point (x, y). */
void  _pl_plan_view_zoom_at      (PlPlanView *self, double x, double y, double factor);
void  _pl_plan_view_pan          (PlPlanView *self, double dx, double dy);

/* pl-plan-view-controls.c: builds the controls over the plan; refills the
 * storey selector from the scene; shows the legend entries that apply;
 * brings the controls up to date from an idle (never while drawing);
 * follows the theme's lightness (TRUE when the palette changed). */
void     _pl_plan_view_build_controls (PlPlanView *self);
void     _pl_plan_view_fill_storeys   (PlPlanView *self);
void     _pl_plan_view_update_legend  (PlPlanView *self);
void     _pl_plan_view_schedule_sync  (PlPlanView *self);
gboolean _pl_plan_view_update_style   (PlPlanView *self);

/* pl-plan-view-cache.c: the cached layers and the frame's texture. Appends
 * frame `f` painted into `area` (widget pixels, whole numbers) as one
 * texture; invalidate drops the layers' keys (the document changed). */
void  _pl_plan_view_init_cache       (PlPlanView *self);
void  _pl_plan_view_clear_cache      (PlPlanView *self);
void  _pl_plan_view_invalidate_cache (PlPlanView *self);
void  _pl_plan_view_append_plan      (PlPlanView *self, GtkSnapshot *snapshot, const PlPlanFrame *f,
                                      const graphene_rect_t *area);

/* Installs the gestures and the key controller (pl-plan-view-input.c). */
void  _pl_plan_view_init_input   (PlPlanView *self);

G_END_DECLS
