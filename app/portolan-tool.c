/* SPDX-License-Identifier: GPL-3.0-or-later */
/* portolan-tool: the headless command line (generate, validate, stats, verify, bench). */
#define G_LOG_DOMAIN "portolan-tool"
#include "config.h"

#include <locale.h>
#include <stdio.h>
#include <string.h>

#include "tool-common.h"

static const ToolCommand commands[] = {
  { "validate", "Check a scene file; exit 1 with the error on a bad one", tool_validate },
  /* generate: building generators */
  { "generate", "Generate a building (department or grid) and the department's tour", tool_generate },
  /* stats: scene and model counts */
  { "stats", "Counts, triangles by part and per cell, load and build times", tool_stats },
  /* verify: culling correctness */
  { "verify", "Check every culler against the exact reference; exit 1 on a false negative", tool_verify },
  /* bench: culling and rendering benchmarks */
  { "bench", "Rendering and culling benchmarks along a path, culling on growing grids (--scaling)", tool_bench },
#ifdef PL_HAVE_DRAW
  /* plan: the plan painter (PNG, SVG, timing) */
  { "plan", "Draw a storey's plan with the culling result (PNG, SVG) or time the drawing", tool_plan },
#endif
};

static void
usage (FILE *out)
{
  fprintf (out, "Usage: portolan-tool COMMAND [OPTION…]\n\nCommands:\n");
  for (guint i = 0; i < G_N_ELEMENTS (commands); i++)
    fprintf (out, "  %-10s %s\n", commands[i].name, commands[i].summary);
  fprintf (out, "\nEvery command takes --help and --json. See docs/cli.md.\n");
}

int
main (int argc, char **argv)
{
  setlocale (LC_ALL, "");
  /* Numbers in output and files are always C-locale. */
  setlocale (LC_NUMERIC, "C");

  if (argc < 2 || strcmp (argv[1], "--help") == 0 || strcmp (argv[1], "-h") == 0)
    {
      usage (argc < 2 ? stderr : stdout);
      return argc < 2 ? 2 : 0;
    }
  if (strcmp (argv[1], "--version") == 0)
    {
      printf ("portolan-tool %s\n", PACKAGE_VERSION);
      return 0;
    }
  for (guint i = 0; i < G_N_ELEMENTS (commands); i++)
    if (strcmp (argv[1], commands[i].name) == 0)
      return commands[i].func (argc - 1, argv + 1);
  g_printerr ("portolan-tool: unknown command “%s”\n", argv[1]);
  usage (stderr);
  return 2;
}
