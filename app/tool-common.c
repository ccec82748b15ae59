/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "tool-common.h"
#include "pl-scene-io.h"

gboolean
tool_parse_options (const char *command, const char *parameter, const char *summary,
                    GOptionEntry *entries, int *argc, char ***argv)
{
  g_autofree char *usage = g_strdup_printf ("%s %s", command, parameter ? parameter : "");
  g_autoptr (GOptionContext) ctx = g_option_context_new (usage);
  g_autoptr (GError) error = NULL;
  g_option_context_set_summary (ctx, summary);
  g_option_context_add_main_entries (ctx, entries, NULL);
  if (!g_option_context_parse (ctx, argc, argv, &error))
    {
      g_printerr ("portolan-tool %s: %s\n", command, error->message);
      return FALSE;
    }
  return TRUE;
}

PlScene *
tool_load_scene (const char *path)
{
  g_autoptr (GError) error = NULL;
  PlScene *scene = pl_scene_load (path, NULL, &error);
  if (scene == NULL)
    g_printerr ("%s\n", error->message);
  return scene;
}

void
tool_print_json (cJSON *json)
{
  char *text = cJSON_PrintUnformatted (json);
  fputs (text, stdout);
  fputc ('\n', stdout);
  cJSON_free (text);
  cJSON_Delete (json);
}

guint64
tool_now_ns (void)
{
  return (guint64) g_get_monotonic_time () * 1000;
}

static int
cmp_double (const void *a, const void *b)
{
  double x = *(const double *) a, y = *(const double *) b;
  return x < y ? -1 : x > y;
}

double
tool_median (double *v, guint n)
{
  if (n == 0)
    return 0;
  qsort (v, n, sizeof *v, cmp_double);
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

gboolean
tool_parse_size (const char *text, guint *width, guint *height)
{
  char *end = NULL;
  guint64 w = g_ascii_strtoull (text, &end, 10);
  if (end == text || (*end != 'x' && *end != 'X'))
    return FALSE;
  const char *rest = end + 1;
  guint64 h = g_ascii_strtoull (rest, &end, 10);
  if (end == rest || *end != '\0' || w < 1 || h < 1 || w > 16384 || h > 16384)
    return FALSE;
  *width = (guint) w;
  *height = (guint) h;
  return TRUE;
}
