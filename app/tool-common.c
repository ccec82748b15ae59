/* SPDX-License-Identifier: GPL-3.0-or-later */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <stdio.h>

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
