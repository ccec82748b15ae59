# SPDX-License-Identifier: GPL-3.0-or-later
project('portolan', 'c',
  version: '0.1.0',
  license: 'GPL-3.0-or-later',
  meson_version: '>= 1.0',
  default_options: [
    'c_std=gnu17',
    'warning_level=2',
    'buildtype=debugoptimized',
  ],
)

cc = meson.get_compiler('c')
add_project_arguments(
  cc.get_supported_arguments([
    '-Wno-unused-parameter',
    '-Wno-missing-field-initializers',
    '-Wshadow=local',
    '-Wformat=2',
    '-Wundef',
    '-Werror=implicit-function-declaration',
    '-Werror=return-type',
    '-fno-strict-aliasing',
  ]),
  '-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_74',
  '-DGLIB_VERSION_MAX_ALLOWED=GLIB_VERSION_2_74',
  language: 'c',
)

glib_dep = dependency('glib-2.0', version: '>= 2.74')
gio_dep = dependency('gio-2.0', version: '>= 2.74')
cjson_dep = dependency('libcjson')
m_dep = cc.find_library('m', required: false)
thread_dep = dependency('threads')

gtk_dep = dependency('gtk4', version: '>= 4.8', required: get_option('ui'))
epoxy_dep = dependency('epoxy', required: get_option('render'))
egl_dep = dependency('egl', required: get_option('render'))
cairo_dep = dependency('cairo', required: get_option('draw'))

conf = configuration_data()
conf.set_quoted('PACKAGE_VERSION', meson.project_version())
conf.set_quoted('GETTEXT_PACKAGE', 'portolan')
conf.set_quoted('APPLICATION_ID', 'org.portolan.Portolan')
conf.set_quoted('PL_SOURCE_DIR', meson.project_source_root())
conf.set_quoted('PL_DATADIR', get_option('prefix') / get_option('datadir') / 'portolan')
conf.set_quoted('LOCALEDIR', get_option('prefix') / get_option('localedir'))
configure_file(output: 'config.h', configuration: conf)
config_inc = include_directories('.')

subdir('core')
if epoxy_dep.found() and egl_dep.found()
  subdir('core/render')
endif
if cairo_dep.found()
  subdir('core/draw')
endif
subdir('resources')
if gtk_dep.found() and is_variable('portolan_render_dep')
  subdir('ui')
endif
subdir('po')
subdir('app')
subdir('tests')
