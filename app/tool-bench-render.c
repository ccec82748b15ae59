/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool bench (rendering): the tour drawn once per method on one
 * headless context, at the requested size.
 *
 * Order of a run, and why:
 *  1. the pixel reference of every frame (ID pass), before anything is
 *     timed: it gives the oracle's set (exactly the visible triangles) and,
 *     with --truth, each culler's false negatives and excess — the truth
 *     costs a full draw per frame and must not sit inside a timed region;
 *  2. warm-up: frames drawn with no culling, because a fresh llvmpipe
 *     process runs 2-3x slower until one large draw has happened
 *     (PLATFORM.md), then a few untimed frames before each method's tour;
 *  3. the tours, every method's whole tour, the methods taking turns frame
 *     by frame (run_tours()): cull (the culler's own time), draw, glFinish.
 *     Each frame is timed whole, so a method's frame rate includes its
 *     culling cost (the oracle has none: its set was computed in step 1);
 *  4. the summary (tool-bench-report.c) and the charts (tool-bench-charts.c). */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "tool-common.h"
#include "tool-bench-render.h"
#include "pl-pvs.h"
#include "pl-scene-io.h"

/* Untimed frames: drawn with no culling before any tour (one large draw
 * warms llvmpipe up), then with each method before the tours. */
#define BENCH_WARMUP_GLOBAL 24
#define BENCH_WARMUP_METHOD 8

const char *
bench_method_name (guint method)
{
  return method == BENCH_ORACLE ? "oracle" : pl_cull_method_name ((PlCullMethod) method);
}

/* ---- progress on stderr ---- */

static gboolean
stderr_takes_color (void)
{
  const char *term = g_getenv ("TERM");
  return isatty (STDERR_FILENO) && term != NULL && *term != '\0' && strcmp (term, "dumb") != 0
         && g_getenv ("NO_COLOR") == NULL;
}

void
bench_progress_begin (BenchProgress *p, const BenchCtx *ctx, const char *what, guint total)
{
  p->ctx = ctx;
  p->what = what;
  p->total = MAX (total, 1u);
  p->last_decile = 0;
  p->start_ns = p->last_ns = tool_now_ns ();
  if (!ctx->progress_color)
    fprintf (stderr, "bench: %s: %u frames\n", what, total);
}

void
bench_progress_step (BenchProgress *p, guint done)
{
  guint64 now = tool_now_ns ();
  double elapsed = (now - p->start_ns) / 1e9;
  double left = done > 0 ? elapsed * (p->total - MIN (done, p->total)) / done : 0;
  if (p->ctx->progress_color)
    {
      /* Rewritten in place, at most ten times a second. */
      if (now - p->last_ns < 100000000 && done < p->total)
        return;
      p->last_ns = now;
      fprintf (stderr, "\r\033[1;34mbench\033[0m %-34s \033[1m%5.1f%%\033[0m %u/%u  %.0f s left\033[K",
               p->what, 100.0 * done / p->total, done, p->total, left);
      fflush (stderr);
      return;
    }
  guint decile = done * 10 / p->total;
  if (decile > p->last_decile && decile < 10)
    {
      p->last_decile = decile;
      fprintf (stderr, "bench: %s: %u%% (%u/%u frames, %.0f s, about %.0f s left)\n", p->what, decile * 10, done,
               p->total, elapsed, left);
    }
}

void
bench_progress_end (BenchProgress *p)
{
  double elapsed = (tool_now_ns () - p->start_ns) / 1e9;
  if (p->ctx->progress_color)
    fprintf (stderr, "\r\033[1;34mbench\033[0m %-34s \033[1;32mdone\033[0m in %.1f s\033[K\n", p->what, elapsed);
  else
    fprintf (stderr, "bench: %s: done in %.1f s\n", p->what, elapsed);
}

/* ---- small helpers ---- */

/* The benchmark's name for tool_median() (tool-common.h), which the plain
 * and the rendering benchmark share. */
double
bench_median (double *v, guint n)
{
  return tool_median (v, n);
}

static gboolean
parse_methods (const char *list, gboolean *use)
{
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    use[m] = list == NULL;
  if (list == NULL)
    return TRUE;
  g_auto (GStrv) names = g_strsplit (list, ",", -1);
  for (guint k = 0; names[k]; k++)
    {
      const char *name = g_strstrip (names[k]);
      PlCullMethod m;
      if (strcmp (name, "oracle") == 0)
        use[BENCH_ORACLE] = TRUE;
      else if (pl_cull_method_from_name (name, &m))
        use[m] = TRUE;
      else
        {
          g_printerr ("portolan-tool bench: unknown method “%s” (none, vfc-box, vfc-circle, pvs+vfc, "
                      "dv-object, dv-polygon, oracle)\n", name);
          return FALSE;
        }
    }
  return TRUE;
}

/* The oracle's set for view i: exactly the visible triangles. */
static void
oracle_set (const BenchCtx *ctx, guint i, PlVisibleSet *set)
{
  pl_visible_set_reset (set);
  set->method = PL_CULL_NONE;
  set->polygon_level = TRUE;
  const BenchTriList *t = &ctx->oracle_tris[i];
  set->polygons.n = 0;
  set->polygons.v = pl_array_reserve (set->polygons.v, &set->polygons.cap, t->n, sizeof (guint32));
  if (t->n > 0)
    memcpy (set->polygons.v, t->v, t->n * sizeof (guint32));
  set->polygons.n = t->n;
  set->stats.triangles_drawn = t->n;
  set->stats.objects_accepted = ctx->oracle_objects[i];
}

void
bench_method_set (BenchCtx *ctx, guint method, guint i, PlVisibleSet *set)
{
  if (method == BENCH_ORACLE)
    oracle_set (ctx, i, set);
  else
    pl_culler_run (ctx->culler, (PlCullMethod) method, &ctx->views[i], set, NULL);
}

void
bench_draw_frame (BenchCtx *ctx, guint i, const PlVisibleSet *set, BenchFrame *f)
{
  PlRenderStats rs;
  pl_framebuffer_bind (ctx->framebuffer);
  guint64 t0 = tool_now_ns ();
  pl_renderer_draw (ctx->renderer, &ctx->views[i], set, ctx->width, ctx->height, &rs);
  pl_renderer_finish (ctx->renderer);
  f->render_ns = tool_now_ns () - t0;
  f->render_cpu_ns = rs.cpu_ns;
  f->triangles_submitted = rs.triangles;
  f->draw_calls = rs.draw_calls;
}

void
bench_warm_up (BenchCtx *ctx, gint method, guint warmup, PlVisibleSet *scratch)
{
  BenchFrame f;
  for (guint k = 0; k < warmup && ctx->n_frames > 0; k++)
    {
      guint i = warmup > 1 ? k * (ctx->n_frames - 1) / (warmup - 1) : 0;
      if (method >= 0)
        bench_method_set (ctx, (guint) method, i, scratch);
      bench_draw_frame (ctx, i, method >= 0 ? scratch : NULL, &f);
    }
}

/* ---- the truth pass ---- */

static gboolean
truth_pass (BenchCtx *ctx, PlVisibleSet *set)
{
  PlIdResult truth;
  pl_id_result_init (&truth, ctx->model);
  PlVisibleSet oracle;
  pl_visible_set_init (&oracle, ctx->scene);
  BenchProgress p;
  bench_progress_begin (&p, ctx, ctx->have_truth ? "pixel reference and comparison" : "pixel reference",
                        ctx->n_frames);
  gboolean ok = TRUE;
  for (guint i = 0; i < ctx->n_frames && ok; i++)
    {
      g_autoptr (GError) error = NULL;
      if (!pl_id_pass_run (ctx->id_pass, &ctx->views[i], ctx->width, ctx->height, &truth, &error))
        {
          g_printerr ("portolan-tool bench: pixel reference failed at frame %u: %s\n", ctx->path_frames[i],
                      error->message);
          ok = FALSE;
          break;
        }
      pl_id_result_to_visible_set (&truth, &oracle);
      BenchTriList *t = &ctx->oracle_tris[i];
      t->v = g_memdup2 (oracle.polygons.v, MAX (oracle.polygons.n, 1u) * sizeof (guint32));
      t->n = t->cap = oracle.polygons.n;
      ctx->oracle_objects[i] = truth.n_objects;
      for (guint m = 0; m < BENCH_N_METHODS && ctx->have_truth; m++)
        {
          if (!ctx->use[m])
            continue;
          const PlVisibleSet *s = &oracle;
          if (m != BENCH_ORACLE)
            {
              pl_culler_run (ctx->culler, (PlCullMethod) m, &ctx->views[i], set, NULL);
              s = set;
            }
          PlIdComparison cmp;
          pl_id_compare (ctx->model, &truth, s, &cmp);
          BenchFrame *f = &ctx->frames[m][i];
          f->visible_objects = cmp.visible_objects;
          f->visible_triangles = cmp.visible_triangles;
          f->fn_triangles = cmp.false_negative_triangles;
          f->fn_objects = cmp.false_negative_objects;
          f->drawn_objects_truth = cmp.drawn_objects;
          f->drawn_triangles_truth = cmp.drawn_triangles;
        }
      bench_progress_step (&p, i + 1);
    }
  bench_progress_end (&p);
  pl_visible_set_clear (&oracle);
  pl_id_result_clear (&truth);
  return ok;
}

/* ---- the timed tours ---- */

/* Every method draws the whole tour once; the methods take turns frame by
 * frame. The machine is shared (and llvmpipe's threads compete with
 * whatever else runs), so a tour run after another would carry any change
 * of load into the comparison between methods; taking turns puts every
 * method's frame i at the same moment, which the per-frame claims (DV
 * against PVS+VFC on every frame) need. Measured on the department at
 * 1280x1024: the turn-taking times agree with method-by-method tours
 * within the noise (none 37.4 / 37.6 ms, dv-polygon 18.3 / 18.2, oracle
 * 17.4 / 17.3), while method-by-method tours under a build's load showed
 * vfc-box and vfc-circle, which draw the same triangles, 25% apart. */
static void
run_tours (BenchCtx *ctx, PlVisibleSet *set)
{
  guint n_methods = 0, repeat = (guint) MAX (ctx->args->repeat, 1);
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    if (ctx->use[m])
      {
        bench_warm_up (ctx, (gint) m, BENCH_WARMUP_METHOD, set);
        n_methods++;
      }
  /* With --repeat R each frame is drawn R times per method in a row of
   * turns, and its figures are the medians: one hiccup of the machine then
   * decides no per-frame comparison. */
  double *t = g_new (double, (gsize) BENCH_N_METHODS * 4 * repeat);
  g_autofree char *what = g_strdup_printf ("tours, %u methods taking turns", n_methods);
  BenchProgress p;
  bench_progress_begin (&p, ctx, what, ctx->n_frames);
  for (guint i = 0; i < ctx->n_frames; i++)
    {
      for (guint r = 0; r < repeat; r++)
        for (guint method = 0; method < BENCH_N_METHODS; method++)
          {
            if (!ctx->use[method])
              continue;
            BenchFrame *f = &ctx->frames[method][i];
            f->path_frame = ctx->path_frames[i];
            if (method == BENCH_ORACLE)
              oracle_set (ctx, i, set);   /* no culling cost: the truth came from the untimed pass */
            guint64 t0 = tool_now_ns ();
            if (method != BENCH_ORACLE)
              pl_culler_run (ctx->culler, (PlCullMethod) method, &ctx->views[i], set, NULL);
            guint64 t1 = tool_now_ns ();
            bench_draw_frame (ctx, i, set, f);
            double *ts = t + ((gsize) method * 4) * repeat;
            ts[r] = (double) ((t1 - t0) + f->render_ns);
            ts[repeat + r] = (double) f->render_ns;
            ts[2 * repeat + r] = method == BENCH_ORACLE ? 0 : (double) set->stats.ns;
            ts[3 * repeat + r] = (double) f->render_cpu_ns;
            f->cells_visited = set->stats.cells_visited;
            f->objects_drawn = set->stats.objects_accepted;
            f->triangles_drawn = set->stats.triangles_drawn;
          }
      for (guint method = 0; method < BENCH_N_METHODS; method++)
        {
          if (!ctx->use[method])
            continue;
          BenchFrame *f = &ctx->frames[method][i];
          double *ts = t + ((gsize) method * 4) * repeat;
          f->frame_ns = (guint64) bench_median (ts, repeat);
          f->render_ns = (guint64) bench_median (ts + repeat, repeat);
          f->cull_ns = (guint64) bench_median (ts + 2 * repeat, repeat);
          f->render_cpu_ns = (guint64) bench_median (ts + 3 * repeat, repeat);
          /* A median frame is never shorter than its median render. */
          f->frame_ns = MAX (f->frame_ns, f->render_ns);
        }
      bench_progress_step (&p, i + 1);
    }
  bench_progress_end (&p);
  g_free (t);
}

/* ---- setup and teardown ---- */

static gboolean
ctx_open (BenchCtx *ctx, const BenchRenderArgs *args, const PlPath *path, PlPvs **pvs_out)
{
  g_autoptr (GError) error = NULL;
  ctx->model = pl_model_build (ctx->scene);
  ctx->culler = pl_culler_new (ctx->scene, ctx->model);
  ctx->total_triangles = pl_model_n_triangles (ctx->model);
  if (ctx->use[PL_CULL_PVS_VFC])
    {
      *pvs_out = pl_pvs_compute (ctx->scene, NULL, NULL, NULL, &error);
      if (*pvs_out == NULL)
        {
          g_printerr ("portolan-tool bench: PVS: %s\n", error->message);
          return FALSE;
        }
      pl_culler_set_pvs (ctx->culler, *pvs_out);
    }

  guint n = path->frames;
  if (args->frames > 0 && (guint) args->frames < n)
    n = (guint) args->frames;
  ctx->n_frames = n;
  ctx->views = g_new0 (PlView, MAX (n, 1u));
  ctx->path_frames = g_new0 (guint, MAX (n, 1u));
  for (guint i = 0; i < n; i++)
    {
      /* --frames N spreads N frames over the whole path, so a short run
       * still sees every part of the building. */
      guint64 f = n == path->frames ? i : n > 1 ? (guint64) i * (path->frames - 1) / (n - 1) : 0;
      ctx->path_frames[i] = (guint) f;
      pl_view_from_path (&ctx->views[i], ctx->scene, path, (guint) f, ctx->width, ctx->height);
    }
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    if (ctx->use[m])
      ctx->frames[m] = g_new0 (BenchFrame, MAX (n, 1u));

  ctx->egl = pl_egl_context_new (&error);
  if (ctx->egl == NULL)
    {
      g_printerr ("portolan-tool bench: no headless OpenGL: %s\n", error->message);
      return FALSE;
    }
  ctx->framebuffer = pl_framebuffer_new (ctx->width, ctx->height, PL_FRAMEBUFFER_COLOR, &error);
  if (ctx->framebuffer == NULL)
    {
      g_printerr ("portolan-tool bench: framebuffer %ux%u: %s\n", ctx->width, ctx->height, error->message);
      return FALSE;
    }
  ctx->renderer = pl_renderer_new (ctx->scene, ctx->model, &ctx->options, &error);
  if (ctx->renderer == NULL)
    {
      g_printerr ("portolan-tool bench: renderer: %s\n", error->message);
      return FALSE;
    }
  if (ctx->use[BENCH_ORACLE] || ctx->have_truth)
    {
      ctx->id_pass = pl_id_pass_new (ctx->renderer, &error);
      if (ctx->id_pass == NULL)
        {
          g_printerr ("portolan-tool bench: ID pass: %s\n", error->message);
          return FALSE;
        }
      ctx->oracle_tris = g_new0 (BenchTriList, MAX (n, 1u));
      ctx->oracle_objects = g_new0 (guint, MAX (n, 1u));
    }
  return TRUE;
}

static void
ctx_close (BenchCtx *ctx)
{
  /* GL objects go while the context is current; the context last. */
  g_clear_pointer (&ctx->id_pass, pl_id_pass_free);
  g_clear_pointer (&ctx->renderer, pl_renderer_free);
  g_clear_pointer (&ctx->framebuffer, pl_framebuffer_free);
  g_clear_pointer (&ctx->egl, pl_egl_context_free);
  for (guint i = 0; ctx->oracle_tris != NULL && i < ctx->n_frames; i++)
    PL_ARRAY_CLEAR (ctx->oracle_tris[i]);
  g_clear_pointer (&ctx->oracle_tris, g_free);
  g_clear_pointer (&ctx->oracle_objects, g_free);
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    g_clear_pointer (&ctx->frames[m], g_free);
  g_clear_pointer (&ctx->views, g_free);
  g_clear_pointer (&ctx->path_frames, g_free);
  g_clear_pointer (&ctx->culler, pl_culler_free);
  g_clear_pointer (&ctx->model, pl_model_free);
  g_clear_pointer (&ctx->scene, pl_scene_free);
  g_clear_pointer (&ctx->chart_json, cJSON_Delete);
  if (ctx->chart_text != NULL)
    g_string_free (g_steal_pointer (&ctx->chart_text), TRUE);
}

int
tool_bench_render (const BenchRenderArgs *args)
{
  BenchCtx ctx = { .args = args };
  ctx.width = 1280;
  ctx.height = 1024;
  if (args->size != NULL && !tool_parse_size (args->size, &ctx.width, &ctx.height))
    {
      g_printerr ("portolan-tool bench: --size expects WxH, for example 1280x1024\n");
      return 2;
    }
  pl_render_options_init (&ctx.options);
  if (args->lighting != NULL && strcmp (args->lighting, "sw") == 0)
    ctx.options.lighting = PL_LIGHTING_SW;
  else if (args->lighting != NULL && strcmp (args->lighting, "hw") != 0)
    {
      g_printerr ("portolan-tool bench: --lighting expects hw or sw\n");
      return 2;
    }
  if (args->no_illumination)
    ctx.options.shadow_maps = ctx.options.floor_reflection = FALSE;
  if (!parse_methods (args->methods, ctx.use))
    return 2;
  if (args->frames < 0 || args->repeat < 1)
    {
      g_printerr ("portolan-tool bench: --frames and --repeat must be at least 1\n");
      return 2;
    }
#ifndef PL_HAVE_DRAW
  if (args->svg_dir != NULL)
    {
      g_printerr ("portolan-tool bench: --svg needs the chart painter (cairo), which this build does not have\n");
      return 2;
    }
#endif
  /* The run-time-against-error chart needs every method's excess. */
  ctx.have_truth = args->truth || args->svg_dir != NULL;
  ctx.progress_color = stderr_takes_color ();

  ctx.scene = tool_load_scene (args->scene_file);
  if (ctx.scene == NULL)
    return 1;
  g_autoptr (GError) error = NULL;
  g_autoptr (PlPath) path = pl_path_load (args->path_file, &error);
  if (path == NULL)
    {
      g_printerr ("%s\n", error->message);
      pl_scene_free (ctx.scene);
      return 1;
    }
  g_autoptr (PlPvs) pvs = NULL;
  int status = 1;
  PlVisibleSet set;
  pl_visible_set_init (&set, ctx.scene);
  if (!ctx_open (&ctx, args, path, &pvs))
    goto out;
  if (ctx.id_pass != NULL && !truth_pass (&ctx, &set))
    goto out;
  bench_warm_up (&ctx, -1, BENCH_WARMUP_GLOBAL, &set);
  run_tours (&ctx, &set);
  bench_summarize_all (&ctx);
  gboolean files_ok = args->csv_file == NULL || bench_write_csv (&ctx);
#ifdef PL_HAVE_DRAW
  if (args->svg_dir != NULL)
    files_ok = bench_write_charts (&ctx) && files_ok;
#endif
  /* The figures are printed even when a file failed: the run is not lost. */
  bench_report (&ctx, pvs);
  if (!files_ok)
    goto out;
  status = 0;
  /* A culler that misses a visible triangle is a bug: fail like verify. */
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    if (ctx.use[m] && ctx.summary[m].false_negatives > 0)
      status = 1;
out:
  pl_visible_set_clear (&set);
  ctx_close (&ctx);
  return status;
}
