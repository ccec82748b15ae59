/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool verify SCENE: every culler against the truth, on random views
 * or along a path. False negatives (visible but culled) must be zero; the
 * excess (drawn / visible) says how tight each culler is; DV must never draw
 * an object that PVS+VFC culls (containment).
 *
 * The truth is a "judge". Today there is one, the exact 2D reference
 * (pl-reference.h). The pixel reference of the renderer plugs in as a second
 * judge: a VerifyJudge whose run() fills the same PlReferenceResult from an
 * ID-buffer render (see `judges` and --pixel below). */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "tool-common.h"
#include "pl-cull.h"
#include "pl-model.h"
#include "pl-pvs.h"
#include "pl-reference.h"
#include "pl-scene-io.h"

typedef struct {
  const char *name;
  /* Fills `truth` for `view`; `self` is the judge's state from new(). */
  gpointer (*new)  (const PlScene *scene, const PlModel *model, GError **error);
  void     (*run)  (gpointer self, const PlView *view, PlReferenceResult *truth);
  void     (*free) (gpointer self);
  /* The width / height of the picture the judge looks at, which every view
   * is given so that the cullers' frustum is the one judged; NULL keeps
   * the views' own aspect (pl-reference.h: 1.25). */
  double   (*aspect) (void);
} VerifyJudge;

static gpointer
judge_2d_new (const PlScene *scene, const PlModel *model, GError **error)
{
  return pl_reference_new (scene, model);
}

static void
judge_2d_run (gpointer self, const PlView *view, PlReferenceResult *truth)
{
  pl_reference_run (self, view, truth);
}

static void
judge_2d_free (gpointer self)
{
  pl_reference_free (self);
}

static const VerifyJudge judge_2d = { "2d", judge_2d_new, judge_2d_run, judge_2d_free, NULL };

#ifdef PL_HAVE_RENDER
/* ---- the pixel judge (core/render): what the GPU shows ----
 * An ID-buffer render of the whole model at --size (headless EGL), read
 * back and written into the same PlReferenceResult, so the one checker
 * below judges every culler against the pixels. */
#include <stdlib.h>
#include "pl-id-pass.h"

static guint pixel_width = 320, pixel_height = 256;

static gpointer
judge_pixel_new (const PlScene *scene, const PlModel *model, GError **error)
{
  return pl_pixel_reference_new (scene, model, pixel_width, pixel_height, error);
}

static void
judge_pixel_run (gpointer self, const PlView *view, PlReferenceResult *truth)
{
  g_autoptr (GError) error = NULL;
  const PlIdResult *ids = pl_pixel_reference_run (self, view, &error);
  if (ids == NULL)
    {
      /* An empty truth would pass every culler: stop instead. */
      g_printerr ("portolan-tool verify: pixel reference failed: %s\n", error->message);
      exit (1);
    }
  pl_id_result_to_reference (ids, truth);
}

static void
judge_pixel_free (gpointer self)
{
  pl_pixel_reference_free (self);
}

/* The ID buffer is --size: views of its shape, not the 2D judge's 1.25. */
static double
judge_pixel_aspect (void)
{
  return (double) pixel_width / pixel_height;
}

static const VerifyJudge judge_pixel = { "pixel", judge_pixel_new, judge_pixel_run, judge_pixel_free,
                                         judge_pixel_aspect };

#endif

typedef struct {
  guint64 fn_objects, fn_triangles;
  guint   views_with_fn;
  double  excess_objects, excess_triangles;   /* sums over views with something visible */
  guint   excess_views_objects, excess_views_triangles;
  double  drawn_objects, drawn_triangles, cull_ns;
  gint    example_view, example_object, example_triangle;
} MethodAcc;

typedef struct {
  guint   views;
  double  aspect;                             /* of the views judged */
  double  visible_objects, visible_triangles, judge_ns;
  guint   containment_views;
  guint64 containment_objects;
  gint    containment_example;
  MethodAcc m[PL_CULL_N_METHODS];
} VerifyAcc;

static void
verify_view (PlCuller *culler, PlReference *checker, const VerifyJudge *judge, gpointer judge_self,
             const PlView *view, guint index, PlVisibleSet *sets, PlReferenceResult *truth, VerifyAcc *acc)
{
  guint64 t0 = tool_now_ns ();
  judge->run (judge_self, view, truth);
  acc->judge_ns += tool_now_ns () - t0;
  acc->views++;
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    {
      MethodAcc *a = &acc->m[m];
      pl_culler_run (culler, m, view, &sets[m], NULL);
      PlReferenceCheck ck;
      pl_reference_check (checker, truth, &sets[m], &ck);
      if (m == 0)
        {
          acc->visible_objects += ck.visible_objects;
          acc->visible_triangles += ck.visible_triangles;
        }
      a->fn_objects += ck.fn_objects;
      a->fn_triangles += ck.fn_triangles;
      if ((ck.fn_objects || ck.fn_triangles) && a->views_with_fn++ == 0)
        {
          a->example_view = (gint) index;
          a->example_object = ck.first_fn_object;
          a->example_triangle = ck.first_fn_triangle;
        }
      if (ck.visible_objects > 0)
        {
          a->excess_objects += (double) ck.drawn_objects / ck.visible_objects;
          a->excess_views_objects++;
        }
      if (ck.visible_triangles > 0)
        {
          a->excess_triangles += (double) ck.drawn_triangles / ck.visible_triangles;
          a->excess_views_triangles++;
        }
      a->drawn_objects += ck.drawn_objects;
      a->drawn_triangles += ck.drawn_triangles;
      a->cull_ns += sets[m].stats.ns;
    }
  /* Containment: every object DV draws, PVS+VFC draws too. The checker's
   * per-set scratch is refreshed for each set before asking. */
  const PlVisibleSet *pvs = &sets[PL_CULL_PVS_VFC];
  static const PlCullMethod dv[2] = { PL_CULL_DV_OBJECT, PL_CULL_DV_POLYGON };
  gboolean violated = FALSE;
  for (guint k = 0; k < 2; k++)
    {
      PlReferenceCheck ck;
      pl_reference_check (checker, truth, &sets[dv[k]], &ck);
      for (guint o = 0; o < pvs->objects.n_bits; o++)
        if (pl_reference_set_draws_object (checker, &sets[dv[k]], o) && !pl_bitset_get (&pvs->objects, o))
          {
            acc->containment_objects++;
            if (!violated && acc->containment_views == 0)
              acc->containment_example = (gint) index;
            violated = TRUE;
          }
    }
  acc->containment_views += violated;
}

static cJSON *
to_json (const char *scene_path, const char *judge, guint64 seed, const char *path, const VerifyAcc *acc,
         const PlPvs *pvs)
{
  cJSON *o = cJSON_CreateObject ();
  cJSON_AddStringToObject (o, "scene", scene_path);
  cJSON_AddNumberToObject (o, "views", acc->views);
  cJSON_AddStringToObject (o, "judge", judge);
  cJSON_AddNumberToObject (o, "aspect", acc->aspect);
  if (path)
    cJSON_AddStringToObject (o, "path", path);
  else
    cJSON_AddNumberToObject (o, "seed", (double) seed);
  cJSON *ms = cJSON_AddObjectToObject (o, "methods");
  double n = MAX (acc->views, 1u);
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    {
      const MethodAcc *a = &acc->m[m];
      cJSON *j = cJSON_AddObjectToObject (ms, pl_cull_method_name (m));
      cJSON_AddNumberToObject (j, "false_negatives", (double) (a->fn_objects + a->fn_triangles));
      cJSON_AddNumberToObject (j, "false_negative_objects", (double) a->fn_objects);
      cJSON_AddNumberToObject (j, "false_negative_triangles", (double) a->fn_triangles);
      cJSON_AddNumberToObject (j, "views_with_false_negatives", a->views_with_fn);
      cJSON_AddNumberToObject (j, "excess_objects", a->excess_views_objects ? a->excess_objects / a->excess_views_objects : 0);
      cJSON_AddNumberToObject (j, "excess_triangles", a->excess_views_triangles ? a->excess_triangles / a->excess_views_triangles : 0);
      cJSON_AddNumberToObject (j, "objects_drawn_mean", a->drawn_objects / n);
      cJSON_AddNumberToObject (j, "triangles_drawn_mean", a->drawn_triangles / n);
      cJSON_AddNumberToObject (j, "mean_cull_us", a->cull_ns / n / 1000);
      if (a->views_with_fn)
        {
          cJSON_AddNumberToObject (j, "first_false_negative_view", a->example_view);
          cJSON_AddNumberToObject (j, "first_false_negative_object", a->example_object);
          cJSON_AddNumberToObject (j, "first_false_negative_triangle", a->example_triangle);
        }
    }
  cJSON_AddNumberToObject (o, "containment_violations", acc->containment_views);
  cJSON_AddNumberToObject (o, "containment_violation_objects", (double) acc->containment_objects);
  cJSON_AddNumberToObject (o, "visible_objects_mean", acc->visible_objects / n);
  cJSON_AddNumberToObject (o, "visible_triangles_mean", acc->visible_triangles / n);
  cJSON_AddNumberToObject (o, "reference_mean_us", acc->judge_ns / n / 1000);
  cJSON_AddNumberToObject (o, "pvs_compute_ms", pl_pvs_compute_ns (pvs) / 1e6);
  cJSON_AddNumberToObject (o, "pvs_memory_bytes", (double) pl_pvs_memory_bytes (pvs));
  return o;
}

static void
print_table (const char *scene_path, const char *judge, const VerifyAcc *acc, const PlPvs *pvs)
{
  double n = MAX (acc->views, 1u);
  g_print ("%s: %u views, truth: %s (%.1f µs per view)\n", scene_path, acc->views,
           g_str_equal (judge, "pixel") ? "pixel reference (ID buffer)" : "exact 2D reference",
           acc->judge_ns / n / 1000);
  g_print ("visible per view: %.1f objects, %.0f triangles\n\n", acc->visible_objects / n, acc->visible_triangles / n);
  g_print ("%-11s %8s %8s %9s %9s %10s %11s %9s\n", "method", "FN obj", "FN tri", "excess o", "excess t",
           "objects", "triangles", "cull µs");
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    {
      const MethodAcc *a = &acc->m[m];
      g_print ("%-11s %8" G_GUINT64_FORMAT " %8" G_GUINT64_FORMAT " %9.2f %9.2f %10.1f %11.0f %9.2f\n",
               pl_cull_method_name (m), a->fn_objects, a->fn_triangles,
               a->excess_views_objects ? a->excess_objects / a->excess_views_objects : 0,
               a->excess_views_triangles ? a->excess_triangles / a->excess_views_triangles : 0,
               a->drawn_objects / n, a->drawn_triangles / n, a->cull_ns / n / 1000);
      if (a->views_with_fn)
        g_print ("            first false negative: view %d, object %d, triangle %d\n", a->example_view,
                 a->example_object, a->example_triangle);
    }
  g_print ("\ncontainment (DV objects within PVS+VFC objects): %u violating views", acc->containment_views);
  if (acc->containment_views)
    g_print (" (first: view %d)", acc->containment_example);
  g_print ("\nPVS: %.1f ms to compute, %.1f KiB\n", pl_pvs_compute_ns (pvs) / 1e6, pl_pvs_memory_bytes (pvs) / 1024.0);
}

int
tool_verify (int argc, char **argv)
{
  gint views = 1000;
  gint64 seed = 1;
  gboolean json = FALSE, pixel = FALSE;
  g_autofree char *path_file = NULL;
  g_autofree char *pixel_size = NULL;
  GOptionEntry entries[] = {
    { "views", 0, 0, G_OPTION_ARG_INT, &views, "Number of random views (default 1000)", "N" },
    { "seed", 0, 0, G_OPTION_ARG_INT64, &seed, "Seed of the random views (default 1)", "S" },
    { "path", 0, 0, G_OPTION_ARG_FILENAME, &path_file, "Use every frame of this path instead", "FILE" },
    { "pixel", 0, 0, G_OPTION_ARG_NONE, &pixel, "Judge with the pixel reference (needs the renderer)", NULL },
    { "size", 0, 0, G_OPTION_ARG_STRING, &pixel_size, "Resolution of the pixel reference and shape of the views (default 320x256)", "WxH" },
    { "json", 0, 0, G_OPTION_ARG_NONE, &json, "Print the result as one JSON object", NULL },
    { NULL }
  };
  if (!tool_parse_options ("verify", "SCENE", "Check every culler against the exact reference; exit 1 on any false negative.",
                           entries, &argc, &argv))
    return 2;
  if (argc != 2 || views < 1)
    {
      g_printerr ("portolan-tool verify: expected one SCENE file and --views >= 1 (see --help)\n");
      return 2;
    }
  const VerifyJudge *judge = &judge_2d;
  if (pixel)
    {
#ifdef PL_HAVE_RENDER
      if (pixel_size != NULL && !tool_parse_size (pixel_size, &pixel_width, &pixel_height))
        {
          g_printerr ("portolan-tool verify: --size expects WxH, for example 640x512\n");
          return 2;
        }
      judge = &judge_pixel;
#else
      g_printerr ("portolan-tool verify: --pixel needs the renderer, which this build does not have\n");
      return 2;
#endif
    }
  else if (pixel_size != NULL)
    {
      g_printerr ("portolan-tool verify: --size only applies with --pixel\n");
      return 2;
    }
  g_autoptr (PlScene) scene = tool_load_scene (argv[1]);
  if (scene == NULL)
    return 1;
  if (scene->cells.n == 0)
    {
      g_printerr ("portolan-tool verify: %s has no cells\n", argv[1]);
      return 1;
    }
  g_autoptr (PlPath) path = NULL;
  if (path_file)
    {
      g_autoptr (GError) error = NULL;
      path = pl_path_load (path_file, &error);
      if (path == NULL)
        {
          g_printerr ("%s\n", error->message);
          return 1;
        }
      views = (gint) path->frames;
    }
  g_autoptr (PlModel) model = pl_model_build (scene);
  g_autoptr (GError) error = NULL;
  g_autoptr (PlPvs) pvs = pl_pvs_compute (scene, NULL, NULL, NULL, &error);
  g_autoptr (PlCuller) culler = pl_culler_new (scene, model);
  pl_culler_set_pvs (culler, pvs);
  g_autoptr (PlReference) checker = pl_reference_new (scene, model);
  gpointer judge_self = judge->new (scene, model, &error);
  if (judge_self == NULL)
    {
      g_printerr ("portolan-tool verify: %s\n", error ? error->message : "judge unavailable");
      return 1;
    }

  PlVisibleSet sets[PL_CULL_N_METHODS];
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    pl_visible_set_init (&sets[m], scene);
  PlReferenceResult truth;
  pl_reference_result_init (&truth, scene, model);
  VerifyAcc acc = { 0 };
  GRand *rand = g_rand_new_with_seed ((guint32) seed);
  for (gint i = 0; i < views; i++)
    {
      PlView view;
      if (path)
        pl_reference_path_view (scene, path, (guint) i, &view);
      else
        pl_reference_random_view (scene, rand, &view);
      if (judge->aspect != NULL)
        view.aspect = judge->aspect ();
      acc.aspect = view.aspect;
      verify_view (culler, checker, judge, judge_self, &view, (guint) i, sets, &truth, &acc);
    }
  g_rand_free (rand);

  if (json)
    tool_print_json (to_json (argv[1], judge->name, (guint64) seed, path_file, &acc, pvs));
  else
    print_table (argv[1], judge->name, &acc, pvs);

  gboolean fn = FALSE;
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    fn = fn || acc.m[m].views_with_fn > 0;
  pl_reference_result_clear (&truth);
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    pl_visible_set_clear (&sets[m]);
  judge->free (judge_self);
  return fn ? 1 : 0;
}
