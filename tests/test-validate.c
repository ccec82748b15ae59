/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Validation rules (docs/scene-format.md): each rule broken once through the
 * API (message path and text), each rule broken once in a fixture file
 * (message path, line:column and text, all exact), overlap detection against
 * brute force, and the portal tolerance at large coordinates. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-scene-io.h"
#include "pl-geom.h"
#include "scene-sample.h"

static PlCatalog *catalog;

typedef void (*Mutate) (PlScene *s);

typedef struct {
  const char  *name;
  Mutate       mutate;
  PlSceneError code;
  const char  *message;  /* the whole expected message */
} Rule;

#define M(name) static void name (PlScene *s)
M (storey_height) { pl_scene_add_storey (s, "roof", 6.2, 0); }
M (storey_height_nan) { pl_scene_add_storey (s, "roof", 6.2, NAN); }
M (storey_elevation) { pl_scene_add_storey (s, "mezzanine", 3.2, 1); }
M (storey_overlap) { pl_scene_add_storey (s, "roof", 6, 1); }
M (storey_name) { pl_scene_add_storey (s, "\xff", 7, 1); }
M (wall_storey) { s->walls.v[3].storey = 2; }
M (wall_length) { pl_scene_add_wall (s, 0, pl_vec2 (9, 0), pl_vec2 (9, 0), 0.1, 3); }
M (wall_long) { pl_scene_add_wall (s, 0, pl_vec2 (-9000, 0), pl_vec2 (9000, 0), 0.1, 3); }
M (wall_thickness) { s->walls.v[1].thickness = -0.1; }
M (wall_infinite) { s->walls.v[1].a.y = INFINITY; }
M (wall_height) { s->walls.v[2].height = 3.5; }
M (opening_kind) { s->openings.v[1].kind = 7; }
M (opening_wall) { s->openings.v[1].wall = 9; }
M (opening_offset) { s->openings.v[1].offset = -0.5; }
M (opening_width) { s->openings.v[1].width = 0; }
M (opening_wider) { s->openings.v[1].width = 3.5; }
M (opening_sill_head) { s->openings.v[1].sill = 2.2; }
M (opening_above_ceiling) { s->openings.v[1].head = 3.2; }
M (door_sill) { s->openings.v[2].sill = 0.1; }
M (opening_hinge) { s->openings.v[2].hinge = 2; }
M (opening_swing) { s->openings.v[2].swing = 0; }
static void
add_cell6 (PlScene *s, guint storey, const PlVec2 *p, guint n)
{
  pl_scene_add_cell (s, "extra", PL_CELL_ROOM, storey, p, n);
}
M (cell_vertices) { const PlVec2 p[] = { { 10, 0 }, { 12, 0 } }; add_cell6 (s, 0, p, 2); }
M (cell_not_convex) { const PlVec2 p[] = { { 10, 0 }, { 14, 0 }, { 14, 3 }, { 12, 1 }, { 10, 3 } }; add_cell6 (s, 0, p, 5); }
M (cell_star) { const PlVec2 p[] = { { 0, 10 }, { 2, 16 }, { 4, 10 }, { -1, 14 }, { 5, 14 } }; add_cell6 (s, 0, p, 5); }
M (cell_not_ccw) { const PlVec2 p[] = { { 10, 0 }, { 10, 3 }, { 14, 3 }, { 14, 0 } }; add_cell6 (s, 0, p, 4); }
M (cell_collinear) { const PlVec2 p[] = { { 10, 0 }, { 12, 0 }, { 14, 0 }, { 14, 3 }, { 10, 3 } }; add_cell6 (s, 0, p, 5); }
M (cell_repeated) { const PlVec2 p[] = { { 10, 0 }, { 14, 0 }, { 14, 3 }, { 14, 3 }, { 10, 3 } }; add_cell6 (s, 0, p, 5); }
M (cell_overlap) { const PlVec2 p[] = { { 3, 2 }, { 5, 2 }, { 5, 4 }, { 3, 4 } }; add_cell6 (s, 0, p, 4); }
M (cell_overlap_upper) { const PlVec2 p[] = { { 5, 1 }, { 7, 1 }, { 7, 2 }, { 5, 2 } }; add_cell6 (s, 1, p, 4); }
M (cell_storey) { const PlVec2 p[] = { { 10, 0 }, { 14, 0 }, { 14, 3 }, { 10, 3 } }; add_cell6 (s, 5, p, 4); }
M (cell_kind) { s->cells.v[2].kind = 9; }
M (cell_nan) { const PlVec2 p[] = { { 10, 0 }, { 14, 0 }, { NAN, 3 }, { 10, 3 } }; add_cell6 (s, 0, p, 4); }
M (portal_kind) { s->portals.v[3].kind = 8; }
M (portal_cell) { s->portals.v[3].cell[1] = 9; }
M (portal_same_cell) { s->portals.v[3].cell[1] = 1; }
M (portal_storeys) { s->portals.v[3].cell[1] = 5; }
M (portal_off_boundary) { s->portals.v[3].a = pl_vec2 (4, 6.5); }
M (portal_corner) { s->portals.v[3].a = pl_vec2 (4, 5); }
M (portal_zero_length) { s->portals.v[3].a = s->portals.v[3].b = pl_vec2 (5, 6); }
M (portal_opening_mismatch) { s->portals.v[0].b.y = 1.8; }
M (portal_opening_ref) { s->portals.v[0].opening = 9; }
M (portal_opening_kind) { s->portals.v[1].opening = 2; }
M (portal_opening_twice) { pl_scene_add_portal (s, PL_PORTAL_DOOR, 0, 1, pl_vec2 (4, 1), pl_vec2 (4, 1.9), 0); }
M (portal_open_with_opening) { s->portals.v[3].opening = 1; }
M (portal_door_without_opening) { s->portals.v[2].opening = -1; }
M (portal_stair_with_opening) { s->portals.v[4].opening = 1; }
M (stair_storeys) { s->portals.v[4].cell[0] = 4; s->portals.v[4].cell[1] = 3; }
M (stair_footprint) { s->portals.v[4].cell[1] = 5; }
M (portal_other_storey_opening) { s->portals.v[5].opening = 2; s->portals.v[2].opening = 3; }
M (object_type) { s->objects.v[1].type = 999; }
M (object_storey) { s->objects.v[1].storey = 4; }
M (object_outside) { s->objects.v[0].position = pl_vec3 (20, 20, 0); }
M (object_sunk) { s->objects.v[2].position.z = 3.1; }
M (object_scale) { s->objects.v[1].scale.y = 0; }
M (object_scale_negative) { s->objects.v[1].scale.x = -1; }
M (object_yaw) { s->objects.v[1].yaw = NAN; }
M (light_storey) { s->lights.v[1].storey = 3; }
M (light_height) { s->lights.v[1].position.z = 7; }
M (light_color) { s->lights.v[0].color[1] = 1.5; }
M (light_intensity) { s->lights.v[0].intensity = -1; }
M (path_key_order) { s->paths.v[0]->keys.v[2].t = 2; }
M (path_frames) { s->paths.v[0]->frames = 0; }
M (path_no_keys) { s->paths.v[0]->keys.n = 0; }
M (path_fov) { s->paths.v[0]->fov = 3.2; }
M (path_pitch) { s->paths.v[0]->keys.v[1].pitch = 2; }
M (path_eye) { s->paths.v[0]->keys.v[1].eye.y = -INFINITY; }
M (path_name) { g_free (s->paths.v[0]->name); s->paths.v[0]->name = g_strdup ("t\xe9"); }
M (path_time_nan) { s->paths.v[0]->keys.v[0].t = NAN; }
M (scene_name) { g_free (s->name); s->name = g_strdup ("\xc3"); }
#undef M

static const Rule rules[] = {
  { "storey-height", storey_height, PL_SCENE_ERROR_FIELD, "storeys[2].height: storey height must be positive (found 0)" },
  { "storey-height-nan", storey_height_nan, PL_SCENE_ERROR_FIELD, "storeys[2].height: storey height nan is not finite or larger than 10000 m" },
  { "storey-elevation", storey_elevation, PL_SCENE_ERROR_GEOMETRY, "storeys[2].elevation: storey elevations must increase (3.2 is not above 3.2)" },
  { "storey-overlap", storey_overlap, PL_SCENE_ERROR_GEOMETRY, "storeys[2].elevation: storey overlaps the one below (floor 6 is below its ceiling 6.2)" },
  { "storey-name", storey_name, PL_SCENE_ERROR_FIELD, "storeys[2].name: name is not valid UTF-8" },
  { "wall-storey", wall_storey, PL_SCENE_ERROR_REFERENCE, "walls[3].storey: storey 2 does not exist (the scene has 2)" },
  { "wall-length", wall_length, PL_SCENE_ERROR_GEOMETRY, "walls[4].b: wall has zero length (b equals a)" },
  { "wall-long", wall_long, PL_SCENE_ERROR_FIELD, "walls[4].b: wall length 18000 is larger than 10000 m" },
  { "wall-thickness", wall_thickness, PL_SCENE_ERROR_FIELD, "walls[1].thickness: wall thickness must be positive (found -0.1)" },
  { "wall-infinite", wall_infinite, PL_SCENE_ERROR_FIELD, "walls[1].a[1]: coordinate inf is not finite or beyond 10000000 m from the origin" },
  { "wall-height", wall_height, PL_SCENE_ERROR_GEOMETRY, "walls[2].height: wall is higher than its storey (3.5 > storey height 3)" },
  { "opening-kind", opening_kind, PL_SCENE_ERROR_FIELD, "openings[1].kind: unknown opening kind 7" },
  { "opening-wall", opening_wall, PL_SCENE_ERROR_REFERENCE, "openings[1].wall: wall 9 does not exist (the scene has 4)" },
  { "opening-offset", opening_offset, PL_SCENE_ERROR_FIELD, "openings[1].offset: opening offset must be zero or positive (found -0.5)" },
  { "opening-width", opening_width, PL_SCENE_ERROR_FIELD, "openings[1].width: opening width must be positive (found 0)" },
  { "opening-wider", opening_wider, PL_SCENE_ERROR_GEOMETRY, "openings[1].width: opening is wider than its wall (offset 1 + width 3.5 > wall length 4)" },
  { "opening-sill-head", opening_sill_head, PL_SCENE_ERROR_GEOMETRY, "openings[1].head: head must be above the sill (head 2.1 <= sill 2.2)" },
  { "opening-above-ceiling", opening_above_ceiling, PL_SCENE_ERROR_GEOMETRY, "openings[1].head: opening is above the ceiling (head 3.2 > wall height 3)" },
  { "door-sill", door_sill, PL_SCENE_ERROR_GEOMETRY, "openings[2].sill: a door's sill must be 0 (found 0.1)" },
  { "opening-hinge", opening_hinge, PL_SCENE_ERROR_FIELD, "openings[2].hinge: unknown hinge 2" },
  { "opening-swing", opening_swing, PL_SCENE_ERROR_FIELD, "openings[2].swing: swing must be 1 or -1 (found 0)" },
  { "cell-vertices", cell_vertices, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon: cell has 2 vertices (at least 3 are needed)" },
  { "cell-not-convex", cell_not_convex, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon: cell is not convex" },
  { "cell-star", cell_star, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon: cell is not convex" },
  { "cell-not-ccw", cell_not_ccw, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon: cell is not counter-clockwise" },
  { "cell-collinear", cell_collinear, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon[1]: vertex is repeated or collinear with its neighbours" },
  { "cell-repeated", cell_repeated, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon[2]: vertex is repeated or collinear with its neighbours" },
  { "cell-overlap", cell_overlap, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon: cell overlaps cells[0]" },
  { "cell-overlap-upper", cell_overlap_upper, PL_SCENE_ERROR_GEOMETRY, "cells[6].polygon: cell overlaps cells[4]" },
  { "cell-storey", cell_storey, PL_SCENE_ERROR_REFERENCE, "cells[6].storey: storey 5 does not exist (the scene has 2)" },
  { "cell-kind", cell_kind, PL_SCENE_ERROR_FIELD, "cells[2].kind: unknown cell kind 9" },
  { "cell-nan", cell_nan, PL_SCENE_ERROR_FIELD, "cells[6].polygon[2][0]: coordinate nan is not finite or beyond 10000000 m from the origin" },
  { "portal-kind", portal_kind, PL_SCENE_ERROR_FIELD, "portals[3].kind: unknown portal kind 8" },
  { "portal-cell", portal_cell, PL_SCENE_ERROR_REFERENCE, "portals[3].cells[1]: cell 9 does not exist (the scene has 6)" },
  { "portal-same-cell", portal_same_cell, PL_SCENE_ERROR_REFERENCE, "portals[3].cells: a portal must join two different cells (both are 1)" },
  { "portal-storeys", portal_storeys, PL_SCENE_ERROR_GEOMETRY, "portals[3].cells: cells[1] and cells[5] are on different storeys (only stair portals join storeys)" },
  { "portal-off-boundary", portal_off_boundary, PL_SCENE_ERROR_GEOMETRY, "portals[3].a: portal is not on the shared boundary of its two cells (not on an edge of cells[1])" },
  { "portal-corner", portal_corner, PL_SCENE_ERROR_GEOMETRY, "portals[3].b: portal is not on the shared boundary of its two cells (not on an edge of cells[1])" },
  { "portal-zero-length", portal_zero_length, PL_SCENE_ERROR_GEOMETRY, "portals[3].b: portal has zero length (b equals a)" },
  { "portal-opening-mismatch", portal_opening_mismatch, PL_SCENE_ERROR_GEOMETRY, "portals[0].opening: portal does not match the segment of openings[0] ((4, 1)-(4, 1.9), tolerance 9e-09 m)" },
  { "portal-opening-ref", portal_opening_ref, PL_SCENE_ERROR_REFERENCE, "portals[0].opening: opening 9 does not exist (the scene has 5)" },
  { "portal-opening-kind", portal_opening_kind, PL_SCENE_ERROR_REFERENCE, "portals[1].opening: a window portal needs a window opening, openings[2] is a door" },
  { "portal-opening-twice", portal_opening_twice, PL_SCENE_ERROR_REFERENCE, "portals[6].opening: openings[0] already belongs to portals[0]" },
  { "portal-open-with-opening", portal_open_with_opening, PL_SCENE_ERROR_REFERENCE, "portals[3].opening: an open portal has no opening (found 1)" },
  { "portal-door-without-opening", portal_door_without_opening, PL_SCENE_ERROR_REFERENCE, "portals[2].opening: a door portal needs a door opening" },
  { "portal-stair-with-opening", portal_stair_with_opening, PL_SCENE_ERROR_REFERENCE, "portals[4].opening: a stair portal has no opening (found 1)" },
  { "portal-other-storey-opening", portal_other_storey_opening, PL_SCENE_ERROR_GEOMETRY, "portals[2].opening: openings[3] is on another storey than the portal" },
  { "stair-storeys", stair_storeys, PL_SCENE_ERROR_GEOMETRY, "portals[4].cells: a stair portal joins a cell to one on the storey above (cells[4] is on storey 1, cells[3] on storey 0)" },
  { "stair-footprint", stair_footprint, PL_SCENE_ERROR_GEOMETRY, "portals[4].cells: the footprints of cells[3] and cells[5] do not overlap" },
  { "object-type", object_type, PL_SCENE_ERROR_REFERENCE, NULL },
  { "object-storey", object_storey, PL_SCENE_ERROR_REFERENCE, "objects[1].storey: storey 4 does not exist (the scene has 2)" },
  { "object-outside", object_outside, PL_SCENE_ERROR_GEOMETRY, "objects[0].position: object is outside every cell of storey 0" },
  { "object-sunk", object_sunk, PL_SCENE_ERROR_GEOMETRY, "objects[2].position[2]: object is sunk into the floor (z 3.1 < floor 3.2)" },
  { "object-scale", object_scale, PL_SCENE_ERROR_FIELD, "objects[1].scale[1]: scale must be positive and finite (found 0)" },
  { "object-scale-negative", object_scale_negative, PL_SCENE_ERROR_FIELD, "objects[1].scale[0]: scale must be positive and finite (found -1)" },
  { "object-yaw", object_yaw, PL_SCENE_ERROR_FIELD, "objects[1].yaw: coordinate nan is not finite or beyond 10000000 m from the origin" },
  { "light-storey", light_storey, PL_SCENE_ERROR_REFERENCE, "lights[1].storey: storey 3 does not exist (the scene has 2)" },
  { "light-height", light_height, PL_SCENE_ERROR_GEOMETRY, "lights[1].position[2]: light is outside its storey's height range (z 7 not in [3.2, 6.2])" },
  { "light-color", light_color, PL_SCENE_ERROR_FIELD, "lights[0].color[1]: colour components lie in [0, 1] (found 1.5)" },
  { "light-intensity", light_intensity, PL_SCENE_ERROR_FIELD, "lights[0].intensity: intensity must be finite and >= 0 (found -1)" },
  { "path-key-order", path_key_order, PL_SCENE_ERROR_FIELD, "paths[0].keys[2].t: key times must increase (2 is not after 2.5)" },
  { "path-frames", path_frames, PL_SCENE_ERROR_FIELD, "paths[0].frames: a path is rendered in at least 1 frame" },
  { "path-no-keys", path_no_keys, PL_SCENE_ERROR_FIELD, "paths[0].keys: a path needs at least one key frame" },
  { "path-fov", path_fov, PL_SCENE_ERROR_FIELD, "paths[0].fov: field of view must lie strictly between 0 and pi radians (found 3.2)" },
  { "path-pitch", path_pitch, PL_SCENE_ERROR_FIELD, "paths[0].keys[1].pitch: pitch lies in [-pi/2, pi/2] (found 2)" },
  { "path-eye", path_eye, PL_SCENE_ERROR_FIELD, "paths[0].keys[1].eye[1]: coordinate -inf is not finite or beyond 10000000 m from the origin" },
  { "path-name", path_name, PL_SCENE_ERROR_FIELD, "paths[0].name: name is not valid UTF-8" },
  { "path-time-nan", path_time_nan, PL_SCENE_ERROR_FIELD, "paths[0].keys[0].t: time nan is not finite" },
  { "scene-name", scene_name, PL_SCENE_ERROR_FIELD, "name: name is not valid UTF-8" },
};

static void
test_good (void)
{
  g_autoptr (PlScene) s = sample_scene_new (catalog);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_scene_validate (s, &error));
  g_assert_no_error (error);
  /* An empty scene is valid too. */
  g_autoptr (PlScene) empty = pl_scene_new (catalog);
  g_assert_true (pl_scene_validate (empty, &error));
}

/* Each rule broken alone on the sample scene; the first message must be exactly that rule's. */
static void
test_rules (void)
{
  g_autofree char *bad_type = g_strdup_printf ("objects[1].type: furniture type 999 does not exist (the catalog has %u)",
                                               pl_catalog_n_types (catalog));
  for (guint i = 0; i < G_N_ELEMENTS (rules); i++)
    {
      const Rule *r = &rules[i];
      g_autoptr (PlScene) s = sample_scene_new (catalog);
      g_autoptr (GError) error = NULL;
      r->mutate (s);
      pl_scene_finish (s);
      g_test_message ("rule %s", r->name);
      g_assert_false (pl_scene_validate (s, &error));
      g_assert_error (error, PL_SCENE_ERROR, (gint) r->code);
      g_assert_cmpstr (error->message, ==, r->message ? r->message : bad_type);
    }
}

typedef struct {
  const char *file;
  guint       line, column;
  const char *message;  /* after "FILE:LINE:COLUMN: " */
} Fixture;

/* Each file is tests/fixtures/good.json with one edit; positions were taken
 * from the edited text by string search when the fixtures were written. */
static const Fixture fixtures[] = {
  { "bad-storey-height.json", 8, 50, "storeys[2].height: storey height must be positive (found 0)" },
  { "bad-storey-elevation.json", 8, 40, "storeys[2].elevation: storey elevations must increase (3.2 is not above 3.2)" },
  { "bad-storey-overlap.json", 8, 35, "storeys[2].elevation: storey overlaps the one below (floor 6 is below its ceiling 6.2)" },
  { "bad-wall-storey.json", 13, 16, "walls[3].storey: storey 2 does not exist (the scene has 2)" },
  { "bad-wall-length.json", 14, 37, "walls[4].b: wall has zero length (b equals a)" },
  { "bad-wall-thickness.json", 11, 58, "walls[1].thickness: wall thickness must be positive (found 0)" },
  { "bad-wall-size.json", 11, 58, "walls[1].thickness: wall thickness 20000 is not finite or larger than 10000 m" },
  { "bad-wall-height.json", 12, 73, "walls[2].height: wall is higher than its storey (3.5 > storey height 3)" },
  { "bad-opening-wall.json", 17, 32, "openings[1].wall: wall 9 does not exist (the scene has 4)" },
  { "bad-opening-offset.json", 17, 45, "openings[1].offset: opening offset must be zero or positive (found -0.5)" },
  { "bad-opening-width.json", 17, 57, "openings[1].width: opening width must be positive (found 0)" },
  { "bad-opening-wider.json", 17, 57, "openings[1].width: opening is wider than its wall (offset 1 + width 3.5 > wall length 4)" },
  { "bad-opening-sill-head.json", 17, 83, "openings[1].head: head must be above the sill (head 2.1 <= sill 2.2)" },
  { "bad-opening-above-ceiling.json", 17, 83, "openings[1].head: opening is above the ceiling (head 3.2 > wall height 3)" },
  { "bad-door-sill.json", 18, 68, "openings[2].sill: a door's sill must be 0 (found 0.1)" },
  { "bad-opening-swing.json", 18, 125, "openings[2].swing: swing must be 1 or -1 (found 2)" },
  { "bad-cell-vertices.json", 29, 63, "cells[6].polygon: cell has 2 vertices (at least 3 are needed)" },
  { "bad-cell-not-convex.json", 29, 63, "cells[6].polygon: cell is not convex" },
  { "bad-cell-not-ccw.json", 29, 63, "cells[6].polygon: cell is not counter-clockwise" },
  { "bad-cell-collinear.json", 29, 73, "cells[6].polygon[1]: vertex is repeated or collinear with its neighbours" },
  { "bad-cell-overlap.json", 29, 63, "cells[6].polygon: cell overlaps cells[0]" },
  { "bad-cell-storey.json", 29, 49, "cells[6].storey: storey 5 does not exist (the scene has 2)" },
  { "bad-cell-huge-coordinate.json", 29, 83, "cells[6].polygon[2][0]: number 100000000 is out of range (|x| > 10000000)" },
  { "bad-portal-cell.json", 34, 35, "portals[3].cells[1]: cell 9 does not exist (the scene has 6)" },
  { "bad-portal-same-cell.json", 34, 31, "portals[3].cells: a portal must join two different cells (both are 1)" },
  { "bad-portal-storeys.json", 34, 31, "portals[3].cells: cells[1] and cells[5] are on different storeys (only stair portals join storeys)" },
  { "bad-portal-off-boundary.json", 34, 44, "portals[3].a: portal is not on the shared boundary of its two cells (not on an edge of cells[1])" },
  { "bad-portal-zero-length.json", 34, 57, "portals[3].b: portal has zero length (b equals a)" },
  { "bad-portal-opening-mismatch.json", 31, 78, "portals[0].opening: portal does not match the segment of openings[0] ((4, 1)-(4, 1.9), tolerance 9e-09 m)" },
  { "bad-portal-opening-ref.json", 31, 78, "portals[0].opening: opening 9 does not exist (the scene has 5)" },
  { "bad-portal-opening-kind.json", 32, 97, "portals[1].opening: a window portal needs a window opening, openings[2] is a door" },
  { "bad-portal-opening-twice.json", 37, 78, "portals[6].opening: openings[0] already belongs to portals[0]" },
  { "bad-portal-open-with-opening.json", 34, 76, "portals[3].opening: an open portal has no opening (found 1)" },
  { "bad-portal-door-without-opening.json", 33, 80, "portals[2].opening: a door portal needs a door opening" },
  { "bad-stair-storeys.json", 35, 32, "portals[4].cells: a stair portal joins a cell to one on the storey above (cells[4] is on storey 1, cells[3] on storey 0)" },
  { "bad-stair-footprint.json", 35, 32, "portals[4].cells: the footprints of cells[3] and cells[5] do not overlap" },
  { "bad-object-type.json", 40, 14, "objects[1].type: unknown furniture type \"throne\"" },
  { "bad-object-storey.json", 40, 32, "objects[1].storey: storey 4 does not exist (the scene has 2)" },
  { "bad-object-outside.json", 39, 47, "objects[0].position: object is outside every cell of storey 0" },
  { "bad-object-sunk.json", 41, 56, "objects[2].position[2]: object is sunk into the floor (z 3.1 < floor 3.2)" },
  { "bad-object-scale.json", 40, 98, "objects[1].scale[1]: scale must be positive and finite (found 0)" },
  { "bad-light-storey.json", 46, 16, "lights[1].storey: storey 3 does not exist (the scene has 2)" },
  { "bad-light-height.json", 46, 40, "lights[1].position[2]: light is outside its storey's height range (z 7 not in [3.2, 6.2])" },
  { "bad-light-color.json", 45, 59, "lights[0].color[1]: colour components lie in [0, 1] (found 1.5)" },
  { "bad-light-intensity.json", 45, 83, "lights[0].intensity: intensity must be finite and >= 0 (found -1)" },
  { "bad-path-key-order.json", 52, 13, "paths[0].keys[2].t: key times must increase (2 is not after 2.5)" },
  { "bad-path-frames.json", 49, 59, "paths[0].frames: a path is rendered in at least 1 frame" },
  { "bad-path-no-keys.json", 49, 72, "paths[0].keys: a path needs at least one key frame" },
  { "bad-path-fov.json", 49, 29, "paths[0].fov: field of view must lie strictly between 0 and pi radians (found 3.2)" },
  { "bad-path-pitch.json", 51, 74, "paths[0].keys[1].pitch: pitch lies in [-pi/2, pi/2] (found 2)" },
  { "bad-format.json", 2, 13, "format: not a portolan-scene file (format is \"portolan-path\")" },
  { "bad-version.json", 3, 14, "version: unsupported version 2 (this program reads version 1)" },
  { "bad-unknown-field.json", 11, 57, "walls[1].thicknes: unknown field" },
  { "bad-missing-field.json", 12, 5, "walls[2].height: missing field" },
  { "bad-duplicate-field.json", 11, 58, "walls[1].thickness: field appears twice" },
  { "bad-wrong-type.json", 18, 43, "openings[2].offset: expected a number, found a string" },
  { "bad-infinite-number.json", 6, 50, "storeys[0].height: number is out of range (it overflows to infinity)" },
  { "bad-utf8.json", 25, 14, "cells[2].name: string is not valid UTF-8" },
  { "bad-syntax.json", 10, 44, "expected ',' or '}'" },
  { "bad-truncated.json", 31, 6, "unexpected end of the file (truncated, or a bracket is not closed)" },
  { "bad-empty.json", 1, 1, "empty file (expected a JSON object)" },
  { "bad-binary.json", 3, 1, "NUL byte in the file (not a JSON text)" },
  { "bad-garbage.json", 1, 1, "expected a value (object, array, string, number, true, false or null)" },
  { "bad-deep.json", 4, 74, "nesting deeper than 64 levels" },
};

static void
test_fixtures (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  for (guint i = 0; i < G_N_ELEMENTS (fixtures); i++)
    {
      const Fixture *f = &fixtures[i];
      g_autofree char *path = g_build_filename (src ? src : PL_SOURCE_DIR, "tests", "fixtures", f->file, NULL);
      g_autoptr (GError) error = NULL;
      g_autoptr (PlScene) s = pl_scene_load (path, catalog, &error);
      g_assert_null (s);
      g_assert_nonnull (error);
      g_assert_true (error->domain == PL_SCENE_ERROR);
      g_autofree char *expect = g_strdup_printf ("%s:%u:%u: %s", path, f->line, f->column, f->message);
      g_assert_cmpstr (error->message, ==, expect);
    }
}

/* The sweep against all pairs, on random rectangles and triangles over two
 * storeys: the same verdict and the same reported pair. */
static void
test_overlap_brute_force (void)
{
  g_autoptr (GRand) rand = g_rand_new_with_seed (7);
  for (guint round = 0; round < 60; round++)
    {
      g_autoptr (PlScene) s = pl_scene_new (catalog);
      pl_scene_add_storey (s, "a", 0, 3);
      pl_scene_add_storey (s, "b", 3, 3);
      guint n = g_rand_int_range (rand, 2, 40);
      for (guint i = 0; i < n; i++)
        {
          double x = g_rand_int_range (rand, 0, 60), y = g_rand_int_range (rand, 0, 60);
          double w = g_rand_int_range (rand, 1, 8), h = g_rand_int_range (rand, 1, 8);
          guint storey = g_rand_int_range (rand, 0, 2);
          if (g_rand_boolean (rand))
            sample_add_rect (s, "r", PL_CELL_ROOM, storey, x, y, x + w, y + h);
          else
            {
              const PlVec2 t[3] = { { x, y }, { x + w, y }, { x, y + h } };
              pl_scene_add_cell (s, "t", PL_CELL_ROOM, storey, t, 3);
            }
        }
      pl_scene_finish (s);
      guint hi = G_MAXUINT, lo = G_MAXUINT;
      for (guint j = 0; j < n && hi == G_MAXUINT; j++)
        for (guint i = 0; i < j && hi == G_MAXUINT; i++)
          {
            const PlCell *a = &s->cells.v[i], *b = &s->cells.v[j];
            if (a->storey == b->storey && pl_convex_overlap (a->polygon.v, a->polygon.n, b->polygon.v, b->polygon.n))
              hi = j, lo = i;
          }
      g_autoptr (GError) error = NULL;
      gboolean ok = pl_scene_validate (s, &error);
      if (hi == G_MAXUINT)
        g_assert_true (ok);
      else
        {
          g_autofree char *expect = g_strdup_printf ("cells[%u].polygon: cell overlaps cells[%u]", hi, lo);
          g_assert_cmpstr (error ? error->message : "(valid)", ==, expect);
        }
    }
}

/* 10,000 cells in a 100 x 100 grid validate; one more that overlaps is found. */
static void
test_overlap_grid (void)
{
  g_autoptr (PlScene) s = pl_scene_new (catalog);
  g_autoptr (GError) error = NULL;
  pl_scene_add_storey (s, "ground", 0, 3);
  for (guint j = 0; j < 100; j++)
    for (guint i = 0; i < 100; i++)
      sample_add_rect (s, "", PL_CELL_ROOM, 0, i * 4.0, j * 3.0, (i + 1) * 4.0, (j + 1) * 3.0);
  pl_scene_finish (s);
  g_assert_true (pl_scene_validate (s, &error));
  g_assert_no_error (error);
  sample_add_rect (s, "", PL_CELL_ROOM, 0, 201, 151, 202, 152);
  pl_scene_finish (s);
  g_assert_false (pl_scene_validate (s, &error));
  g_assert_cmpstr (error->message, ==, "cells[10000].polygon: cell overlaps cells[5050]");
}

/* A portal matches its opening within 1e-9 of the plan's largest coordinate:
 * far from the origin the rounding of the opening's segment still passes,
 * and an error of a few times the tolerance does not. */
static void
test_portal_tolerance (void)
{
  const double far[] = { 0, 1e3, 1e6 };
  for (guint f = 0; f < G_N_ELEMENTS (far); f++)
    {
      double o = far[f];
      double tol = 1e-9 * MAX (1.0, o + 10);
      const double shift[] = { 0.5 * tol, 3 * tol };
      for (guint k = 0; k < G_N_ELEMENTS (shift); k++)
        {
          g_autoptr (PlScene) s = pl_scene_new (catalog);
          pl_scene_add_storey (s, "ground", 0, 3);
          /* Far from the origin the end points are rounded along the wall. */
          sample_add_rect (s, "a", PL_CELL_ROOM, 0, o, o, o + 10, o + 5);
          sample_add_rect (s, "b", PL_CELL_ROOM, 0, o, o + 5, o + 10, o + 10);
          pl_scene_add_wall (s, 0, pl_vec2 (o, o + 5), pl_vec2 (o + 10, o + 5), 0.1, 3);
          sample_add_opening (s, PL_OPENING_DOOR, 0, 1.1, 0.7, 0, 2, TRUE, PL_HINGE_START, 1);
          PlVec2 a, b;
          pl_scene_opening_segment (s, 0, &a, &b);
          b.x += shift[k];
          pl_scene_add_portal (s, PL_PORTAL_DOOR, 0, 1, a, b, 0);
          pl_scene_finish (s);
          g_autoptr (GError) error = NULL;
          gboolean ok = pl_scene_validate (s, &error);
          g_assert_cmpint (ok, ==, k == 0);
          if (!ok)
            g_assert_true (g_str_has_prefix (error->message, "portals[0].opening: portal does not match"));
        }
    }
}

/* A door on an oblique wall: its end points, computed along the wall, are
 * rounded off the cells' shared edge by an ulp or so and must still pass;
 * moved a millimetre off the edge they must not. */
static void
test_portal_oblique (void)
{
  const double off[] = { 0, 1e-3 };
  for (guint k = 0; k < G_N_ELEMENTS (off); k++)
    {
      g_autoptr (PlScene) s = pl_scene_new (catalog);
      pl_scene_add_storey (s, "ground", 0, 3);
      const PlVec2 a[] = { { 0, 0 }, { 10, 0 }, { 10, 7 } };
      const PlVec2 b[] = { { 0, 0 }, { 10, 7 }, { 10, 10 }, { 0, 10 } };
      pl_scene_add_cell (s, "a", PL_CELL_ROOM, 0, a, 3);
      pl_scene_add_cell (s, "b", PL_CELL_ROOM, 0, b, 4);
      pl_scene_add_wall (s, 0, pl_vec2 (0, 0), pl_vec2 (10, 7), 0.1, 3);
      sample_add_opening (s, PL_OPENING_DOOR, 0, 3.1, 0.9, 0, 2, TRUE, PL_HINGE_START, 1);
      PlVec2 pa, pb;
      pl_scene_opening_segment (s, 0, &pa, &pb);
      /* Perpendicular to the wall, towards cell a. */
      PlVec2 n = pl_vec2 (7 / sqrt (149.0), -10 / sqrt (149.0));
      pa = pl_vec2_add (pa, pl_vec2_scale (n, off[k]));
      pb = pl_vec2_add (pb, pl_vec2_scale (n, off[k]));
      pl_scene_add_portal (s, PL_PORTAL_DOOR, 0, 1, pa, pb, 0);
      pl_scene_finish (s);
      g_autoptr (GError) error = NULL;
      gboolean ok = pl_scene_validate (s, &error);
      if (k == 0)
        g_assert_no_error (error);
      else
        g_assert_true (error != NULL && strstr (error->message, "not on the shared boundary") != NULL);
      g_assert_cmpint (ok, ==, k == 0);
    }
}

/* A file that breaks a rule leaves nothing behind: the loader frees its
 * scene (checked under the sanitizers and valgrind) and returns NULL. */
static void
test_refused_whole (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *path = g_build_filename (src ? src : PL_SOURCE_DIR, "tests", "fixtures", "bad-path-pitch.json", NULL);
  gsize len;
  g_autofree char *data = NULL;
  g_assert_true (g_file_get_contents (path, &data, &len, NULL));
  for (guint i = 0; i < 50; i++)
    {
      g_autoptr (GError) error = NULL;
      PlScene *s = pl_scene_load_from_data (data, len, "p.json", catalog, &error);
      g_assert_null (s);
      g_assert_error (error, PL_SCENE_ERROR, PL_SCENE_ERROR_FIELD);
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  catalog = pl_catalog_new ();
  g_test_add_func ("/scene/validate/good", test_good);
  g_test_add_func ("/scene/validate/rules", test_rules);
  g_test_add_func ("/scene/validate/fixtures", test_fixtures);
  g_test_add_func ("/scene/validate/overlap-brute-force", test_overlap_brute_force);
  g_test_add_func ("/scene/validate/overlap-grid", test_overlap_grid);
  g_test_add_func ("/scene/validate/portal-tolerance", test_portal_tolerance);
  g_test_add_func ("/scene/validate/portal-oblique", test_portal_oblique);
  g_test_add_func ("/scene/validate/refused-whole", test_refused_whole);
  int ret = g_test_run ();
  pl_catalog_unref (catalog);
  return ret;
}
