# SPDX-License-Identifier: GPL-3.0-or-later
# libportolan-draw: cairo painters for the plan (cells, portals, wedges) and
# for charts (SVG, PNG, live plots). Depends on core and cairo only.
draw_sources = files(
  'pl-plan-transform.c',
  'pl-plan-painter.c',
  'pl-plan-architecture.c',
  'pl-plan-pick.c',
  'pl-chart.c',
  'pl-chart-draw.c',
)

libportolan_draw = static_library('portolan-draw', draw_sources,
  dependencies: [portolan_dep, cairo_dep],
  include_directories: include_directories('.'),
)
portolan_draw_dep = declare_dependency(
  link_with: libportolan_draw,
  dependencies: [portolan_dep, cairo_dep],
  include_directories: include_directories('.'),
  compile_args: ['-DPL_HAVE_DRAW=1'],
)
