# SPDX-License-Identifier: GPL-3.0-or-later
# libportolan-render: the one GL renderer (libepoxy, OpenGL 3.3 core), headless
# EGL contexts and the pixel reference. Only this directory includes GL headers.
gnome = import('gnome')

render_resources = gnome.compile_resources('pl-render-resources',
  meson.project_source_root() / 'resources' / 'render.gresource.xml',
  source_dir: meson.project_source_root() / 'resources',
  c_name: 'pl_render',
)

render_sources = files(
  'pl-egl.c',
  'pl-gl-program.c',
  'pl-illumination.c',
  'pl-lightmap.c',
  'pl-lightmap-texels.c',
  'pl-reflection.c',
  'pl-lighting-sw.c',
  'pl-renderer.c',
  'pl-renderer-draw.c',
  'pl-id-pass.c',
  'pl-pixel-reference.c',
)

render_deps = [portolan_dep, epoxy_dep, egl_dep, gio_dep, m_dep]
render_inc = include_directories('.')

libportolan_render = static_library('portolan-render', render_sources, render_resources,
  dependencies: render_deps,
  include_directories: [config_inc, render_inc],
)
portolan_render_dep = declare_dependency(
  link_with: libportolan_render,
  # The resource header is generated: users that include nothing from it still
  # need it built before them, so it travels with the dependency.
  sources: render_resources[1],
  # Lets optional users (portolan-tool verify --pixel, bench) know the renderer is there.
  compile_args: ['-DPL_HAVE_RENDER=1'],
  dependencies: render_deps,
  include_directories: [render_inc],
)
