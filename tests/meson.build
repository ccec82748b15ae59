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
# catalog tests
# model tests
# generator tests
# culling tests
# pvs and reference tests

foreach t : core_tests
  exe = executable('test-' + t, 'test-' + t + '.c',
    dependencies: [portolan_dep],
  )
  test(t, exe, env: test_env, protocol: 'tap', args: ['--tap'], suite: 'core',
       timeout: 300)
endforeach
