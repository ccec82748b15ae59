/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench-render.h: the internals of the rendering benchmark, shared by
 * tool-bench-render.c (setup, the pixel reference, the timed tours),
 * tool-bench-report.c (the summary, the claims, JSON and CSV) and
 * tool-bench-charts.c (the extra runs behind the paper's figures and the
 * SVG/PNG charts). Only built with the renderer (PL_HAVE_RENDER).
 *
 * One headless EGL context, one framebuffer of the requested size, one
 * renderer and one ID pass (the pixel reference) serve every method, so the
 * figures of a run are comparable with one another. */
#pragma once

#include <glib.h>
#include <cjson/cJSON.h>

#include "tool-bench.h"
#include "pl-cull.h"
#include "pl-model.h"
#include "pl-scene.h"
#include "pl-egl.h"
#include "pl-renderer.h"
#include "pl-id-pass.h"
#include "pl-pvs.h"

G_BEGIN_DECLS

/* The methods of the rendering benchmark: the six cullers, then the oracle. */
#define BENCH_ORACLE   PL_CULL_N_METHODS
#define BENCH_N_METHODS (PL_CULL_N_METHODS + 1)

const char *bench_method_name (guint method);

/* One frame of one method. Times are wall-clock nanoseconds; the render time
 * runs from the draw call to the return of glFinish (pl_renderer_finish()). */
typedef struct {
  guint   path_frame;          /* index into the path */
  guint64 cull_ns;             /* the culler's own measurement (PlCullStats.ns); 0 for the oracle */
  guint64 frame_ns;            /* cull + draw + glFinish */
  guint64 render_ns;           /* draw + glFinish */
  guint64 render_cpu_ns;       /* the renderer's CPU preparation (PlRenderStats.cpu_ns) */
  guint   cells_visited, objects_drawn, triangles_drawn;
  guint   triangles_submitted, draw_calls;
  /* With the truth (else 0): what the pixel reference shows and how the set compares. */
  guint   visible_objects, visible_triangles;
  guint   fn_triangles, fn_objects;
  guint   drawn_objects_truth, drawn_triangles_truth;   /* pl_id_compare()'s drawn counts */
} BenchFrame;

/* The summary of one method's tour (see bench_summarize()). */
typedef struct {
  gboolean ran;
  double   mean_fps, median_fps;         /* frames / total time; 1 / median frame time */
  double   mean_frame_ms, median_frame_ms, median_render_ms;
  double   median_cull_us, mean_cull_us;
  double   cpu_share;                    /* (cull + renderer CPU) / frame time, over the tour */
  double   objects_mean, triangles_mean, culled_pct, cells_mean;
  double   speedup_vs_none;              /* mean fps / none's mean fps (NAN without none) */
  double   oracle_ratio;                 /* mean frame time / the oracle's (NAN without it) */
  guint64  false_negatives, fn_triangles, fn_objects;   /* false_negatives = triangles + objects */
  guint    fn_frames;                    /* frames with a false negative */
  double   excess_objects, excess_triangles;   /* mean drawn / visible over frames that see something */
} BenchSummary;

typedef PL_ARRAY (guint32) BenchTriList;

/* The shared state of one benchmark run. */
typedef struct {
  const BenchRenderArgs *args;
  PlScene       *scene;
  PlModel       *model;
  PlCuller      *culler;
  PlEglContext  *egl;
  PlRenderer    *renderer;
  PlRenderOptions options;        /* the options of the timed tours */
  PlFramebuffer *framebuffer;
  PlIdPass      *id_pass;         /* NULL when no truth is needed */
  guint          width, height;
  guint          n_frames;
  PlView        *views;           /* n_frames */
  guint         *path_frames;     /* n_frames: the path index of each view */
  gboolean       use[BENCH_N_METHODS];
  gboolean       have_truth;      /* truth figures filled for every frame of every run */
  /* The pixel reference per frame, computed before any timing: the visible
   * triangles (the oracle's set) and the visible object count. */
  BenchTriList  *oracle_tris;     /* n_frames */
  guint         *oracle_objects;
  BenchFrame    *frames[BENCH_N_METHODS];    /* n_frames each, for the methods run */
  BenchSummary   summary[BENCH_N_METHODS];
  guint          total_triangles;
  gboolean       progress_color;  /* stderr is a terminal that takes ANSI colours */
  /* Filled by bench_write_charts(): the figures behind the charts, printed
   * by bench_report() after the table (text) or under "charts" (JSON). */
  cJSON         *chart_json;
  GString       *chart_text;
} BenchCtx;

/* Progress on stderr: a line rewritten in place on a colour terminal, else a
 * plain line every 10%. */
typedef struct {
  const BenchCtx *ctx;
  const char     *what;
  guint           total, last_decile;
  guint64         start_ns, last_ns;
} BenchProgress;

void bench_progress_begin (BenchProgress *p, const BenchCtx *ctx, const char *what, guint total);
void bench_progress_step  (BenchProgress *p, guint done);
void bench_progress_end   (BenchProgress *p);

/* The set of `method` for view i: the culler's (timed in set->stats.ns), or
 * the oracle's (needs the truth pass; stats.ns 0). */
void bench_method_set     (BenchCtx *ctx, guint method, guint i, PlVisibleSet *set);

/* Draws `set` (NULL: everything) for view i into the benchmark framebuffer
 * and waits for glFinish; fills the render part of `f`. */
void bench_draw_frame     (BenchCtx *ctx, guint i, const PlVisibleSet *set, BenchFrame *f);

/* Draws `warmup` frames spread over the views with `set` (NULL: everything)
 * or with `method`'s culler, untimed: llvmpipe and the driver's buffers are
 * warm before the first timed frame. */
void bench_warm_up        (BenchCtx *ctx, gint method, guint warmup, PlVisibleSet *scratch);

/* Median of v[0 .. n) (sorts v). 0 for n = 0. */
double bench_median       (double *v, guint n);

/* tool-bench-report.c: the summary of n frames (`truth`: the frames carry
 * pixel-reference figures). Ratios to none and to the oracle are left NAN. */
void     bench_summarize  (const BenchFrame *frames, guint n, guint total_triangles, gboolean truth,
                           BenchSummary *s);
/* Summarises every method run into ctx->summary, with the speedups against
 * none and the ratios to the oracle. */
void     bench_summarize_all (BenchCtx *ctx);
/* Prints the table, the paper's claims and the chart figures, or with
 * --json one object. `pvs` may be NULL (pvs+vfc not run). */
void     bench_report     (BenchCtx *ctx, const PlPvs *pvs);
/* Writes ctx->args->csv_file: a header and one row per frame per method.
 * FALSE with a message on stderr when it cannot be written. */
gboolean bench_write_csv  (const BenchCtx *ctx);

/* tool-bench-charts.c: the extra runs behind Figure 7 and Figures 10-12
 * and every chart, into ctx->args->svg_dir (SVG and PNG). FALSE with a
 * message on stderr when a file cannot be written. */
gboolean bench_write_charts (BenchCtx *ctx);

G_END_DECLS
