/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool bench: culling benchmarks.
 *
 *   bench SCENE --path FILE --no-render [--methods LIST] [--repeat N] [--json]
 *   bench --scaling [--sizes LIST] [--views N] [--json]
 *   bench SCENE --path FILE [--frames N] [--size WxH] [--methods LIST] [--lighting hw|sw]
 *         [--csv FILE] [--svg DIR] [--truth] [--json]      (rendering: tool-bench-render.c)
 *
 * The tour benchmark runs the path once per method to warm up, then `repeat`
 * times; each frame's cull time is the median over the repeats, and the
 * figures are the median and mean of those over the frames. The per-frame
 * loop (bench_frames) is separate from the output so a rendering pass can be
 * added around the same loop: BenchFrame has room for render figures.
 * The scaling benchmark generates grids of growing size and prints DV's time
 * per frame (random views) beside the PVS precompute time and memory. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tool-common.h"
#include "tool-bench.h"
#include "pl-cull.h"
#include "pl-generate.h"
#include "pl-model.h"
#include "pl-pvs.h"
#include "pl-reference.h"
#include "pl-scene-io.h"

/* One frame of one method. */
typedef struct {
  double   cull_ns;           /* median over the repeats */
  guint    objects_drawn, triangles_drawn, cells_visited;
} BenchFrame;

typedef struct {
  PlCullMethod method;
  BenchFrame  *frames;
  guint        n_frames;
} BenchRun;

typedef struct {
  const PlScene *scene;
  const PlModel *model;
  PlCuller      *culler;
  PlView        *views;
  guint          n_views;
  guint          repeat;
} BenchCtx;

/* The per-frame loop: culls every view of ctx with `method`, once to warm up
 * and then ctx->repeat times, and fills run->frames. */
static void
bench_frames (const BenchCtx *ctx, PlCullMethod method, BenchRun *run)
{
  PlVisibleSet set;
  pl_visible_set_init (&set, ctx->scene);
  run->method = method;
  run->n_frames = ctx->n_views;
  run->frames = g_new0 (BenchFrame, MAX (ctx->n_views, 1u));
  double *times = g_new (double, (gsize) ctx->n_views * ctx->repeat + 1);
  for (guint i = 0; i < ctx->n_views; i++)
    pl_culler_run (ctx->culler, method, &ctx->views[i], &set, NULL);
  for (guint r = 0; r < ctx->repeat; r++)
    for (guint i = 0; i < ctx->n_views; i++)
      {
        pl_culler_run (ctx->culler, method, &ctx->views[i], &set, NULL);
        times[(gsize) i * ctx->repeat + r] = (double) set.stats.ns;
        if (r == 0)
          {
            BenchFrame *f = &run->frames[i];
            f->objects_drawn = set.stats.objects_accepted;
            f->triangles_drawn = set.stats.triangles_drawn;
            f->cells_visited = set.stats.cells_visited;
          }
      }
  for (guint i = 0; i < ctx->n_views; i++)
    run->frames[i].cull_ns = tool_median (times + (gsize) i * ctx->repeat, ctx->repeat);
  g_free (times);
  pl_visible_set_clear (&set);
}

typedef struct {
  double median_us, mean_us, objects_mean, triangles_mean, culled_pct, cells_mean;
} BenchSummary;

static void
summarize (const BenchRun *run, guint total_triangles, BenchSummary *s)
{
  double *t = g_new (double, MAX (run->n_frames, 1u));
  memset (s, 0, sizeof *s);
  for (guint i = 0; i < run->n_frames; i++)
    {
      const BenchFrame *f = &run->frames[i];
      t[i] = f->cull_ns / 1000;
      s->mean_us += t[i];
      s->objects_mean += f->objects_drawn;
      s->triangles_mean += f->triangles_drawn;
      s->cells_mean += f->cells_visited;
      s->culled_pct += total_triangles ? 100.0 * (1.0 - (double) f->triangles_drawn / total_triangles) : 0;
    }
  double n = MAX (run->n_frames, 1u);
  s->mean_us /= n, s->objects_mean /= n, s->triangles_mean /= n, s->cells_mean /= n, s->culled_pct /= n;
  s->median_us = tool_median (t, run->n_frames);
  g_free (t);
}

static gboolean
parse_methods (const char *list, gboolean *use)
{
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    use[m] = list == NULL;
  if (list == NULL)
    return TRUE;
  g_auto (GStrv) names = g_strsplit (list, ",", -1);
  for (guint k = 0; names[k]; k++)
    {
      PlCullMethod m;
      if (!pl_cull_method_from_name (g_strstrip (names[k]), &m))
        {
          g_printerr ("portolan-tool bench: unknown method “%s”\n", names[k]);
          return FALSE;
        }
      use[m] = TRUE;
    }
  return TRUE;
}

static int
bench_tour (const char *scene_file, const char *path_file, const char *methods, guint repeat, gboolean json)
{
  gboolean use[PL_CULL_N_METHODS];
  if (!parse_methods (methods, use))
    return 2;
  g_autoptr (PlScene) scene = tool_load_scene (scene_file);
  if (scene == NULL)
    return 1;
  g_autoptr (GError) error = NULL;
  g_autoptr (PlPath) path = pl_path_load (path_file, &error);
  if (path == NULL)
    {
      g_printerr ("%s\n", error->message);
      return 1;
    }
  g_autoptr (PlModel) model = pl_model_build (scene);
  g_autoptr (PlCuller) culler = pl_culler_new (scene, model);
  g_autoptr (PlPvs) pvs = NULL;
  if (use[PL_CULL_PVS_VFC])
    {
      pvs = pl_pvs_compute (scene, NULL, NULL, NULL, &error);
      pl_culler_set_pvs (culler, pvs);
    }
  BenchCtx ctx = { scene, model, culler, g_new (PlView, MAX (path->frames, 1u)), path->frames, repeat };
  for (guint i = 0; i < path->frames; i++)
    pl_reference_path_view (scene, path, i, &ctx.views[i]);

  guint total = pl_model_n_triangles (model);
  cJSON *o = cJSON_CreateObject (), *ms = NULL;
  cJSON_AddStringToObject (o, "scene", scene_file);
  cJSON_AddStringToObject (o, "path", path_file);
  cJSON_AddNumberToObject (o, "frames", path->frames);
  cJSON_AddNumberToObject (o, "repeat", repeat);
  cJSON_AddNumberToObject (o, "triangles_total", total);
  if (pvs)
    {
      cJSON_AddNumberToObject (o, "pvs_compute_ms", pl_pvs_compute_ns (pvs) / 1e6);
      cJSON_AddNumberToObject (o, "pvs_memory_bytes", (double) pl_pvs_memory_bytes (pvs));
    }
  ms = cJSON_AddObjectToObject (o, "methods");
  if (!json)
    {
      g_print ("%s along %s: %u frames, median of %u runs, %u triangles in the model\n\n", scene_file, path_file,
               path->frames, repeat, total);
      g_print ("%-11s %10s %10s %9s %11s %9s %7s\n", "method", "median µs", "mean µs", "objects", "triangles",
               "culled %", "cells");
    }
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    {
      if (!use[m])
        continue;
      BenchRun run;
      bench_frames (&ctx, m, &run);
      BenchSummary s;
      summarize (&run, total, &s);
      cJSON *j = cJSON_AddObjectToObject (ms, pl_cull_method_name (m));
      cJSON_AddNumberToObject (j, "median_cull_us", s.median_us);
      cJSON_AddNumberToObject (j, "mean_cull_us", s.mean_us);
      cJSON_AddNumberToObject (j, "objects_drawn_mean", s.objects_mean);
      cJSON_AddNumberToObject (j, "triangles_drawn_mean", s.triangles_mean);
      cJSON_AddNumberToObject (j, "triangles_culled_pct", s.culled_pct);
      cJSON_AddNumberToObject (j, "cells_visited_mean", s.cells_mean);
      if (!json)
        g_print ("%-11s %10.2f %10.2f %9.1f %11.0f %9.3f %7.1f\n", pl_cull_method_name (m), s.median_us, s.mean_us,
                 s.objects_mean, s.triangles_mean, s.culled_pct, s.cells_mean);
      g_free (run.frames);
    }
  if (json)
    tool_print_json (o);
  else
    {
      if (pvs)
        g_print ("\nPVS: %.1f ms to compute, %.1f KiB\n", pl_pvs_compute_ns (pvs) / 1e6, pl_pvs_memory_bytes (pvs) / 1024.0);
      g_print ("paper (dynamic visibility): 99.9%% of polygons culled on average\n");
      cJSON_Delete (o);
    }
  g_free (ctx.views);
  return 0;
}

static int
bench_scaling (const char *sizes, guint n_views, gboolean json)
{
  g_auto (GStrv) list = g_strsplit (sizes ? sizes : "100,1000,10000", ",", -1);
  cJSON *o = cJSON_CreateObject ();
  cJSON *rows = cJSON_AddArrayToObject (o, "grids");
  cJSON_AddNumberToObject (o, "views", n_views);
  if (!json)
    g_print ("%7s %8s %9s %11s %11s %11s %12s %12s\n", "cells", "objects", "triangles", "dv-obj µs",
             "dv-poly µs", "pvs+vfc µs", "pvs ms", "pvs KiB");
  for (guint k = 0; list[k]; k++)
    {
      guint cells = (guint) g_ascii_strtoull (list[k], NULL, 10);
      PlGenerateOptions opt = { .preset = "grid", .seed = 1, .cells = cells };
      g_autoptr (GError) error = NULL;
      g_autoptr (PlScene) scene = pl_generate (&opt, NULL, &error);
      if (scene == NULL)
        {
          g_printerr ("portolan-tool bench: grid of %u cells: %s\n", cells, error->message);
          cJSON_Delete (o);
          return 1;
        }
      g_autoptr (PlModel) model = pl_model_build (scene);
      g_autoptr (PlPvs) pvs = pl_pvs_compute (scene, NULL, NULL, NULL, &error);
      g_autoptr (PlCuller) culler = pl_culler_new (scene, model);
      pl_culler_set_pvs (culler, pvs);
      BenchCtx ctx = { scene, model, culler, g_new (PlView, n_views), n_views, 5 };
      GRand *rand = g_rand_new_with_seed (1);
      for (guint i = 0; i < n_views; i++)
        pl_reference_random_view (scene, rand, &ctx.views[i]);
      g_rand_free (rand);
      static const PlCullMethod methods[3] = { PL_CULL_DV_OBJECT, PL_CULL_DV_POLYGON, PL_CULL_PVS_VFC };
      double med[3];
      for (guint m = 0; m < 3; m++)
        {
          BenchRun run;
          BenchSummary s;
          bench_frames (&ctx, methods[m], &run);
          summarize (&run, pl_model_n_triangles (model), &s);
          med[m] = s.median_us;
          g_free (run.frames);
        }
      cJSON *r = cJSON_CreateObject ();
      cJSON_AddNumberToObject (r, "cells", scene->cells.n);
      cJSON_AddNumberToObject (r, "objects", scene->objects.n);
      cJSON_AddNumberToObject (r, "triangles", pl_model_n_triangles (model));
      cJSON_AddNumberToObject (r, "dv_object_median_us", med[0]);
      cJSON_AddNumberToObject (r, "dv_polygon_median_us", med[1]);
      cJSON_AddNumberToObject (r, "pvs_vfc_median_us", med[2]);
      cJSON_AddNumberToObject (r, "pvs_compute_ms", pl_pvs_compute_ns (pvs) / 1e6);
      cJSON_AddNumberToObject (r, "pvs_memory_bytes", (double) pl_pvs_memory_bytes (pvs));
      cJSON_AddItemToArray (rows, r);
      if (!json)
        g_print ("%7u %8u %9u %11.2f %11.2f %11.2f %12.1f %12.1f\n", scene->cells.n, scene->objects.n,
                 pl_model_n_triangles (model), med[0], med[1], med[2], pl_pvs_compute_ns (pvs) / 1e6,
                 pl_pvs_memory_bytes (pvs) / 1024.0);
      g_free (ctx.views);
    }
  if (json)
    tool_print_json (o);
  else
    cJSON_Delete (o);
  return 0;
}

int
tool_bench (int argc, char **argv)
{
  gboolean json = FALSE, no_render = FALSE, scaling = FALSE, truth = FALSE, no_illumination = FALSE;
  gint repeat = 0, views = 500, frames = 0;   /* repeat 0: the mode's default (5 culling, 1 rendering) */
  g_autofree char *path_file = NULL, *methods = NULL, *sizes = NULL;
  g_autofree char *size = NULL, *lighting = NULL, *csv_file = NULL, *svg_dir = NULL;
  GOptionEntry entries[] = {
    { "path", 0, 0, G_OPTION_ARG_FILENAME, &path_file, "Walkthrough path to follow", "FILE" },
    { "no-render", 0, 0, G_OPTION_ARG_NONE, &no_render, "Cull only, draw nothing", NULL },
    { "methods", 0, 0, G_OPTION_ARG_STRING, &methods, "Comma-separated methods (default: all; rendering adds oracle)", "LIST" },
    { "repeat", 0, 0, G_OPTION_ARG_INT, &repeat,
      "Timed runs of the path per method (default 5; rendering: draws per frame, default 1)", "N" },
    { "scaling", 0, 0, G_OPTION_ARG_NONE, &scaling, "DV per frame and PVS cost on growing grids", NULL },
    { "sizes", 0, 0, G_OPTION_ARG_STRING, &sizes, "Grid sizes in cells for --scaling (default 100,1000,10000)", "LIST" },
    { "views", 0, 0, G_OPTION_ARG_INT, &views, "Random views per grid for --scaling (default 500)", "N" },
    { "json", 0, 0, G_OPTION_ARG_NONE, &json, "Print the result as one JSON object", NULL },
    /* rendering (tool-bench-render.c) */
    { "frames", 0, 0, G_OPTION_ARG_INT, &frames, "Render N frames spread over the path (default: every frame)", "N" },
    { "size", 0, 0, G_OPTION_ARG_STRING, &size, "Frame size (default 1280x1024)", "WxH" },
    { "lighting", 0, 0, G_OPTION_ARG_STRING, &lighting, "Shader (hw, default) or software vertex (sw) lighting", "hw|sw" },
    { "csv", 0, 0, G_OPTION_ARG_FILENAME, &csv_file, "Write one row per frame and method", "FILE" },
    { "svg", 0, 0, G_OPTION_ARG_FILENAME, &svg_dir, "Write the charts (SVG and PNG) into DIR", "DIR" },
    { "truth", 0, 0, G_OPTION_ARG_NONE, &truth, "Compare every frame with the pixel reference", NULL },
    { "no-illumination", 0, 0, G_OPTION_ARG_NONE, &no_illumination,
      "Render without the illumination textures (shadow maps, floor reflection)", NULL },
    { NULL }
  };
  if (!tool_parse_options ("bench", "[SCENE]",
                           "Rendering and culling benchmarks along a path, or culling on growing grids (--scaling).",
                           entries, &argc, &argv))
    return 2;
  if (repeat < 0 || views < 1)
    {
      g_printerr ("portolan-tool bench: --repeat and --views must be at least 1\n");
      return 2;
    }
  if (scaling)
    return bench_scaling (sizes, (guint) views, json);
  if (argc != 2 || path_file == NULL)
    {
      g_printerr ("portolan-tool bench: expected SCENE and --path FILE (see --help)\n");
      return 2;
    }
  if (!no_render)
    {
#ifdef PL_HAVE_RENDER
      BenchRenderArgs args = { argv[1], path_file, methods, size, lighting, csv_file, svg_dir, frames,
                               repeat ? repeat : 1, truth, no_illumination, json };
      return tool_bench_render (&args);
#else
      g_printerr ("portolan-tool bench: rendering needs the renderer, which this build does not have; use --no-render\n");
      return 2;
#endif
    }
  if (frames != 0 || size || lighting || csv_file || svg_dir || truth || no_illumination)
    {
      g_printerr ("portolan-tool bench: --frames, --size, --lighting, --csv, --svg, --truth and --no-illumination "
                  "only apply when rendering\n");
      return 2;
    }
  return bench_tour (argv[1], path_file, methods, repeat ? (guint) repeat : 5, json);
}
