/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-common.h: shared plumbing for portolan-tool subcommands. */
#pragma once

#include <glib.h>
#include <cjson/cJSON.h>

#include "pl-scene.h"

G_BEGIN_DECLS

/* A subcommand: returns the process exit status (0 ok, 1 failure, 2 usage). */
typedef int (*ToolCommandFunc) (int argc, char **argv);

typedef struct {
  const char     *name;
  const char     *summary;
  ToolCommandFunc func;
} ToolCommand;

/* Parses options with GOptionContext; on error prints it and returns FALSE.
 * `parameter` is the usage line after the subcommand name ("SCENE"). */
gboolean tool_parse_options (const char *command, const char *parameter, const char *summary,
                             GOptionEntry *entries, int *argc, char ***argv);

/* Loads a scene, printing the loader's message to stderr on failure. */
PlScene *tool_load_scene    (const char *path);

/* Prints `json` on stdout as one object followed by a newline, then frees it. */
void     tool_print_json    (cJSON *json);

/* Monotonic nanoseconds. */
guint64  tool_now_ns        (void);

/* The median of v[0..n) (the mean of the middle two for even n; 0 for
 * n = 0). Sorts v in place. */
double   tool_median        (double *v, guint n);

/* Parses "WxH" (or "WXH"), both whole numbers in 1..16384 and nothing
 * after; FALSE (width and height untouched) otherwise. */
gboolean tool_parse_size    (const char *text, guint *width, guint *height);

/* Subcommands (one file each: tool-NAME.c). */
int tool_validate (int argc, char **argv);
int tool_stats    (int argc, char **argv);
int tool_generate (int argc, char **argv);
int tool_verify   (int argc, char **argv);
int tool_bench    (int argc, char **argv);
int tool_plan     (int argc, char **argv);   /* only with PL_HAVE_DRAW */

G_END_DECLS
