/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-benchmark.h: the application measuring itself (portolan
 * --benchmark-tour): how long an interactive frame takes, how soon an edit
 * shows, and what the window costs while idle.
 *
 * A run on a window, in order:
 *  1. waits for the scene and its first frame, then sizes the window so the
 *     3D view is exactly `width` × `height` (default 1280×720) with the plan
 *     and the side panel beside it, as in use (the plan pane shrinks when the
 *     screen is too small for both; `view_only` hides both instead, to
 *     see what the rest of the window costs);
 *  2. computes the PVS, so the statistics panel compares with a real one,
 *     and draws `warmup_frames` frames of the first view (llvmpipe and the
 *     shader cache warm up on the first large draws);
 *  3. plays the tour with dv-object through the frame clock, as the play
 *     button does, for `tour_seconds` (0: to its end) at `speed` times real
 *     time. Every paint of the window is timed, from the frame clock's
 *     before-paint to its after-paint: the tour step, layout, the plan view,
 *     the 3D view's frame (which waits for its GL with glFinish() in this
 *     mode only, pl_gl_view_set_benchmark()) and GTK's compositing. Beside
 *     it the 3D view's own cull, submission and GL times, the main thread's
 *     and the whole process's CPU time per frame, and the time between the
 *     starts of successive frames;
 *  4. half way through the tour, closes an open door that the current
 *     frame's DV traversal crosses and that alone leads to some visible
 *     cells (win.toggle-door, as a click does), and checks that the very
 *     next frame no longer visits those cells; then opens it again (undo)
 *     and checks the frame after shows them again;
 *  5. after the tour, lets pending timeouts settle, then idles for
 *     `idle_seconds` measuring the process's CPU time (getrusage) and
 *     counting paints and 3D frames (none are expected).
 * Then "finished" is emitted; the report is ready as JSON and as text.
 * Timings are measurements for docs/benchmarks.md, never test assertions. */
#pragma once

#include <gtk/gtk.h>

#include "pl-window.h"

G_BEGIN_DECLS

typedef struct {
  guint  width, height;     /* the 3D view, pixels */
  double tour_seconds;      /* of wall time; 0: the whole tour */
  double speed;             /* tour playback, times real time */
  double idle_seconds;
  guint  warmup_frames;
  gboolean illumination;    /* FALSE: illumination textures off, as the preferences can */
  gboolean view_only;       /* hide the plan and the side panel: the window is the 3D view */
} PlBenchmarkOptions;

/* 1280×720, the whole tour at real speed, 5 s idle, 30 warm-up frames,
 * the settings' defaults (illumination textures on). */
void pl_benchmark_options_init (PlBenchmarkOptions *options);

#define PL_TYPE_BENCHMARK (pl_benchmark_get_type ())
G_DECLARE_FINAL_TYPE (PlBenchmark, pl_benchmark, PL, BENCHMARK, GObject)

/* A run on `window` (a weak reference: closing the window ends the run
 * with an error). Puts the window in benchmark mode. */
PlBenchmark *pl_benchmark_new        (PlWindow *window, const PlBenchmarkOptions *options);
/* Starts the run; "finished" (no arguments) is emitted at its end, from
 * the main loop. */
void         pl_benchmark_start      (PlBenchmark *bench);
gboolean     pl_benchmark_is_finished (PlBenchmark *bench);
/* NULL when the run measured what it should; else why not. */
const char  *pl_benchmark_get_error  (PlBenchmark *bench);
/* The report, once finished (newly allocated): one JSON object on one line
 * (keys in docs/benchmarks.md), or a few lines of text. */
char        *pl_benchmark_report_json (PlBenchmark *bench);
char        *pl_benchmark_report_text (PlBenchmark *bench);

G_END_DECLS
