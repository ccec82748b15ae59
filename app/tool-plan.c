/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool plan: draws a storey's plan as the plan view does — cells
 * by culling state, DV's wedges (paper Figure 5) or the PVS overlay
 * (Figure 6) — into a PNG or SVG, and times the painter.
 *
 *   plan SCENE [--path FILE --frame N] [--method NAME] [--overlay dv|pvs]
 *        [--highlight STEP] [--size WxH] [--output FILE.png|FILE.svg]
 *        [--bench] [--json]
 *
 * --bench draws every frame of the path (or the one view 300 times) into
 * an ARGB image of the given size, as the plan view's cairo node is drawn,
 * and reports the median, 95th percentile and maximum of the painter's time
 * (wall clock, and this thread's CPU time, which a busy machine does not
 * inflate) beside the cull (with its DV trace) that precedes each frame;
 * and the CPU time of the way GTK draws the plan view's cairo node: the
 * drawing recorded, then replayed into an image. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <cairo.h>
#if CAIRO_HAS_SVG_SURFACE
#include <cairo-svg.h>
#endif

#include "tool-common.h"
#include "pl-plan-painter.h"
#include "pl-reference.h"
#include "pl-scene-io.h"
#include "pl-walk.h"

typedef struct {
  PlScene      *scene;
  PlModel      *model;
  PlCuller     *culler;
  PlPvs        *pvs;
  PlCullMethod  method;
  PlPlanOverlay overlay;
  PlVisibleSet  set;
  PlDvTrace    *trace;
  PlBitset      pvs_cells, pvs_objects;
} PlanCtx;

/* CPU time of this thread: what the painter costs, without the time the
 * machine gave to other processes meanwhile. */
static guint64
thread_cpu_ns (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_THREAD_CPUTIME_ID, &ts);
  return (guint64) ts.tv_sec * 1000000000u + (guint64) ts.tv_nsec;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

/* The view the plan shows with no path: the middle of the first cell of the
 * ground floor, looking east (as the application starts without a tour). */
static void
default_view (const PlScene *s, PlView *v)
{
  memset (v, 0, sizeof *v);
  for (guint i = 0; i < s->cells.n; i++)
    if (s->cells.v[i].storey == 0)
      {
        const PlBox2 *b = &s->cells.v[i].bounds;
        v->eye = pl_vec3 ((b->min.x + b->max.x) / 2, (b->min.y + b->max.y) / 2,
                          pl_scene_floor_z (s, 0) + PL_WALK_EYE_HEIGHT);
        break;
      }
  v->fov = 60 * G_PI / 180;
  v->aspect = 1.25;
  v->near = 0.05;
  v->far = 1000;
}

/* What the plan view does when the viewer moves: the culler's set, DV's
 * trace (the plan's wedges come from dv-object when the method is not DV),
 * and the PVS of the eye's cells. */
static void
cull (PlanCtx *c, const PlView *view)
{
  PlCullMethod m = c->overlay == PL_PLAN_OVERLAY_PVS ? PL_CULL_PVS_VFC : c->method;
  gboolean dv = m == PL_CULL_DV_OBJECT || m == PL_CULL_DV_POLYGON;
  pl_culler_run (c->culler, m, view, &c->set, dv ? c->trace : NULL);
  if (!dv && c->overlay == PL_PLAN_OVERLAY_DV)
    {
      PlVisibleSet scratch;
      pl_visible_set_init (&scratch, c->scene);
      pl_culler_run (c->culler, PL_CULL_DV_OBJECT, view, &scratch, c->trace);
      pl_visible_set_clear (&scratch);
    }
  pl_plan_pvs_of_view (c->pvs, c->scene, view, &c->pvs_cells, &c->pvs_objects);
}

static void
frame_for (PlanCtx *c, const PlView *view, gint highlight, PlPlanFrame *f)
{
  pl_plan_frame_init (f, c->scene, view->storey);
  f->model = c->model;
  f->view = view;
  f->set = &c->set;
  f->pvs_cells = c->pvs ? &c->pvs_cells : NULL;
  f->pvs_objects = c->pvs ? &c->pvs_objects : NULL;
  f->trace = c->overlay == PL_PLAN_OVERLAY_DV ? c->trace : NULL;
  f->highlight_step = highlight;
  f->overlay = c->overlay;
}

static void
fit (const PlanCtx *c, guint storey, int w, int h, PlPlanTransform *t)
{
  pl_plan_transform_init (t, w, h);
  PlBox2 box;
  pl_plan_storey_bounds (c->scene, storey, &box);
  pl_plan_transform_fit (t, &box, 16);
}

static gboolean
write_image (PlanCtx *c, PlPlanPainter *p, const PlView *view, gint highlight, int w, int h, const char *out)
{
  PlPlanTransform t;
  fit (c, view->storey, w, h, &t);
  PlPlanFrame f;
  frame_for (c, view, highlight, &f);
  cairo_surface_t *surface;
  gboolean svg = g_str_has_suffix (out, ".svg");
#if CAIRO_HAS_SVG_SURFACE
  if (svg)
    surface = cairo_svg_surface_create (out, w, h);
  else
#endif
    surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, w, h);
  cairo_t *cr = cairo_create (surface);
  pl_plan_painter_draw (p, cr, &t, &f);
  cairo_status_t status = cairo_status (cr);
  cairo_destroy (cr);
  if (status == CAIRO_STATUS_SUCCESS && !svg)
    status = cairo_surface_write_to_png (surface, out);
  cairo_surface_finish (surface);
  if (status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_status (surface);
  cairo_surface_destroy (surface);
  if (status != CAIRO_STATUS_SUCCESS)
    {
      g_printerr ("portolan-tool plan: %s: %s\n", out, cairo_status_to_string (status));
      return FALSE;
    }
  return TRUE;
}

typedef struct {
  double median, p95, max;
} Spread;

static Spread
spread (double *v, guint n)
{
  Spread s = { 0 };
  if (n == 0)
    return s;
  qsort (v, n, sizeof *v, cmp_double);
  s.median = n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
  s.p95 = v[MIN ((guint) ceil (0.95 * n) - 1, n - 1)];
  s.max = v[n - 1];
  return s;
}

static int
bench (PlanCtx *c, PlPlanPainter *p, const PlPath *path, const PlView *single, int w, int h, gboolean json)
{
  guint n = path ? path->frames : 300;
  g_autofree double *draw_ms = g_new (double, n);
  g_autofree double *cull_us = g_new (double, n);
  g_autofree double *cpu_ms = g_new (double, n);
  g_autofree double *gtk_ms = g_new (double, n);
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, w, h);
  PlPlanTransform t;
  fit (c, single->storey, w, h, &t);
  /* Ten untimed draws: fonts, glyph and pixman caches warm up once per process. */
  for (int pass = 0; pass < 2; pass++)
    for (guint i = 0; i < (pass ? n : MIN (n, 10u)); i++)
      {
        PlView view = *single;
        if (path)
          pl_reference_path_view (c->scene, path, i, &view);
        guint64 t0 = tool_now_ns ();
        cull (c, &view);
        guint64 t1 = tool_now_ns ();
        guint64 c1 = thread_cpu_ns ();
        PlPlanFrame f;
        frame_for (c, &view, -1, &f);
        cairo_t *cr = cairo_create (surface);
        pl_plan_painter_draw (p, cr, &t, &f);
        cairo_destroy (cr);
        cairo_surface_flush (surface);
        guint64 t2 = tool_now_ns ();
        guint64 c2 = thread_cpu_ns ();
        /* As the plan view's cairo node is drawn: recorded during the
         * snapshot, replayed into an image when GTK renders the node. */
        cairo_surface_t *rec = cairo_recording_surface_create (CAIRO_CONTENT_COLOR_ALPHA,
                                                               &(cairo_rectangle_t) { 0, 0, w, h });
        cr = cairo_create (rec);
        pl_plan_painter_draw (p, cr, &t, &f);
        cairo_destroy (cr);
        cr = cairo_create (surface);
        cairo_set_source_surface (cr, rec, 0, 0);
        cairo_paint (cr);
        cairo_destroy (cr);
        cairo_surface_flush (surface);
        cairo_surface_destroy (rec);
        guint64 c3 = thread_cpu_ns ();
        if (pass)
          {
            cpu_ms[i] = (c2 - c1) / 1e6;
            gtk_ms[i] = (c3 - c2) / 1e6;
            cull_us[i] = (t1 - t0) / 1e3;
            draw_ms[i] = (t2 - t1) / 1e6;
          }
      }
  cairo_surface_destroy (surface);
  Spread d = spread (draw_ms, n), k = spread (cull_us, n), u = spread (cpu_ms, n), g = spread (gtk_ms, n);
  const char *overlay = c->overlay == PL_PLAN_OVERLAY_PVS ? "pvs" : "dv";
  if (json)
    {
      cJSON *o = cJSON_CreateObject ();
      cJSON_AddNumberToObject (o, "frames", n);
      cJSON_AddNumberToObject (o, "width", w);
      cJSON_AddNumberToObject (o, "height", h);
      cJSON_AddStringToObject (o, "method", pl_cull_method_name (c->method));
      cJSON_AddStringToObject (o, "overlay", overlay);
      cJSON_AddNumberToObject (o, "draw_median_ms", d.median);
      cJSON_AddNumberToObject (o, "draw_p95_ms", d.p95);
      cJSON_AddNumberToObject (o, "draw_max_ms", d.max);
      cJSON_AddNumberToObject (o, "draw_cpu_median_ms", u.median);
      cJSON_AddNumberToObject (o, "draw_cpu_p95_ms", u.p95);
      cJSON_AddNumberToObject (o, "draw_cpu_max_ms", u.max);
      cJSON_AddNumberToObject (o, "record_replay_cpu_median_ms", g.median);
      cJSON_AddNumberToObject (o, "record_replay_cpu_p95_ms", g.p95);
      cJSON_AddNumberToObject (o, "record_replay_cpu_max_ms", g.max);
      cJSON_AddNumberToObject (o, "cull_median_us", k.median);
      tool_print_json (o);
    }
  else
    {
      g_print ("%u frames at %d×%d, method %s, %s overlay\n", n, w, h, pl_cull_method_name (c->method), overlay);
      g_print ("  plan drawing, wall clock: median %.2f ms, 95%% %.2f ms, max %.2f ms\n", d.median, d.p95, d.max);
      g_print ("  plan drawing, thread CPU: median %.2f ms, 95%% %.2f ms, max %.2f ms\n", u.median, u.p95, u.max);
      g_print ("  recorded, then replayed as GTK does, thread CPU: median %.2f ms, 95%% %.2f ms, max %.2f ms\n",
               g.median, g.p95, g.max);
      g_print ("  cull and trace before it: median %.1f µs\n", k.median);
    }
  return 0;
}

int
tool_plan (int argc, char **argv)
{
  g_autofree char *path_file = NULL, *method_name = NULL, *overlay_name = NULL, *size = NULL, *output = NULL;
  int frame = 0, highlight = -1;
  gboolean do_bench = FALSE, json = FALSE;
  GOptionEntry entries[] = {
    { "path", 0, 0, G_OPTION_ARG_FILENAME, &path_file, "Walkthrough path giving the viewer", "FILE" },
    { "frame", 0, 0, G_OPTION_ARG_INT, &frame, "Frame of the path to draw (default 0)", "N" },
    { "method", 0, 0, G_OPTION_ARG_STRING, &method_name, "Culler whose result colours the plan (default dv-object)", "NAME" },
    { "overlay", 0, 0, G_OPTION_ARG_STRING, &overlay_name, "dv: DV's wedges (Figure 5); pvs: PVS + VFC (Figure 6)", "dv|pvs" },
    { "highlight", 0, 0, G_OPTION_ARG_INT, &highlight, "Trace step to highlight", "STEP" },
    { "size", 0, 0, G_OPTION_ARG_STRING, &size, "Image size in pixels (default 900x700)", "WxH" },
    { "output", 'o', 0, G_OPTION_ARG_FILENAME, &output, "Write the plan to a PNG or SVG file", "FILE" },
    { "bench", 0, 0, G_OPTION_ARG_NONE, &do_bench, "Time the painter over the path's frames", NULL },
    { "json", 0, 0, G_OPTION_ARG_NONE, &json, "Print the timings as one JSON object", NULL },
    { NULL }
  };
  if (!tool_parse_options ("plan", "SCENE", "Draw a storey's plan with the culling result, as the plan view "
                           "shows it, into a PNG or SVG, or time the drawing (--bench).", entries, &argc, &argv))
    return 2;
  int w = 900, h = 700;
  if (argc != 2 || (output == NULL && !do_bench) ||
      (size != NULL && (sscanf (size, "%dx%d", &w, &h) != 2 || w < 16 || h < 16 || w > 16384 || h > 16384)))
    {
      g_printerr ("portolan-tool plan: expected SCENE and --output FILE or --bench (see --help)\n");
      return 2;
    }
  PlanCtx c = { 0 };
  c.method = PL_CULL_DV_OBJECT;
  if (method_name != NULL && !pl_cull_method_from_name (method_name, &c.method))
    {
      g_printerr ("portolan-tool plan: unknown method “%s”\n", method_name);
      return 2;
    }
  c.overlay = g_strcmp0 (overlay_name, "pvs") == 0 ? PL_PLAN_OVERLAY_PVS : PL_PLAN_OVERLAY_DV;
  if (overlay_name != NULL && c.overlay == PL_PLAN_OVERLAY_DV && strcmp (overlay_name, "dv") != 0)
    {
      g_printerr ("portolan-tool plan: --overlay is dv or pvs\n");
      return 2;
    }

  c.scene = tool_load_scene (argv[1]);
  if (c.scene == NULL)
    return 1;
  g_autoptr (PlPath) path = NULL;
  if (path_file != NULL)
    {
      g_autoptr (GError) error = NULL;
      path = pl_path_load (path_file, &error);
      if (path == NULL)
        {
          g_printerr ("%s\n", error->message);
          pl_scene_free (c.scene);
          return 1;
        }
    }
  c.model = pl_model_build (c.scene);
  c.culler = pl_culler_new (c.scene, c.model);
  c.trace = pl_dv_trace_new ();
  pl_visible_set_init (&c.set, c.scene);
  if (c.method == PL_CULL_PVS_VFC || c.overlay == PL_PLAN_OVERLAY_PVS)
    {
      g_autoptr (GError) error = NULL;
      c.pvs = pl_pvs_compute (c.scene, NULL, NULL, NULL, &error);
      if (c.pvs == NULL)
        g_printerr ("portolan-tool plan: no PVS: %s\n", error->message);
      pl_culler_set_pvs (c.culler, c.pvs);
    }

  PlView view;
  if (path != NULL)
    pl_reference_path_view (c.scene, path, (guint) CLAMP (frame, 0, (int) path->frames - 1), &view);
  else
    default_view (c.scene, &view);

  g_autoptr (PlPlanPainter) painter = pl_plan_painter_new ();
  int status = 0;
  if (output != NULL)
    {
      cull (&c, &view);
      status = write_image (&c, painter, &view, highlight, w, h, output) ? 0 : 1;
    }
  if (status == 0 && do_bench)
    status = bench (&c, painter, path, &view, w, h, json);

  pl_bitset_clear (&c.pvs_cells);
  pl_bitset_clear (&c.pvs_objects);
  pl_visible_set_clear (&c.set);
  pl_dv_trace_free (c.trace);
  pl_pvs_free (c.pvs);
  pl_culler_free (c.culler);
  pl_model_free (c.model);
  pl_scene_free (c.scene);
  return status;
}
