/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tool-run.h: shared by the tests that run portolan-tool as a program
 * (test-bench.c, test-verify.c): running it, finding the bundled
 * resources, reading numbers from its JSON, and skipping without headless
 * EGL. The tool's path is the test program's first argument
 * (tests/meson.build); tool_run_init() takes it. */
#pragma once

#include <sys/wait.h>
#include <glib.h>
#include <cjson/cJSON.h>

#include "pl-egl.h"

static const char *tool_run_path;
static gboolean tool_run_have_egl;

/* After g_test_init(): takes the tool's path from argv[1] (the test fails
 * without it) and probes headless EGL once, so that a machine without it
 * skips instead of failing. The display is never terminated (PLATFORM.md). */
static inline void
tool_run_init (int argc, char **argv, const char *program)
{
  if (argc < 2)
    g_error ("usage: %s PATH-TO-portolan-tool", program);
  tool_run_path = argv[1];
  g_autoptr (GError) error = NULL;
  PlEglContext *ctx = pl_egl_context_new (&error);
  tool_run_have_egl = ctx != NULL;
  pl_egl_context_free (ctx);
}

/* Runs portolan-tool with `args` (NULL-terminated); returns the exit status
 * and the outputs (caller frees; NULL for one not wanted). TERM is set so
 * that only the isatty test decides whether progress is coloured. */
static inline int
tool_run (const char *const *args, char **out, char **err)
{
  g_autoptr (GPtrArray) argv = g_ptr_array_new ();
  g_ptr_array_add (argv, (gpointer) tool_run_path);
  for (guint i = 0; args[i]; i++)
    g_ptr_array_add (argv, (gpointer) args[i]);
  g_ptr_array_add (argv, NULL);
  g_auto (GStrv) env = g_get_environ ();
  env = g_environ_setenv (env, "TERM", "xterm-256color", TRUE);
  env = g_environ_unsetenv (env, "NO_COLOR");
  int status = 0;
  g_autoptr (GError) error = NULL;
  g_assert_true (g_spawn_sync (NULL, (char **) argv->pdata, env, G_SPAWN_DEFAULT, NULL, NULL, out, err, &status,
                               &error));
  g_assert_no_error (error);
  return g_spawn_check_wait_status (status, NULL) ? 0 : WEXITSTATUS (status);
}

/* resources/DIR/NAME in the source tree (PL_SOURCE_DIR); free it. */
static inline char *
tool_run_resource (const char *dir, const char *name)
{
  const char *src = g_getenv ("PL_SOURCE_DIR");
  return g_build_filename (src ? src : PL_SOURCE_DIR, "resources", dir, name, NULL);
}

/* The number under `key` of object `o`; the test fails when it is missing
 * or not a number. */
static inline double
tool_run_number (const cJSON *o, const char *key)
{
  const cJSON *v = cJSON_GetObjectItemCaseSensitive (o, key);
  if (!cJSON_IsNumber (v))
    g_error ("key “%s” is missing or not a number", key);
  return v->valuedouble;
}

/* Skips the current test (and returns from it) without headless EGL. */
#define TOOL_RUN_REQUIRE_EGL()                               \
  G_STMT_START {                                             \
    if (!tool_run_have_egl)                                  \
      {                                                      \
        g_test_skip ("no headless EGL");                     \
        return;                                              \
      }                                                      \
  } G_STMT_END
