/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "test-pixel-tour"
#include "config.h"

#include "render-fixture.h"
#include "pl-id-pass.h"
#include "pl-cull.h"
#include "pl-pvs.h"
#include "pl-scene-io.h"

/* Every culler against what the GPU shows, along the department tour:
 * 60 frames spread over the whole path at 320x256. A false negative is a
 * culling bug; the failure names the frame, the method, the triangle and
 * its owner so it can be reproduced with `portolan-tool verify --pixel`. */

#define W 320
#define H 256
#define FRAMES 60

static const char *
owner_kind (guint8 kind)
{
  return kind == PL_OWNER_CELL ? "cell" : kind == PL_OWNER_DOOR ? "door of opening" : "object";
}

static void
test_tour_no_false_negatives (void)
{
  FIXTURE_REQUIRE_EGL ();
  g_autofree char *scene_file = g_build_filename (PL_SOURCE_DIR, "resources", "scenes", "department.json", NULL);
  g_autofree char *path_file = g_build_filename (PL_SOURCE_DIR, "resources", "paths", "department-tour.json", NULL);
  if (!g_file_test (scene_file, G_FILE_TEST_EXISTS) || !g_file_test (path_file, G_FILE_TEST_EXISTS))
    {
      g_test_skip ("resources/scenes/department.json or resources/paths/department-tour.json is absent");
      return;
    }
  g_autoptr (GError) error = NULL;
  g_autoptr (PlScene) scene = pl_scene_load (scene_file, NULL, &error);
  g_assert_no_error (error);
  g_autoptr (PlPath) path = pl_path_load (path_file, &error);
  g_assert_no_error (error);
  g_autoptr (PlModel) model = pl_model_build (scene);

  PlRenderOptions opt;
  pl_render_options_init (&opt);
  opt.shadow_maps = opt.floor_reflection = FALSE;   /* only ids are drawn here */
  g_autoptr (PlRenderer) renderer = pl_renderer_new (scene, model, &opt, &error);
  g_assert_no_error (error);
  g_autoptr (PlIdPass) pass = pl_id_pass_new (renderer, &error);
  g_assert_no_error (error);
  g_autoptr (PlPvs) pvs = pl_pvs_compute (scene, NULL, NULL, NULL, &error);
  g_assert_no_error (error);
  g_autoptr (PlCuller) culler = pl_culler_new (scene, model);
  pl_culler_set_pvs (culler, pvs);

  PlIdResult truth;
  pl_id_result_init (&truth, model);
  PlVisibleSet set;
  pl_visible_set_init (&set, scene);
  guint failures = 0, checked = 0;
  guint64 visible_sum = 0;
  g_autoptr (GString) report = g_string_new (NULL);

  for (guint f = 0; f < FRAMES; f++)
    {
      guint frame = path->frames > 1 ? f * (path->frames - 1) / (FRAMES - 1) : 0;
      PlView view;
      pl_view_from_path (&view, scene, path, frame, W, H);
      g_assert_true (pl_id_pass_run (pass, &view, W, H, &truth, &error));
      visible_sum += truth.n_triangles;
      for (guint m = 0; m < PL_CULL_N_METHODS; m++)
        {
          pl_culler_run (culler, (PlCullMethod) m, &view, &set, NULL);
          PlIdComparison cmp;
          pl_id_compare (model, &truth, &set, &cmp);
          checked++;
          if (cmp.false_negative_triangles == 0)
            continue;
          failures++;
          const PlTriOwner *o = &model->owners[cmp.first_false_negative];
          g_string_append_printf (report,
                                  "frame %u (eye %.3f %.3f %.3f yaw %.4f pitch %.4f storey %u) %s: "
                                  "%u visible triangles not drawn (%u cells, %u doors, %u objects), "
                                  "first triangle %u of %s %u\n",
                                  frame, view.eye.x, view.eye.y, view.eye.z, view.yaw, view.pitch, view.storey,
                                  pl_cull_method_name ((PlCullMethod) m), cmp.false_negative_triangles,
                                  cmp.false_negative_cells, cmp.false_negative_doors, cmp.false_negative_objects,
                                  cmp.first_false_negative, owner_kind (o->kind), o->index);
        }
    }
  g_test_message ("%u frames x %u methods checked, mean %.0f visible triangles per frame",
                  FRAMES, (guint) PL_CULL_N_METHODS, (double) visible_sum / FRAMES);
  g_assert_cmpuint (checked, ==, FRAMES * PL_CULL_N_METHODS);
  /* Every frame shows something: an empty truth would make the check vacuous. */
  g_assert_cmpuint (visible_sum, >, FRAMES * 10);
  if (failures > 0)
    g_test_fail_printf ("%u culls missed visible triangles:\n%s", failures, report->str);
  pl_visible_set_clear (&set);
  pl_id_result_clear (&truth);
}

int
main (int argc, char **argv)
{
  g_test_init (&argc, &argv, NULL);
  g_test_add_func ("/pixel/tour/no-false-negatives", test_tour_no_false_negatives);
  int ret = g_test_run ();
  pl_egl_context_free (fixture_ctx);
  g_free (fixture_ctx_error);
  return ret;
}
