/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-bench.h: the entry of the rendering benchmark of `portolan-tool
 * bench` (without --no-render), called by tool-bench.c. Its internals are in
 * tool-bench-render.h. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* What the command line asked for; strings are borrowed from tool_bench(). */
typedef struct {
  const char *scene_file;
  const char *path_file;
  const char *methods;     /* comma-separated names, NULL: every method and the oracle */
  const char *size;        /* "WxH", NULL: 1280x1024 */
  const char *lighting;    /* "hw" or "sw", NULL: hw */
  const char *csv_file;    /* per-frame rows, NULL: none */
  const char *svg_dir;     /* charts, NULL: none */
  gint        frames;      /* frames spread over the path, <= 0: every frame */
  gint        repeat;      /* draws of each frame per method (>= 1); the figures are their medians */
  gboolean    truth;       /* compare every frame with the pixel reference */
  gboolean    no_illumination;  /* draw without shadow maps and floor reflection */
  gboolean    json;
} BenchRenderArgs;

/* Runs the rendering benchmark; returns the exit status (0 ok, 1 failure,
 * 2 usage). Only in builds with the renderer (PL_HAVE_RENDER). */
int tool_bench_render (const BenchRenderArgs *args);

G_END_DECLS
