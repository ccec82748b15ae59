# SPDX-License-Identifier: GPL-3.0-or-later
# Each subcommand lives in its own file, tool-<name>.c, and adds itself below.
tool_sources = files(
  'portolan-tool.c',
  'tool-common.c',
  'tool-validate.c',
)
# subcommands
tool_sources += files('tool-generate.c')
tool_sources += files('tool-verify.c', 'tool-bench.c')
tool_sources += files('tool-stats.c')
# renderer: verify --pixel (and bench) link it when it is built; it defines PL_HAVE_RENDER
tool_deps = [portolan_dep] + (is_variable('portolan_render_dep') ? [portolan_render_dep] : [])
# bench: the rendering benchmark needs the renderer, its charts the chart painter (cairo, linked below)
if is_variable('portolan_render_dep')
  tool_sources += files('tool-bench-render.c', 'tool-bench-report.c')
  tool_sources += is_variable('portolan_draw_dep') ? files('tool-bench-charts.c', 'tool-bench-charts-fig7.c',
                                                         'tool-bench-charts-sweep.c', 'tool-bench-figures.c') : []
endif
# plan: the plan painter (PL_HAVE_DRAW) when cairo is there
if is_variable('portolan_draw_dep')
  tool_sources += files('tool-plan.c')
  tool_deps += [portolan_draw_dep]
endif

portolan_tool = executable('portolan-tool', tool_sources,
  dependencies: tool_deps,
  install: true,
)
# the GTK application
if is_variable('portolan_ui_dep')
  executable('portolan', 'portolan.c', dependencies: [portolan_ui_dep], install: true)
endif
