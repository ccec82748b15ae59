#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# check-translations.sh SRCDIR BUILDDIR LANG...: every translatable string of
# the files in POTFILES.in has a translation, none fuzzy, and each .po file
# passes msgfmt --check.
set -eu
src=$1 build=$2
shift 2
pot="$build/check-translations.pot"
xgettext --package-name=portolan --from-code=UTF-8 --add-comments \
  -k_ -kN_ -kC_:1c,2 -kNC_:1c,2 -kg_dngettext:2,3 -kg_dpgettext2:2c,3 \
  -D "$src" -f "$src/po/POTFILES.in" -o "$pot"
status=0
for lang in "$@"; do
  po="$src/po/$lang.po"
  msgfmt --check --statistics -o /dev/null "$po" 2>"$build/check-$lang.txt" || status=1
  cat "$build/check-$lang.txt"
  if grep -Eq "fuzzy|untranslated" "$build/check-$lang.txt"; then
    echo "$lang.po: has fuzzy or untranslated messages" >&2
    status=1
  fi
  # Every message of the sources must be in the translation.
  msgcmp --use-untranslated "$po" "$pot" || status=1
done
# Every file that marks strings for translation must be listed.
for f in $(cd "$src" && grep -rlE '\b(_|N_|NC_|C_)\(|translatable="yes"' app ui resources --include='*.c' --include='*.ui' --include='*.in' --include='*.xml' 2>/dev/null); do
  case "$f" in *.gresource.xml) continue ;; esac
  if ! grep -qx "$f" "$src/po/POTFILES.in"; then
    echo "$f has translatable strings but is not in po/POTFILES.in" >&2
    status=1
  fi
done
exit $status
