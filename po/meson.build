# SPDX-License-Identifier: GPL-3.0-or-later
# Translations: `ninja portolan-pot` refreshes po/portolan.pot from
# POTFILES.in, `ninja portolan-update-po` merges it into every language.
i18n = import('i18n')
i18n.gettext(meson.project_name(), preset: 'glib')

# Every string translated, every translatable file listed.
sh = find_program('sh')
if find_program('msgcmp', required: false).found() and find_program('xgettext', required: false).found()
  test('translations', sh,
    args: [files('check-translations.sh'), meson.project_source_root(), meson.current_build_dir()] +
          import('fs').read('LINGUAS').split(),
    suite: 'data')
endif
