# SPDX-License-Identifier: GPL-3.0-or-later
# Unit and property tests (GLib g_test, TAP). One line per test program below.
test_env = environment()
test_env.set('G_TEST_SRCDIR', meson.current_source_dir())
test_env.set('G_TEST_BUILDDIR', meson.current_build_dir())
test_env.set('PL_SOURCE_DIR', meson.project_source_root())
test_env.set('PL_SHARED_DATA', meson.project_source_root() / '..' / 'shared' / 'data')
test_env.set('G_DEBUG', 'fatal-criticals')
test_env.set('MALLOC_CHECK_', '2')

core_tests = [
  'geom',
]
# scene I/O tests
core_tests += ['scene-io', 'validate']
subdir('fuzz')
# catalog tests
core_tests += ['mesh', 'catalog']
# model tests
core_tests += ['model']
# generator tests
core_tests += ['generate']
# culling tests
core_tests += ['wedge', 'vfc', 'dv', 'stress']
# pvs and reference tests
core_tests += ['pvs', 'reference', 'conservative']
fuzz_cull = executable('fuzz-cull', 'fuzz/fuzz-cull.c', dependencies: [portolan_dep])
test('fuzz-cull', fuzz_cull, env: test_env, suite: 'fuzz', timeout: 300)
test('verify-department', portolan_tool, args: ['verify', meson.project_source_root() / 'resources' / 'scenes' / 'department.json', '--views', '500', '--json'], env: test_env, suite: 'cli', timeout: 300)
test('bench-tour-smoke', portolan_tool, args: ['bench', meson.project_source_root() / 'resources' / 'scenes' / 'department.json', '--path', meson.project_source_root() / 'resources' / 'paths' / 'department-tour.json', '--no-render', '--repeat', '1', '--json'], env: test_env, suite: 'cli', timeout: 300)
# editing tests: commands and undo, placement, cutting openings
core_tests += ['command', 'placement', 'edit-opening', 'walk']
# statistics log tests
core_tests += ['stats-log']

foreach t : core_tests
  exe = executable('test-' + t, 'test-' + t + '.c',
    dependencies: [portolan_dep],
  )
  test(t, exe, env: test_env, protocol: 'tap', args: ['--tap'], suite: 'core',
       timeout: 300)
endforeach
# draw tests: the plan painter and the charts (cairo, no display)
if is_variable('portolan_draw_dep')
  foreach t : ['plan-painter', 'chart']
    # test-chart also builds the benchmark's figures (app/tool-bench-figures.c) from fixed data
    exe = executable('test-' + t, ['test-' + t + '.c'] + (t == 'chart' ? files('../app/tool-bench-figures.c') : []),
                     include_directories: include_directories('../app'), dependencies: [portolan_draw_dep])
    test(t, exe, env: test_env, protocol: 'tap', args: ['--tap'], suite: 'draw', timeout: 300)
  endforeach
endif
# render tests
render_tests = ['render', 'id-pass', 'pixel-tour', 'illumination']
if is_variable('portolan_render_dep')
  foreach t : render_tests
    exe = executable('test-' + t, 'test-' + t + '.c',
      dependencies: [portolan_render_dep],
    )
    test(t, exe, env: test_env, protocol: 'tap', args: ['--tap'], suite: 'render',
         timeout: 300)
  endforeach
endif
# bench test: a tiny rendering benchmark through portolan-tool (checks keys and truth, never timing)
if is_variable('portolan_render_dep')
  test('bench', executable('test-bench', 'test-bench.c', dependencies: [portolan_render_dep, cjson_dep]),
       env: test_env, protocol: 'tap', args: [portolan_tool.full_path(), '--tap'], depends: portolan_tool,
       suite: 'render', timeout: 300)
  # verify test: portolan-tool verify --pixel, views shaped like --size
  test('verify', executable('test-verify', 'test-verify.c', dependencies: [portolan_render_dep, cjson_dep]),
       env: test_env, protocol: 'tap', args: [portolan_tool.full_path(), '--tap'], depends: portolan_tool,
       suite: 'render', timeout: 300)
endif
# ui tests
if is_variable('portolan_ui_dep')
  ui_env = environment()
  ui_env.set('G_TEST_SRCDIR', meson.current_source_dir())
  ui_env.set('G_TEST_BUILDDIR', meson.current_build_dir())
  ui_env.set('PL_SOURCE_DIR', meson.project_source_root())
  ui_env.set('G_DEBUG', 'fatal-criticals')
  ui_env.set('GSETTINGS_BACKEND', 'memory')
  ui_env.set('GSETTINGS_SCHEMA_DIR', schema_build_dir)
  ui_env.set('GTK_A11Y', 'none')
  ui_env.set('GDK_BACKEND', 'x11')
  ui_env.set('NO_AT_BRIDGE', '1')
  # Real pointer input through the X server when libXtst is there.
  xtst_dep = dependency('xtst', required: false)
  x11_dep = dependency('x11', required: false)
  ui_test_deps = [portolan_ui_dep]
  ui_test_args = []
  if xtst_dep.found() and x11_dep.found()
    ui_test_deps += [xtst_dep, x11_dep]
    ui_test_args += ['-DPL_HAVE_XTEST=1']
  endif
  # The shared harness of the UI tests (ui-harness.h): new UI tests use ui_harness_dep.
  ui_harness_dep = declare_dependency(
    link_with: static_library('ui-harness', 'ui-harness.c', dependencies: ui_test_deps, c_args: ui_test_args),
    dependencies: ui_test_deps, compile_args: ui_test_args)
  test('ui', executable('test-ui', 'test-ui.c', dependencies: [ui_harness_dep]),
       env: ui_env, protocol: 'exitcode', suite: 'ui', timeout: 600, is_parallel: false)
endif
# ui plan tests: the plan view, statistics and teaching mode in the running application
if is_variable('portolan_ui_dep')
  test('ui-plan', executable('test-ui-plan', 'test-ui-plan.c', dependencies: [ui_harness_dep]),
       env: ui_env, protocol: 'exitcode', suite: 'ui', timeout: 600, is_parallel: false)
endif
# ui shell tests: side panel pages, plan width, shortcuts window, benchmark mode (runs app/portolan)
if is_variable('portolan_ui_dep')
  test('ui-shell', executable('test-ui-shell', 'test-ui-shell.c', dependencies: [ui_harness_dep]),
       env: ui_env, protocol: 'exitcode', suite: 'ui', timeout: 600, is_parallel: false)
endif
# ui performance behaviour: the plan view's cached layers, the plan width, idle, read-back (never timing)
if is_variable('portolan_ui_dep')
  test('ui-perf', executable('test-ui-perf', 'test-ui-perf.c', dependencies: [ui_harness_dep]),
       env: ui_env, protocol: 'exitcode', suite: 'ui', timeout: 600, is_parallel: false)
endif
