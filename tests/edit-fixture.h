/* SPDX-License-Identifier: GPL-3.0-or-later */
/* edit-fixture.h: the small one-storey scene the editing tests work on.
 *
 * Plan (metres), storey 0 at elevation 0, 3 m high:
 *
 *   y=6 +-------------------------------+
 *       |  cell 2 corridor [0,8]x[4,6]  |
 *   y=4 +--door 0--+--------------------+   wall 4: (0,4)-(8,4), one wall along both rooms
 *       |          |                    |
 *       | cell 0 A d1(closed) cell 1 B  |   wall 5: (4,0)-(4,4)
 *       |          |                    |
 *   y=0 +----------+--------------------+
 *      x=0        x=4                  x=8
 *
 * Door 0 (open) joins A and the corridor through wall 4, door 1 (closed)
 * joins A and B through wall 5. Objects: a desk in A, a desk in B, a small
 * piece (see fixture_small_type) resting on A's desk. */
#pragma once

#include <math.h>

#include "pl-scene.h"
#include "pl-catalog.h"
#include "pl-scene-io.h"

static inline guint
fixture_rect (PlScene *s, const char *name, PlCellKind kind, double x0, double y0, double x1, double y1)
{
  const PlVec2 p[4] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  return pl_scene_add_cell (s, name, kind, 0, p, 4);
}

static inline guint
fixture_door (PlScene *s, guint wall, double offset, gboolean open, guint c0, guint c1)
{
  PlOpening op = { PL_OPENING_DOOR, wall, offset, 0.9, 0, 2.1, open, PL_HINGE_START, 1 };
  guint o = pl_scene_add_opening (s, &op);
  PlVec2 a, b;
  pl_scene_opening_segment (s, o, &a, &b);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, c0, c1, a, b, (gint) o);
  return o;
}

/* The catalog type used as the small piece: the desk lamp, else any lamp,
 * else the smallest type that offers no top to rest things on. */
static inline guint
fixture_small_type (const PlCatalog *catalog)
{
  guint best = 0;
  double best_area = G_MAXDOUBLE;
  if (pl_catalog_lookup (catalog, "desk-lamp", &best))
    return best;
  for (guint i = 0; i < pl_catalog_n_types (catalog); i++)
    {
      const PlFurnitureType *t = pl_catalog_get (catalog, i);
      if (strstr (t->name, "lamp") != NULL)
        return i;
      double area = t->half_extent.x * t->half_extent.y;
      if (t->top_height == 0 && area < best_area)
        {
          best = i;
          best_area = area;
        }
    }
  return best;
}

/* Scale that makes the small piece small even when the catalog only has desks. */
static inline PlVec3
fixture_small_scale (const PlCatalog *catalog, guint type)
{
  const PlFurnitureType *t = pl_catalog_get (catalog, type);
  double s = MIN (1.0, 0.2 / MAX (t->half_extent.x, t->half_extent.y));
  return pl_vec3 (s, s, 1);
}

static inline PlScene *
fixture_scene_new (void)
{
  PlScene *s = pl_scene_new (NULL);
  guint desk;
  g_assert_true (pl_catalog_lookup (s->catalog, "desk", &desk));
  g_free (s->name);
  s->name = g_strdup ("editing fixture");
  pl_scene_add_storey (s, "ground", 0, 3);

  pl_scene_add_wall (s, 0, pl_vec2 (0, 0), pl_vec2 (8, 0), 0.2, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (8, 0), pl_vec2 (8, 6), 0.2, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (8, 6), pl_vec2 (0, 6), 0.2, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 6), pl_vec2 (0, 0), 0.2, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 4), pl_vec2 (8, 4), 0.1, 3);
  pl_scene_add_wall (s, 0, pl_vec2 (4, 0), pl_vec2 (4, 4), 0.1, 3);

  guint a = fixture_rect (s, "A", PL_CELL_ROOM, 0, 0, 4, 4);
  guint b = fixture_rect (s, "B", PL_CELL_ROOM, 4, 0, 8, 4);
  guint c = fixture_rect (s, "corridor", PL_CELL_CORRIDOR, 0, 4, 8, 6);
  fixture_door (s, 4, 1.5, TRUE, a, c);
  fixture_door (s, 5, 1.5, FALSE, a, b);

  pl_scene_add_object (s, desk, 0, pl_vec3 (2, 1.5, 0), 0, pl_vec3 (1, 1, 1));
  pl_scene_add_object (s, desk, 0, pl_vec3 (6, 1.5, 0), G_PI / 2, pl_vec3 (1, 1, 1));
  guint small = fixture_small_type (s->catalog);
  const PlFurnitureType *dt = pl_catalog_get (s->catalog, desk);
  pl_scene_add_object (s, small, 0, pl_vec3 (2.3, 1.6, dt->top_height), 0.4,
                       fixture_small_scale (s->catalog, small));
  pl_scene_finish (s);
  return s;
}

/* The canonical bytes of a scene, for exact comparisons. */
static inline char *
fixture_bytes (const PlScene *s)
{
  gsize len;
  return pl_scene_to_data (s, &len);
}

/* Fails the test unless `s` passes pl_scene_validate(), showing why. */
static inline void
fixture_assert_valid (const PlScene *s)
{
  GError *error = NULL;
  gboolean ok = pl_scene_validate (s, &error);
  g_assert_no_error (error);
  g_assert_true (ok);
}
