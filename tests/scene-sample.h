/* SPDX-License-Identifier: GPL-3.0-or-later */
/* scene-sample.h: the hand-built two-storey scene shared by the scene I/O and
 * validation tests. Its canonical serialization is tests/fixtures/good.json,
 * and every tests/fixtures/bad-*.json is that file with one rule broken.
 *
 * Plan (metres), ground floor, storey 0 (elevation 0, height 3):
 *   cell 0 office     [0,4]x[0,3]   door (portal 0) and window (portal 1) to the corridor
 *   cell 1 corridor   [4,6]x[0,6]   door (portal 2, closed) to the stairwell, open boundary (portal 3) to the hall
 *   cell 2 hall       [4,6]x[6,9]
 *   cell 3 stairwell  [6,9]x[0,3]   stair portal 4 up to cell 4
 * first floor, storey 1 (elevation 3.2, height 3):
 *   cell 4 landing    [6,9]x[0,3]   door (portal 5) to the lab
 *   cell 5 lab        [0,6]x[0,3]
 * Four desks (one straddling corridor and hall), two lights, one path. */
#pragma once

#include <math.h>

#include "pl-scene.h"
#include "pl-catalog.h"

static inline guint
sample_add_rect (PlScene *s, const char *name, PlCellKind kind, guint storey,
                 double x0, double y0, double x1, double y1)
{
  const PlVec2 p[4] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  return pl_scene_add_cell (s, name, kind, storey, p, 4);
}

static inline guint
sample_add_opening (PlScene *s, PlOpeningKind kind, guint wall, double offset, double width,
                    double sill, double head, gboolean open, PlHinge hinge, int swing)
{
  PlOpening op = { kind, wall, offset, width, sill, head, open, hinge, swing };
  return pl_scene_add_opening (s, &op);
}

/* A finished, valid scene; `catalog` as for pl_scene_new(). */
static inline PlScene *
sample_scene_new (PlCatalog *catalog)
{
  PlScene *s = pl_scene_new (catalog);
  guint desk;
  g_assert_true (pl_catalog_lookup (s->catalog, "desk", &desk));
  g_free (s->name);
  s->name = g_strdup ("sample: two storeys");

  pl_scene_add_storey (s, "ground", 0, 3);
  pl_scene_add_storey (s, "first \"upper\"", 3.2, 3);

  pl_scene_add_wall (s, 0, pl_vec2 (4, 0), pl_vec2 (4, 3), 0.1, 3);   /* office | corridor */
  pl_scene_add_wall (s, 0, pl_vec2 (0, 0), pl_vec2 (4, 0), 0.25, 3);  /* office, outside */
  pl_scene_add_wall (s, 0, pl_vec2 (6, 0), pl_vec2 (6, 3), 0.1, 2.9); /* corridor | stairwell */
  pl_scene_add_wall (s, 1, pl_vec2 (6, 0), pl_vec2 (6, 3), 0.1, 3);   /* lab | landing */

  sample_add_opening (s, PL_OPENING_DOOR, 0, 1, 0.9, 0, 2.1, TRUE, PL_HINGE_START, 1);
  sample_add_opening (s, PL_OPENING_WINDOW, 1, 1, 1.5, 0.9, 2.1, FALSE, PL_HINGE_START, 1);
  sample_add_opening (s, PL_OPENING_DOOR, 2, 0.5, 1, 0, 2.05, FALSE, PL_HINGE_END, -1);
  sample_add_opening (s, PL_OPENING_DOOR, 3, 1.25, 0.8, 0, 2.1, TRUE, PL_HINGE_START, -1);
  sample_add_opening (s, PL_OPENING_WINDOW, 0, 2.2, 0.6, 1, 2, FALSE, PL_HINGE_START, 1);

  sample_add_rect (s, "office\n\t\"A\" \xc3\xbc", PL_CELL_ROOM, 0, 0, 0, 4, 3);
  sample_add_rect (s, "corridor", PL_CELL_CORRIDOR, 0, 4, 0, 6, 6);
  sample_add_rect (s, "hall", PL_CELL_OPEN_AREA, 0, 4, 6, 6, 9);
  sample_add_rect (s, "stairs down", PL_CELL_STAIRWELL, 0, 6, 0, 9, 3);
  sample_add_rect (s, "stairs up", PL_CELL_STAIRWELL, 1, 6, 0, 9, 3);
  sample_add_rect (s, "lab", PL_CELL_ROOM, 1, 0, 0, 6, 3);

  PlVec2 a, b;
  pl_scene_opening_segment (s, 0, &a, &b);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, 0, 1, a, b, 0);
  pl_scene_opening_segment (s, 4, &a, &b);
  pl_scene_add_portal (s, PL_PORTAL_WINDOW, 1, 0, b, a, 4);
  pl_scene_opening_segment (s, 2, &a, &b);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, 1, 3, a, b, 2);
  pl_scene_add_portal (s, PL_PORTAL_OPEN, 1, 2, pl_vec2 (4, 6), pl_vec2 (6, 6), -1);
  pl_scene_add_portal (s, PL_PORTAL_STAIR, 3, 4, pl_vec2 (0, 0), pl_vec2 (0, 0), -1);
  pl_scene_opening_segment (s, 3, &a, &b);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, 5, 4, a, b, 3);

  pl_scene_add_object (s, desk, 0, pl_vec3 (2, 1.5, 0), 0, pl_vec3 (1, 1, 1));
  pl_scene_add_object (s, desk, 0, pl_vec3 (5, 3, 0), G_PI / 2, pl_vec3 (1, 1, 1.1));
  /* 0.1 + 0.2 is the classic number a 15-digit printer gets wrong. */
  pl_scene_add_object (s, desk, 1, pl_vec3 (3, 1.5, 3.2), 0.1 + 0.2, pl_vec3 (0.9, 1, 1));
  pl_scene_add_object (s, desk, 0, pl_vec3 (5, 6, 0), -G_PI / 2, pl_vec3 (1, 1, 1));

  guint l = pl_scene_add_light (s, 0, pl_vec3 (2, 1.5, 2.9), 0.8);
  s->lights.v[l].color[1] = 0.9;
  s->lights.v[l].color[2] = 0.8;
  pl_scene_add_light (s, 1, pl_vec3 (3, 1.5, 6.1), 1);

  PlPath *path = pl_path_new ("tour", G_PI / 3, 120);
  pl_path_add_key (path, 0, pl_vec3 (1, 1, 1.6), -0.0, 0);
  pl_path_add_key (path, 2.5, pl_vec3 (5, 2, 1.6), G_PI / 2, -0.1);
  pl_path_add_key (path, 4, pl_vec3 (5, 7, 1.6), G_PI, 1e-300);
  pl_scene_add_path (s, path);

  pl_scene_finish (s);
  return s;
}
