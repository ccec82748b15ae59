/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-benchmark-report.c: the benchmark's figures — medians and tails of
 * the samples pl-benchmark.c took, the door's check, the idle CPU — as one
 * JSON object and as text. */
#define G_LOG_DOMAIN "pl-benchmark"
#include "config.h"

#include <stdlib.h>
#include <cjson/cJSON.h>

#include "pl-benchmark-private.h"

/* The targets of issue 5: an interactive frame in under 16 ms — judged by
 * the 95th percentile, so the odd slow frame is seen but does not decide;
 * both for the 3D view's own frame (cull, submission, GL) and for the
 * window's whole paint (with the plan, the statistics and GTK's
 * compositing) — and an idle window costing under 1% of one core. */
#define FRAME_TARGET_MS     16.0
#define IDLE_TARGET_PERCENT 1.0

typedef struct {
  guint  n;
  double median, p95, p99, max, mean;
} Spread;

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

/* Order statistics of `n` values (sorted in place); nearest-rank percentiles. */
static Spread
spread (double *v, guint n)
{
  Spread s = { n, 0, 0, 0, 0, 0 };
  if (n == 0)
    return s;
  qsort (v, n, sizeof *v, cmp_double);
  double sum = 0;
  for (guint i = 0; i < n; i++)
    sum += v[i];
  s.median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  s.p95 = v[MIN ((guint) (0.95 * n + 0.999999) - 1, n - 1)];
  s.p99 = v[MIN ((guint) (0.99 * n + 0.999999) - 1, n - 1)];
  s.max = v[n - 1];
  s.mean = sum / n;
  return s;
}

/* The spread of one field of an array of structs. */
static Spread
spread_of (GArray *a, gsize offset)
{
  g_autofree double *v = g_new (double, MAX (a->len, 1u));
  for (guint i = 0; i < a->len; i++)
    v[i] = *(const double *) (a->data + (gsize) i * g_array_get_element_size (a) + offset);
  return spread (v, a->len);
}

typedef struct {
  Spread work, interval, main_cpu, process_cpu, cull, gl_cpu, gl_gpu, gl_frame;
  guint  over_target, late;
  double idle_percent;
  gboolean frame_ok, view_ok, door_ok, idle_ok;
} Figures;

static void
figures (PlBenchmark *self, Figures *f)
{
  f->work = spread_of (self->paints, G_STRUCT_OFFSET (BenchPaint, work_ms));
  f->interval = spread_of (self->paints, G_STRUCT_OFFSET (BenchPaint, interval_ms));
  f->main_cpu = spread_of (self->paints, G_STRUCT_OFFSET (BenchPaint, main_cpu_ms));
  f->process_cpu = spread_of (self->paints, G_STRUCT_OFFSET (BenchPaint, process_cpu_ms));
  f->cull = spread_of (self->gl, G_STRUCT_OFFSET (BenchGlFrame, cull_us));
  f->gl_cpu = spread_of (self->gl, G_STRUCT_OFFSET (BenchGlFrame, cpu_ms));
  f->gl_gpu = spread_of (self->gl, G_STRUCT_OFFSET (BenchGlFrame, gpu_ms));
  f->gl_frame = spread_of (self->gl, G_STRUCT_OFFSET (BenchGlFrame, frame_ms));
  f->over_target = f->late = 0;
  for (guint i = 0; i < self->paints->len; i++)
    {
      const BenchPaint *p = &g_array_index (self->paints, BenchPaint, i);
      f->over_target += p->work_ms > FRAME_TARGET_MS;
      /* A frame clock at 60 Hz: more than one and a half periods is a missed frame. */
      f->late += p->interval_ms > 1.5 * 1000.0 / 60;
    }
  f->idle_percent = self->idle_wall_s > 0 ? 100.0 * self->idle_cpu_ms / (self->idle_wall_s * 1000) : 0;
  f->frame_ok = f->work.n > 0 && f->work.p95 < FRAME_TARGET_MS;
  f->view_ok = f->gl_frame.n > 0 && f->gl_frame.p95 < FRAME_TARGET_MS;
  f->door_ok = self->door.measured && self->door.effect_next_frame && self->door.reopened_next_frame;
  f->idle_ok = self->idle_wall_s > 0 && f->idle_percent < IDLE_TARGET_PERCENT && self->idle_frames == 0;
}

/* "cairo" or "gl": GTK's renderer of the benchmarked window. */
static const char *
window_drawing (PlBenchmark *self)
{
  if (self->window == NULL)
    return "";
  GskRenderer *r = gtk_native_get_renderer (GTK_NATIVE (self->window));
  return r == NULL ? "" : GSK_IS_CAIRO_RENDERER (r) ? "cairo" : "gl";
}

static cJSON *
spread_json (const Spread *s)
{
  cJSON *o = cJSON_CreateObject ();
  cJSON_AddNumberToObject (o, "median", s->median);
  cJSON_AddNumberToObject (o, "p95", s->p95);
  cJSON_AddNumberToObject (o, "p99", s->p99);
  cJSON_AddNumberToObject (o, "max", s->max);
  cJSON_AddNumberToObject (o, "mean", s->mean);
  return o;
}

char *
pl_benchmark_report_json (PlBenchmark *self)
{
  Figures f;
  figures (self, &f);
  cJSON *o = cJSON_CreateObject ();
  cJSON_AddBoolToObject (o, "ok", self->error == NULL);
  if (self->error)
    cJSON_AddStringToObject (o, "error", self->error);
  cJSON_AddStringToObject (o, "scene", self->scene_name ? self->scene_name : "");
  cJSON_AddStringToObject (o, "renderer", self->renderer ? self->renderer : "");
  cJSON_AddStringToObject (o, "window_drawing", window_drawing (self));
  cJSON_AddNumberToObject (o, "model_triangles", self->model_triangles);
  cJSON_AddStringToObject (o, "method", "dv-object");
  cJSON_AddStringToObject (o, "lighting", self->lighting ? self->lighting : "");
  cJSON_AddBoolToObject (o, "illumination_textures", self->illumination);
  cJSON_AddNumberToObject (o, "gl_width", self->gl_width);
  cJSON_AddNumberToObject (o, "gl_height", self->gl_height);
  cJSON_AddBoolToObject (o, "view_only", self->opt.view_only);
  cJSON_AddNumberToObject (o, "plan_width", self->opt.view_only ? 0 : self->plan_width);
  cJSON_AddNumberToObject (o, "window_width", self->window_width);
  cJSON_AddNumberToObject (o, "window_height", self->window_height);

  cJSON *tour = cJSON_AddObjectToObject (o, "tour");
  cJSON_AddNumberToObject (tour, "speed", self->opt.speed);
  cJSON_AddNumberToObject (tour, "seconds", self->tour_wall_s);
  cJSON_AddNumberToObject (tour, "first_frame", self->first_tour_frame);
  cJSON_AddNumberToObject (tour, "last_frame", self->last_tour_frame);
  cJSON_AddNumberToObject (tour, "frames", self->gl->len);
  cJSON_AddNumberToObject (tour, "paints", self->paints->len);
  cJSON_AddItemToObject (tour, "frame_work_ms", spread_json (&f.work));
  cJSON_AddItemToObject (tour, "frame_interval_ms", spread_json (&f.interval));
  cJSON_AddItemToObject (tour, "main_thread_cpu_ms", spread_json (&f.main_cpu));
  cJSON_AddItemToObject (tour, "process_cpu_ms", spread_json (&f.process_cpu));
  cJSON_AddItemToObject (tour, "cull_us", spread_json (&f.cull));
  cJSON_AddItemToObject (tour, "gl_cpu_ms", spread_json (&f.gl_cpu));
  cJSON_AddItemToObject (tour, "gl_gpu_ms", spread_json (&f.gl_gpu));
  cJSON_AddItemToObject (tour, "view_frame_ms", spread_json (&f.gl_frame));
  cJSON_AddNumberToObject (tour, "frames_over_16ms", f.over_target);
  cJSON_AddNumberToObject (tour, "late_frames", f.late);

  const BenchDoor *d = &self->door;
  cJSON *door = cJSON_AddObjectToObject (o, "door");
  cJSON_AddBoolToObject (door, "measured", d->measured);
  cJSON_AddNumberToObject (door, "opening", d->opening);
  cJSON_AddNumberToObject (door, "tour_frame", d->tour_frame);
  cJSON_AddNumberToObject (door, "exclusive_cells", d->exclusive_cells);
  cJSON_AddNumberToObject (door, "frames_to_effect", d->frames_to_effect);
  cJSON_AddNumberToObject (door, "latency_ms", d->latency_ms);
  cJSON_AddBoolToObject (door, "effect_next_frame", d->effect_next_frame);
  cJSON_AddBoolToObject (door, "reopened_next_frame", d->reopened_next_frame);
  cJSON_AddNumberToObject (door, "cells_before", d->cells_before);
  cJSON_AddNumberToObject (door, "cells_after", d->cells_after);
  cJSON_AddNumberToObject (door, "cells_reopened", d->cells_reopened);
  cJSON_AddNumberToObject (door, "objects_before", d->objects_before);
  cJSON_AddNumberToObject (door, "objects_after", d->objects_after);
  cJSON_AddNumberToObject (door, "objects_reopened", d->objects_reopened);

  cJSON *idle = cJSON_AddObjectToObject (o, "idle");
  cJSON_AddNumberToObject (idle, "seconds", self->idle_wall_s);
  cJSON_AddNumberToObject (idle, "cpu_ms", self->idle_cpu_ms);
  cJSON_AddNumberToObject (idle, "cpu_percent", f.idle_percent);
  cJSON_AddNumberToObject (idle, "frames", self->idle_frames);
  cJSON_AddNumberToObject (idle, "paints", self->idle_paints);

  cJSON *targets = cJSON_AddObjectToObject (o, "targets");
  cJSON_AddBoolToObject (targets, "view_frame_under_16ms", f.view_ok);
  cJSON_AddBoolToObject (targets, "frame_under_16ms", f.frame_ok);
  cJSON_AddBoolToObject (targets, "door_within_one_frame", f.door_ok);
  cJSON_AddBoolToObject (targets, "idle_cpu_near_zero", f.idle_ok);

  char *text = cJSON_PrintUnformatted (o);
  cJSON_Delete (o);
  char *out = g_strdup (text);
  cJSON_free (text);
  return out;
}

static const char *
verdict (gboolean ok)
{
  return ok ? "met" : "MISSED";
}

char *
pl_benchmark_report_text (PlBenchmark *self)
{
  Figures f;
  figures (self, &f);
  GString *s = g_string_new (NULL);
  if (self->error)
    g_string_append_printf (s, "benchmark failed: %s\n", self->error);
  g_string_append_printf (s, "%s, dv-object, 3D view %d×%d (plan %d px, window %d×%d), %s lighting, "
                          "illumination textures %s, %s, window drawn with %s\n",
                          self->scene_name ? self->scene_name : "(no scene)", self->gl_width, self->gl_height,
                          self->opt.view_only ? 0 : self->plan_width, self->window_width, self->window_height,
                          self->lighting ? self->lighting : "?", self->illumination ? "on" : "off",
                          self->renderer ? self->renderer : "(no GL)", window_drawing (self));
  g_string_append_printf (s, "tour: %.1f s at %.3g× speed, tour frames %d to %d, %u frames drawn\n",
                          self->tour_wall_s, self->opt.speed, self->first_tour_frame, self->last_tour_frame,
                          self->gl->len);
  g_string_append_printf (s, "  window's frame (the whole paint): median %.2f ms, 95%% %.2f ms, 99%% %.2f ms, "
                          "max %.2f ms; %u over 16 ms — %s\n", f.work.median, f.work.p95, f.work.p99, f.work.max,
                          f.over_target, verdict (f.frame_ok));
  g_string_append_printf (s, "  frame interval: median %.2f ms, 95%% %.2f ms, max %.2f ms; %u late\n",
                          f.interval.median, f.interval.p95, f.interval.max, f.late);
  g_string_append_printf (s, "  3D view's frame (cull, submission, glFinish): median %.2f ms, 95%% %.2f ms, max %.2f ms "
                          "— %s; cull median %.1f µs, CPU median %.2f ms, GL median %.2f ms\n", f.gl_frame.median,
                          f.gl_frame.p95, f.gl_frame.max, verdict (f.view_ok), f.cull.median, f.gl_cpu.median,
                          f.gl_gpu.median);
  g_string_append_printf (s, "  CPU per frame: main thread median %.2f ms, whole process median %.2f ms\n",
                          f.main_cpu.median, f.process_cpu.median);
  const BenchDoor *d = &self->door;
  if (d->measured)
    g_string_append_printf (s, "door %d at tour frame %d: closed, the next frame (%u after) visits %u → %u cells "
                            "(%u hidden behind it), %u → %u objects, %.1f ms after the click; opened again: %u cells "
                            "— %s\n", d->opening, d->tour_frame, d->frames_to_effect, d->cells_before, d->cells_after,
                            d->exclusive_cells, d->objects_before, d->objects_after, d->latency_ms, d->cells_reopened,
                            verdict (f.door_ok));
  else
    g_string_append (s, "door: not measured (no open door in sight hid anything during the run) — MISSED\n");
  g_string_append_printf (s, "idle: %.1f s, %.1f ms of CPU (%.3f %%), %u frames, %u paints — %s\n",
                          self->idle_wall_s, self->idle_cpu_ms, f.idle_percent, self->idle_frames, self->idle_paints,
                          verdict (f.idle_ok));
  return g_string_free (s, FALSE);
}
