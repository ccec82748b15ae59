# SPDX-License-Identifier: GPL-3.0-or-later
# libportolan-ui: the GTK widgets of the application. The entry point is
# app/portolan.c; tests/test-ui.c links the same library.
ui_sources = files(
  'pl-application.c',
  'pl-catalog-panel.c',
  'pl-document.c',
  'pl-document-pvs.c',
  'pl-document-recovery.c',
  'pl-gl-view.c',
  'pl-gl-view-input.c',
  'pl-gl-view-readback.c',
  'pl-preferences.c',
  'pl-window.c',
  'pl-window-dialogs.c',
  'pl-window-edit.c',
  'pl-window-files.c',
  'pl-window-drawing.c',
  'pl-window-plan-width.c',
)
# the benchmark mode (portolan --benchmark-tour)
ui_sources += files('pl-benchmark.c', 'pl-benchmark-door.c', 'pl-benchmark-report.c')
# the plan view, statistics and teaching mode (cairo painters from core/draw)
ui_sources += files('pl-plan-view.c', 'pl-plan-view-cache.c', 'pl-frame-ring.c', 'pl-follow.c', 'pl-plan-view-controls.c', 'pl-plan-view-input.c', 'pl-stats-panel.c', 'pl-stats-panel-build.c', 'pl-teaching-panel.c', 'pl-teaching-steps.c')

ui_deps = [gtk_dep, portolan_render_dep, portolan_dep]
ui_deps += [portolan_draw_dep]
ui_deps += [cjson_dep]
ui_inc = include_directories('.')

libportolan_ui = static_library('portolan-ui', ui_sources, app_resources,
  dependencies: ui_deps,
  include_directories: [config_inc, ui_inc],
  c_args: ['-DPL_SCHEMA_BUILD_DIR="@0@"'.format(schema_build_dir)],
)
portolan_ui_dep = declare_dependency(
  link_with: libportolan_ui,
  sources: [app_resources[1], compiled_schemas],
  dependencies: ui_deps,
  include_directories: [ui_inc],
)
