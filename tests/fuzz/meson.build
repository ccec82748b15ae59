# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: one LLVMFuzzerTestOneInput per loader, fuzz-NAME.c, with its
# corpus in corpus/NAME/. Each is linked with fuzz-replay.c into a plain
# program that replays the corpus under `meson test --suite fuzz`; with clang
# the libFuzzer binary fuzz-NAME is built as well (see fuzz-scene.c for the
# commands). Other loaders add their name to fuzz_targets.
fuzz_targets = ['scene']
fuzz_libfuzzer = cc.get_id() == 'clang' and cc.has_argument('-fsanitize=fuzzer-no-link')

# libFuzzer steers by coverage of the code under test, so its binaries link
# a copy of the core compiled with coverage instrumentation. Built only on
# request (ninja tests/fuzz/fuzz-NAME).
if fuzz_libfuzzer
  fuzz_core = static_library('portolan-fuzz', core_sources,
    c_args: ['-fsanitize=fuzzer-no-link'],
    dependencies: core_deps,
    include_directories: [config_inc, core_inc],
    build_by_default: false,
  )
endif

foreach t : fuzz_targets
  replay = executable('fuzz-' + t + '-replay', 'fuzz-' + t + '.c', 'fuzz-replay.c',
    dependencies: [portolan_dep],
  )
  test('fuzz-' + t, replay, args: [meson.current_source_dir() / 'corpus' / t],
       env: test_env, suite: 'fuzz', timeout: 300)
  if fuzz_libfuzzer
    executable('fuzz-' + t, 'fuzz-' + t + '.c',
      link_with: fuzz_core,
      dependencies: core_deps,
      include_directories: [config_inc, core_inc],
      c_args: ['-fsanitize=fuzzer'],
      link_args: ['-fsanitize=fuzzer'],
      build_by_default: false,
    )
  endif
endforeach
