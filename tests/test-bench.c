/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-bench"
#include "config.h"

#include <string.h>
#include <glib/gstdio.h>
#include <cjson/cJSON.h>

#include "tool-run.h"
#include "test-util.h"

/* `portolan-tool bench` with rendering, run as a program on a few frames at
 * a tiny size: the JSON carries every documented key, the pixel reference
 * finds no false negative for any culler, the oracle draws exactly what is
 * visible, the CSV and the charts are written, progress on a non-terminal
 * is plain text, and bad arguments are usage errors. Nothing here is timed:
 * only the presence and the consistency of the figures is checked. The path
 * of portolan-tool is the first argument (tests/meson.build). */

static const char *const methods[] = { "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon", "oracle" };

static void
test_json (void)
{
  TOOL_RUN_REQUIRE_EGL ();
  g_autofree char *scene = tool_run_resource ("scenes", "department.json");
  g_autofree char *path = tool_run_resource ("paths", "department-tour.json");
  const char *args[] = { "bench", scene, "--path", path, "--frames", "5", "--size", "64x48", "--truth", "--json", NULL };
  g_autofree char *out = NULL, *err = NULL;
  int status = tool_run (args, &out, &err);
  g_assert_cmpint (status, ==, 0);   /* 1 would mean a false negative */
  cJSON *o = cJSON_Parse (out);
  g_assert_nonnull (o);
  g_assert_cmpfloat (tool_run_number (o, "frames"), ==, 5);
  g_assert_cmpfloat (tool_run_number (o, "width"), ==, 64);
  g_assert_cmpfloat (tool_run_number (o, "height"), ==, 48);
  double total = tool_run_number (o, "triangles_total");
  g_assert_cmpfloat (total, >, 1000);
  tool_run_number (o, "pvs_compute_ms");
  tool_run_number (o, "pvs_memory_bytes");
  g_assert_true (cJSON_IsString (cJSON_GetObjectItem (o, "gl_renderer")));
  const cJSON *ms = cJSON_GetObjectItem (o, "methods");
  static const char *const keys[] = {
    "median_cull_us", "mean_cull_us", "objects_drawn_mean", "triangles_drawn_mean", "triangles_culled_pct",
    "cells_visited_mean", "mean_fps", "median_fps", "mean_frame_ms", "median_frame_ms", "median_render_ms",
    "cpu_share", "speedup_vs_none", "frame_time_vs_oracle", "false_negatives", "false_negative_triangles",
    "false_negative_objects", "excess_objects", "excess_triangles",
  };
  for (guint m = 0; m < G_N_ELEMENTS (methods); m++)
    {
      const cJSON *j = cJSON_GetObjectItemCaseSensitive (ms, methods[m]);
      g_assert_nonnull (j);
      for (guint k = 0; k < G_N_ELEMENTS (keys); k++)
        tool_run_number (j, keys[k]);
      g_assert_cmpfloat (tool_run_number (j, "false_negatives"), ==, 0);
      /* Conservative cullers draw at least what is visible. */
      g_assert_cmpfloat (tool_run_number (j, "excess_triangles"), >=, 1);
      g_assert_cmpfloat (tool_run_number (j, "excess_objects"), >=, 1);
    }
  const cJSON *none = cJSON_GetObjectItem (ms, "none"), *oracle = cJSON_GetObjectItem (ms, "oracle");
  const cJSON *dvp = cJSON_GetObjectItem (ms, "dv-polygon");
  g_assert_cmpfloat (tool_run_number (none, "triangles_drawn_mean"), ==, total);
  g_assert_cmpfloat (tool_run_number (none, "triangles_culled_pct"), ==, 0);
  g_assert_cmpfloat (tool_run_number (none, "speedup_vs_none"), ==, 1);
  g_assert_cmpfloat (tool_run_number (oracle, "frame_time_vs_oracle"), ==, 1);
  /* The oracle draws exactly the visible triangles, at no culling cost. */
  g_assert_cmpfloat (tool_run_number (oracle, "excess_triangles"), ==, 1);
  g_assert_cmpfloat (tool_run_number (oracle, "excess_objects"), ==, 1);
  g_assert_cmpfloat (tool_run_number (oracle, "median_cull_us"), ==, 0);
  g_assert_cmpfloat (tool_run_number (oracle, "triangles_drawn_mean"), <=, tool_run_number (dvp, "triangles_drawn_mean"));
  g_assert_cmpfloat (tool_run_number (oracle, "triangles_drawn_mean"), >, 0);
  const cJSON *claims = cJSON_GetObjectItem (o, "claims");
  g_assert_cmpfloat (tool_run_number (claims, "false_negatives"), ==, 0);
  tool_run_number (claims, "best_dv_speedup_vs_none");
  tool_run_number (claims, "best_dv_frame_time_vs_oracle");
  /* Progress went to stderr, plain: stderr is a pipe, not a terminal. */
  g_assert_nonnull (strstr (err, "bench: tours, 7 methods taking turns: done in "));
  g_assert_null (strchr (err, '\033'));
  cJSON_Delete (o);
}

static void
test_csv_and_charts (void)
{
  TOOL_RUN_REQUIRE_EGL ();
  g_autofree char *scene = tool_run_resource ("scenes", "department.json");
  g_autofree char *path = tool_run_resource ("paths", "department-tour.json");
  g_autoptr (GError) error = NULL;
  g_autofree char *dir = g_dir_make_tmp ("pl-bench-XXXXXX", &error);
  g_assert_no_error (error);
  g_autofree char *csv = g_build_filename (dir, "frames.csv", NULL);
  g_autofree char *charts = g_build_filename (dir, "charts", NULL);
  const char *args[] = { "bench", scene, "--path", path, "--frames", "3", "--size", "48x40",
                         "--methods", "none,vfc-box,vfc-circle,dv-object,dv-polygon,oracle",
                         "--lighting", "sw", "--repeat", "2", "--csv", csv, "--svg", charts, NULL };
  g_autofree char *out = NULL, *err = NULL;
  g_assert_cmpint (tool_run (args, &out, &err), ==, 0);
  /* The human table names every method that ran, and the claims. */
  for (guint m = 0; m < G_N_ELEMENTS (methods); m++)
    if (strcmp (methods[m], "pvs+vfc") != 0)
      g_assert_nonnull (strstr (out, methods[m]));
  g_assert_null (strstr (out, "pvs+vfc"));
  g_assert_nonnull (strstr (out, "software (sw) lighting"));
  g_assert_nonnull (strstr (out, "false negatives against the pixel reference, every culler: 0"));

  g_autofree char *rows = NULL;
  g_assert_true (g_file_get_contents (csv, &rows, NULL, &error));
  g_assert_cmpuint (test_util_count_lines (rows), ==, 1 + 6 * 3);   /* header + 6 methods x 3 frames */
  g_assert_true (g_str_has_prefix (rows, "method,frame,path_frame,"));
  g_assert_nonnull (strstr (rows, "\noracle,2,1408,"));   /* 3 frames spread over 1409: 0, 704, 1408 */

  static const char *const names[] = { "fig7-non-culling", "fig8-culling", "fig10-object-sweep",
                                       "fig11-polygon-sweep", "fig12-sweep-fps", "time-vs-error" };
  for (guint k = 0; k < G_N_ELEMENTS (names); k++)
    for (guint e = 0; e < 2; e++)
      {
        g_autofree char *file = g_strdup_printf ("%s/%s.%s", charts, names[k], e ? "png" : "svg");
        g_autofree char *data = NULL;
        gsize len = 0;
        g_assert_true (g_file_get_contents (file, &data, &len, &error));
        g_assert_cmpuint (len, >, 1000);
        if (e)
          g_assert_cmpmem (data, 4, "\x89PNG", 4);
        else
          g_assert_nonnull (strstr (data, "<svg"));
        g_unlink (file);
      }
  g_assert_nonnull (strstr (out, "Figure 7 (method none, 3 frames)"));
  g_rmdir (charts);
  g_unlink (csv);
  g_rmdir (dir);
}

static void
test_usage_errors (void)
{
  g_autofree char *scene = tool_run_resource ("scenes", "department.json");
  g_autofree char *path = tool_run_resource ("paths", "department-tour.json");
  const char *bad_size[] = { "bench", scene, "--path", path, "--size", "64", NULL };
  const char *bad_method[] = { "bench", scene, "--path", path, "--methods", "dv-object,oracle,nope", NULL };
  const char *bad_lighting[] = { "bench", scene, "--path", path, "--lighting", "gpu", NULL };
  const char *render_only[] = { "bench", scene, "--path", path, "--no-render", "--truth", NULL };
  const char *const *cases[] = { bad_size, bad_method, bad_lighting, render_only };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      g_autofree char *out = NULL, *err = NULL;
      g_assert_cmpint (tool_run (cases[i], &out, &err), ==, 2);
      g_assert_cmpstr (out, ==, "");
      g_assert_nonnull (strstr (err, "portolan-tool bench:"));
    }
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  tool_run_init (argc, argv, "test-bench");
  g_test_add_func ("/bench/render/json", test_json);
  g_test_add_func ("/bench/render/csv-and-charts", test_csv_and_charts);
  g_test_add_func ("/bench/render/usage-errors", test_usage_errors);
  return g_test_run ();
}
