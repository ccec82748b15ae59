/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-scene.h: the scene model — storeys, walls, openings, cells, portals,
 * objects, lights and walkthrough paths.
 *
 * A PlScene is plain data held in typed arrays; entities refer to each other by
 * index. Sources (the JSON loader, the generator, importers) fill the primary
 * fields and then call pl_scene_finish(), which validates nothing but derives
 * every cached field (cell portal lists, object bounds and cell membership).
 * pl_scene_validate() checks the rules of docs/scene-format.md.
 *
 * Conventions: metres; x east, y north, z up; yaw in radians counter-clockwise
 * from +x. Cell polygons are convex and counter-clockwise. A wall's centre line
 * lies on the cell boundaries it separates; the model builder splits its faces
 * between the cells on either side (paper §3). */
#pragma once

#include "pl-types.h"
#include "pl-array.h"

G_BEGIN_DECLS

#define PL_SCENE_ERROR (pl_scene_error_quark ())
GQuark pl_scene_error_quark (void);

typedef enum {
  PL_SCENE_ERROR_PARSE,      /* not JSON, truncated, too deep */
  PL_SCENE_ERROR_FORMAT,     /* wrong format name or version */
  PL_SCENE_ERROR_FIELD,      /* missing field, wrong type, bad number */
  PL_SCENE_ERROR_REFERENCE,  /* index or name that refers to nothing */
  PL_SCENE_ERROR_GEOMETRY,   /* geometric rule broken (convexity, overlap, ...) */
  PL_SCENE_ERROR_IO,         /* reading or writing the file failed */
} PlSceneError;

/* Largest coordinate magnitude and size accepted anywhere in a scene (metres). */
#define PL_SCENE_MAX_COORD 1.0e7
#define PL_SCENE_MAX_SIZE  1.0e4

typedef struct {
  char  *name;
  double elevation;     /* z of the floor */
  double height;        /* floor to ceiling */
} PlStorey;

typedef struct {
  guint  storey;
  PlVec2 a, b;          /* centre line */
  double thickness;
  double height;        /* from the storey floor */
} PlWall;

typedef enum {
  PL_OPENING_DOOR,
  PL_OPENING_WINDOW,
} PlOpeningKind;

typedef enum {
  PL_HINGE_START,       /* hinge at the end nearer the wall's a */
  PL_HINGE_END,         /* hinge at the end nearer the wall's b */
} PlHinge;

typedef struct {
  PlOpeningKind kind;
  guint    wall;
  double   offset;      /* distance along the wall from a to the opening's start */
  double   width;
  double   sill;        /* bottom, above the storey floor (0 for doors) */
  double   head;        /* top, above the storey floor */
  gboolean open;        /* doors: open or closed; windows are always see-through */
  PlHinge  hinge;
  int      swing;       /* +1: the leaf swings to the left of a→b, -1: to the right */
} PlOpening;

typedef enum {
  PL_CELL_ROOM,
  PL_CELL_CORRIDOR,
  PL_CELL_OPEN_AREA,
  PL_CELL_STAIRWELL,
} PlCellKind;

typedef struct {
  char      *name;
  PlCellKind kind;
  guint      storey;
  PL_ARRAY (PlVec2) polygon;    /* convex, counter-clockwise */
  /* derived by pl_scene_finish() */
  PlBox2     bounds;
  PL_ARRAY (guint) portals;     /* indices into scene->portals */
  PL_ARRAY (guint) objects;     /* objects whose footprint overlaps the cell */
  gboolean   has_floor;         /* FALSE above a stair portal */
  gboolean   has_ceiling;       /* FALSE below a stair portal */
} PlCell;

typedef enum {
  PL_PORTAL_OPEN,       /* an open boundary with no wall (a corridor split in two) */
  PL_PORTAL_DOOR,
  PL_PORTAL_WINDOW,
  PL_PORTAL_STAIR,      /* vertical: cell[0] below, cell[1] above, same footprint */
} PlPortalKind;

typedef struct {
  PlPortalKind kind;
  guint  cell[2];
  PlVec2 a, b;          /* the segment on the shared boundary (unused for stairs) */
  gint   opening;       /* index into scene->openings, or -1 */
} PlPortal;

typedef struct {
  guint  type;          /* index into the scene's catalog */
  guint  storey;
  PlVec3 position;      /* footprint centre; z is the absolute height of its base */
  double yaw;
  PlVec3 scale;
  /* derived by pl_scene_update_object() */
  PlBox3 box;           /* world axis-aligned bounding box */
  PlVec2 center;        /* bounding circle in the plan */
  double radius;
  PlVec2 footprint[4];  /* world footprint rectangle, counter-clockwise */
  PL_ARRAY (guint) cells;
} PlObject;

typedef struct {
  guint  storey;
  PlVec3 position;
  double color[3];
  double intensity;
} PlLight;

typedef struct {
  double t;             /* seconds from the start */
  PlVec3 eye;
  double yaw, pitch;
} PlKeyFrame;

struct _PlPath {
  char  *name;
  double fov;           /* horizontal, radians */
  guint  frames;        /* frames the path is rendered in, evenly spaced in time */
  PL_ARRAY (PlKeyFrame) keys;
};

struct _PlScene {
  char       *name;
  PlCatalog  *catalog;  /* owned reference */
  PL_ARRAY (PlStorey)  storeys;
  PL_ARRAY (PlWall)    walls;
  PL_ARRAY (PlOpening) openings;
  PL_ARRAY (PlCell)    cells;
  PL_ARRAY (PlPortal)  portals;
  PL_ARRAY (PlObject)  objects;
  PL_ARRAY (PlLight)   lights;
  PL_ARRAY (PlPath *)  paths;
  guint64    revision;  /* bumped by every mutation through the pl_scene_* API */
};

/* Creates an empty scene using `catalog` (a reference is taken; NULL uses a new default catalog). */
PlScene   *pl_scene_new              (PlCatalog *catalog);
void       pl_scene_free             (PlScene *scene);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlScene, pl_scene_free)

/* Deep copy (same catalog). */
PlScene   *pl_scene_copy             (const PlScene *scene);

/* Adders return the new entity's index. Cell polygons are copied. */
guint      pl_scene_add_storey       (PlScene *s, const char *name, double elevation, double height);
guint      pl_scene_add_wall         (PlScene *s, guint storey, PlVec2 a, PlVec2 b, double thickness, double height);
guint      pl_scene_add_opening      (PlScene *s, const PlOpening *opening);
guint      pl_scene_add_cell         (PlScene *s, const char *name, PlCellKind kind, guint storey,
                                      const PlVec2 *polygon, guint n);
guint      pl_scene_add_portal       (PlScene *s, PlPortalKind kind, guint cell0, guint cell1,
                                      PlVec2 a, PlVec2 b, gint opening);
guint      pl_scene_add_object       (PlScene *s, guint type, guint storey, PlVec3 position, double yaw, PlVec3 scale);
guint      pl_scene_add_light        (PlScene *s, guint storey, PlVec3 position, double intensity);
/* Takes ownership of path. */
guint      pl_scene_add_path         (PlScene *s, PlPath *path);

/* Derives all cached fields: cell bounds, portal lists, floor/ceiling flags,
 * every object's bounds and cell membership. Idempotent. */
void       pl_scene_finish           (PlScene *s);

/* Recomputes one object's bounds and its membership in the cells of its storey
 * (both directions: object->cells and cell->objects). Bumps the revision. */
void       pl_scene_update_object    (PlScene *s, guint object);

/* Removes an object; indices above it shift down by one. */
void       pl_scene_remove_object    (PlScene *s, guint object);

/* Door state. Returns FALSE if `opening` is not a door. Bumps the revision. */
gboolean   pl_scene_set_door_open    (PlScene *s, guint opening, gboolean open);

/* TRUE when sight passes through the portal: open boundaries, windows,
 * stairs, and open doors. */
gboolean   pl_scene_portal_passable  (const PlScene *s, guint portal);

/* The neighbour of `cell` across `portal`. */
static inline guint pl_portal_other (const PlPortal *p, guint cell) { return p->cell[0] == cell ? p->cell[1] : p->cell[0]; }

/* Cells on `storey` containing q (on the boundary counts: a point on a shared
 * edge belongs to both cells). Writes up to max indices, returns the number found. */
guint      pl_scene_locate           (const PlScene *s, guint storey, PlVec2 q, guint *cells, guint max);

/* Segment of an opening on its wall's centre line. */
void       pl_scene_opening_segment  (const PlScene *s, guint opening, PlVec2 *a, PlVec2 *b);

/* Absolute z of a storey's floor and ceiling. */
static inline double pl_scene_floor_z (const PlScene *s, guint storey) { return s->storeys.v[storey].elevation; }
static inline double pl_scene_ceiling_z (const PlScene *s, guint storey) { return s->storeys.v[storey].elevation + s->storeys.v[storey].height; }

/* Checks every rule of docs/scene-format.md; on failure sets an error whose
 * message starts with the JSON path of the offending field, for example
 * "cells[3].polygon: cell is not convex". The loader prefixes file:line:column. */
gboolean   pl_scene_validate         (const PlScene *s, GError **error);

const char *pl_cell_kind_to_string   (PlCellKind kind);
gboolean    pl_cell_kind_from_string (const char *str, PlCellKind *kind);
const char *pl_portal_kind_to_string (PlPortalKind kind);
gboolean    pl_portal_kind_from_string (const char *str, PlPortalKind *kind);

/* Paths. */
PlPath    *pl_path_new               (const char *name, double fov, guint frames);
void       pl_path_free              (PlPath *path);
PlPath    *pl_path_copy              (const PlPath *path);
void       pl_path_add_key           (PlPath *path, double t, PlVec3 eye, double yaw, double pitch);
/* The camera at frame i of path->frames (i clamped), interpolated linearly
 * between key frames (yaw along the shorter arc). */
void       pl_path_sample            (const PlPath *path, guint frame, PlVec3 *eye, double *yaw, double *pitch);
/* Checks the path rules of docs/scene-format.md (fov in (0, pi), frames >= 1,
 * at least one key, strictly increasing key times, finite values). Messages
 * start with the path relative to the path object ("keys[3].t: ..."). */
gboolean   pl_path_validate          (const PlPath *path, GError **error);
G_DEFINE_AUTOPTR_CLEANUP_FUNC (PlPath, pl_path_free)

G_END_DECLS
