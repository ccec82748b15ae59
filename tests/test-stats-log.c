/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-stats-log: per-frame records, the ring, and the CSV. */
#define G_LOG_DOMAIN "test-stats-log"
#include "config.h"

#include <locale.h>
#include <math.h>
#include <string.h>
#include <glib/gstdio.h>

#include "pl-stats-log.h"

static PlStatsRecord
make_record (guint i)
{
  PlStatsRecord r = { 0 };
  r.frame = i;
  r.tour_frame = (gint) i - 1;
  r.time_s = i / 60.0;
  r.eye = pl_vec3 (1.5 + i, -2.25, 1.6);
  r.yaw = G_PI / 2;
  r.storey = i % 2;
  r.method = PL_CULL_DV_OBJECT;
  r.interval_ms = 16.5;
  r.cpu_ns = 1500 + i;
  r.total_triangles = 1000;
  r.dv_method = PL_CULL_DV_POLYGON;
  r.dv = (PlCullStats) { 3, 7, 20, 5, 400, 120, 250 + i, 4200 };
  r.pvs = (PlCullStats) { 9, 0, 30, 12, 0, 0, 600, 1800 };
  r.pvs_state = i % 3 == 0 ? PL_STATS_PVS_NONE : i % 3 == 1 ? PL_STATS_PVS_CURRENT : PL_STATS_PVS_STALE;
  return r;
}

static void
test_percent (void)
{
  const struct { guint drawn, total; double pct; } cases[] = {
    { 0, 100, 100 }, { 100, 100, 0 }, { 1, 1000, 99.9 }, { 50, 200, 75 }, { 5, 0, 0 }, { 300, 200, 0 },
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      PlCullStats s = { .triangles_drawn = cases[i].drawn };
      g_assert_cmpfloat_with_epsilon (pl_stats_culled_percent (&s, cases[i].total), cases[i].pct, 1e-9);
    }
}

/* A bounded log keeps the newest `capacity` records, oldest first. */
static void
test_ring (void)
{
  const struct { guint capacity, appended; } cases[] = { { 5, 3 }, { 5, 5 }, { 5, 12 }, { 1, 4 }, { 0, 300 } };
  for (guint c = 0; c < G_N_ELEMENTS (cases); c++)
    {
      g_autoptr (PlStatsLog) log = pl_stats_log_new (cases[c].capacity);
      g_assert_null (pl_stats_log_last (log));
      for (guint i = 0; i < cases[c].appended; i++)
        {
          PlStatsRecord r = make_record (i);
          pl_stats_log_append (log, &r);
        }
      guint kept = cases[c].capacity ? MIN (cases[c].capacity, cases[c].appended) : cases[c].appended;
      g_assert_cmpuint (pl_stats_log_length (log), ==, kept);
      for (guint i = 0; i < kept; i++)
        g_assert_cmpuint (pl_stats_log_get (log, i)->frame, ==, cases[c].appended - kept + i);
      g_assert_cmpuint (pl_stats_log_last (log)->frame, ==, cases[c].appended - 1);
      pl_stats_log_clear (log);
      g_assert_cmpuint (pl_stats_log_length (log), ==, 0);
      PlStatsRecord r = make_record (77);
      pl_stats_log_append (log, &r);
      g_assert_cmpuint (pl_stats_log_get (log, 0)->frame, ==, 77);
    }
}

static guint
column (char **names, const char *name)
{
  for (guint i = 0; names[i]; i++)
    if (strcmp (names[i], name) == 0)
      return i;
  g_error ("no column %s", name);
  return 0;
}

/* The CSV has the header, one line per record with as many fields, and the
 * values read back. Numbers stay C-locale under a comma-decimal locale. */
static void
test_csv (void)
{
  /* A locale with a decimal comma, when the machine has one. */
  const char *old = setlocale (LC_NUMERIC, NULL);
  g_autofree char *saved = g_strdup (old);
  setlocale (LC_NUMERIC, "de_DE.UTF-8");

  g_autoptr (PlStatsLog) log = pl_stats_log_new (0);
  for (guint i = 0; i < 4; i++)
    {
      PlStatsRecord r = make_record (i);
      pl_stats_log_append (log, &r);
    }
  gsize len;
  g_autofree char *csv = pl_stats_log_to_csv (log, &len);
  setlocale (LC_NUMERIC, saved);
  g_assert_cmpuint (strlen (csv), ==, len);
  g_assert_true (g_str_has_suffix (csv, "\n"));

  g_auto (GStrv) lines = g_strsplit (csv, "\n", -1);
  g_assert_cmpuint (g_strv_length (lines), ==, 1 + 4 + 1);   /* the last is the empty tail */
  g_assert_cmpstr (lines[0], ==, pl_stats_log_csv_header ());
  g_auto (GStrv) names = g_strsplit (lines[0], ",", -1);
  guint n = g_strv_length (names);
  for (guint i = 1; i <= 4; i++)
    {
      g_auto (GStrv) f = g_strsplit (lines[i], ",", -1);
      g_assert_cmpuint (g_strv_length (f), ==, n);
      PlStatsRecord r = make_record (i - 1);
      g_assert_cmpuint (g_ascii_strtoull (f[column (names, "frame")], NULL, 10), ==, r.frame);
      g_assert_cmpint (g_ascii_strtoll (f[column (names, "tour_frame")], NULL, 10), ==, r.tour_frame);
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "eye_x")], NULL), r.eye.x, 1e-4);
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "eye_y")], NULL), -2.25, 1e-4);
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "yaw_deg")], NULL), 90, 1e-3);
      g_assert_cmpstr (f[column (names, "method")], ==, "dv-object");
      g_assert_cmpstr (f[column (names, "dv_method")], ==, "dv-polygon");
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "cpu_us")], NULL), r.cpu_ns / 1e3, 1e-3);
      g_assert_cmpuint (g_ascii_strtoull (f[column (names, "dv_triangles_drawn")], NULL, 10), ==, 250 + i - 1);
      g_assert_cmpuint (g_ascii_strtoull (f[column (names, "dv_portals_tested")], NULL, 10), ==, 7);
      g_assert_cmpuint (g_ascii_strtoull (f[column (names, "pvs_objects_drawn")], NULL, 10), ==, 12);
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "pvs_culled_pct")], NULL), 40, 1e-4);
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "dv_cull_us")], NULL), 4.2, 1e-3);
      g_assert_cmpfloat_with_epsilon (g_ascii_strtod (f[column (names, "pvs_cull_us")], NULL), 1.8, 1e-3);
      const char *states[] = { "none", "current", "stale" };
      g_assert_cmpstr (f[column (names, "pvs_state")], ==, states[(i - 1) % 3]);
      /* No locale comma leaked into a number. */
      g_assert_null (strchr (f[column (names, "time_s")], ' '));
    }
}

static void
test_save (void)
{
  g_autoptr (PlStatsLog) log = pl_stats_log_new (10);
  PlStatsRecord r = make_record (3);
  pl_stats_log_append (log, &r);
  g_autofree char *dir = g_dir_make_tmp ("pl-stats-XXXXXX", NULL);
  g_assert_nonnull (dir);
  g_autofree char *path = g_build_filename (dir, "tour.csv", NULL);
  g_autoptr (GError) error = NULL;
  g_assert_true (pl_stats_log_save_csv (log, path, &error));
  g_assert_no_error (error);
  g_autofree char *back = NULL;
  g_assert_true (g_file_get_contents (path, &back, NULL, NULL));
  g_autofree char *csv = pl_stats_log_to_csv (log, NULL);
  g_assert_cmpstr (back, ==, csv);
  g_unlink (path);

  /* A directory that does not exist fails with an error, not a crash. */
  g_autofree char *bad = g_build_filename (dir, "missing", "tour.csv", NULL);
  g_assert_false (pl_stats_log_save_csv (log, bad, &error));
  g_assert_nonnull (error);
  g_rmdir (dir);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/stats-log/culled-percent", test_percent);
  g_test_add_func ("/stats-log/ring", test_ring);
  g_test_add_func ("/stats-log/csv", test_csv);
  g_test_add_func ("/stats-log/save", test_save);
  return g_test_run ();
}
