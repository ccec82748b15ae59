/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench-charts-fig7.c: Figure 7 of `portolan-tool bench --svg`, the
 * non-culling speedups (software vertex colours, shared-vertex indexed
 * meshes, back-face culling, and combinations) with method none, against
 * none of them, and DV with the tour's options in the same loop. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include "tool-common.h"
#include "tool-bench-charts.h"

typedef struct {
  const char    *name;
  PlLightingPath lighting;
  PlGeometryMode geometry;
  gboolean       backface;
} Fig7Config;

static const Fig7Config fig7_configs[] = {
  { "no speedup (shader lighting, separate triangles)", PL_LIGHTING_HW, PL_GEOMETRY_SEPARATE, FALSE },
  { "software vertex colours", PL_LIGHTING_SW, PL_GEOMETRY_SEPARATE, FALSE },
  { "indexed meshes (shared vertices)", PL_LIGHTING_HW, PL_GEOMETRY_INDEXED, FALSE },
  { "back-face culling", PL_LIGHTING_HW, PL_GEOMETRY_SEPARATE, TRUE },
  { "all three (software lighting)", PL_LIGHTING_SW, PL_GEOMETRY_INDEXED, TRUE },
  { "indexed + back-face culling (shader lighting)", PL_LIGHTING_HW, PL_GEOMETRY_INDEXED, TRUE },
};

/* Prints and records the mean frame rates: every configuration against the
 * first (no speedup), then DV with the tour's options. */
static void
fig7_report (BenchCharts *c, const double *total_ns, const PlCullMethod dv[2], const double dv_ns[2])
{
  const BenchCtx *ctx = c->ctx;
  enum { N = G_N_ELEMENTS (fig7_configs) };
  cJSON *j = cJSON_AddObjectToObject (c->json, "figure7");
  g_string_append_printf (c->text, "Figure 7 (method none, %u frames): mean fps per configuration\n", c->n_sub);
  for (guint k = 0; k < N; k++)
    {
      double fps = c->n_sub / (total_ns[k] / 1e9), base = c->n_sub / (total_ns[0] / 1e9);
      cJSON_AddNumberToObject (j, fig7_configs[k].name, fps);
      g_string_append_printf (c->text, "  %-50s %7.2f fps  (x%.2f)\n", fig7_configs[k].name, fps, fps / base);
    }
  for (guint d = 0; d < 2; d++)
    if (ctx->use[dv[d]])
      {
        double fps = c->n_sub / (dv_ns[d] / 1e9), base = c->n_sub / (total_ns[0] / 1e9);
        g_autofree char *name = g_strdup_printf ("%s with the tour's options", pl_cull_method_name (dv[d]));
        cJSON_AddNumberToObject (j, name, fps);
        g_string_append_printf (c->text, "  %-50s %7.2f fps  (x%.2f; paper: about 20x with every speedup)\n", name,
                                fps, fps / base);
      }
}

/* The configurations are interleaved frame by frame, so that a change of
 * the machine's load (it is shared) weighs on all of them alike. */
gboolean
bench_charts_fig7 (BenchCharts *c)
{
  BenchCtx *ctx = c->ctx;
  enum { N = G_N_ELEMENTS (fig7_configs) };
  PlRenderOptions opt[N];
  double total_ns[N] = { 0 };
  g_autofree double *x = g_new (double, MAX (c->n_sub, 1u));
  g_autofree double *fps = g_new (double, (gsize) N * MAX (c->n_sub, 1u));
  BenchFrame f;
  for (guint k = 0; k < N; k++)
    {
      opt[k] = ctx->options;
      opt[k].lighting = fig7_configs[k].lighting;
      opt[k].geometry = fig7_configs[k].geometry;
      opt[k].backface_cull = fig7_configs[k].backface;
      /* Warm: the first separate or software frame builds its buffers. */
      pl_renderer_set_options (ctx->renderer, &opt[k]);
      for (guint w = 0; w < 3; w++)
        bench_draw_frame (ctx, c->sub[w * (c->n_sub - 1) / 2], NULL, &f);
    }
  /* The paper's closing comparison (§6: "about 20 frames per second with
   * every speedup against about 1 with none"): DV with the tour's options,
   * in the same interleaved loop, against the first configuration. */
  static const PlCullMethod dv[2] = { PL_CULL_DV_OBJECT, PL_CULL_DV_POLYGON };
  double dv_ns[2] = { 0 };
  PlVisibleSet set;
  pl_visible_set_init (&set, ctx->scene);
  BenchProgress p;
  bench_progress_begin (&p, ctx, "figure 7, non-culling speedups", c->n_sub * (N + 2));
  for (guint i = 0; i < c->n_sub; i++)
    {
      x[i] = ctx->path_frames[c->sub[i]];
      for (guint k = 0; k < N; k++)
        {
          pl_renderer_set_options (ctx->renderer, &opt[k]);
          bench_draw_frame (ctx, c->sub[i], NULL, &f);
          total_ns[k] += (double) f.render_ns;
          fps[(gsize) k * c->n_sub + i] = 1e9 / MAX (f.render_ns, 1u);
          bench_progress_step (&p, i * (N + 2) + k + 1);
        }
      pl_renderer_set_options (ctx->renderer, &ctx->options);
      for (guint d = 0; d < 2; d++)
        if (ctx->use[dv[d]])
          {
            guint64 t0 = tool_now_ns ();
            bench_method_set (ctx, dv[d], c->sub[i], &set);
            guint64 cull = tool_now_ns () - t0;
            bench_draw_frame (ctx, c->sub[i], &set, &f);
            dv_ns[d] += (double) (cull + f.render_ns);
          }
      bench_progress_step (&p, (i + 1) * (N + 2));
    }
  bench_progress_end (&p);
  pl_visible_set_clear (&set);
  pl_renderer_set_options (ctx->renderer, &ctx->options);

  fig7_report (c, total_ns, dv, dv_ns);
  BenchCurve curves[N];
  for (guint k = 0; k < N; k++)
    curves[k] = (BenchCurve) { fig7_configs[k].name, c->n_sub, x, fps + (gsize) k * c->n_sub };
  g_autoptr (PlChart) chart = bench_figure_non_culling (curves, N);
  return bench_charts_save (c, chart, "fig7-non-culling");
}
