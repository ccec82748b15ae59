/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool validate SCENE: exit 0 on a good file, 1 with the loader's message on a bad one. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include "tool-common.h"
#include "pl-scene-io.h"

int
tool_validate (int argc, char **argv)
{
  gboolean json = FALSE;
  GOptionEntry entries[] = {
    { "json", 0, 0, G_OPTION_ARG_NONE, &json, "Print the result as one JSON object", NULL },
    { NULL }
  };
  if (!tool_parse_options ("validate", "SCENE", "Check a scene file against every rule of docs/scene-format.md.",
                           entries, &argc, &argv))
    return 2;
  if (argc != 2)
    {
      g_printerr ("portolan-tool validate: expected one SCENE file (see --help)\n");
      return 2;
    }
  g_autoptr (GError) error = NULL;
  g_autoptr (PlScene) scene = pl_scene_load (argv[1], NULL, &error);
  if (json)
    {
      cJSON *o = cJSON_CreateObject ();
      cJSON_AddStringToObject (o, "file", argv[1]);
      cJSON_AddBoolToObject (o, "valid", scene != NULL);
      if (scene == NULL)
        cJSON_AddStringToObject (o, "error", error->message);
      else
        {
          cJSON_AddNumberToObject (o, "cells", scene->cells.n);
          cJSON_AddNumberToObject (o, "portals", scene->portals.n);
          cJSON_AddNumberToObject (o, "objects", scene->objects.n);
        }
      tool_print_json (o);
    }
  else if (scene == NULL)
    g_printerr ("%s\n", error->message);
  else
    g_print ("%s: valid (%u cells, %u portals, %u objects)\n", argv[1],
             scene->cells.n, scene->portals.n, scene->objects.n);
  return scene != NULL ? 0 : 1;
}
