/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-plan-private.h: the plan painter's struct and the layers shared by
 * pl-plan-painter.c (cells, sight, highlight, viewer, labels) and
 * pl-plan-architecture.c (walls, openings, portals, furniture). */
#pragma once

#include "pl-plan-painter.h"
#include "pl-array.h"

G_BEGIN_DECLS

struct _PlPlanPainter {
  PlPlanStyle style;

  /* Openings of each wall sorted by offset (CSR), rebuilt when the scene
   * or its revision changes. */
  const PlScene *scene;
  guint64        revision;
  guint          n_walls, n_openings;
  guint         *wall_open_start;     /* n_walls + 1 */
  guint         *wall_open;

  /* Per draw */
  double         px;                  /* metres per pixel */
  PlBox2         clip;                /* world box of the clip, grown by a margin */
  cairo_matrix_t base;                /* the caller's matrix: pixels */
  PL_ARRAY (guint8) marks;            /* scratch: a PlPlanMark per cell or object */
  PL_ARRAY (PlVec2) poly;             /* scratch polygons for clipping */
  PL_ARRAY (PlVec2) poly2;
};

static inline void
_pl_plan_set_color (cairo_t *cr, const PlRgba *c)
{
  cairo_set_source_rgba (cr, c->r, c->g, c->b, c->a);
}

/* A line `pixels` wide whatever the zoom. */
static inline void
_pl_plan_set_width (PlPlanPainter *p, cairo_t *cr, double pixels)
{
  cairo_set_line_width (cr, pixels * p->px);
}

/* TRUE when the box lies at least partly inside the clip. */
static inline gboolean
_pl_plan_in_clip (const PlPlanPainter *p, const PlBox2 *b)
{
  return pl_box2_overlaps (&p->clip, b);
}

void _pl_plan_polygon_path  (cairo_t *cr, const PlVec2 *v, guint n);
/* Keeps the opening lists current for `scene`. */
void _pl_plan_sync_openings (PlPlanPainter *p, const PlScene *scene);

/* Layers in pl-plan-architecture.c. */
void _pl_plan_draw_portals  (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f);
void _pl_plan_draw_walls    (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f);
void _pl_plan_draw_openings (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f);
void _pl_plan_draw_objects  (PlPlanPainter *p, cairo_t *cr, const PlPlanFrame *f);

G_END_DECLS
