/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-pvs.c: the line-stabbing test and the PVS on scenes with known answers. */
#define G_LOG_DOMAIN "test-pvs"
#include "config.h"

#include <gio/gio.h>

#include "pl-pvs.h"
#include "pl-pvs-private.h"
#include "pl-geom.h"
#include "rooms-sample.h"
#include "scene-sample.h"

typedef struct {
  const char *name;
  guint n;                      /* portals */
  double l[6][2], r[6][2];      /* left and right endpoints */
  gboolean expect;
} StabCase;

static const StabCase stab_cases[] = {
  { "one portal", 1, { { 0, 1 } }, { { 0, 0 } }, TRUE },
  { "aligned", 3, { { 0, 2 }, { 4, 2 }, { 8, 2 } }, { { 0, 1 }, { 4, 1 }, { 8, 1 } }, TRUE },
  { "zigzag", 3, { { 0, 1 }, { 4, 4 }, { 8, 1 } }, { { 0, 0 }, { 4, 3 }, { 8, 0 } }, FALSE },
  { "steep but straight", 2, { { 0, 1 }, { 4, 4 } }, { { 0, 0 }, { 4, 3 } }, TRUE },
  /* The only line passes exactly through r0 and l2 and l1 = r1 on it. */
  { "touching exactly", 3, { { 0, 1 }, { 4, 2 }, { 8, 3 } }, { { 0, 0 }, { 4, 2 }, { 8, 2.5 } }, TRUE },
  { "touching, one step too far", 3, { { 0, 1 }, { 4, 2 }, { 8, 3 } }, { { 0, 0 }, { 4, 2.0000001 }, { 8, 2.5 } }, FALSE },
  { "nanometre portals", 3, { { 0, 1e-9 }, { 4, 1e-9 }, { 8, 1e-9 } }, { { 0, 0 }, { 4, 0 }, { 8, 0 } }, TRUE },
  { "nanometre portals offset", 3, { { 0, 1e-9 }, { 4, 3e-9 }, { 8, 1e-9 } }, { { 0, 0 }, { 4, 2e-9 }, { 8, 0 } }, FALSE },
  { "far from origin", 3, { { 1e6, 1e6 + 2 }, { 1e6 + 4, 1e6 + 2 }, { 1e6 + 8, 1e6 + 2 } },
    { { 1e6, 1e6 + 1 }, { 1e6 + 4, 1e6 + 1 }, { 1e6 + 8, 1e6 + 1 } }, TRUE },
  { "far from origin zigzag", 3, { { 1e6, 1e6 + 1 }, { 1e6 + 4, 1e6 + 4 }, { 1e6 + 8, 1e6 + 1 } },
    { { 1e6, 1e6 }, { 1e6 + 4, 1e6 + 3 }, { 1e6 + 8, 1e6 } }, FALSE },
  /* Travelling the wrong way round: left and right swapped on the second portal. */
  { "reversed portal", 2, { { 0, 1 }, { 4, 0 } }, { { 0, 0 }, { 4, 1 } }, FALSE },
  { "corner turn", 2, { { 0, 1 }, { 1, 2 } }, { { 0, 0 }, { 2, 2 } }, TRUE },
};

static void
test_stab_table (void)
{
  for (guint c = 0; c < G_N_ELEMENTS (stab_cases); c++)
    {
      const StabCase *t = &stab_cases[c];
      PlVec2 L[8], R[8], scratch[64];
      for (guint i = 0; i < t->n; i++)
        {
          L[i] = pl_vec2 (t->l[i][0], t->l[i][1]);
          R[i] = pl_vec2 (t->r[i][0], t->r[i][1]);
        }
      PlVec2 line[2];
      gboolean got = _pl_stab_feasible (L, t->n, R, t->n, scratch, line);
      if (got)
        for (guint i = 0; i < t->n; i++)
          g_assert_true (pl_orient2d (line[0], line[1], L[i]) >= 0 && pl_orient2d (line[0], line[1], R[i]) <= 0);
      if (got != t->expect)
        g_error ("stab case “%s”: expected %d, got %d", t->name, t->expect, got);
    }
}

static void
test_stab_polygon (void)
{
  /* Two aligned portals along y in [1, 2] at x = 0 and x = 4. */
  PlVec2 L[4] = { { 0, 2 }, { 4, 2 } }, R[4] = { { 0, 1 }, { 4, 1 } }, scratch[64];
  const PlVec2 ahead[4] = { { 9, 1.2 }, { 10, 1.2 }, { 10, 1.8 }, { 9, 1.8 } };
  const PlVec2 wide[4] = { { 9, 5 }, { 10, 5 }, { 10, 6 }, { 9, 6 } };      /* reachable: y up to 2 + 2.5 * 1/4 ... */
  const PlVec2 high[4] = { { 9, 9 }, { 10, 9 }, { 10, 10 }, { 9, 10 } };    /* no line reaches */
  g_assert_true (_pl_stab_meets_polygon (L, 2, R, 2, ahead, 4, scratch));
  g_assert_false (_pl_stab_meets_polygon (L, 2, R, 2, high, 4, scratch));
  /* Lines through (0, 1) and (4, 2) reach y = 1 + 10/4 = 3.5 at x = 10: not 5. */
  g_assert_false (_pl_stab_meets_polygon (L, 2, R, 2, wide, 4, scratch));
  const PlVec2 edge[4] = { { 9, 3.25 }, { 10, 3.25 }, { 10, 4 }, { 9, 4 } }; /* touched at (9, 3.25) */
  g_assert_true (_pl_stab_meets_polygon (L, 2, R, 2, edge, 4, scratch));
}

static void
test_hull (void)
{
  const PlVec2 p[] = { { 0, 0 }, { 2, 0 }, { 1, 1 }, { 2, 2 }, { 0, 2 }, { 1, 0 }, { 0, 0 } };
  PlVec2 h[16];
  g_assert_cmpuint (_pl_convex_hull (p, G_N_ELEMENTS (p), h), ==, 4);
  const PlVec2 line[] = { { 0, 0 }, { 1, 1 }, { 2, 2 } };
  g_assert_cmpuint (_pl_convex_hull (line, 3, h), ==, 2);
  const PlVec2 dot[] = { { 3, 3 }, { 3, 3 } };
  g_assert_cmpuint (_pl_convex_hull (dot, 2, h), ==, 1);
}

static PlPvs *
compute (const PlScene *s)
{
  g_autoptr (GError) error = NULL;
  PlPvs *pvs = pl_pvs_compute (s, NULL, NULL, NULL, &error);
  g_assert_no_error (error);
  g_assert_nonnull (pvs);
  return pvs;
}

static void
test_corridor_aligned (void)
{
  const double door_y[4] = { 1.5, 1.5, 1.5, 1.5 };
  g_autoptr (PlScene) s = rooms_row_new (5, door_y, NULL, pl_vec2 (0, 0));
  g_autoptr (PlPvs) pvs = compute (s);
  for (guint a = 0; a < 5; a++)
    {
      g_assert_cmpuint (pl_bitset_count (pl_pvs_cells (pvs, a)), ==, 5);
      g_assert_cmpuint (pl_bitset_count (pl_pvs_objects (pvs, a)), ==, 5);
    }
  g_assert_false (pl_pvs_is_stale (pvs, s));
  g_assert_cmpuint (pl_pvs_memory_bytes (pvs), >=, 5 * 2 * sizeof (guint64));
}

static void
test_corridor_offset (void)
{
  const double door_y[4] = { 0.2, 2.9, 0.2, 2.9 };
  g_autoptr (PlScene) s = rooms_row_new (5, door_y, NULL, pl_vec2 (0, 0));
  g_autoptr (PlPvs) pvs = compute (s);
  const PlBitset *c0 = pl_pvs_cells (pvs, 0), *o0 = pl_pvs_objects (pvs, 0);
  g_assert_true (pl_bitset_get (c0, 0) && pl_bitset_get (c0, 1) && pl_bitset_get (c0, 2));
  /* No line goes up through door 2 and back down through door 3. */
  g_assert_false (pl_bitset_get (c0, 3));
  g_assert_false (pl_bitset_get (c0, 4));
  g_assert_true (pl_bitset_get (o0, 0) && pl_bitset_get (o0, 1));
  g_assert_false (pl_bitset_get (o0, 3));
  g_assert_false (pl_bitset_get (o0, 4));
  /* Symmetric: room 4 does not see room 1. */
  g_assert_false (pl_bitset_get (pl_pvs_cells (pvs, 4), 1));
  g_assert_true (pl_bitset_get (pl_pvs_cells (pvs, 4), 2));
}

static void
test_closed_door (void)
{
  const double door_y[3] = { 1.5, 1.5, 1.5 };
  const gboolean open[3] = { TRUE, FALSE, TRUE };
  g_autoptr (PlScene) s = rooms_row_new (4, door_y, open, pl_vec2 (0, 0));
  g_autoptr (PlPvs) pvs = compute (s);
  g_assert_cmpuint (pl_bitset_count (pl_pvs_cells (pvs, 0)), ==, 2);
  g_assert_false (pl_bitset_get (pl_pvs_objects (pvs, 0), 2));
  g_assert_cmpuint (pl_bitset_count (pl_pvs_cells (pvs, 3)), ==, 2);

  /* Opening the door makes the PVS stale; recomputing sees through. */
  guint opening = (guint) s->portals.v[1].opening;
  g_assert_true (pl_scene_set_door_open (s, opening, TRUE));
  g_assert_true (pl_pvs_is_stale (pvs, s));
  g_autoptr (PlPvs) again = compute (s);
  g_assert_false (pl_pvs_is_stale (again, s));
  g_assert_cmpuint (pl_bitset_count (pl_pvs_cells (again, 0)), ==, 4);
  g_assert_cmpuint (pl_pvs_revision (again), ==, s->revision);
}

static void
on_progress (double fraction, gpointer data)
{
  double *last = data;
  g_assert_cmpfloat (fraction, >=, *last);
  *last = fraction;
}

static void
test_progress_cancel (void)
{
  const double door_y[2] = { 1.5, 1.5 };
  g_autoptr (PlScene) s = rooms_row_new (3, door_y, NULL, pl_vec2 (0, 0));
  double last = 0;
  g_autoptr (PlPvs) pvs = pl_pvs_compute (s, on_progress, &last, NULL, NULL);
  g_assert_nonnull (pvs);
  g_assert_cmpfloat (last, ==, 1.0);
  g_autoptr (GCancellable) cancel = g_cancellable_new ();
  g_cancellable_cancel (cancel);
  g_autoptr (GError) error = NULL;
  PlPvs *none = pl_pvs_compute (s, NULL, NULL, cancel, &error);
  g_assert_null (none);
  g_assert_error (error, G_IO_ERROR, G_IO_ERROR_CANCELLED);
}

static void
test_stair (void)
{
  /* scene-sample.h: the stairwell (cell 3) is closed off from the corridor
   * by a door, and joined to the landing (cell 4) upstairs, whose door opens
   * on the lab (cell 5). */
  g_autoptr (PlScene) s = sample_scene_new (NULL);
  g_autoptr (PlPvs) pvs = compute (s);
  const PlBitset *c3 = pl_pvs_cells (pvs, 3);
  g_assert_true (pl_bitset_get (c3, 4));
  g_assert_true (pl_bitset_get (c3, 5));
  g_assert_false (pl_bitset_get (c3, 1));
  /* ... and back down from the lab. */
  g_assert_true (pl_bitset_get (pl_pvs_cells (pvs, 5), 3));
  /* The office sees the corridor and the hall, not the stairwell behind the closed door. */
  const PlBitset *c0 = pl_pvs_cells (pvs, 0);
  g_assert_true (pl_bitset_get (c0, 1));
  g_assert_false (pl_bitset_get (c0, 3));
  g_assert_false (pl_bitset_get (c0, 5));
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/pvs/stab/table", test_stab_table);
  g_test_add_func ("/pvs/stab/polygon", test_stab_polygon);
  g_test_add_func ("/pvs/stab/hull", test_hull);
  g_test_add_func ("/pvs/corridor/aligned", test_corridor_aligned);
  g_test_add_func ("/pvs/corridor/offset", test_corridor_offset);
  g_test_add_func ("/pvs/closed-door", test_closed_door);
  g_test_add_func ("/pvs/progress-cancel", test_progress_cancel);
  g_test_add_func ("/pvs/stair", test_stair);
  return g_test_run ();
}
