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
core_sources += files('pl-furniture.c')
# scene I/O and validation
# model building
# generators
# culling
# pvs and references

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
