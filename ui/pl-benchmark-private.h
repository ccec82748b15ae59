/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-benchmark-private.h: the benchmark's state, shared by pl-benchmark.c
 * (the run and its measurements) and pl-benchmark-report.c (the figures and
 * their JSON and text). */
#pragma once

#include "pl-benchmark.h"
#include "pl-window-private.h"
#include "pl-dv.h"

G_BEGIN_DECLS

typedef enum {
  PHASE_NEW,
  PHASE_WAIT,      /* for the scene and the first frame */
  PHASE_SIZE,      /* the 3D view to its size */
  PHASE_PVS,
  PHASE_WARMUP,
  PHASE_TOUR,
  PHASE_SETTLE,    /* pending label and plot timeouts run out */
  PHASE_IDLE,
  PHASE_DONE,
} BenchPhase;

/* One paint of the window in which the 3D view drew a tour frame. */
typedef struct {
  double work_ms;         /* before-paint to after-paint, wall clock */
  double interval_ms;     /* from the previous such paint's start to this one's */
  double main_cpu_ms;     /* main thread CPU since the previous such paint */
  double process_cpu_ms;  /* all threads' CPU (llvmpipe's included) since then */
} BenchPaint;

/* The 3D view's own share of one tour frame. */
typedef struct {
  double cull_us;         /* the culler */
  double cpu_ms;          /* cull plus draw submission */
  double gpu_ms;          /* glFinish() after the submission */
  double frame_ms;        /* the two together: the 3D view's whole frame */
} BenchGlFrame;

typedef enum { DOOR_LOOKING, DOOR_CLOSED, DOOR_REOPENED, DOOR_DONE } DoorStage;

/* The door closed half way through the tour and opened again. */
typedef struct {
  DoorStage stage;
  gboolean  measured;
  gint      opening;
  gint      tour_frame;
  guint     exclusive_cells;      /* cells only that door led to in the frame before */
  PlBitset  exclusive;
  guint     cells_before, cells_after, cells_reopened;
  guint     objects_before, objects_after, objects_reopened;
  guint     frames_to_effect;     /* frames drawn from the toggle to the one showing it: 1 at best */
  double    latency_ms;           /* toggle to the end of that frame's GL work */
  gboolean  effect_next_frame;    /* the first frame after closing visits none of those cells */
  gboolean  reopened_next_frame;  /* the first frame after opening visits them again */
  guint     toggle_serial;        /* the 3D view's frame count when toggled */
  gint64    toggle_us;
} BenchDoor;

struct _PlBenchmark {
  GObject            parent_instance;

  PlWindow          *window;          /* weak */
  PlBenchmarkOptions opt;
  BenchPhase         phase;
  char              *error;
  guint              timer;
  guint              finish_idle;
  gulong             frame_id, playing_id, before_id, after_id;
  GdkFrameClock     *clock;

  /* Sizing */
  guint              size_attempts;
  int                last_window_width;

  /* Warm-up and tour */
  guint              warm_left;
  gint64             tour_start_us;
  double             tour_wall_s;
  gint               first_tour_frame, last_tour_frame;
  gint64             paint_start_us;
  guint              paint_start_frames;
  gboolean           have_last_paint;
  gint64             last_paint_start_us;
  guint64            last_main_cpu_ns, last_process_cpu_ns;
  GArray            *paints;          /* BenchPaint */
  GArray            *gl;              /* BenchGlFrame */
  BenchDoor          door;
  PlVisibleSet       scratch;
  PlDvTrace         *trace;

  /* Idle */
  gint64             idle_start_us;
  guint64            idle_start_cpu_ns;
  guint              idle_start_frames;
  guint              idle_paints;
  guint              idle_frames;
  double             idle_wall_s;
  double             idle_cpu_ms;

  /* What was measured on */
  char              *scene_name;
  char              *renderer;
  char              *lighting;        /* the "lighting" setting: shader or software */
  gboolean           illumination;    /* illumination textures on */
  int                gl_width, gl_height;
  int                plan_width, window_width, window_height;
  guint              model_triangles;
};

/* Called with every tour frame (pl-benchmark-door.c): half way through the
 * run (`run_fraction` >= 0.5) closes a door the frame's DV traversal crosses
 * and that alone leads to some cells, checks the next frame, opens it again
 * (undo) and checks the frame after. */
void    _pl_benchmark_door_step      (PlBenchmark *self, const PlGlFrame *frame, double run_fraction);
/* Process and main-thread CPU time, nanoseconds. */
guint64 _pl_benchmark_process_cpu_ns (void);
guint64 _pl_benchmark_thread_cpu_ns  (void);

G_END_DECLS
