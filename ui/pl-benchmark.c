/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-benchmark.c: the benchmark's run — its phases and what each measures
 * (pl-benchmark.h). The figures and the report are in pl-benchmark-report.c. */
#define G_LOG_DOMAIN "pl-benchmark"
#include "config.h"

#include <time.h>
#include <sys/resource.h>

#include "pl-benchmark-private.h"

G_DEFINE_FINAL_TYPE (PlBenchmark, pl_benchmark, G_TYPE_OBJECT)

enum { SIGNAL_FINISHED, N_SIGNALS };
static guint signals[N_SIGNALS];

/* How long the scene and the first frame may take, and a PVS. */
#define WAIT_LIMIT_S   60
#define PVS_LIMIT_S    120
/* Sizing: attempts, 100 ms apart; the plan pane's least width. */
#define SIZE_ATTEMPTS  40
#define PLAN_MIN_WIDTH 240
/* After the tour: the statistics panel's label and plot timeouts, and the
 * frame clock, come to rest within this. */
#define SETTLE_MS      1500

void
pl_benchmark_options_init (PlBenchmarkOptions *o)
{
  o->width = 1280;
  o->height = 720;
  o->tour_seconds = 0;
  o->speed = 1;
  o->idle_seconds = 5;
  o->warmup_frames = 30;
  o->illumination = TRUE;
  o->view_only = FALSE;
}

guint64
_pl_benchmark_process_cpu_ns (void)
{
  struct rusage ru;
  getrusage (RUSAGE_SELF, &ru);
  return ((guint64) ru.ru_utime.tv_sec + (guint64) ru.ru_stime.tv_sec) * 1000000000u +
         ((guint64) ru.ru_utime.tv_usec + (guint64) ru.ru_stime.tv_usec) * 1000u;
}

guint64
_pl_benchmark_thread_cpu_ns (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &ts);
  return (guint64) ts.tv_sec * 1000000000u + (guint64) ts.tv_nsec;
}

static PlGlView *view_of (PlBenchmark *self) { return pl_window_get_gl_view (self->window); }
static PlDocument *doc_of (PlBenchmark *self) { return pl_window_get_document (self->window); }

/* ---- the end ---- */

static gboolean
emit_finished (gpointer data)
{
  PlBenchmark *self = data;
  self->finish_idle = 0;
  g_signal_emit (self, signals[SIGNAL_FINISHED], 0);
  return G_SOURCE_REMOVE;
}

static void
disconnect_all (PlBenchmark *self)
{
  g_clear_handle_id (&self->timer, g_source_remove);
  if (self->clock)
    {
      g_clear_signal_handler (&self->before_id, self->clock);
      g_clear_signal_handler (&self->after_id, self->clock);
      g_clear_object (&self->clock);
    }
  if (self->window)
    {
      g_clear_signal_handler (&self->frame_id, view_of (self));
      g_clear_signal_handler (&self->playing_id, view_of (self));
      pl_gl_view_set_benchmark (view_of (self), FALSE);
    }
}

/* Ends the run; `error` (may be NULL: success) says why it could not measure. */
static void
finish (PlBenchmark *self, const char *error)
{
  if (self->phase == PHASE_DONE)
    return;
  if (error != NULL && self->error == NULL)
    self->error = g_strdup (error);
  self->phase = PHASE_DONE;
  disconnect_all (self);
  if (self->window && pl_gl_view_get_playing (view_of (self)))
    g_object_set (self->window, "playing", FALSE, NULL);
  /* From the main loop: "finished" handlers may quit or destroy the window. */
  self->finish_idle = g_idle_add (emit_finished, self);
}

static void
on_window_gone (gpointer data, GObject *where_the_window_was)
{
  PlBenchmark *self = data;
  self->window = NULL;
  /* The 3D view's handlers went with it; the frame clock's are ours to drop. */
  self->frame_id = self->playing_id = 0;
  finish (self, "the window was closed");
}

/* ---- idle ---- */

static gboolean
idle_done (gpointer data)
{
  PlBenchmark *self = data;
  self->timer = 0;
  self->idle_wall_s = (g_get_monotonic_time () - self->idle_start_us) / 1e6;
  self->idle_cpu_ms = (_pl_benchmark_process_cpu_ns () - self->idle_start_cpu_ns) / 1e6;
  self->idle_frames = pl_gl_view_get_frame_count (view_of (self)) - self->idle_start_frames;
  finish (self, NULL);
  return G_SOURCE_REMOVE;
}

static gboolean
start_idle (gpointer data)
{
  PlBenchmark *self = data;
  self->timer = 0;
  self->phase = PHASE_IDLE;
  self->idle_paints = 0;
  self->idle_start_frames = pl_gl_view_get_frame_count (view_of (self));
  self->idle_start_us = g_get_monotonic_time ();
  self->idle_start_cpu_ns = _pl_benchmark_process_cpu_ns ();
  self->timer = g_timeout_add ((guint) (self->opt.idle_seconds * 1000), idle_done, self);
  return G_SOURCE_REMOVE;
}

static void
end_tour (PlBenchmark *self)
{
  if (self->phase != PHASE_TOUR)
    return;
  self->tour_wall_s = (g_get_monotonic_time () - self->tour_start_us) / 1e6;
  self->phase = PHASE_SETTLE;
  if (pl_gl_view_get_playing (view_of (self)))
    g_object_set (self->window, "playing", FALSE, NULL);
  g_clear_handle_id (&self->timer, g_source_remove);
  self->timer = g_timeout_add (SETTLE_MS, start_idle, self);
}

static void
on_playing_notify (GObject *view, GParamSpec *pspec, gpointer data)
{
  PlBenchmark *self = data;
  if (self->phase == PHASE_TOUR && !pl_gl_view_get_playing (PL_GL_VIEW (view)))
    end_tour (self);   /* the tour came to its end */
}

/* ---- per frame ---- */

static void
on_before_paint (GdkFrameClock *clock, gpointer data)
{
  PlBenchmark *self = data;
  self->paint_start_us = g_get_monotonic_time ();
  self->paint_start_frames = self->window ? pl_gl_view_get_frame_count (view_of (self)) : 0;
}

/* A paint in which the 3D view drew a tour frame is one sample: its work,
 * and the time and CPU since the previous one. */
static void
on_after_paint (GdkFrameClock *clock, gpointer data)
{
  PlBenchmark *self = data;
  if (self->window == NULL)
    return;
  if (self->phase == PHASE_IDLE)
    {
      self->idle_paints++;
      return;
    }
  if (self->phase != PHASE_TOUR)
    return;
  gint64 now = g_get_monotonic_time ();
  if (pl_gl_view_get_frame_count (view_of (self)) == self->paint_start_frames)
    return;
  /* From the start of one paint to the start of the next: the frame
   * clock's own frame times are aligned to its refresh period, not to when
   * the paints really began. */
  gint64 paint_start = self->paint_start_us;
  guint64 main_cpu = _pl_benchmark_thread_cpu_ns (), process_cpu = _pl_benchmark_process_cpu_ns ();
  if (self->have_last_paint)
    {
      BenchPaint p = {
        .work_ms = (now - self->paint_start_us) / 1e3,
        .interval_ms = (paint_start - self->last_paint_start_us) / 1e3,
        .main_cpu_ms = (main_cpu - self->last_main_cpu_ns) / 1e6,
        .process_cpu_ms = (process_cpu - self->last_process_cpu_ns) / 1e6,
      };
      g_array_append_val (self->paints, p);
    }
  self->have_last_paint = TRUE;
  self->last_paint_start_us = paint_start;
  self->last_main_cpu_ns = main_cpu;
  self->last_process_cpu_ns = process_cpu;
}

static void start_tour (PlBenchmark *self);

static void
on_frame (PlGlView *view, gpointer frame_ptr, gpointer data)
{
  PlBenchmark *self = data;
  const PlGlFrame *f = frame_ptr;
  if (self->phase == PHASE_WARMUP)
    {
      if (self->warm_left > 0)
        self->warm_left--;
      if (self->warm_left == 0)
        start_tour (self);
      else
        gtk_gl_area_queue_render (GTK_GL_AREA (view));
      return;
    }
  if (self->phase != PHASE_TOUR || f->tour_frame < 0)
    return;
  BenchGlFrame g = { f->cull.ns / 1e3, f->cpu_ns / 1e6, f->finish_ns / 1e6, (f->cpu_ns + f->finish_ns) / 1e6 };
  g_array_append_val (self->gl, g);
  if (self->first_tour_frame < 0)
    self->first_tour_frame = f->tour_frame;
  self->last_tour_frame = MAX (self->last_tour_frame, f->tour_frame);
  double run_s = (g_get_monotonic_time () - self->tour_start_us) / 1e6;
  /* Half way through the run: through the wall time when it is limited,
   * else through the tour. */
  const PlPath *tour = pl_document_get_tour (doc_of (self));
  double fraction = self->opt.tour_seconds > 0 ? run_s / self->opt.tour_seconds
                    : tour && tour->frames > 1 ? (double) f->tour_frame / (tour->frames - 1) : 1.0;
  _pl_benchmark_door_step (self, f, fraction);
  if (self->opt.tour_seconds > 0 && run_s >= self->opt.tour_seconds)
    end_tour (self);
}

/* ---- phases before the tour ---- */

static void
start_tour (PlBenchmark *self)
{
  self->phase = PHASE_TOUR;
  self->first_tour_frame = self->last_tour_frame = -1;
  self->have_last_paint = FALSE;
  g_array_set_size (self->paints, 0);
  g_array_set_size (self->gl, 0);
  pl_gl_view_set_tour_speed (view_of (self), self->opt.speed);
  self->tour_start_us = g_get_monotonic_time ();
  g_object_set (self->window, "playing", TRUE, NULL);
  if (!pl_gl_view_get_playing (view_of (self)))
    finish (self, "the scene has no tour to play");
}

static void
start_warmup (PlBenchmark *self)
{
  PlGlView *view = view_of (self);
  self->phase = PHASE_WARMUP;
  g_object_set (self->window, "method", "dv-object", NULL);
  pl_gl_view_reset_camera (view);
  self->warm_left = MAX (self->opt.warmup_frames, 1u);
  gtk_gl_area_queue_render (GTK_GL_AREA (view));
}

static gboolean
pvs_poll (gpointer data)
{
  PlBenchmark *self = data;
  PlDocument *doc = doc_of (self);
  if (!pl_document_is_computing_pvs (doc) && pl_document_get_pvs (doc) != NULL)
    {
      self->timer = 0;
      start_warmup (self);
      return G_SOURCE_REMOVE;
    }
  if (++self->size_attempts > PVS_LIMIT_S * 10)
    {
      self->timer = 0;
      finish (self, "the PVS did not finish in time");
      return G_SOURCE_REMOVE;
    }
  return G_SOURCE_CONTINUE;
}

static void
start_pvs (PlBenchmark *self)
{
  self->phase = PHASE_PVS;
  self->size_attempts = 0;
  PlDocument *doc = doc_of (self);
  if (pl_document_get_pvs (doc) == NULL || pl_document_pvs_is_stale (doc))
    gtk_widget_activate_action (GTK_WIDGET (self->window), "win.recompute-pvs", NULL);
  self->timer = g_timeout_add (100, pvs_poll, self);
}

/* Grows or shrinks the window by what the 3D view lacks; when the window
 * cannot grow (the screen is too small) the plan pane gives up width. */
static gboolean
size_step (gpointer data)
{
  PlBenchmark *self = data;
  GtkWidget *gl = GTK_WIDGET (view_of (self));
  GtkWindow *win = GTK_WINDOW (self->window);
  int w = gtk_widget_get_width (gl), h = gtk_widget_get_height (gl);
  int dw = (int) self->opt.width - w, dh = (int) self->opt.height - h;
  if (dw == 0 && dh == 0)
    {
      self->timer = 0;
      self->gl_width = w;
      self->gl_height = h;
      self->plan_width = gtk_paned_get_position (self->window->main_paned);
      self->window_width = gtk_widget_get_width (GTK_WIDGET (win));
      self->window_height = gtk_widget_get_height (GTK_WIDGET (win));
      start_pvs (self);
      return G_SOURCE_REMOVE;
    }
  if (++self->size_attempts > SIZE_ATTEMPTS)
    {
      self->timer = 0;
      g_autofree char *msg = g_strdup_printf ("could not make the 3D view %u×%u (it is %d×%d): the screen is too small",
                                              self->opt.width, self->opt.height, w, h);
      finish (self, msg);
      return G_SOURCE_REMOVE;
    }
  int window_width = gtk_widget_get_width (GTK_WIDGET (win));
  if (dw > 0 && self->size_attempts > 1 && window_width == self->last_window_width)
    {
      int plan = gtk_paned_get_position (self->window->main_paned);
      gtk_paned_set_position (self->window->main_paned, MAX (PLAN_MIN_WIDTH, plan - dw));
    }
  self->last_window_width = window_width;
  int dwidth, dheight;
  gtk_window_get_default_size (win, &dwidth, &dheight);
  if (dwidth <= 0 || dheight <= 0)
    {
      dwidth = window_width;
      dheight = gtk_widget_get_height (GTK_WIDGET (win));
    }
  gtk_window_set_default_size (win, dwidth + dw, dheight + dh);
  return G_SOURCE_CONTINUE;
}

static void
start_size (PlBenchmark *self)
{
  self->phase = PHASE_SIZE;
  self->size_attempts = 0;
  self->last_window_width = -1;
  /* Growth goes to the 3D view; the plan and the side panel keep theirs. */
  gtk_paned_set_resize_start_child (self->window->main_paned, FALSE);
  g_object_set (self->window, "side-panel-visible", !self->opt.view_only, NULL);
  gtk_widget_set_visible (GTK_WIDGET (self->window->plan_view_slot), !self->opt.view_only);
  /* As the preferences would set it (the settings of a benchmark run live
   * in memory only). */
  if (!self->opt.illumination)
    g_settings_set_boolean (self->window->settings, "illumination-textures", FALSE);
  self->illumination = g_settings_get_boolean (self->window->settings, "illumination-textures");
  g_autofree char *lighting = g_settings_get_string (self->window->settings, "lighting");
  self->lighting = g_strdup (lighting);
  if (gtk_window_is_maximized (GTK_WINDOW (self->window)))
    gtk_window_unmaximize (GTK_WINDOW (self->window));
  self->timer = g_timeout_add (100, size_step, self);
}

static gboolean
wait_poll (gpointer data)
{
  PlBenchmark *self = data;
  PlDocument *doc = doc_of (self);
  PlGlView *view = view_of (self);
  if (pl_document_get_scene (doc) != NULL && pl_gl_view_get_frame_count (view) > 0 &&
      gtk_widget_get_frame_clock (GTK_WIDGET (self->window)) != NULL)
    {
      self->timer = 0;
      if (pl_document_get_tour (doc) == NULL)
        {
          finish (self, "the scene has no tour to play");
          return G_SOURCE_REMOVE;
        }
      self->scene_name = g_strdup (pl_document_get_title (doc));
      self->renderer = g_strdup (pl_gl_view_get_gl_renderer (view));
      self->model_triangles = pl_model_n_triangles (pl_document_get_model (doc));
      pl_visible_set_init (&self->scratch, pl_document_get_scene (doc));
      self->clock = g_object_ref (gtk_widget_get_frame_clock (GTK_WIDGET (self->window)));
      self->before_id = g_signal_connect (self->clock, "before-paint", G_CALLBACK (on_before_paint), self);
      self->after_id = g_signal_connect (self->clock, "after-paint", G_CALLBACK (on_after_paint), self);
      self->frame_id = g_signal_connect (view, "frame", G_CALLBACK (on_frame), self);
      self->playing_id = g_signal_connect (view, "notify::playing", G_CALLBACK (on_playing_notify), self);
      pl_gl_view_set_benchmark (view, TRUE);
      start_size (self);
      return G_SOURCE_REMOVE;
    }
  if (++self->size_attempts > WAIT_LIMIT_S * 10)
    {
      self->timer = 0;
      finish (self, pl_document_get_scene (doc) ? "the 3D view drew no frame" : "no scene is open");
      return G_SOURCE_REMOVE;
    }
  return G_SOURCE_CONTINUE;
}

void
pl_benchmark_start (PlBenchmark *self)
{
  g_return_if_fail (self->phase == PHASE_NEW);
  if (self->window == NULL)
    {
      finish (self, "the window was closed");
      return;
    }
  self->phase = PHASE_WAIT;
  self->size_attempts = 0;
  self->timer = g_timeout_add (100, wait_poll, self);
}

gboolean pl_benchmark_is_finished (PlBenchmark *self) { return self->phase == PHASE_DONE && self->finish_idle == 0; }
const char *pl_benchmark_get_error (PlBenchmark *self) { return self->error; }

/* ---- object ---- */

static void
pl_benchmark_dispose (GObject *object)
{
  PlBenchmark *self = PL_BENCHMARK (object);
  disconnect_all (self);
  g_clear_handle_id (&self->finish_idle, g_source_remove);
  if (self->window)
    g_object_weak_unref (G_OBJECT (self->window), on_window_gone, self);
  self->window = NULL;
  G_OBJECT_CLASS (pl_benchmark_parent_class)->dispose (object);
}

static void
pl_benchmark_finalize (GObject *object)
{
  PlBenchmark *self = PL_BENCHMARK (object);
  g_array_unref (self->paints);
  g_array_unref (self->gl);
  pl_bitset_clear (&self->door.exclusive);
  pl_visible_set_clear (&self->scratch);
  pl_dv_trace_free (self->trace);
  g_free (self->error);
  g_free (self->scene_name);
  g_free (self->renderer);
  g_free (self->lighting);
  G_OBJECT_CLASS (pl_benchmark_parent_class)->finalize (object);
}

static void
pl_benchmark_class_init (PlBenchmarkClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  object_class->dispose = pl_benchmark_dispose;
  object_class->finalize = pl_benchmark_finalize;
  signals[SIGNAL_FINISHED] = g_signal_new ("finished", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL,
                                           NULL, G_TYPE_NONE, 0);
}

static void
pl_benchmark_init (PlBenchmark *self)
{
  self->paints = g_array_new (FALSE, FALSE, sizeof (BenchPaint));
  self->gl = g_array_new (FALSE, FALSE, sizeof (BenchGlFrame));
  self->trace = pl_dv_trace_new ();
  self->door.opening = -1;
  self->door.tour_frame = -1;
  self->first_tour_frame = self->last_tour_frame = -1;
  pl_benchmark_options_init (&self->opt);
}

PlBenchmark *
pl_benchmark_new (PlWindow *window, const PlBenchmarkOptions *options)
{
  PlBenchmark *self = g_object_new (PL_TYPE_BENCHMARK, NULL);
  if (options)
    self->opt = *options;
  self->opt.width = MAX (self->opt.width, 16u);
  self->opt.height = MAX (self->opt.height, 16u);
  if (self->opt.speed <= 0)
    self->opt.speed = 1;
  self->opt.idle_seconds = MAX (self->opt.idle_seconds, 0.1);
  self->window = window;
  g_object_weak_ref (G_OBJECT (window), on_window_gone, self);
  pl_window_set_benchmark_mode (window, TRUE);
  return self;
}
