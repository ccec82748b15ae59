/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool generate: writes a generated building (and the department's tour). */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "tool-common.h"
#include "pl-catalog.h"
#include "pl-generate.h"
#include "pl-model.h"
#include "pl-scene-io.h"

/* Triangles of the scene's model: the architecture and door leaves from a
 * model built without the furniture (so a million-object grid needs no
 * billion-vertex mesh), plus every object's catalog mesh, which the model
 * builder appends whole. */
static guint64
count_triangles (const PlScene *scene)
{
  PlScene *bare = pl_scene_copy (scene);
  for (guint i = 0; i < bare->objects.n; i++)
    PL_ARRAY_CLEAR (bare->objects.v[i].cells);
  bare->objects.n = 0;
  for (guint c = 0; c < bare->cells.n; c++)
    bare->cells.v[c].objects.n = 0;
  PlModel *model = pl_model_build (bare);
  guint64 n = pl_model_n_triangles (model);
  pl_model_free (model);
  pl_scene_free (bare);
  for (guint i = 0; i < scene->objects.n; i++)
    n += pl_mesh_n_triangles (&pl_catalog_get (scene->catalog, scene->objects.v[i].type)->mesh);
  return n;
}

static gboolean
parse_uint (const char *what, const char *text, guint64 max, guint64 *out)
{
  char *end = NULL;
  if (text == NULL)
    return TRUE;
  guint64 v = g_ascii_strtoull (text, &end, 10);
  if (*text == '\0' || *end != '\0' || text[0] == '-' || v > max)
    {
      g_printerr ("portolan-tool generate: --%s wants a whole number up to %" G_GUINT64_FORMAT ", not “%s”\n",
                  what, max, text);
      return FALSE;
    }
  *out = v;
  return TRUE;
}

int
tool_generate (int argc, char **argv)
{
  g_autofree char *preset = NULL, *output = NULL, *tour = NULL;
  g_autofree char *seed_s = NULL, *cells_s = NULL, *objects_s = NULL, *storeys_s = NULL;
  gboolean json = FALSE;
  GOptionEntry entries[] = {
    { "preset", 0, 0, G_OPTION_ARG_STRING, &preset, "Building to generate: department or grid", "NAME" },
    { "seed", 0, 0, G_OPTION_ARG_STRING, &seed_s, "Random seed (default 1)", "N" },
    { "cells", 0, 0, G_OPTION_ARG_STRING, &cells_s, "grid: number of cells (default 100)", "N" },
    { "objects", 0, 0, G_OPTION_ARG_STRING, &objects_s, "grid: number of objects (default 10 per room)", "N" },
    { "storeys", 0, 0, G_OPTION_ARG_STRING, &storeys_s, "grid: number of storeys (default 1)", "N" },
    { "tour", 0, 0, G_OPTION_ARG_FILENAME, &tour, "department: also write its tour path to FILE", "FILE" },
    { "output", 'o', 0, G_OPTION_ARG_FILENAME, &output, "Scene file to write", "FILE" },
    { "json", 0, 0, G_OPTION_ARG_NONE, &json, "Print the result as one JSON object", NULL },
    { NULL }
  };
  if (!tool_parse_options ("generate", "--preset NAME -o FILE",
                           "Generate a building deterministically: the same options give the same file.",
                           entries, &argc, &argv))
    return 2;
  if (argc != 1 || preset == NULL || output == NULL)
    {
      g_printerr ("portolan-tool generate: --preset NAME and -o FILE are required (see --help)\n");
      return 2;
    }
  guint64 seed = 1, cells = 0, objects = 0, storeys = 0;
  if (!parse_uint ("seed", seed_s, G_MAXUINT64, &seed) || !parse_uint ("cells", cells_s, G_MAXUINT, &cells) ||
      !parse_uint ("objects", objects_s, G_MAXUINT, &objects) ||
      !parse_uint ("storeys", storeys_s, G_MAXUINT, &storeys))
    return 2;
  if (tour != NULL && g_strcmp0 (preset, "department") != 0)
    {
      g_printerr ("portolan-tool generate: --tour is only for the department preset\n");
      return 2;
    }

  PlGenerateOptions opt = { preset, seed, (guint) cells, (guint) objects, (guint) storeys };
  g_autoptr (GError) error = NULL;
  guint64 t0 = tool_now_ns ();
  g_autoptr (PlScene) scene = pl_generate (&opt, NULL, &error);
  guint64 t1 = tool_now_ns ();
  if (scene == NULL)
    {
      g_printerr ("portolan-tool generate: %s\n", error->message);
      return error->domain == PL_GENERATE_ERROR && error->code == PL_GENERATE_ERROR_PRESET ? 2 : 1;
    }
  if (!pl_scene_save (scene, output, &error))
    {
      g_printerr ("portolan-tool generate: %s\n", error->message);
      return 1;
    }
  guint64 t2 = tool_now_ns ();
  guint tour_frames = 0;
  if (tour != NULL)
    {
      g_autoptr (PlPath) path = pl_generate_tour (scene);
      if (path == NULL || !pl_path_save (path, tour, &error))
        {
          g_printerr ("portolan-tool generate: %s\n", error ? error->message : "the tour could not be laid out");
          return 1;
        }
      tour_frames = path->frames;
    }
  guint64 triangles = count_triangles (scene);
  if (json)
    {
      cJSON *o = cJSON_CreateObject ();
      cJSON_AddStringToObject (o, "preset", preset);
      cJSON_AddNumberToObject (o, "seed", (double) seed);
      cJSON_AddNumberToObject (o, "cells", scene->cells.n);
      cJSON_AddNumberToObject (o, "portals", scene->portals.n);
      cJSON_AddNumberToObject (o, "objects", scene->objects.n);
      cJSON_AddNumberToObject (o, "triangles", (double) triangles);
      cJSON_AddStringToObject (o, "file", output);
      if (tour != NULL)
        cJSON_AddStringToObject (o, "tour", tour);
      tool_print_json (o);
    }
  else
    {
      g_print ("%s: %s, seed %" G_GUINT64_FORMAT ": %u storeys, %u cells, %u portals, %u objects, "
               "%" G_GUINT64_FORMAT " triangles\n",
               output, preset, seed, scene->storeys.n, scene->cells.n, scene->portals.n, scene->objects.n, triangles);
      g_print ("generated in %.3f s, saved in %.3f s\n", (t1 - t0) / 1e9, (t2 - t1) / 1e9);
      if (tour != NULL)
        g_print ("%s: tour of %u frames\n", tour, tour_frames);
    }
  return 0;
}
