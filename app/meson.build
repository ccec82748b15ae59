# SPDX-License-Identifier: GPL-3.0-or-later
# Each subcommand lives in its own file, tool-<name>.c, and adds itself below.
tool_sources = files(
  'portolan-tool.c',
  'tool-common.c',
  'tool-validate.c',
)
# subcommands
tool_sources += files('tool-generate.c')
tool_sources += files('tool-verify.c', 'tool-bench.c')
tool_sources += files('tool-stats.c')

portolan_tool = executable('portolan-tool', tool_sources,
  dependencies: [portolan_dep],
  install: true,
)
