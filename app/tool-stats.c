/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool stats SCENE [--json] [--per-cell]: what a scene holds and what
 * its model costs — counts, triangles by part and per cell, load and build
 * times, peak memory. */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <stdlib.h>
#include <sys/resource.h>

#include "tool-common.h"
#include "pl-model.h"
#include "pl-scene-io.h"

typedef struct {
  guint arch, doors, objects, total;
} CellTris;

/* Triangles drawn with cell c: its architecture, the leaves of the doors on
 * its portals and the objects overlapping it (an object or door shared by
 * two cells counts in both). */
static CellTris
cell_triangles (const PlScene *s, const PlModel *m, guint c)
{
  const PlCell *cell = &s->cells.v[c];
  CellTris t = { .arch = m->cell_tris[c].count };
  for (guint k = 0; k < cell->portals.n; k++)
    {
      gint op = s->portals.v[cell->portals.v[k]].opening;
      if (op >= 0 && (guint) op < m->n_openings)
        t.doors += m->door_tris[op].count;
    }
  for (guint k = 0; k < cell->objects.n; k++)
    t.objects += m->object_tris[cell->objects.v[k]].count;
  t.total = t.arch + t.doors + t.objects;
  return t;
}

static int
cmp_guint (const void *a, const void *b)
{
  guint x = *(const guint *) a, y = *(const guint *) b;
  return x < y ? -1 : x > y;
}

/* Peak resident set size of this process in KiB (Linux reports KiB). */
static long
peak_rss_kib (void)
{
  struct rusage ru;
  return getrusage (RUSAGE_SELF, &ru) == 0 ? ru.ru_maxrss : 0;
}

int
tool_stats (int argc, char **argv)
{
  gboolean json = FALSE, per_cell = FALSE;
  GOptionEntry entries[] = {
    { "json", 0, 0, G_OPTION_ARG_NONE, &json, "Print the figures as one JSON object", NULL },
    { "per-cell", 0, 0, G_OPTION_ARG_NONE, &per_cell, "List the triangles of every cell", NULL },
    { NULL }
  };
  if (!tool_parse_options ("stats", "SCENE", "Load a scene, build its 3D model and print counts, "
                           "triangles by part and per cell, load and build times and peak memory.",
                           entries, &argc, &argv))
    return 2;
  if (argc != 2)
    {
      g_printerr ("portolan-tool stats: expected one SCENE file (see --help)\n");
      return 2;
    }

  guint64 t0 = tool_now_ns ();
  g_autoptr (PlScene) s = tool_load_scene (argv[1]);
  guint64 t1 = tool_now_ns ();
  if (s == NULL)
    return 1;
  g_autoptr (PlModel) m = pl_model_build (s);
  guint64 t2 = tool_now_ns ();
  double load_ms = (t1 - t0) / 1e6, build_ms = (t2 - t1) / 1e6;
  long rss = peak_rss_kib ();

  guint by_kind[PL_PORTAL_STAIR + 1] = { 0 };
  for (guint i = 0; i < s->portals.n; i++)
    if (s->portals.v[i].kind <= PL_PORTAL_STAIR)
      by_kind[s->portals.v[i].kind]++;

  guint nc = s->cells.n;
  CellTris *ct = g_new0 (CellTris, MAX (nc, 1u));
  guint *sorted = g_new (guint, MAX (nc, 1u));
  for (guint c = 0; c < nc; c++)
    {
      ct[c] = cell_triangles (s, m, c);
      sorted[c] = ct[c].total;
    }
  qsort (sorted, nc, sizeof (guint), cmp_guint);
  double median = nc == 0 ? 0 : nc % 2 ? sorted[nc / 2] : (sorted[nc / 2 - 1] + (double) sorted[nc / 2]) / 2;
  guint tmin = nc ? sorted[0] : 0, tmax = nc ? sorted[nc - 1] : 0;

  if (json)
    {
      cJSON *o = cJSON_CreateObject ();
      cJSON_AddStringToObject (o, "file", argv[1]);
      cJSON_AddStringToObject (o, "scene", s->name ? s->name : "");
      cJSON_AddNumberToObject (o, "storeys", s->storeys.n);
      cJSON_AddNumberToObject (o, "cells", nc);
      cJSON *p = cJSON_AddObjectToObject (o, "portals");
      cJSON_AddNumberToObject (p, "total", s->portals.n);
      for (guint k = 0; k <= PL_PORTAL_STAIR; k++)
        cJSON_AddNumberToObject (p, pl_portal_kind_to_string (k), by_kind[k]);
      cJSON_AddNumberToObject (o, "walls", s->walls.n);
      cJSON_AddNumberToObject (o, "openings", s->openings.n);
      cJSON_AddNumberToObject (o, "objects", s->objects.n);
      cJSON *t = cJSON_AddObjectToObject (o, "triangles");
      cJSON_AddNumberToObject (t, "total", pl_model_n_triangles (m));
      cJSON_AddNumberToObject (t, "architecture", m->n_arch_triangles);
      cJSON_AddNumberToObject (t, "doors", m->n_door_triangles);
      cJSON_AddNumberToObject (t, "objects", m->n_object_triangles);
      cJSON_AddNumberToObject (o, "vertices", m->mesh.vertices.n);
      cJSON *pc = cJSON_AddObjectToObject (o, "triangles_per_cell");
      cJSON_AddNumberToObject (pc, "min", tmin);
      cJSON_AddNumberToObject (pc, "median", median);
      cJSON_AddNumberToObject (pc, "max", tmax);
      if (per_cell)
        {
          cJSON *arr = cJSON_AddArrayToObject (o, "per_cell");
          for (guint c = 0; c < nc; c++)
            {
              cJSON *e = cJSON_CreateObject ();
              cJSON_AddNumberToObject (e, "index", c);
              cJSON_AddStringToObject (e, "name", s->cells.v[c].name ? s->cells.v[c].name : "");
              cJSON_AddStringToObject (e, "kind", pl_cell_kind_to_string (s->cells.v[c].kind));
              cJSON_AddNumberToObject (e, "storey", s->cells.v[c].storey);
              cJSON_AddNumberToObject (e, "architecture", ct[c].arch);
              cJSON_AddNumberToObject (e, "doors", ct[c].doors);
              cJSON_AddNumberToObject (e, "objects", ct[c].objects);
              cJSON_AddNumberToObject (e, "total", ct[c].total);
              cJSON_AddItemToArray (arr, e);
            }
        }
      cJSON_AddNumberToObject (o, "load_ms", load_ms);
      cJSON_AddNumberToObject (o, "build_ms", build_ms);
      cJSON_AddNumberToObject (o, "peak_rss_kib", (double) rss);
      tool_print_json (o);
    }
  else
    {
      g_print ("scene:        %s (%s)\n", argv[1], s->name && *s->name ? s->name : "unnamed");
      g_print ("storeys:      %u\n", s->storeys.n);
      g_print ("cells:        %u\n", nc);
      g_print ("portals:      %u (open %u, door %u, window %u, stair %u)\n", s->portals.n,
               by_kind[PL_PORTAL_OPEN], by_kind[PL_PORTAL_DOOR], by_kind[PL_PORTAL_WINDOW], by_kind[PL_PORTAL_STAIR]);
      g_print ("walls:        %u, openings %u\n", s->walls.n, s->openings.n);
      g_print ("objects:      %u\n", s->objects.n);
      g_print ("triangles:    %u (architecture %u, doors %u, objects %u)\n", pl_model_n_triangles (m),
               m->n_arch_triangles, m->n_door_triangles, m->n_object_triangles);
      g_print ("vertices:     %u\n", m->mesh.vertices.n);
      g_print ("per cell:     min %u, median %g, max %u (architecture + door leaves + objects overlapping it)\n",
               tmin, median, tmax);
      if (per_cell)
        {
          g_print ("\n%6s  %-24s %-10s %6s %12s %6s %8s %8s\n", "cell", "name", "kind", "storey",
                   "architecture", "doors", "objects", "total");
          for (guint c = 0; c < nc; c++)
            g_print ("%6u  %-24s %-10s %6u %12u %6u %8u %8u\n", c, s->cells.v[c].name ? s->cells.v[c].name : "",
                     pl_cell_kind_to_string (s->cells.v[c].kind), s->cells.v[c].storey,
                     ct[c].arch, ct[c].doors, ct[c].objects, ct[c].total);
          g_print ("\n");
        }
      g_print ("load:         %.2f ms\n", load_ms);
      g_print ("build:        %.2f ms\n", build_ms);
      g_print ("peak memory:  %.1f MiB\n", rss / 1024.0);
    }
  g_free (ct);
  g_free (sorted);
  return 0;
}
