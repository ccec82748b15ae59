# SPDX-License-Identifier: GPL-3.0-or-later
# libportolan: geometry, scene, model, culling, I/O. No GTK, no GL.
# Each module adds its own line below.
core_sources = files(
  'pl-geom.c',
  'pl-scene.c',
  'pl-path.c',
  'pl-mesh.c',
  'pl-catalog.c',
)
# catalog meshes
core_sources += files('pl-mesh-sweep.c', 'pl-furniture.c', 'pl-furniture-office.c', 'pl-furniture-home.c', 'pl-furniture-fixtures.c')
# scene I/O and validation
core_sources += files('pl-scene-io.c', 'pl-json-read.c', 'pl-scene-write.c', 'pl-scene-validate.c', 'pl-json-locate.c')
# model building
core_sources += files('pl-model.c', 'pl-model-walls.c', 'pl-model-grid.c', 'pl-model-doors.c')
# generators
core_sources += files('pl-generate.c', 'pl-generate-plan.c', 'pl-generate-department.c', 'pl-generate-grid.c', 'pl-generate-furnish.c', 'pl-generate-recipes.c', 'pl-tour.c', 'pl-scene-index.c')
# culling
core_sources += files('pl-wedge.c', 'pl-vfc.c', 'pl-dv.c', 'pl-dv-trace.c', 'pl-cull.c', 'pl-cull-locate.c')
# pvs and references
core_sources += files('pl-pvs.c', 'pl-pvs-stab.c', 'pl-reference.c', 'pl-reference-walls.c', 'pl-reference-sweep.c', 'pl-reference-check.c')
# editing: undoable commands, gravity placement, cutting openings
core_sources += files('pl-command.c', 'pl-undo-stack.c', 'pl-placement.c', 'pl-edit-opening.c', 'pl-walk.c', 'pl-walk-pick.c')
# statistics: per-frame records and their CSV (plan and statistics panels)
core_sources += files('pl-stats-log.c')

core_deps = [glib_dep, gio_dep, cjson_dep, m_dep, thread_dep]
core_inc = include_directories('.')

libportolan = static_library('portolan', core_sources,
  dependencies: core_deps,
  include_directories: [config_inc, core_inc],
)
portolan_dep = declare_dependency(
  link_with: libportolan,
  dependencies: core_deps,
  include_directories: [config_inc, core_inc],
)
