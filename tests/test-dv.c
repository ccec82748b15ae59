/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-dv"
#include "config.h"

#include <math.h>

#include "pl-model.h"
#include "pl-dv.h"
#include "pl-vfc.h"
#include "cull-fixtures.h"

/* Scenes whose answer is known by construction. Coordinates are given at the
 * origin and shifted by (ox, oy); every expectation holds at any offset. */

#define END -1

static void
assert_bits (const PlBitset *b, const int *expected)
{
  guint n = 0;
  for (; expected[n] != END; n++)
    if (!pl_bitset_get (b, (guint) expected[n]))
      g_error ("bit %d expected set", expected[n]);
  if (pl_bitset_count (b) != n)
    {
      GString *got = g_string_new (NULL);
      for (guint i = pl_bitset_next_set (b, 0); i < b->n_bits; i = pl_bitset_next_set (b, i + 1))
        g_string_append_printf (got, " %u", i);
      g_error ("expected %u bits, got%s", n, got->str);
    }
}

static void
add_box_walls (PlScene *s, guint storey, double ox, double oy, double x0, double y0, double x1, double y1)
{
  pl_scene_add_wall (s, storey, pl_vec2 (ox + x0, oy + y0), pl_vec2 (ox + x1, oy + y0), 0.2, 3);
  pl_scene_add_wall (s, storey, pl_vec2 (ox + x1, oy + y0), pl_vec2 (ox + x1, oy + y1), 0.2, 3);
  pl_scene_add_wall (s, storey, pl_vec2 (ox + x1, oy + y1), pl_vec2 (ox + x0, oy + y1), 0.2, 3);
  pl_scene_add_wall (s, storey, pl_vec2 (ox + x0, oy + y1), pl_vec2 (ox + x0, oy + y0), 0.2, 3);
}

/* Room A [0,4]² (cell 0), room B [4,8]x[0,4] (cell 1), a 0.4 m door at x = 4,
 * y in [1.8, 2.2] (portal 0). Plants: 0 at (6,2) in B, 1 at (0.7,2) in A,
 * 2 at (7,3.3) in B. With tiny_portal > 0 the door is replaced by an open
 * portal of that width from (4,2) upwards. */
static PlScene *
two_rooms (PlCatalog *cat, double ox, double oy, gboolean open, double tiny_portal)
{
  PlScene *s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  guint a = fx_rect (s, 0, ox, oy, ox + 4, oy + 4), b = fx_rect (s, 0, ox + 4, oy, ox + 8, oy + 4);
  if (tiny_portal > 0)
    {
      pl_scene_add_wall (s, 0, pl_vec2 (ox + 4, oy), pl_vec2 (ox + 4, oy + 4), 0.1, 3);
      pl_scene_add_portal (s, PL_PORTAL_OPEN, a, b, pl_vec2 (ox + 4, oy + 2),
                           pl_vec2 (ox + 4, oy + 2 + tiny_portal), -1);
    }
  else
    fx_door (s, 0, pl_vec2 (ox + 4, oy), pl_vec2 (ox + 4, oy + 4), 1.8, 0.4, open, a, b);
  add_box_walls (s, 0, ox, oy, 0, 0, 8, 4);
  fx_object (s, "plant", 0, ox + 6, oy + 2, 0, 0);
  fx_object (s, "plant", 0, ox + 0.7, oy + 2, 0, 0);
  fx_object (s, "plant", 0, ox + 7, oy + 3.3, 0, 0);
  pl_scene_finish (s);
  return s;
}

/* Runs `method` and checks the basic invariants every run must keep. */
static void
run_checked (PlCuller *c, const PlScene *s, PlCullMethod m, const PlView *v, PlVisibleSet *set,
             PlDvTrace *trace)
{
  g_assert_true (pl_culler_run (c, m, v, set, trace));
  g_assert_cmpint (set->method, ==, m);
  g_assert_cmpuint (set->stats.objects_accepted, <=, s->objects.n);
  if (trace)
    for (guint i = 0; i < pl_dv_trace_n_steps (trace); i++)
      {
        const PlDvStep *st = pl_dv_trace_get_step (trace, i);
        g_assert_false (isnan (pl_wedge_angle (&st->wedge)));
        g_assert_cmpint (st->parent, <, (gint) i);
      }
}

typedef struct {
  gboolean open;
  double x, y, yaw, fov;
  int cells[4];
  int objects[4];
} TwoRoomCase;

static const TwoRoomCase two_room_cases[] = {
  /* A closed door: nothing beyond it. */
  { FALSE, 2, 2, 0, 60, { 0, END }, { END } },
  /* Open: the next room's plant in line with the door; the off-axis one is hidden. */
  { TRUE, 2, 2, 0, 60, { 0, 1, END }, { 0, END } },
  { TRUE, 2, 2, G_PI, 60, { 0, END }, { 1, END } },
  /* Eye exactly on the door's endpoint, inside it, and on its wall line
   * beside it: in both rooms, so it starts in both with the whole wedge. */
  { TRUE, 4, 1.8, 0, 60, { 0, 1, END }, { 0, 2, END } },
  { TRUE, 4, 2, 0, 60, { 0, 1, END }, { 0, 2, END } },
  { TRUE, 4, 0.5, 0, 60, { 0, 1, END }, { 0, END } },
  /* Inside the wall's thickness (the solid is x in [3.95, 4.05]) on A's side:
   * the camera is behind both faces and sees through the wall, closed door
   * or not; looking back, B is out of view and not entered. */
  { TRUE, 3.97, 2, 0, 60, { 0, 1, END }, { 0, 2, END } },
  { FALSE, 3.97, 2, 0, 60, { 0, 1, END }, { 0, 2, END } },
  { FALSE, 3.97, 2, G_PI, 60, { 0, END }, { 1, END } },
  /* A closed door with the eye on it still sees both rooms (it is in both). */
  { FALSE, 4, 2, 0, 60, { 0, 1, END }, { 0, 2, END } },
  /* FOV near 0: one ray along y = 2 through the door. */
  { TRUE, 2, 2, 0, 1e-7, { 0, 1, END }, { 0, END } },
  /* FOV near 180: the door still narrows it. */
  { TRUE, 2, 2, 0, 179.9, { 0, 1, END }, { 0, END } },
};

static void
check_two_rooms_at (double ox, double oy)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  for (guint i = 0; i < G_N_ELEMENTS (two_room_cases); i++)
    {
      const TwoRoomCase *tc = &two_room_cases[i];
      g_autoptr (PlScene) s = two_rooms (cat, ox, oy, tc->open, 0);
      g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
      g_autoptr (PlDvTrace) trace = pl_dv_trace_new ();
      PlVisibleSet set;
      pl_visible_set_init (&set, s);
      PlView v = fx_view (ox + tc->x, oy + tc->y, tc->yaw, tc->fov);
      for (PlCullMethod m = PL_CULL_DV_OBJECT; m <= PL_CULL_DV_POLYGON; m++)
        {
          run_checked (c, s, m, &v, &set, trace);
          assert_bits (&set.cells, tc->cells);
          if (m == PL_CULL_DV_OBJECT)
            assert_bits (&set.objects, tc->objects);
        }
      pl_visible_set_clear (&set);
    }
}

static void
test_two_rooms (void)
{
  check_two_rooms_at (0, 0);
}

/* The same scenes 10^6 m away give the same answers. */
static void
test_offset (void)
{
  check_two_rooms_at (1.0e6, 1.0e6);
  check_two_rooms_at (-3.0e6, 2.0e6);
}

/* Opening the door is seen at once (DV reads door states live). */
static void
test_open_door_live (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = two_rooms (cat, 0, 0, FALSE, 0);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  PlView v = fx_view (2, 2, 0, 60);
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
  g_assert_false (pl_bitset_get (&set.objects, 0));
  g_assert_true (pl_scene_set_door_open (s, 0, TRUE));
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
  g_assert_true (pl_bitset_get (&set.objects, 0));
  g_assert_true (pl_bitset_get (&set.doors, 0));
  g_assert_true (pl_scene_set_door_open (s, 0, FALSE));
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
  g_assert_false (pl_bitset_get (&set.objects, 0));
  /* The closed leaf stands between the rooms and is drawn from A. */
  g_assert_true (pl_bitset_get (&set.doors, 0));
  pl_visible_set_clear (&set);
}

/* A 10^-9 m open portal at the origin and far away. */
static void
test_tiny_portal (void)
{
  const double offs[] = { 0, 1.0e6 };
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  for (guint k = 0; k < G_N_ELEMENTS (offs); k++)
    {
      g_autoptr (PlScene) s = two_rooms (cat, offs[k], offs[k], TRUE, 1e-9);
      g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
      PlVisibleSet set;
      pl_visible_set_init (&set, s);
      PlView v = fx_view (offs[k] + 2, offs[k] + 2, 0, 60);
      run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
      static const int cells[] = { 0, 1, END }, objects[] = { 0, END };
      assert_bits (&set.cells, cells);
      assert_bits (&set.objects, objects);
      pl_visible_set_clear (&set);
    }
}

/* An L of rooms: A [0,4]² (0), B [4,8]x[0,4] (1), C [4,8]x[4,8] (2); doors
 * A|B at x = 4, y in [1.8, 2.2] and B|C at y = 4, x in [6, 7]. */
static void
test_l_shape (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  guint a = fx_rect (s, 0, 0, 0, 4, 4), b = fx_rect (s, 0, 4, 0, 8, 4), cc = fx_rect (s, 0, 4, 4, 8, 8);
  fx_door (s, 0, pl_vec2 (4, 0), pl_vec2 (4, 4), 1.8, 0.4, TRUE, a, b);
  fx_door (s, 0, pl_vec2 (4, 4), pl_vec2 (8, 4), 2, 1, TRUE, b, cc);
  fx_object (s, "plant", 0, 7, 6.5, 0, 0);   /* 0: in C, behind the corner */
  fx_object (s, "plant", 0, 6.5, 2, 0, 0);   /* 1: in B */
  pl_scene_finish (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  struct { double x, y, yaw; int cells[4], objects[4]; } cases[] = {
    { 2, 2, 0, { 0, 1, END }, { 1, END } },                 /* C is around the corner */
    { 3.9, 0.2, 80 * G_PI / 180, { 0, 1, END }, { END } },  /* a sliver through the door */
    { 6.5, 1, G_PI / 2, { 1, 2, END }, { 0, 1, END } },     /* from B, up through the door */
    { 6.5, 6, -G_PI / 2, { 1, 2, END }, { 1, END } },       /* from C, down */
    { 6.5, 6, G_PI, { 2, END }, { END } },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      PlView v = fx_view (cases[i].x, cases[i].y, cases[i].yaw, 60);
      run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
      assert_bits (&set.cells, cases[i].cells);
      assert_bits (&set.objects, cases[i].objects);
    }
  pl_visible_set_clear (&set);
}

/* A corridor [0,40]x[0,2] (cell 0) with ten rooms above it (cells 1..10),
 * each behind a door at y = 2, x in [4i+1.5, 4i+2.5]. From (0.5, 1) looking
 * along it with a 120° fov every door is in view. */
static PlScene *
corridor (PlCatalog *cat, guint closed_mask)
{
  PlScene *s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  guint corr = fx_rect (s, 0, 0, 0, 40, 2);
  for (guint i = 0; i < 10; i++)
    {
      guint r = fx_rect (s, 0, 4 * i, 2, 4 * i + 4, 6);
      fx_door (s, 0, pl_vec2 (4 * i, 2), pl_vec2 (4 * i + 4, 2), 1.5, 1, !(closed_mask & (1u << i)), corr, r);
      fx_object (s, "plant", 0, 4 * i + 2, 5, 0, 0);
    }
  add_box_walls (s, 0, 0, 0, 0, 0, 40, 6);
  pl_scene_finish (s);
  return s;
}

static void
test_corridor (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  const guint masks[] = { 0, 0x2aa, 0x3ff };
  for (guint k = 0; k < G_N_ELEMENTS (masks); k++)
    {
      g_autoptr (PlScene) s = corridor (cat, masks[k]);
      g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
      PlVisibleSet set;
      pl_visible_set_init (&set, s);
      PlView v = fx_view (0.5, 1, 0, 120);
      run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
      g_assert_true (pl_bitset_get (&set.cells, 0));
      for (guint i = 0; i < 10; i++)
        g_assert_cmpint (pl_bitset_get (&set.cells, i + 1), ==, !(masks[k] & (1u << i)));
      /* The plants sit deep in the rooms, out of every door's span. */
      g_assert_cmpuint (pl_bitset_count (&set.objects), ==, 0);
      g_assert_cmpuint (set.stats.portals_tested, >=, 10);
      /* Looking into room 3 through its door from in front of it. */
      PlView in_front = fx_view (14, 1, G_PI / 2, 60);
      run_checked (c, s, PL_CULL_DV_OBJECT, &in_front, &set, NULL);
      g_assert_cmpint (pl_bitset_get (&set.objects, 3), ==, !(masks[k] & (1u << 3)));
      pl_visible_set_clear (&set);
    }
}

/* Eight 2x2 cells in a ring around a solid block, joined by open portals
 * into one cycle. From (1,1) at 45° with a 100° fov every cell but the
 * opposite corner (cell 4) is visible (worked out from the portal spans). */
static void
test_ring (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  static const int cell_xy[8][2] = { { 0, 0 }, { 1, 0 }, { 2, 0 }, { 2, 1 }, { 2, 2 }, { 1, 2 }, { 0, 2 }, { 0, 1 } };
  for (guint i = 0; i < 8; i++)
    fx_rect (s, 0, 2 * cell_xy[i][0], 2 * cell_xy[i][1], 2 * cell_xy[i][0] + 2, 2 * cell_xy[i][1] + 2);
  for (guint i = 0; i < 8; i++)
    {
      guint j = (i + 1) % 8;
      int ax = cell_xy[i][0], ay = cell_xy[i][1], bx = cell_xy[j][0], by = cell_xy[j][1];
      PlVec2 p, q;
      if (ax != bx)
        {
          double x = 2.0 * MAX (ax, bx);
          p = pl_vec2 (x, 2.0 * ay);
          q = pl_vec2 (x, 2.0 * ay + 2);
        }
      else
        {
          double y = 2.0 * MAX (ay, by);
          p = pl_vec2 (2.0 * ax, y);
          q = pl_vec2 (2.0 * ax + 2, y);
        }
      pl_scene_add_portal (s, PL_PORTAL_OPEN, i, j, p, q, -1);
    }
  pl_scene_finish (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  g_autoptr (PlDvTrace) trace = pl_dv_trace_new ();
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  PlView v = fx_view (1, 1, G_PI / 4, 100);
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, trace);
  static const int cells[] = { 0, 1, 2, 3, 5, 6, 7, END };
  assert_bits (&set.cells, cells);
  /* Each way round the ring is followed once; the sequences never repeat a portal. */
  for (guint i = 0; i < pl_dv_trace_n_steps (trace); i++)
    {
      guint seq[16];
      guint n = pl_dv_trace_portal_sequence (trace, i, seq, G_N_ELEMENTS (seq));
      g_assert_cmpuint (n, <=, 8);
      for (guint a = 0; a < n; a++)
        for (guint b = a + 1; b < n; b++)
          g_assert_cmpuint (seq[a], !=, seq[b]);
    }
  /* Eye exactly on the corner shared by cells 0, 1 and 7's portals. */
  PlView corner = fx_view (2, 2, G_PI / 4, 100);
  run_checked (c, s, PL_CULL_DV_OBJECT, &corner, &set, trace);
  g_assert_true (pl_bitset_get (&set.cells, 0) && pl_bitset_get (&set.cells, 1) &&
                 pl_bitset_get (&set.cells, 7));
  pl_visible_set_clear (&set);
}

/* Two storeys: lower L [0,4]² (0) under upper U [0,4]² (1) joined by a stair
 * portal; room R [4,8]x[0,4] (2) beside U upstairs, open to it at x = 4. */
static void
test_stair (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = pl_scene_new (cat);
  pl_scene_add_storey (s, "ground", 0, 3);
  pl_scene_add_storey (s, "first", 3, 3);
  guint l = fx_rect (s, 0, 0, 0, 4, 4), u = fx_rect (s, 1, 0, 0, 4, 4), r = fx_rect (s, 1, 4, 0, 8, 4);
  pl_scene_add_portal (s, PL_PORTAL_STAIR, l, u, pl_vec2 (0, 0), pl_vec2 (0, 0), -1);
  pl_scene_add_portal (s, PL_PORTAL_OPEN, u, r, pl_vec2 (4, 0), pl_vec2 (4, 4), -1);
  fx_object (s, "plant", 0, 2, 2, 0, 0);     /* 0: downstairs */
  fx_object (s, "plant", 1, 6, 3.5, 3, 0);   /* 1: in R */
  pl_scene_finish (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  PlView v = fx_view (7.5, 2, G_PI, 60);
  v.storey = 1;
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, NULL);
  static const int cells[] = { 0, 1, 2, END }, objects[] = { 0, END };
  assert_bits (&set.cells, cells);
  assert_bits (&set.objects, objects);
  /* Standing over the stairwell: the lower cell with the wedge unchanged. */
  PlView over = fx_view (2, 2, 0, 60);
  over.storey = 1;
  run_checked (c, s, PL_CULL_DV_OBJECT, &over, &set, NULL);
  g_assert_true (pl_bitset_get (&set.cells, 0));
  g_assert_true (pl_bitset_get (&set.objects, 1));
  /* Looking away from both: only R. */
  PlView away = fx_view (7, 2, 0, 60);
  away.storey = 1;
  run_checked (c, s, PL_CULL_DV_OBJECT, &away, &set, NULL);
  static const int only_r[] = { 2, END };
  assert_bits (&set.cells, only_r);
  pl_visible_set_clear (&set);
}

/* The trace: parents first, depth = parent's + 1, sequences readable, and
 * the objects of every step add up to the stats. */
static void
test_trace (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = corridor (cat, 0x2aa);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  g_autoptr (PlDvTrace) trace = pl_dv_trace_new ();
  PlVisibleSet set;
  pl_visible_set_init (&set, s);
  PlView v = fx_view (10, 1, G_PI / 2, 100);
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &set, trace);
  g_assert_cmpint (pl_dv_trace_method (trace), ==, PL_CULL_DV_OBJECT);
  guint n = pl_dv_trace_n_steps (trace), tested = 0, accepted = 0, expanded = 0;
  g_assert_cmpuint (n, >=, 2);
  const guint *pool = pl_dv_trace_objects (trace);
  for (guint i = 0; i < n; i++)
    {
      const PlDvStep *st = pl_dv_trace_get_step (trace, i);
      if (st->parent < 0)
        {
          g_assert_cmpuint (st->depth, ==, 0);
          g_assert_cmpint (st->portal, ==, -1);
        }
      else
        {
          g_assert_cmpuint (st->depth, ==, pl_dv_trace_get_step (trace, st->parent)->depth + 1);
          const PlPortal *p = &s->portals.v[st->portal];
          guint parent_cell = pl_dv_trace_get_step (trace, st->parent)->cell;
          g_assert_cmpuint (pl_portal_other (p, parent_cell), ==, st->cell);
          g_assert_true (pl_wedge_contains_wedge (&pl_dv_trace_get_step (trace, st->parent)->wedge, &st->wedge));
        }
      guint seq[64];
      g_assert_cmpuint (pl_dv_trace_portal_sequence (trace, i, seq, 64), ==, st->depth);
      if (st->depth > 0)
        g_assert_cmpint ((gint) seq[st->depth - 1], ==, st->portal);
      tested += st->n_accepted + st->n_rejected;
      accepted += st->n_accepted;
      expanded += st->covered_by < 0;
      for (guint k = 0; k < st->n_accepted; k++)
        g_assert_true (pl_bitset_get (&set.objects, pool[st->accepted_first + k]));
    }
  g_assert_cmpuint (tested, ==, set.stats.objects_tested);
  g_assert_cmpuint (accepted, ==, set.stats.objects_accepted);
  g_assert_cmpuint (expanded, ==, set.stats.cells_visited);
  g_assert_true (pl_bitset_get (&set.objects, 2));
  pl_visible_set_clear (&set);
}

/* Eye in no cell: FALSE, and the set is what vfc-box gives. */
static void
test_eye_outside (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = two_rooms (cat, 0, 0, TRUE, 0);
  g_autoptr (PlCuller) c = pl_culler_new (s, NULL);
  PlVisibleSet set, vfc;
  pl_visible_set_init (&set, s);
  pl_visible_set_init (&vfc, s);
  PlView v = fx_view (-5, 2, 0, 60);
  g_assert_false (pl_culler_run (c, PL_CULL_DV_OBJECT, &v, &set, NULL));
  g_assert_cmpint (set.method, ==, PL_CULL_VFC_BOX);
  g_assert_true (pl_culler_run (c, PL_CULL_VFC_BOX, &v, &vfc, NULL));
  g_assert_true (fx_bitset_subset (&vfc.objects, &set.objects) && fx_bitset_subset (&set.objects, &vfc.objects));
  g_assert_cmpuint (pl_bitset_count (&set.objects), ==, 3);
  PlView nan_view = fx_view (NAN, 2, 0, 60);
  g_assert_false (pl_culler_run (c, PL_CULL_DV_POLYGON, &nan_view, &set, NULL));
  g_assert_cmpuint (pl_bitset_count (&set.objects), ==, 3);
  pl_visible_set_clear (&set);
  pl_visible_set_clear (&vfc);
}

/* Polygon level on the model: triangles of visited cells, doors and partly
 * visible objects only, back faces culled, counts consistent. */
static void
test_polygon_level (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (PlScene) s = two_rooms (cat, 0, 0, TRUE, 0);
  /* 3: a desk straddling the view's left bound in A. */
  fx_object (s, "desk", 0, 3, 3.2, 0, 0);
  pl_scene_finish (s);
  g_autoptr (PlModel) m = pl_model_build (s);
  g_autoptr (PlCuller) c = pl_culler_new (s, m);
  PlVisibleSet obj, poly;
  pl_visible_set_init (&obj, s);
  pl_visible_set_init (&poly, s);
  PlView v = fx_view (1, 2, 0, 60);
  run_checked (c, s, PL_CULL_DV_OBJECT, &v, &obj, NULL);
  run_checked (c, s, PL_CULL_DV_POLYGON, &v, &poly, NULL);
  g_assert_true (poly.polygon_level);
  g_assert_true (pl_bitset_get (&obj.objects, 3));
  /* The desk is tested per triangle: not whole, some of its triangles listed. */
  g_assert_false (pl_bitset_get (&poly.objects, 3));
  guint desk_listed = 0;
  for (guint i = 0; i < poly.polygons.n; i++)
    {
      guint t = poly.polygons.v[i];
      const PlTriOwner *ow = &m->owners[t];
      if (ow->kind == PL_OWNER_OBJECT && ow->index == 3)
        desk_listed++;
    }
  g_assert_cmpuint (desk_listed, >, 0);
  g_assert_cmpuint (desk_listed, <, m->object_tris[3].count);
  /* The plant in line with the door is wholly inside: no wedge test, but its
   * back faces are culled, so its front triangles are listed one by one. */
  g_assert_false (pl_bitset_get (&poly.objects, 0));
  guint plant_listed = 0;
  for (guint i = 0; i < poly.polygons.n; i++)
    if (m->owners[poly.polygons.v[i]].kind == PL_OWNER_OBJECT && m->owners[poly.polygons.v[i]].index == 0)
      plant_listed++;
  g_assert_cmpuint (plant_listed, >, m->object_tris[0].count / 4);
  g_assert_cmpuint (plant_listed, <, m->object_tris[0].count);
  /* Culling happened (wedge and back faces) and the counts add up. */
  g_assert_cmpuint (poly.stats.polygons_accepted, <, poly.stats.polygons_tested);
  g_assert_cmpuint (poly.stats.polygons_accepted, ==, poly.polygons.n);
  guint whole = 0;
  for (guint o = 0; o < s->objects.n; o++)
    if (pl_bitset_get (&poly.objects, o))
      whole += m->object_tris[o].count;
  g_assert_cmpuint (poly.stats.triangles_drawn, ==, poly.polygons.n + whole);
  g_assert_cmpuint (poly.stats.triangles_drawn, <, obj.stats.triangles_drawn);
  /* dv-object's count is what its parts add up to. */
  guint expect = 0;
  for (guint i = 0; i < s->cells.n; i++)
    if (pl_bitset_get (&obj.cells, i))
      expect += m->cell_tris[i].count;
  for (guint o = 0; o < s->objects.n; o++)
    if (pl_bitset_get (&obj.objects, o))
      expect += m->object_tris[o].count;
  for (guint o = 0; o < s->openings.n; o++)
    if (pl_bitset_get (&obj.doors, o))
      expect += m->door_tris[o].count;
  g_assert_cmpuint (obj.stats.triangles_drawn, ==, expect);
  /* No listed triangle faces away from the eye by more than the tolerance. */
  for (guint i = 0; i < poly.polygons.n; i++)
    {
      const guint32 *ix = &m->mesh.indices.v[3 * poly.polygons.v[i]];
      const float *p0 = m->mesh.vertices.v[ix[0]].position, *p1 = m->mesh.vertices.v[ix[1]].position,
                  *p2 = m->mesh.vertices.v[ix[2]].position;
      PlVec3 a = pl_vec3 (p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]);
      PlVec3 b = pl_vec3 (p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]);
      PlVec3 n = pl_vec3_cross (a, b);
      double len = sqrt (pl_vec3_dot (n, n));
      if (len > 0)
        g_assert_cmpfloat (pl_vec3_dot (n, pl_vec3_sub (v.eye, pl_vec3 (p0[0], p0[1], p0[2]))) / len, >=, -1e-5);
    }
  pl_visible_set_clear (&obj);
  pl_visible_set_clear (&poly);
}

/* On random grid scenes and views: DV within VFC; dv-polygon's triangles
 * within the triangles dv-object draws; both contain every brute-force
 * claim (nothing a ray reaches is culled). */
static void
test_random_containment (void)
{
  g_autoptr (PlCatalog) cat = pl_catalog_new ();
  g_autoptr (GRand) rng = g_rand_new_with_seed (11);
  for (guint sc = 0; sc < 6; sc++)
    {
      FxGridSpec g = { 4 + sc % 3, 3 + sc % 2, 4, 3.5, sc % 2 ? 1.0e6 : 0, sc % 2 ? -2.0e6 : 0,
                       0.15, 0.6, 0.2, 0.6, 0, 3, 100 + sc };
      g_autoptr (PlScene) s = fx_grid_scene (&g, cat);
      g_autoptr (PlModel) m = pl_model_build (s);
      g_autoptr (PlCuller) c = pl_culler_new (s, m);
      PlVisibleSet vfc, dvo, dvp;
      PlBitset bc, bo;
      pl_visible_set_init (&vfc, s);
      pl_visible_set_init (&dvo, s);
      pl_visible_set_init (&dvp, s);
      pl_bitset_init (&bc, s->cells.n);
      pl_bitset_init (&bo, s->objects.n);
      g_autofree guint8 *drawn = g_new0 (guint8, pl_model_n_triangles (m));
      for (guint k = 0; k < 60; k++)
        {
          PlView v = fx_view (g.ox + g_rand_double_range (rng, 0, g.nx * g.w),
                              g.oy + g_rand_double_range (rng, 0, g.ny * g.h),
                              g_rand_double_range (rng, -G_PI, G_PI), g_rand_double_range (rng, 20, 120));
          run_checked (c, s, PL_CULL_VFC_BOX, &v, &vfc, NULL);
          run_checked (c, s, PL_CULL_DV_OBJECT, &v, &dvo, NULL);
          run_checked (c, s, PL_CULL_DV_POLYGON, &v, &dvp, NULL);
          g_assert_true (fx_bitset_subset (&dvo.objects, &vfc.objects));
          g_assert_true (fx_bitset_subset (&dvo.cells, &vfc.cells));
          g_assert_true (fx_bitset_subset (&dvp.objects, &dvo.objects));
          g_assert_true (fx_bitset_subset (&dvp.cells, &dvo.cells));
          /* Every triangle dv-polygon draws, dv-object draws too. */
          memset (drawn, 0, pl_model_n_triangles (m));
          for (guint i = 0; i < s->cells.n; i++)
            if (pl_bitset_get (&dvo.cells, i))
              memset (drawn + m->cell_tris[i].first, 1, m->cell_tris[i].count);
          for (guint o = 0; o < s->openings.n; o++)
            if (pl_bitset_get (&dvo.doors, o))
              memset (drawn + m->door_tris[o].first, 1, m->door_tris[o].count);
          for (guint o = 0; o < s->objects.n; o++)
            if (pl_bitset_get (&dvo.objects, o))
              memset (drawn + m->object_tris[o].first, 1, m->object_tris[o].count);
          for (guint i = 0; i < dvp.polygons.n; i++)
            g_assert_true (drawn[dvp.polygons.v[i]]);
          g_assert_cmpuint (dvp.stats.triangles_drawn, <=, dvo.stats.triangles_drawn);
          pl_bitset_reset (&bc);
          pl_bitset_reset (&bo);
          fx_brute_view (s, &v, 300, rng, &bc, &bo);
          gint miss = fx_first_missing (&bo, &dvo.objects);
          if (miss >= 0)
            g_error ("scene %u view %u: object %d reached by a ray but culled", sc, k, miss);
          g_assert_true (fx_bitset_subset (&bc, &dvo.cells));
          g_assert_true (fx_bitset_subset (&bc, &dvp.cells));
        }
      pl_bitset_clear (&bc);
      pl_bitset_clear (&bo);
      pl_visible_set_clear (&vfc);
      pl_visible_set_clear (&dvo);
      pl_visible_set_clear (&dvp);
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/cull/dv/two-rooms", test_two_rooms);
  g_test_add_func ("/cull/dv/offset", test_offset);
  g_test_add_func ("/cull/dv/open-door-live", test_open_door_live);
  g_test_add_func ("/cull/dv/tiny-portal", test_tiny_portal);
  g_test_add_func ("/cull/dv/l-shape", test_l_shape);
  g_test_add_func ("/cull/dv/corridor", test_corridor);
  g_test_add_func ("/cull/dv/ring", test_ring);
  g_test_add_func ("/cull/dv/stair", test_stair);
  g_test_add_func ("/cull/dv/trace", test_trace);
  g_test_add_func ("/cull/dv/eye-outside", test_eye_outside);
  g_test_add_func ("/cull/dv/polygon-level", test_polygon_level);
  g_test_add_func ("/cull/dv/random-containment", test_random_containment);
  return g_test_run ();
}
