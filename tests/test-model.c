/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The 3D model: walls with openings cut, the split of walls between cells,
 * floors and ceilings, door leaves, objects, in-place updates. Scenes are
 * built by hand through the pl_scene_add_* API. */
#include "config.h"

#include <math.h>
#include <string.h>

#include "pl-model.h"
#include "pl-catalog.h"
#include "pl-scene-io.h"

/* Coordinates here are metres near the origin: float positions are good to
 * about 1e-6 m, so geometric checks allow 1e-5 m. */
#define TOL 1e-5

#define STOREY_H   3.0
#define WALL_T     0.1
#define EXT_T      0.2

static PlScene *
new_scene (void)
{
  PlScene *s = pl_scene_new (NULL);
  pl_scene_add_storey (s, "ground", 0, STOREY_H);
  return s;
}

static guint
add_rect (PlScene *s, guint storey, double x0, double y0, double x1, double y1)
{
  PlVec2 p[4] = { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
  return pl_scene_add_cell (s, "cell", PL_CELL_ROOM, storey, p, 4);
}

static guint
add_opening (PlScene *s, PlOpeningKind kind, guint wall, double offset, double width,
             double sill, double head, PlHinge hinge, int swing)
{
  PlOpening op = { .kind = kind, .wall = wall, .offset = offset, .width = width, .sill = sill,
                   .head = head, .hinge = hinge, .swing = swing };
  return pl_scene_add_opening (s, &op);
}

/* Two 4 × 4 m rooms side by side, A = [0,4]², B = [4,8]×[0,4], long exterior
 * walls along y = 0 and y = 4 crossing both, and the shared wall x = 4 from
 * (4,0) to (4,4) (its left side, -x, is room A). Returns the shared wall. */
static guint
two_rooms (PlScene *s)
{
  add_rect (s, 0, 0, 0, 4, 4);
  add_rect (s, 0, 4, 0, 8, 4);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 0), pl_vec2 (8, 0), EXT_T, STOREY_H);
  pl_scene_add_wall (s, 0, pl_vec2 (8, 0), pl_vec2 (8, 4), EXT_T, STOREY_H);
  pl_scene_add_wall (s, 0, pl_vec2 (8, 4), pl_vec2 (0, 4), EXT_T, STOREY_H);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 4), pl_vec2 (0, 0), EXT_T, STOREY_H);
  return pl_scene_add_wall (s, 0, pl_vec2 (4, 0), pl_vec2 (4, 4), WALL_T, STOREY_H);
}

static PlVec3
vpos (const PlModel *m, guint32 v)
{
  const float *p = m->mesh.vertices.v[v].position;
  return pl_vec3 (p[0], p[1], p[2]);
}

static PlVec3
tri_normal (const PlModel *m, guint t)
{
  return pl_vec3 (m->tri_normals[3 * t], m->tri_normals[3 * t + 1], m->tri_normals[3 * t + 2]);
}

/* Möller–Trumbore: TRUE when the segment from o along dir (length 1 = |dir|)
 * crosses triangle t. */
static gboolean
segment_hits (const PlModel *m, guint t, PlVec3 o, PlVec3 dir)
{
  const guint32 *idx = &m->mesh.indices.v[3 * t];
  PlVec3 a = vpos (m, idx[0]), b = vpos (m, idx[1]), c = vpos (m, idx[2]);
  PlVec3 e1 = pl_vec3_sub (b, a), e2 = pl_vec3_sub (c, a);
  PlVec3 p = pl_vec3_cross (dir, e2);
  double det = pl_vec3_dot (e1, p);
  if (fabs (det) < 1e-14)
    return FALSE;
  PlVec3 tv = pl_vec3_sub (o, a);
  double u = pl_vec3_dot (tv, p) / det;
  if (u < 0 || u > 1)
    return FALSE;
  PlVec3 q = pl_vec3_cross (tv, e1);
  double v = pl_vec3_dot (dir, q) / det;
  if (v < 0 || u + v > 1)
    return FALSE;
  double s = pl_vec3_dot (e2, q) / det;
  return s >= 0 && s <= 1;
}

/* Architecture triangles crossed by the segment o → o + dir. */
static guint
arch_hits (const PlModel *m, PlVec3 o, PlVec3 dir)
{
  guint hits = 0;
  for (guint t = 0; t < m->n_arch_triangles; t++)
    hits += segment_hits (m, t, o, dir);
  return hits;
}

/* Every architecture vertex of every cell lies in the cell's polygon and
 * between its floor and ceiling; ranges are contiguous and in cell order. */
static void
assert_cells_contain_their_polygons (const PlScene *s, const PlModel *m)
{
  guint next = 0;
  for (guint c = 0; c < s->cells.n; c++)
    {
      const PlCell *cell = &s->cells.v[c];
      PlRange r = m->cell_tris[c];
      g_assert_cmpuint (r.first, ==, next);
      next = r.first + r.count;
      /* The block's top is the ceiling, or the next floor for a stairwell open above. */
      double zf = pl_scene_floor_z (s, cell->storey), zc = m->cell_blocks[c].max.z;
      g_assert_cmpfloat (zc, ==, cell->has_ceiling ? pl_scene_ceiling_z (s, cell->storey)
                                                   : MAX (pl_scene_ceiling_z (s, cell->storey),
                                                          cell->storey + 1 < s->storeys.n ? pl_scene_floor_z (s, cell->storey + 1) : 0));
      for (guint t = r.first; t < r.first + r.count; t++)
        {
          g_assert_cmpuint (m->owners[t].kind, ==, PL_OWNER_CELL);
          g_assert_cmpuint (m->owners[t].index, ==, c);
          for (guint k = 0; k < 3; k++)
            {
              PlVec3 p = vpos (m, m->mesh.indices.v[3 * t + k]);
              g_assert_cmpfloat (p.z, >=, zf - TOL);
              g_assert_cmpfloat (p.z, <=, zc + TOL);
              g_assert_cmpfloat (p.x, >=, m->cell_blocks[c].min.x - TOL);
              g_assert_cmpfloat (p.x, <=, m->cell_blocks[c].max.x + TOL);
              for (guint e = 0; e < cell->polygon.n; e++)
                {
                  PlVec2 a = cell->polygon.v[e], b = cell->polygon.v[(e + 1) % cell->polygon.n];
                  PlVec2 ab = pl_vec2_sub (b, a);
                  double dist = pl_vec2_cross (ab, pl_vec2_sub (pl_vec2 (p.x, p.y), a)) / sqrt (pl_vec2_dot (ab, ab));
                  g_assert_cmpfloat (dist, >=, -TOL);
                }
            }
        }
    }
  g_assert_cmpuint (next, ==, m->n_arch_triangles);
}

/* Triangles of cell c whose normal is within a degree of n. */
static guint
count_facing (const PlModel *m, guint c, PlVec3 n)
{
  guint k = 0;
  PlRange r = m->cell_tris[c];
  for (guint t = r.first; t < r.first + r.count; t++)
    k += pl_vec3_dot (tri_normal (m, t), n) > 0.9998;
  return k;
}

static double
tri_area (const PlModel *m, guint t)
{
  const guint32 *idx = &m->mesh.indices.v[3 * t];
  PlVec3 a = vpos (m, idx[0]);
  PlVec3 c = pl_vec3_cross (pl_vec3_sub (vpos (m, idx[1]), a), pl_vec3_sub (vpos (m, idx[2]), a));
  return sqrt (pl_vec3_dot (c, c)) / 2;
}

static void
test_single_room (void)
{
  g_autoptr (PlScene) s = new_scene ();
  add_rect (s, 0, 0, 0, 5, 4);
  const PlVec2 c[4] = { { 0, 0 }, { 5, 0 }, { 5, 4 }, { 0, 4 } };
  for (guint i = 0; i < 4; i++)
    pl_scene_add_wall (s, 0, c[i], c[(i + 1) % 4], EXT_T, STOREY_H);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);

  /* Four inner wall faces, a floor and a ceiling, two triangles each: the
   * outer faces and the end caps at the corners lie outside the cell. */
  g_assert_cmpuint (m->n_arch_triangles, ==, 12);
  g_assert_cmpuint (m->cell_tris[0].count, ==, 12);
  g_assert_cmpuint (m->n_door_triangles, ==, 0);
  g_assert_cmpuint (m->n_object_triangles, ==, 0);
  g_assert_cmpuint (pl_model_n_triangles (m), ==, 12);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, 0, 1)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, 0, -1)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (1, 0, 0)), ==, 2);   /* west wall, seen from inside */
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (-1, 0, 0)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, 1, 0)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, -1, 0)), ==, 2);
  assert_cells_contain_their_polygons (s, m);

  /* The inner faces stand half a thickness inside the boundary. */
  PlRange r = m->cell_tris[0];
  for (guint t = r.first; t < r.first + r.count; t++)
    if (fabs (tri_normal (m, t).x) > 0.99)
      for (guint k = 0; k < 3; k++)
        {
          double x = vpos (m, m->mesh.indices.v[3 * t + k]).x;
          g_assert_true (fabs (x - EXT_T / 2) < TOL || fabs (x - (5 - EXT_T / 2)) < TOL);
        }
  g_assert_cmpfloat (m->cell_blocks[0].min.z, ==, 0);
  g_assert_cmpfloat (m->cell_blocks[0].max.z, ==, STOREY_H);
  g_assert_cmpfloat (m->cell_blocks[0].max.x, ==, 5);
}

static void
test_door_hole (void)
{
  g_autoptr (PlScene) s = new_scene ();
  guint wall = two_rooms (s);
  guint door = add_opening (s, PL_OPENING_DOOR, wall, 1.5, 0.9, 0, 2.1, PL_HINGE_START, 1);
  PlVec2 pa, pb;
  pl_scene_finish (s);
  pl_scene_opening_segment (s, door, &pa, &pb);
  pl_scene_add_portal (s, PL_PORTAL_DOOR, 0, 1, pa, pb, (gint) door);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);

  /* The portal joins the two cells. */
  g_assert_cmpuint (s->cells.v[0].portals.n, ==, 1);
  g_assert_cmpuint (pl_portal_other (&s->portals.v[s->cells.v[0].portals.v[0]], 0), ==, 1);

  /* Rays across the wall, both ways: through the opening's centre nothing
   * is hit; through solid wall beside it, or the lintel above, both faces
   * are. */
  double yc = 1.5 + 0.45, zc = 1.05;
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, yc, zc), pl_vec3 (2, 0, 0)), ==, 0);
  g_assert_cmpuint (arch_hits (m, pl_vec3 (5, yc, zc), pl_vec3 (-2, 0, 0)), ==, 0);
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, 0.8, zc), pl_vec3 (2, 0, 0)), ==, 2);
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, 3.2, zc), pl_vec3 (2, 0, 0)), ==, 2);
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, yc, 2.5), pl_vec3 (2, 0, 0)), ==, 2);
  /* The reveals: a vertical ray down from inside the lintel meets its
   * underside; a ray along the wall through the opening meets both jambs. */
  g_assert_cmpuint (arch_hits (m, pl_vec3 (4.01, yc, 2.3), pl_vec3 (0, 0, -0.4)), ==, 1);
  g_assert_cmpuint (arch_hits (m, pl_vec3 (4.01, 1.0, 1.0), pl_vec3 (0, 2.0, 0)), ==, 2);

  /* Per cell: the two exterior faces and the far wall (2 each), floor and
   * ceiling (2 each), and the shared wall: three face quads around the
   * opening (6), half of the lintel underside (2), half of each jamb (2 + 2).
   * The shared wall's end caps are inside the exterior walls and left out. */
  g_assert_cmpuint (m->cell_tris[0].count, ==, 22);
  g_assert_cmpuint (m->cell_tris[1].count, ==, 22);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, 0, -1)), ==, 4);  /* ceiling + lintel half */
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, 1, 0)), ==, 4);   /* exterior + jamb half */
  assert_cells_contain_their_polygons (s, m);

  /* The door leaf: a slab and six handle boxes. */
  g_assert_cmpuint (m->door_tris[door].count, ==, 84);
  g_assert_cmpuint (m->door_verts[door].count, ==, 168);
  g_assert_cmpuint (m->n_door_triangles, ==, 84);
  for (guint t = m->door_tris[door].first; t < m->door_tris[door].first + 84; t++)
    {
      g_assert_cmpuint (m->owners[t].kind, ==, PL_OWNER_DOOR);
      g_assert_cmpuint (m->owners[t].index, ==, door);
    }
}

static void
test_window_hole (void)
{
  g_autoptr (PlScene) s = new_scene ();
  guint wall = two_rooms (s);
  guint win = add_opening (s, PL_OPENING_WINDOW, wall, 1.0, 1.2, 0.9, 2.1, PL_HINGE_START, 1);
  /* A wide window gets a mullion. */
  guint wide = add_opening (s, PL_OPENING_WINDOW, wall, 2.4, 1.6, 0.9, 2.1, PL_HINGE_START, 1);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);

  double yc = 1.6;
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, yc, 1.5), pl_vec3 (2, 0, 0)), ==, 0);   /* through the glass */
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, yc, 0.45), pl_vec3 (2, 0, 0)), ==, 2);  /* sill wall */
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, yc, 2.5), pl_vec3 (2, 0, 0)), ==, 2);   /* lintel */
  /* The sill's top face is there, under the frame's bottom rail. */
  g_assert_cmpuint (arch_hits (m, pl_vec3 (4.045, yc, 1.2), pl_vec3 (0, 0, -0.5)), ==, 1);
  /* The wide window: the mullion stops a ray through its middle, not one beside it. */
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, 3.2, 1.5), pl_vec3 (2, 0, 0)), >, 0);
  g_assert_cmpuint (arch_hits (m, pl_vec3 (3, 2.8, 1.5), pl_vec3 (2, 0, 0)), ==, 0);

  /* Windows have no leaf; their frame is architecture in both cells. */
  g_assert_cmpuint (m->door_tris[win].count, ==, 0);
  g_assert_cmpuint (m->door_tris[wide].count, ==, 0);
  g_assert_cmpuint (m->n_door_triangles, ==, 0);
  for (guint c = 0; c < 2; c++)
    {
      guint frame = 0;
      PlRange r = m->cell_tris[c];
      for (guint t = r.first; t < r.first + r.count; t++)
        frame += memcmp (m->mesh.vertices.v[m->mesh.indices.v[3 * t]].color, "\xf5\xf5\xf0\xff", 4) == 0;
      /* Per cell and window: stiles 2 × 4, rails 2 × 4; the mullion 6. */
      g_assert_cmpuint (frame, ==, 16 + 16 + 6);
    }
  assert_cells_contain_their_polygons (s, m);

  /* Updating a window's (absent) leaf changes nothing. */
  g_autofree PlVertex *before = g_memdup2 (m->mesh.vertices.v, m->mesh.vertices.n * sizeof (PlVertex));
  pl_model_update_door (m, s, win);
  g_assert_cmpint (memcmp (before, m->mesh.vertices.v, m->mesh.vertices.n * sizeof (PlVertex)), ==, 0);
}

/* A corridor wall along y = 4 crossing three rooms below and a corridor above. */
static void
test_wall_split (void)
{
  g_autoptr (PlScene) s = new_scene ();
  for (guint i = 0; i < 3; i++)
    add_rect (s, 0, 4.0 * i, 0, 4.0 * (i + 1), 4);
  guint corridor = add_rect (s, 0, 0, 4, 12, 6);
  pl_scene_add_wall (s, 0, pl_vec2 (0, 4), pl_vec2 (12, 4), WALL_T, STOREY_H);
  for (guint i = 1; i < 3; i++)
    pl_scene_add_wall (s, 0, pl_vec2 (4.0 * i, 0), pl_vec2 (4.0 * i, 4), WALL_T, STOREY_H);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);
  assert_cells_contain_their_polygons (s, m);

  /* Each room gets the stretch of the wall's south face over its own
   * width, and the stretches add up to the whole face. */
  double total = 0;
  for (guint c = 0; c < 3; c++)
    {
      double area = 0;
      PlRange r = m->cell_tris[c];
      for (guint t = r.first; t < r.first + r.count; t++)
        if (pl_vec3_dot (tri_normal (m, t), pl_vec3 (0, -1, 0)) > 0.9999 &&
            fabs (vpos (m, m->mesh.indices.v[3 * t]).y - (4 - WALL_T / 2)) < TOL)
          area += tri_area (m, t);
      g_assert_cmpfloat (fabs (area - 4 * STOREY_H), <, 1e-4);
      total += area;
    }
  g_assert_cmpfloat (fabs (total - 12 * STOREY_H), <, 1e-4);
  /* The north face is whole in the corridor. */
  g_assert_cmpuint (count_facing (m, corridor, pl_vec3 (0, 1, 0)), ==, 2);
  /* The free ends of the corridor wall face west and east, outside every cell. */
  g_assert_cmpuint (count_facing (m, corridor, pl_vec3 (1, 0, 0)), ==, 0);
}

/* A face lying exactly on a cell boundary goes to the cell it faces. */
static void
test_face_on_boundary (void)
{
  g_autoptr (PlScene) s = new_scene ();
  add_rect (s, 0, 0, 0, 4, 4);
  add_rect (s, 0, 4, 0, 8, 4);
  /* A short wall in room A ending on the open boundary x = 4: its end cap
   * lies in the plane x = 4 and faces +x, into room B. */
  pl_scene_add_wall (s, 0, pl_vec2 (2, 2), pl_vec2 (4, 2), WALL_T, STOREY_H);
  pl_scene_add_portal (s, PL_PORTAL_OPEN, 0, 1, pl_vec2 (4, 0), pl_vec2 (4, 4), -1);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);
  assert_cells_contain_their_polygons (s, m);

  g_assert_cmpuint (count_facing (m, 1, pl_vec3 (1, 0, 0)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (1, 0, 0)), ==, 0);
  /* The short wall's far cap (x = 2, facing -x) and both long faces stay in A. */
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (-1, 0, 0)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, 1, 0)), ==, 2);
  g_assert_cmpuint (count_facing (m, 0, pl_vec3 (0, -1, 0)), ==, 2);
  /* B: floor, ceiling and the cap. */
  g_assert_cmpuint (m->cell_tris[1].count, ==, 6);
}

typedef struct {
  PlHinge hinge;
  int     swing;
} LeafCase;

/* The slab is the door block's first box (24 vertices). */
static void
slab_bounds (const PlModel *m, guint door, PlBox3 *box)
{
  *box = pl_box3_empty ();
  for (guint v = 0; v < 24; v++)
    pl_box3_add (box, vpos (m, m->door_verts[door].first + v));
}

static void
test_door_leaf_poses (void)
{
  const LeafCase cases[] = {
    { PL_HINGE_START, 1 }, { PL_HINGE_START, -1 }, { PL_HINGE_END, 1 }, { PL_HINGE_END, -1 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autoptr (PlScene) s = new_scene ();
      guint wall = two_rooms (s);
      guint door = add_opening (s, PL_OPENING_DOOR, wall, 1.5, 0.9, 0, 2.1, cases[i].hinge, cases[i].swing);
      pl_scene_finish (s);
      g_autoptr (PlModel) m = pl_model_build (s);
      PlBox3 b;

      /* Closed: inside the wall's thickness, covering the whole opening and
       * overlapping its jambs and lintel, so no slit is left to see through. */
      slab_bounds (m, door, &b);
      g_assert_cmpfloat (b.min.x, >=, 4 - WALL_T / 2);
      g_assert_cmpfloat (b.max.x, <=, 4 + WALL_T / 2);
      g_assert_cmpfloat (b.min.y, <, 1.5);
      g_assert_cmpfloat (b.min.y, >, 1.5 - 0.05);
      g_assert_cmpfloat (b.max.y, >, 2.4);
      g_assert_cmpfloat (b.max.y, <, 2.4 + 0.05);
      g_assert_cmpfloat (b.min.z, ==, 0);
      g_assert_cmpfloat (b.max.z, >, 2.1);
      g_assert_cmpfloat (b.max.z, <, 2.1 + 0.05);

      /* Open: swung 90° about the hinge to the swing side. The wall runs
       * +y, so its left (swing +1) is -x. */
      pl_scene_set_door_open (s, door, TRUE);
      pl_model_update_door (m, s, door);
      slab_bounds (m, door, &b);
      double hinge_y = cases[i].hinge == PL_HINGE_START ? 1.5 : 2.4;
      g_assert_cmpfloat (fabs ((b.min.y + b.max.y) / 2 - hinge_y), <, 0.05);
      g_assert_cmpfloat (b.max.y - b.min.y, <, 0.041);
      if (cases[i].swing > 0)
        {
          g_assert_cmpfloat (b.max.x, <=, 4 + TOL);
          g_assert_cmpfloat (b.min.x, <, 4 - 0.85);
        }
      else
        {
          g_assert_cmpfloat (b.min.x, >=, 4 - TOL);
          g_assert_cmpfloat (b.max.x, >, 4 + 0.85);
        }
      /* The in-place update gives exactly what a fresh build gives. */
      g_autoptr (PlModel) fresh = pl_model_build (s);
      g_assert_cmpuint (fresh->mesh.vertices.n, ==, m->mesh.vertices.n);
      g_assert_cmpint (memcmp (fresh->mesh.vertices.v, m->mesh.vertices.v, m->mesh.vertices.n * sizeof (PlVertex)), ==, 0);
      g_assert_cmpint (memcmp (fresh->mesh.indices.v, m->mesh.indices.v, m->mesh.indices.n * sizeof (guint32)), ==, 0);
      g_assert_cmpint (memcmp (fresh->tri_normals, m->tri_normals, 3 * pl_model_n_triangles (m) * sizeof (float)), ==, 0);
    }
}

static void
test_update_object (void)
{
  g_autoptr (PlScene) s = new_scene ();
  two_rooms (s);
  PlCatalog *cat = s->catalog;
  g_assert_cmpuint (pl_catalog_n_types (cat), >, 0);
  guint t0 = 0, t1 = pl_catalog_n_types (cat) - 1;
  pl_scene_add_object (s, t0, 0, pl_vec3 (2, 2, 0), 0.3, pl_vec3 (1, 1, 1));
  guint moved = pl_scene_add_object (s, t1, 0, pl_vec3 (6, 2, 0), 0, pl_vec3 (1, 1, 1));
  pl_scene_add_object (s, t0, 0, pl_vec3 (1, 1, 0), 1.0, pl_vec3 (1.2, 0.8, 1));
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);

  for (guint i = 0; i < s->objects.n; i++)
    {
      const PlMesh *tm = &pl_catalog_get (cat, s->objects.v[i].type)->mesh;
      g_assert_cmpuint (m->object_tris[i].count, ==, pl_mesh_n_triangles (tm));
      g_assert_cmpuint (m->object_verts[i].count, ==, tm->vertices.n);
      for (guint t = m->object_tris[i].first; t < m->object_tris[i].first + m->object_tris[i].count; t++)
        {
          g_assert_cmpuint (m->owners[t].kind, ==, PL_OWNER_OBJECT);
          g_assert_cmpuint (m->owners[t].index, ==, i);
        }
    }
  g_assert_cmpuint (m->n_arch_triangles + m->n_door_triangles + m->n_object_triangles, ==, pl_model_n_triangles (m));

  gsize nv = m->mesh.vertices.n;
  g_autofree PlVertex *before = g_memdup2 (m->mesh.vertices.v, nv * sizeof (PlVertex));
  PlRange vr = m->object_verts[moved];
  s->objects.v[moved].position = pl_vec3 (6.5, 2.25, 0);
  pl_scene_update_object (s, moved);
  pl_model_update_object (m, s, moved);
  g_assert_cmpuint (m->mesh.vertices.n, ==, nv);
  for (guint v = 0; v < nv; v++)
    {
      if (v >= vr.first && v < vr.first + vr.count)
        {
          const float *p = m->mesh.vertices.v[v].position, *q = before[v].position;
          g_assert_cmpfloat (fabs (p[0] - q[0] - 0.5), <, TOL);
          g_assert_cmpfloat (fabs (p[1] - q[1] - 0.25), <, TOL);
          g_assert_cmpfloat (p[2], ==, q[2]);
          g_assert_cmpint (memcmp (m->mesh.vertices.v[v].normal, before[v].normal, sizeof before[v].normal), ==, 0);
        }
      else
        g_assert_cmpint (memcmp (&m->mesh.vertices.v[v], &before[v], sizeof (PlVertex)), ==, 0);
    }
  g_autoptr (PlModel) fresh = pl_model_build (s);
  g_assert_cmpint (memcmp (fresh->mesh.vertices.v, m->mesh.vertices.v, nv * sizeof (PlVertex)), ==, 0);
  g_assert_cmpint (memcmp (fresh->mesh.indices.v, m->mesh.indices.v, m->mesh.indices.n * sizeof (guint32)), ==, 0);

  /* A mirrored scale flips the winding: the update rewrites indices too. */
  s->objects.v[moved].scale = pl_vec3 (-1, 1, 1);
  pl_scene_update_object (s, moved);
  pl_model_update_object (m, s, moved);
  g_autoptr (PlModel) mirrored = pl_model_build (s);
  g_assert_cmpint (memcmp (mirrored->mesh.indices.v, m->mesh.indices.v, m->mesh.indices.n * sizeof (guint32)), ==, 0);
  g_assert_cmpint (memcmp (mirrored->tri_normals, m->tri_normals, 3 * pl_model_n_triangles (m) * sizeof (float)), ==, 0);
}

static void
test_stair_portal (void)
{
  g_autoptr (PlScene) s = pl_scene_new (NULL);
  pl_scene_add_storey (s, "ground", 0, STOREY_H);
  pl_scene_add_storey (s, "first", STOREY_H, STOREY_H);
  guint lower = add_rect (s, 0, 0, 0, 3, 5);
  guint upper = add_rect (s, 1, 0, 0, 3, 5);
  guint other = add_rect (s, 0, 3, 0, 8, 5);
  pl_scene_add_portal (s, PL_PORTAL_STAIR, lower, upper, pl_vec2 (0, 0), pl_vec2 (0, 0), -1);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);
  assert_cells_contain_their_polygons (s, m);

  g_assert_cmpuint (m->cell_tris[lower].count, ==, 2);
  g_assert_cmpuint (count_facing (m, lower, pl_vec3 (0, 0, 1)), ==, 2);
  g_assert_cmpuint (m->cell_tris[upper].count, ==, 2);
  g_assert_cmpuint (count_facing (m, upper, pl_vec3 (0, 0, -1)), ==, 2);
  g_assert_cmpuint (m->cell_tris[other].count, ==, 4);
  g_assert_cmpfloat (m->cell_blocks[upper].min.z, ==, STOREY_H);
  g_assert_cmpfloat (m->cell_blocks[upper].max.z, ==, 2 * STOREY_H);
  /* A vertical ray up through the stairwell meets only the top ceiling. */
  g_assert_cmpuint (arch_hits (m, pl_vec3 (1.0, 2.5, 0.5), pl_vec3 (0, 0, 6)), ==, 1);
}

/* A grid of rooms with doors and windows, built through the API. */
static PlScene *
grid_scene (guint nx, guint ny)
{
  PlScene *s = new_scene ();
  const double w = 4, d = 3;
  for (guint j = 0; j < ny; j++)
    for (guint i = 0; i < nx; i++)
      add_rect (s, 0, i * w, j * d, (i + 1) * w, (j + 1) * d);
  /* Long walls along every grid line, a door in each room's west wall and
   * a window in each room's south wall. */
  for (guint i = 0; i <= nx; i++)
    {
      guint wall = pl_scene_add_wall (s, 0, pl_vec2 (i * w, 0), pl_vec2 (i * w, ny * d),
                                      i == 0 || i == nx ? EXT_T : WALL_T, STOREY_H);
      if (i > 0 && i < nx)
        for (guint j = 0; j < ny; j++)
          add_opening (s, PL_OPENING_DOOR, wall, j * d + 1.0, 0.9, 0, 2.1, PL_HINGE_START, (int) (j % 2) * 2 - 1);
    }
  for (guint j = 0; j <= ny; j++)
    {
      guint wall = pl_scene_add_wall (s, 0, pl_vec2 (0, j * d), pl_vec2 (nx * w, j * d),
                                      j == 0 || j == ny ? EXT_T : WALL_T, STOREY_H);
      for (guint i = 0; i < nx; i++)
        add_opening (s, PL_OPENING_WINDOW, wall, i * w + 1.2, 1.4, 0.9, 2.1, PL_HINGE_START, 1);
    }
  pl_scene_finish (s);
  return s;
}

static void
test_grid_invariants (void)
{
  g_autoptr (PlScene) s = grid_scene (12, 9);
  g_autoptr (PlModel) m = pl_model_build (s);
  assert_cells_contain_their_polygons (s, m);
  /* Interior rooms are all alike: same triangle count. */
  guint ref = m->cell_tris[1 * 12 + 1].count;
  for (guint j = 1; j < 8; j++)
    for (guint i = 1; i < 11; i++)
      g_assert_cmpuint (m->cell_tris[j * 12 + i].count, ==, ref);
  /* Unit normals, agreeing with the vertex normals of flat architecture. */
  for (guint t = 0; t < pl_model_n_triangles (m); t++)
    {
      PlVec3 n = tri_normal (m, t);
      g_assert_cmpfloat (fabs (pl_vec3_dot (n, n) - 1), <, 1e-5);
      if (t < m->n_arch_triangles)
        {
          const float *vn = m->mesh.vertices.v[m->mesh.indices.v[3 * t]].normal;
          g_assert_cmpfloat (pl_vec3_dot (n, pl_vec3 (vn[0], vn[1], vn[2])), >, 0.999);
        }
    }
  /* Every door makes a hole: a ray through each opening's centre, across
   * the wall, hits no architecture near it. */
  for (guint i = 0; i < s->openings.n; i++)
    {
      const PlOpening *op = &s->openings.v[i];
      PlVec2 a, b;
      pl_scene_opening_segment (s, i, &a, &b);
      PlVec2 c = pl_vec2_lerp (a, b, 0.5);
      const PlWall *w = &s->walls.v[op->wall];
      PlVec2 dir = pl_vec2_sub (w->b, w->a);
      dir = pl_vec2_scale (dir, 1.0 / sqrt (pl_vec2_dot (dir, dir)));
      PlVec2 nn = pl_vec2 (-dir.y, dir.x);
      double z = (op->sill + op->head) / 2;
      PlVec3 o = pl_vec3 (c.x - nn.x * 0.5, c.y - nn.y * 0.5, z);
      g_assert_cmpuint (arch_hits (m, o, pl_vec3 (nn.x, nn.y, 0)), ==, 0);
      g_assert_cmpuint (m->door_tris[i].count, ==, op->kind == PL_OPENING_DOOR ? 84 : 0);
    }
}

/* Every opening of `s` makes a hole: a ray across its wall through the
 * opening (at its centre for a door, a quarter along for a window, whose
 * middle may hold a mullion) meets no architecture, and an opening with a
 * cell on either side is a portal. */
static void
assert_openings_make_holes (const PlScene *s, const PlModel *m)
{
  for (guint i = 0; i < s->openings.n; i++)
    {
      const PlOpening *op = &s->openings.v[i];
      const PlWall *w = &s->walls.v[op->wall];
      PlVec2 a, b;
      pl_scene_opening_segment (s, i, &a, &b);
      PlVec2 c = pl_vec2_lerp (a, b, op->kind == PL_OPENING_DOOR ? 0.5 : 0.25);
      PlVec2 dir = pl_vec2_sub (w->b, w->a);
      dir = pl_vec2_scale (dir, 1.0 / sqrt (pl_vec2_dot (dir, dir)));
      PlVec2 nn = pl_vec2 (-dir.y, dir.x);
      double reach = w->thickness / 2 + 0.05;
      double z = pl_scene_floor_z (s, w->storey) + (op->sill + op->head) / 2;
      PlVec3 o = pl_vec3 (c.x - nn.x * reach, c.y - nn.y * reach, z);
      if (arch_hits (m, o, pl_vec3 (2 * reach * nn.x, 2 * reach * nn.y, 0)) != 0)
        g_error ("opening %u: architecture across its centre", i);
      guint cells[2];
      PlVec2 centre = pl_vec2_lerp (a, b, 0.5);
      gboolean inner = pl_scene_locate (s, w->storey, pl_vec2_add (centre, pl_vec2_scale (nn, reach)), cells, 1) &&
                       pl_scene_locate (s, w->storey, pl_vec2_sub (centre, pl_vec2_scale (nn, reach)), cells, 1);
      gboolean portal = FALSE;
      for (guint p = 0; p < s->portals.n; p++)
        portal = portal || s->portals.v[p].opening == (gint) i;
      if (inner && !portal)
        g_error ("opening %u: between two cells but no portal", i);
      g_assert_cmpuint (m->door_tris[i].count, ==, op->kind == PL_OPENING_DOOR ? 84 : 0);
    }
}

/* The bundled department, when present: every cell's architecture lies in
 * its block and every opening makes a hole with a portal. */
static void
test_department (void)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  g_autofree char *path = g_build_filename (src ? src : PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  if (!g_file_test (path, G_FILE_TEST_EXISTS))
    {
      g_test_skip ("resources/scenes/department.json not present");
      return;
    }
  g_autoptr (GError) error = NULL;
  g_autoptr (PlScene) s = pl_scene_load (path, NULL, &error);
  g_assert_no_error (error);
  g_autoptr (PlModel) m = pl_model_build (s);
  assert_cells_contain_their_polygons (s, m);
  assert_openings_make_holes (s, m);
  g_assert_cmpuint (m->n_arch_triangles + m->n_door_triangles + m->n_object_triangles, ==, pl_model_n_triangles (m));
  for (guint i = 0; i < s->objects.n; i++)
    g_assert_cmpuint (m->object_tris[i].count, ==,
                      pl_mesh_n_triangles (&pl_catalog_get (s->catalog, s->objects.v[i].type)->mesh));
}

static void
test_deterministic (void)
{
  g_autoptr (PlScene) s = grid_scene (5, 4);
  pl_scene_add_object (s, 0, 0, pl_vec3 (2, 1.5, 0), 0.5, pl_vec3 (1, 1, 1));
  pl_scene_finish (s);
  g_autoptr (PlModel) a = pl_model_build (s);
  g_autoptr (PlScene) copy = pl_scene_copy (s);
  g_autoptr (PlModel) b = pl_model_build (copy);
  guint nt = pl_model_n_triangles (a);
  g_assert_cmpuint (nt, ==, pl_model_n_triangles (b));
  g_assert_cmpuint (a->mesh.vertices.n, ==, b->mesh.vertices.n);
  g_assert_cmpint (memcmp (a->mesh.vertices.v, b->mesh.vertices.v, a->mesh.vertices.n * sizeof (PlVertex)), ==, 0);
  g_assert_cmpint (memcmp (a->mesh.indices.v, b->mesh.indices.v, 3 * nt * sizeof (guint32)), ==, 0);
  g_assert_cmpint (memcmp (a->tri_normals, b->tri_normals, 3 * nt * sizeof (float)), ==, 0);
  for (guint t = 0; t < nt; t++)
    g_assert_true (a->owners[t].kind == b->owners[t].kind && a->owners[t].index == b->owners[t].index);
  for (guint c = 0; c < s->cells.n; c++)
    g_assert_true (a->cell_tris[c].first == b->cell_tris[c].first && a->cell_tris[c].count == b->cell_tris[c].count);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/model/single-room", test_single_room);
  g_test_add_func ("/model/door/hole", test_door_hole);
  g_test_add_func ("/model/window/hole", test_window_hole);
  g_test_add_func ("/model/wall/split-between-cells", test_wall_split);
  g_test_add_func ("/model/wall/face-on-boundary", test_face_on_boundary);
  g_test_add_func ("/model/door/leaf-poses", test_door_leaf_poses);
  g_test_add_func ("/model/object/update", test_update_object);
  g_test_add_func ("/model/stair-portal", test_stair_portal);
  g_test_add_func ("/model/grid/invariants", test_grid_invariants);
  g_test_add_func ("/model/deterministic", test_deterministic);
  g_test_add_func ("/model/department", test_department);
  return g_test_run ();
}
