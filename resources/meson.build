# SPDX-License-Identifier: GPL-3.0-or-later
# The application's data: its GResource (the .ui templates and icons), the
# desktop entry, the AppStream metainfo, the GSettings schema, the icons and
# the bundled scenes. The renderer's shaders are compiled in core/render.
gnome = import('gnome')
i18n = import('i18n')
fs = import('fs')

# Where the project lives on the web (meson option "homepage"): when set, the
# metainfo names it and the screenshot under it; unset, it names neither
# rather than an address that does not exist.
homepage_url = get_option('homepage')
web_entries = ''
if homepage_url != ''
  web_entries = '\n'.join([
    '  <screenshots>',
    '    <screenshot type="default">',
    '      <caption>Walking through the department with dynamic visibility</caption>',
    '      <image>' + homepage_url / 'screenshots' / 'department.png' + '</image>',
    '    </screenshot>',
    '  </screenshots>',
    '  <url type="homepage">' + homepage_url + '</url>',
  ]) + '\n'
endif

datadir = get_option('prefix') / get_option('datadir')
pkgdatadir = datadir / 'portolan'

foreach scene : ['scenes/department.json', 'paths/department-tour.json']
  if fs.exists(scene)
    install_data(scene, install_dir: pkgdatadir / fs.parent(scene))
  endif
endforeach

if gtk_dep.found()
  app_resources = gnome.compile_resources('pl-app-resources', 'portolan.gresource.xml',
    source_dir: [meson.project_source_root() / 'ui', meson.current_source_dir()],
    c_name: 'pl_app',
    extra_args: ['--manual-register'],
  )

  desktop_file = i18n.merge_file(
    input: 'org.portolan.Portolan.desktop.in',
    output: 'org.portolan.Portolan.desktop',
    type: 'desktop',
    po_dir: meson.project_source_root() / 'po',
    install: true,
    install_dir: datadir / 'applications',
  )

  metainfo_conf = configuration_data()
  metainfo_conf.set('VERSION', meson.project_version())
  metainfo_conf.set('WEB_ENTRIES', web_entries)
  metainfo_in = configure_file(
    input: 'org.portolan.Portolan.metainfo.xml.in',
    output: 'org.portolan.Portolan.metainfo.xml.in',
    configuration: metainfo_conf,
  )
  metainfo_file = i18n.merge_file(
    input: metainfo_in,
    output: 'org.portolan.Portolan.metainfo.xml',
    po_dir: meson.project_source_root() / 'po',
    install: true,
    install_dir: datadir / 'metainfo',
  )

  install_data('org.portolan.Portolan.gschema.xml', install_dir: datadir / 'glib-2.0' / 'schemas')
  # Compiled here too, so uninstalled runs and tests find the schema
  # (GSETTINGS_SCHEMA_DIR, or the fallback in pl_settings_new()).
  compiled_schemas = gnome.compile_schemas(build_by_default: true,
    depend_files: files('org.portolan.Portolan.gschema.xml'))
  schema_build_dir = meson.current_build_dir()

  install_data('icons/hicolor/scalable/apps/org.portolan.Portolan.svg',
    install_dir: datadir / 'icons' / 'hicolor' / 'scalable' / 'apps')
  install_data('icons/hicolor/symbolic/apps/org.portolan.Portolan-symbolic.svg',
    install_dir: datadir / 'icons' / 'hicolor' / 'symbolic' / 'apps')
  gnome.post_install(glib_compile_schemas: true, gtk_update_icon_cache: true,
    update_desktop_database: true)

  desktop_validate = find_program('desktop-file-validate', required: false)
  if desktop_validate.found()
    test('desktop-file', desktop_validate, args: [desktop_file], suite: 'data')
  endif
  appstreamcli = find_program('appstreamcli', required: false)
  if appstreamcli.found()
    test('appstream', appstreamcli, args: ['validate', '--no-net', '--explain', metainfo_file], suite: 'data')
  endif
  compile_schemas = find_program('glib-compile-schemas', required: false)
  if compile_schemas.found()
    test('gschema', compile_schemas, args: ['--strict', '--dry-run', meson.current_source_dir()], suite: 'data')
  endif
endif
