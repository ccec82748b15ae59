/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool bench (rendering): the summary table, the paper's claims
 * checked against the run, the JSON object and the per-frame CSV.
 *
 * Definitions (docs/cli.md lists them with the keys):
 *  - mean fps = frames / total frame time (what a walkthrough feels like);
 *    median fps = 1 / median frame time;
 *  - frame time = cull + draw + glFinish; render time = draw + glFinish;
 *  - CPU share = (cull + the renderer's CPU preparation) / frame time, summed
 *    over the tour: the paper's "computation" against the graphics pipeline;
 *  - triangles culled = mean over frames of 1 - drawn / model triangles;
 *  - excess = mean over frames that see something of drawn / visible, with
 *    the pixel reference as the truth (1.0 is perfect). */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tool-common.h"
#include "tool-bench-render.h"

void
bench_summarize (const BenchFrame *frames, guint n, guint total_triangles, gboolean truth, BenchSummary *s)
{
  memset (s, 0, sizeof *s);
  s->ran = TRUE;
  s->speedup_vs_none = s->oracle_ratio = NAN;
  double *frame_ms = g_new (double, MAX (n, 1u));
  double *render_ms = g_new (double, MAX (n, 1u));
  double *cull_us = g_new (double, MAX (n, 1u));
  double total_ns = 0, cpu_ns = 0;
  guint ex_o = 0, ex_t = 0;
  for (guint i = 0; i < n; i++)
    {
      const BenchFrame *f = &frames[i];
      frame_ms[i] = f->frame_ns / 1e6;
      render_ms[i] = f->render_ns / 1e6;
      cull_us[i] = f->cull_ns / 1e3;
      s->mean_cull_us += cull_us[i];
      total_ns += (double) f->frame_ns;
      /* The cull's wall time (frame minus render) plus the renderer's own CPU work. */
      cpu_ns += (double) (f->frame_ns - f->render_ns) + (double) f->render_cpu_ns;
      s->objects_mean += f->objects_drawn;
      s->triangles_mean += f->triangles_drawn;
      s->cells_mean += f->cells_visited;
      s->culled_pct += total_triangles ? 100.0 * (1.0 - (double) f->triangles_drawn / total_triangles) : 0;
      if (!truth)
        continue;
      s->fn_triangles += f->fn_triangles;
      s->fn_objects += f->fn_objects;
      s->fn_frames += f->fn_triangles > 0 || f->fn_objects > 0;
      if (f->visible_objects > 0)
        {
          s->excess_objects += (double) f->drawn_objects_truth / f->visible_objects;
          ex_o++;
        }
      if (f->visible_triangles > 0)
        {
          s->excess_triangles += (double) f->drawn_triangles_truth / f->visible_triangles;
          ex_t++;
        }
    }
  double nn = MAX (n, 1u);
  s->mean_cull_us /= nn;
  s->objects_mean /= nn;
  s->triangles_mean /= nn;
  s->cells_mean /= nn;
  s->culled_pct /= nn;
  s->false_negatives = s->fn_triangles + s->fn_objects;
  s->excess_objects = truth && ex_o ? s->excess_objects / ex_o : NAN;
  s->excess_triangles = truth && ex_t ? s->excess_triangles / ex_t : NAN;
  s->mean_frame_ms = total_ns / nn / 1e6;
  s->mean_fps = total_ns > 0 ? n / (total_ns / 1e9) : 0;
  s->median_frame_ms = bench_median (frame_ms, n);
  s->median_fps = s->median_frame_ms > 0 ? 1000 / s->median_frame_ms : 0;
  s->median_render_ms = bench_median (render_ms, n);
  s->median_cull_us = bench_median (cull_us, n);
  s->cpu_share = total_ns > 0 ? cpu_ns / total_ns : 0;
  g_free (frame_ms);
  g_free (render_ms);
  g_free (cull_us);
}

/* The paper's claims (§6, §7) as measured in this run. */
typedef struct {
  gboolean have_dv_pvs;
  guint    dv_more_objects_frames[2];    /* frames where dv-object / dv-polygon draws more objects than pvs+vfc */
  guint    dv_fewer_objects_frames[2];   /* ... strictly fewer */
  guint    dv_tight_ties[2];             /* ties where DV draws exactly the visible objects (with the truth) */
  guint    dv_faster_frames[2];          /* frames where DV's frame time is below pvs+vfc's */
  gboolean dv_ran[2];
  double   best_speedup, best_oracle_ratio, best_culled_pct;
  guint    best_speedup_method, best_oracle_method, best_culled_method;
  guint64  false_negatives;
} BenchClaims;

static const PlCullMethod dv_methods[2] = { PL_CULL_DV_OBJECT, PL_CULL_DV_POLYGON };

static void
compute_claims (const BenchCtx *ctx, BenchClaims *c)
{
  memset (c, 0, sizeof *c);
  c->best_speedup = c->best_oracle_ratio = c->best_culled_pct = NAN;
  const BenchFrame *pvs = ctx->frames[PL_CULL_PVS_VFC];
  for (guint k = 0; k < 2; k++)
    {
      PlCullMethod m = dv_methods[k];
      const BenchSummary *s = &ctx->summary[m];
      c->dv_ran[k] = s->ran;
      if (!s->ran)
        continue;
      for (guint i = 0; pvs != NULL && i < ctx->n_frames; i++)
        {
          c->dv_more_objects_frames[k] += ctx->frames[m][i].objects_drawn > pvs[i].objects_drawn;
          const BenchFrame *f = &ctx->frames[m][i];
          c->dv_fewer_objects_frames[k] += f->objects_drawn < pvs[i].objects_drawn;
          c->dv_tight_ties[k] += ctx->have_truth && f->objects_drawn == pvs[i].objects_drawn
                                 && f->drawn_objects_truth == f->visible_objects;
          c->dv_faster_frames[k] += f->frame_ns < pvs[i].frame_ns;
        }
      if (isfinite (s->speedup_vs_none) && !(s->speedup_vs_none <= c->best_speedup))
        c->best_speedup = s->speedup_vs_none, c->best_speedup_method = m;
      if (isfinite (s->oracle_ratio) && !(s->oracle_ratio >= c->best_oracle_ratio))
        c->best_oracle_ratio = s->oracle_ratio, c->best_oracle_method = m;
      if (!(s->culled_pct <= c->best_culled_pct))
        c->best_culled_pct = s->culled_pct, c->best_culled_method = m;
    }
  c->have_dv_pvs = pvs != NULL && (c->dv_ran[0] || c->dv_ran[1]);
  for (guint m = 0; m < PL_CULL_N_METHODS; m++)
    if (ctx->use[m])
      c->false_negatives += ctx->summary[m].false_negatives;
}

static void
json_number (cJSON *o, const char *key, double v)
{
  if (isfinite (v))
    cJSON_AddNumberToObject (o, key, v);
  else
    cJSON_AddNullToObject (o, key);
}

static cJSON *
to_json (const BenchCtx *ctx, const PlPvs *pvs, const BenchClaims *c)
{
  const BenchRenderArgs *a = ctx->args;
  cJSON *o = cJSON_CreateObject ();
  cJSON_AddStringToObject (o, "scene", a->scene_file);
  cJSON_AddStringToObject (o, "path", a->path_file);
  cJSON_AddNumberToObject (o, "frames", ctx->n_frames);
  cJSON_AddNumberToObject (o, "repeat", ctx->args->repeat);
  cJSON_AddNumberToObject (o, "triangles_total", ctx->total_triangles);
  if (pvs != NULL)
    {
      cJSON_AddNumberToObject (o, "pvs_compute_ms", pl_pvs_compute_ns (pvs) / 1e6);
      cJSON_AddNumberToObject (o, "pvs_memory_bytes", (double) pl_pvs_memory_bytes (pvs));
    }
  cJSON_AddNumberToObject (o, "width", ctx->width);
  cJSON_AddNumberToObject (o, "height", ctx->height);
  cJSON_AddStringToObject (o, "lighting", ctx->options.lighting == PL_LIGHTING_SW ? "sw" : "hw");
  cJSON_AddBoolToObject (o, "illumination", ctx->options.shadow_maps || ctx->options.floor_reflection);
  cJSON_AddStringToObject (o, "gl_renderer", pl_renderer_gl_renderer (ctx->renderer));
  cJSON_AddStringToObject (o, "gl_version", pl_renderer_gl_version (ctx->renderer));
  cJSON_AddBoolToObject (o, "truth", ctx->have_truth);
  cJSON *ms = cJSON_AddObjectToObject (o, "methods");
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      const BenchSummary *s = &ctx->summary[m];
      if (!s->ran)
        continue;
      cJSON *j = cJSON_AddObjectToObject (ms, bench_method_name (m));
      json_number (j, "median_cull_us", s->median_cull_us);
      json_number (j, "mean_cull_us", s->mean_cull_us);
      json_number (j, "objects_drawn_mean", s->objects_mean);
      json_number (j, "triangles_drawn_mean", s->triangles_mean);
      json_number (j, "triangles_culled_pct", s->culled_pct);
      json_number (j, "cells_visited_mean", s->cells_mean);
      json_number (j, "mean_fps", s->mean_fps);
      json_number (j, "median_fps", s->median_fps);
      json_number (j, "mean_frame_ms", s->mean_frame_ms);
      json_number (j, "median_frame_ms", s->median_frame_ms);
      json_number (j, "median_render_ms", s->median_render_ms);
      json_number (j, "cpu_share", s->cpu_share);
      json_number (j, "speedup_vs_none", s->speedup_vs_none);
      json_number (j, "frame_time_vs_oracle", s->oracle_ratio);
      json_number (j, "false_negatives", ctx->have_truth ? (double) s->false_negatives : NAN);
      json_number (j, "false_negative_triangles", ctx->have_truth ? (double) s->fn_triangles : NAN);
      json_number (j, "false_negative_objects", ctx->have_truth ? (double) s->fn_objects : NAN);
      json_number (j, "frames_with_false_negatives", ctx->have_truth ? (double) s->fn_frames : NAN);
      json_number (j, "excess_objects", s->excess_objects);
      json_number (j, "excess_triangles", s->excess_triangles);
    }
  cJSON *cl = cJSON_AddObjectToObject (o, "claims");
  for (guint k = 0; k < 2 && c->have_dv_pvs; k++)
    if (c->dv_ran[k])
      {
        g_autofree char *more = g_strdup_printf ("%s_more_objects_than_pvs_frames", k ? "dv_polygon" : "dv_object");
        g_autofree char *fps = g_strdup_printf ("%s_mean_fps_over_pvs", k ? "dv_polygon" : "dv_object");
        g_autofree char *fewer = g_strdup_printf ("%s_fewer_objects_than_pvs_frames", k ? "dv_polygon" : "dv_object");
        g_autofree char *faster = g_strdup_printf ("%s_faster_than_pvs_frames", k ? "dv_polygon" : "dv_object");
        cJSON_AddNumberToObject (cl, more, c->dv_more_objects_frames[k]);
        cJSON_AddNumberToObject (cl, fewer, c->dv_fewer_objects_frames[k]);
        cJSON_AddNumberToObject (cl, faster, c->dv_faster_frames[k]);
        json_number (cl, fps, ctx->summary[dv_methods[k]].mean_fps / ctx->summary[PL_CULL_PVS_VFC].mean_fps);
      }
  json_number (cl, "best_dv_speedup_vs_none", c->best_speedup);
  json_number (cl, "oracle_speedup_vs_none", ctx->summary[BENCH_ORACLE].speedup_vs_none);
  json_number (cl, "best_dv_frame_time_vs_oracle", c->best_oracle_ratio);
  json_number (cl, "best_dv_triangles_culled_pct", c->best_culled_pct);
  json_number (cl, "false_negatives", ctx->have_truth ? (double) c->false_negatives : NAN);
  return o;
}

static const char *
verdict (gboolean ok)
{
  return ok ? "met" : "NOT met";
}

static void
print_claims (const BenchCtx *ctx, const BenchClaims *c)
{
  const BenchSummary *sum = ctx->summary;
  g_print ("\nThe paper's claims, measured in this run (paper: SGI R10000 at 1280x1024, 1409 frames):\n");
  if (c->have_dv_pvs)
    for (guint k = 0; k < 2; k++)
      {
        if (!c->dv_ran[k])
          continue;
        PlCullMethod m = dv_methods[k];
        guint ties = ctx->n_frames - c->dv_more_objects_frames[k] - c->dv_fewer_objects_frames[k];
        g_print ("  %s against pvs+vfc: more objects on %u of %u frames, fewer on %u, as many on %u", pl_cull_method_name (m),
                 c->dv_more_objects_frames[k], ctx->n_frames, c->dv_fewer_objects_frames[k], ties);
        if (ctx->have_truth)
          g_print (" (on %u of those DV draws exactly the visible objects)", c->dv_tight_ties[k]);
        g_print (": %s\n    mean fps %.1f against %.1f (%s); faster on %u of %u frames\n",
                 verdict (c->dv_more_objects_frames[k] == 0), sum[m].mean_fps, sum[PL_CULL_PVS_VFC].mean_fps,
                 verdict (sum[m].mean_fps > sum[PL_CULL_PVS_VFC].mean_fps), c->dv_faster_frames[k], ctx->n_frames);
      }
  if (isfinite (c->best_speedup))
    g_print ("  frame rate against none: %s %.1fx (target >= 20x; paper 6.4x with DV alone, 20x with every speedup): %s\n",
             pl_cull_method_name (c->best_speedup_method), c->best_speedup, verdict (c->best_speedup >= 20));
  if (isfinite (sum[BENCH_ORACLE].speedup_vs_none))
    g_print ("  the oracle (exactly the visible triangles, no culling cost) reaches %.1fx none: "
             "no culler can do better on this machine\n", sum[BENCH_ORACLE].speedup_vs_none);
  if (isfinite (c->best_oracle_ratio))
    g_print ("  frame time against the oracle: %s %.2fx (target <= 1.5x): %s\n",
             pl_cull_method_name (c->best_oracle_method), c->best_oracle_ratio, verdict (c->best_oracle_ratio <= 1.5));
  if (isfinite (c->best_culled_pct))
    g_print ("  triangles culled: %s %.2f%% (target >= 99%%; paper 99.9%%): %s\n",
             pl_cull_method_name (c->best_culled_method), c->best_culled_pct, verdict (c->best_culled_pct >= 99));
  if (ctx->have_truth)
    g_print ("  false negatives against the pixel reference, every culler: %" G_GUINT64_FORMAT " (target 0): %s\n",
             c->false_negatives, verdict (c->false_negatives == 0));
  g_print ("  CPU share of frame time: paper nearly 60%% (all computation against the graphics pipeline)\n");
}

static void
print_table (const BenchCtx *ctx, const PlPvs *pvs)
{
  const BenchRenderArgs *a = ctx->args;
  g_print ("%s along %s: %u frames at %ux%u, %s lighting, illumination textures %s, %u triangles in the model\n",
           a->scene_file, a->path_file, ctx->n_frames, ctx->width, ctx->height,
           ctx->options.lighting == PL_LIGHTING_SW ? "software (sw)" : "shader (hw)",
           ctx->options.shadow_maps || ctx->options.floor_reflection ? "on" : "off", ctx->total_triangles);
  g_print ("GL: %s, %s\n\n", pl_renderer_gl_renderer (ctx->renderer), pl_renderer_gl_version (ctx->renderer));
  g_print ("%-10s %8s %8s %7s %9s %9s %8s %8s %9s %8s %6s %7s", "method", "mean fps", "med fps", "×none",
           "frame ms", "render ms", "cull µs", "objects", "triangles", "culled %", "CPU %", "×oracle");
  if (ctx->have_truth)
    g_print (" %6s %8s %8s", "FN", "excess o", "excess t");
  g_print ("\n");
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      const BenchSummary *s = &ctx->summary[m];
      if (!s->ran)
        continue;
      g_print ("%-10s %8.1f %8.1f %7.1f %9.2f %9.2f %8.2f %8.1f %9.0f %8.3f %6.1f %7.2f", bench_method_name (m),
               s->mean_fps, s->median_fps, s->speedup_vs_none, s->median_frame_ms, s->median_render_ms,
               s->median_cull_us, s->objects_mean, s->triangles_mean, s->culled_pct, 100 * s->cpu_share,
               s->oracle_ratio);
      if (ctx->have_truth)
        g_print (" %6" G_GUINT64_FORMAT " %8.2f %8.2f", s->false_negatives, s->excess_objects, s->excess_triangles);
      g_print ("\n");
    }
  g_print ("\nframe and render ms, cull µs: medians over the frames; ×none: mean fps over none's; "
           "×oracle: mean frame time over the oracle's\n");
  if (pvs != NULL)
    g_print ("PVS: %.1f ms to compute, %.1f KiB\n", pl_pvs_compute_ns (pvs) / 1e6, pl_pvs_memory_bytes (pvs) / 1024.0);
}

void
bench_summarize_all (BenchCtx *ctx)
{
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    if (ctx->use[m])
      bench_summarize (ctx->frames[m], ctx->n_frames, ctx->total_triangles, ctx->have_truth, &ctx->summary[m]);
  const BenchSummary *none = &ctx->summary[PL_CULL_NONE], *oracle = &ctx->summary[BENCH_ORACLE];
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      BenchSummary *s = &ctx->summary[m];
      if (!s->ran)
        continue;
      if (none->ran && none->mean_fps > 0)
        s->speedup_vs_none = s->mean_fps / none->mean_fps;
      if (oracle->ran && oracle->mean_frame_ms > 0)
        s->oracle_ratio = s->mean_frame_ms / oracle->mean_frame_ms;
    }
}

void
bench_report (BenchCtx *ctx, const PlPvs *pvs)
{
  BenchClaims claims;
  compute_claims (ctx, &claims);
  if (ctx->args->json)
    {
      cJSON *o = to_json (ctx, pvs, &claims);
      if (ctx->chart_json != NULL)
        cJSON_AddItemToObject (o, "charts", g_steal_pointer (&ctx->chart_json));
      tool_print_json (o);
    }
  else
    {
      print_table (ctx, pvs);
      print_claims (ctx, &claims);
      if (ctx->chart_text != NULL)
        g_print ("\n%s", ctx->chart_text->str);
    }
}

gboolean
bench_write_csv (const BenchCtx *ctx)
{
  const char *file = ctx->args->csv_file;
  FILE *out = fopen (file, "w");
  if (out == NULL)
    {
      g_printerr ("portolan-tool bench: %s: %s\n", file, g_strerror (errno));
      return FALSE;
    }
  fprintf (out, "method,frame,path_frame,cull_us,render_ms,frame_ms,render_cpu_ms,cells_visited,objects_drawn,"
                "triangles_drawn,triangles_submitted,draw_calls,visible_objects,visible_triangles,"
                "false_negative_triangles,false_negative_objects,drawn_objects,drawn_triangles\n");
  for (guint m = 0; m < BENCH_N_METHODS; m++)
    {
      if (!ctx->use[m])
        continue;
      for (guint i = 0; i < ctx->n_frames; i++)
        {
          const BenchFrame *f = &ctx->frames[m][i];
          fprintf (out, "%s,%u,%u,%.3f,%.4f,%.4f,%.4f,%u,%u,%u,%u,%u", bench_method_name (m), i, f->path_frame,
                   f->cull_ns / 1e3, f->render_ns / 1e6, f->frame_ns / 1e6, f->render_cpu_ns / 1e6,
                   f->cells_visited, f->objects_drawn, f->triangles_drawn, f->triangles_submitted, f->draw_calls);
          if (ctx->have_truth)
            fprintf (out, ",%u,%u,%u,%u,%u,%u\n", f->visible_objects, f->visible_triangles, f->fn_triangles,
                     f->fn_objects, f->drawn_objects_truth, f->drawn_triangles_truth);
          else
            fprintf (out, ",,,,,,\n");
        }
    }
  gboolean ok = ferror (out) == 0;
  if (fclose (out) != 0 || !ok)
    {
      g_printerr ("portolan-tool bench: %s: write failed\n", file);
      return FALSE;
    }
  return TRUE;
}
