# SPDX-License-Identifier: GPL-3.0-or-later
# Translations: `ninja portolan-pot` refreshes po/portolan.pot from
# POTFILES.in, `ninja portolan-update-po` merges it into every language.
i18n = import('i18n')
i18n.gettext(meson.project_name(), preset: 'glib')
