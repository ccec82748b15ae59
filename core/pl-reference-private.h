/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-reference-private.h: internals of the 2D reference, shared by
 * pl-reference-walls.c (occluders), pl-reference-sweep.c (angular sweep,
 * pieces), pl-reference.c (queries, truly visible sets) and
 * pl-reference-check.c (comparison with a culler's set, views). */
#pragma once

#include "pl-reference.h"
#include "pl-wedge.h"

G_BEGIN_DECLS

enum { REF_SEG_OCCLUDER, REF_SEG_STAIR };

/* A segment of one storey's plan. Occluders are edges of solid rectangles,
 * counter-clockwise: the solid is on the left, the side they occlude from is
 * the right. Stair segments are the counter-clockwise edges of a stair
 * cell's polygon (interior on the left); tag = 2 * portal + side. An
 * occluder's tag is 1 + the index of its solid in the storey's rects (0 for
 * two-sided segments of walls without thickness). After
 * splitting no two segments of a storey cross at interior points. */
typedef struct {
  PlVec2 a, b;
  guint8 kind;
  guint  tag;
} RefSeg;

typedef struct { PlVec2 p[4]; } RefRect;

typedef struct {
  PL_ARRAY (RefSeg) segs;
  PL_ARRAY (RefRect) rects;   /* the solids; an occluder's tag is its rect + 1 */
} RefStorey;

/* A segment as one view sees it: eye-relative, s clockwise of e. */
typedef struct {
  PlVec2 s, e;
  guint  storey;
  guint8 kind;
  guint8 state;         /* 0 pending, 1 active, 2 done */
  guint  tag;
} ViewSeg;

typedef struct {
  double ang;
  PlVec2 pt;            /* eye-relative direction (a point on the ray) */
  PlVec2 abs;           /* absolute point for the exact comparison */
  gint   seg;           /* -1 for a wedge bound */
  guint8 start;
} RefEvent;

/* One sight layer: the rays on `storey`, entered through stair portal
 * `portal` from layer `parent` where they meet the stair cell with tag
 * `enter_tag` on the parent's storey. */
typedef struct {
  guint    storey;
  gint     parent;
  gint     portal;
  guint    enter_tag;
  gboolean eye_inside;  /* the eye is over the entry footprint */
  /* per interval, during the sweep */
  gboolean valid;
  double   t_start, t_end;
  gint     near, far;   /* view segment indices, -1 for eye / far circle */
} RefLayer;

/* A convex piece of the region: eye-relative vertices, counter-clockwise. */
typedef struct {
  PlVec2 v[4];
  guint  n;
  guint  storey;
  guint  layer;
  double a0, a1;        /* angular range (sweep angles) */
  double far_min;       /* least distance from the eye to the far side */
  double near_max;      /* largest distance of the near side (0 for layer 0) */
  gint   near_seg, far_seg; /* the view segments bounding it (-1: eye, far circle) */
} RefPiece;

#define REF_MAX_LAYERS 16

struct _PlReference {
  const PlScene *scene;
  const PlModel *model;
  guint64   revision;
  gboolean  ready;
  double    eps_geom, eps_tri;
  guint     n_storeys;
  RefStorey *storeys;
  PlBox2    bounds;                 /* every cell */
  PlVec2   *object_hull;            /* per object, hull of projected vertices */
  guint    *object_hull_start;      /* n_objects + 1 */
  /* per view */
  PlVec3    eye3;
  PlVec2    eye;
  PlWedge   wedge;
  PlVec2    ref_dir;                /* unit, angle 0 of the sweep */
  double    width;                  /* angle of the left bound */
  double    far_r;
  RefLayer  layers[REF_MAX_LAYERS];
  guint     n_layers;
  PL_ARRAY (ViewSeg) vsegs;
  PL_ARRAY (RefEvent) events;
  PL_ARRAY (guint) active;          /* view segment indices */
  PL_ARRAY (RefPiece) pieces;       /* sorted by layer, then angle */
  guint     layer_first[REF_MAX_LAYERS + 1];
  /* scratch for checks */
  PlBitset  poly_bits;              /* triangles listed by the set under check */
  PlBitset  poly_objects;           /* objects with a listed triangle */
  PlBitset  truth_tri_objects;      /* objects with a truly visible triangle */
  gint      last_piece[REF_MAX_LAYERS];
  PL_ARRAY (PlVec2) tmp;
};

/* Derives the occluders when the scene moved on (pl-reference-walls.c). */
void   _pl_reference_prepare (PlReference *ref);
void   _pl_reference_free_storeys (PlReference *ref);
/* Runs the sweep for the view in ref (eye, wedge set): fills layers and pieces. */
void   _pl_reference_sweep   (PlReference *ref, guint eye_storey);
/* Sweep angle of an eye-relative direction, in the range of the current wedge. */
double _pl_reference_angle   (const PlReference *ref, PlVec2 d);

G_END_DECLS
