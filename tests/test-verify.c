/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-verify: `portolan-tool verify` run as a program. With --pixel the
 * views take the shape of the ID buffer (--size), so the cullers' frustum
 * is the one the pixels are judged in: a tall picture looking down reaches
 * the vertical (the plan wedge is the whole plane, VFC culls nothing), a
 * wide one does not. The 2D judge keeps its documented aspect 1.25. Zero
 * false negatives throughout. Nothing is timed. The path of portolan-tool
 * is the first argument (tests/meson.build). */
#define G_LOG_DOMAIN "test-verify"
#include "config.h"

#include <math.h>
#include <glib/gstdio.h>

#include "tool-run.h"

static const char *const cullers[] = { "none", "vfc-box", "vfc-circle", "pvs+vfc", "dv-object", "dv-polygon" };

/* Four frames turning on the spot at the tour's start, looking 0.5 rad
 * down: with the horizontal fov of 60°, the frustum's bottom corners reach
 * the vertical when width / height <= tan 30° tan 0.5, about 0.32
 * (pl-wedge.c), and stay well clear of it at 1.25. */
static const char tilted_path[] =
  "{\n  \"format\": \"portolan-path\",\n  \"version\": 1,\n  \"name\": \"tilted\",\n"
  "  \"fov\": 1.0471975511965976,\n  \"frames\": 4,\n  \"keys\": [\n"
  "    {\"t\": 0, \"eye\": [1.5, 6.625, 1.6], \"yaw\": 0, \"pitch\": -0.5},\n"
  "    {\"t\": 1, \"eye\": [1.5, 6.625, 1.6], \"yaw\": 1.5, \"pitch\": -0.5}\n  ]\n}\n";

/* Runs verify with `extra` arguments (NULL-terminated) on the department;
 * asserts exit 0 (no false negative) and returns the parsed JSON. */
static cJSON *
verify_json (const char *const *extra)
{
  g_autofree char *scene = tool_run_resource ("scenes", "department.json");
  g_autoptr (GPtrArray) args = g_ptr_array_new ();
  g_ptr_array_add (args, (gpointer) "verify");
  g_ptr_array_add (args, scene);
  for (guint i = 0; extra[i]; i++)
    g_ptr_array_add (args, (gpointer) extra[i]);
  g_ptr_array_add (args, (gpointer) "--json");
  g_ptr_array_add (args, NULL);
  g_autofree char *out = NULL, *err = NULL;
  int status = tool_run ((const char *const *) args->pdata, &out, &err);
  if (status != 0)
    g_test_message ("verify printed: %s", err);
  g_assert_cmpint (status, ==, 0);
  cJSON *o = cJSON_Parse (out);
  g_assert_nonnull (o);
  const cJSON *ms = cJSON_GetObjectItem (o, "methods");
  for (guint m = 0; m < G_N_ELEMENTS (cullers); m++)
    g_assert_cmpfloat (tool_run_number (cJSON_GetObjectItem (ms, cullers[m]), "false_negatives"), ==, 0);
  return o;
}

static double
drawn_triangles (const cJSON *o, const char *method)
{
  return tool_run_number (cJSON_GetObjectItem (cJSON_GetObjectItem (o, "methods"), method), "triangles_drawn_mean");
}

/* The views have the aspect of --size, and the frustum culls accordingly. */
static void
test_pixel_aspect (void)
{
  TOOL_RUN_REQUIRE_EGL ();
  g_autoptr (GError) error = NULL;
  g_autofree char *dir = g_dir_make_tmp ("pl-verify-XXXXXX", &error);
  g_assert_no_error (error);
  g_autofree char *path = g_build_filename (dir, "tilted.json", NULL);
  g_assert_true (g_file_set_contents (path, tilted_path, -1, &error));

  const struct { const char *size; double aspect; gboolean culls; } cases[] = {
    { "16x64", 0.25, FALSE },     /* tall: the frustum reaches the vertical */
    { "64x16", 4.0, TRUE },       /* wide: the wedge is narrow */
    { "320x256", 1.25, TRUE },    /* the default shape */
  };
  for (guint i = 0; i < G_N_ELEMENTS (cases); i++)
    {
      const char *extra[] = { "--pixel", "--path", path, "--size", cases[i].size, NULL };
      cJSON *o = verify_json (extra);
      double none = drawn_triangles (o, "none"), box = drawn_triangles (o, "vfc-box");
      g_test_message ("%s: vfc-box draws %.0f of %.0f triangles", cases[i].size, box, none);
      g_assert_cmpfloat (none, >, 1000);
      if (cases[i].culls)
        g_assert_cmpfloat (box, <, 0.75 * none);
      else
        g_assert_cmpfloat (box, ==, none);
      g_assert_cmpfloat_with_epsilon (tool_run_number (o, "aspect"), cases[i].aspect, 1e-12);
      cJSON_Delete (o);
    }
  /* Random views take the shape too. */
  const char *random[] = { "--pixel", "--views", "3", "--size", "90x30", NULL };
  cJSON *o = verify_json (random);
  g_assert_cmpfloat_with_epsilon (tool_run_number (o, "aspect"), 3.0, 1e-12);
  cJSON_Delete (o);
  g_unlink (path);
  g_rmdir (dir);
}

/* The exact 2D judge has no picture: its views keep aspect 1.25. */
static void
test_2d_aspect (void)
{
  const char *extra[] = { "--views", "5", NULL };
  cJSON *o = verify_json (extra);
  g_assert_cmpfloat (tool_run_number (o, "aspect"), ==, 1.25);
  g_assert_cmpstr (cJSON_GetStringValue (cJSON_GetObjectItem (o, "judge")), ==, "2d");
  cJSON_Delete (o);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  tool_run_init (argc, argv, "test-verify");
  g_test_add_func ("/verify/pixel/aspect", test_pixel_aspect);
  g_test_add_func ("/verify/2d/aspect", test_2d_aspect);
  return g_test_run ();
}
