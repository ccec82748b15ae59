# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by build-aux/run and build-aux/test: installs missing Debian packages,
# then configures and builds with meson into $PL_BUILD (default: build/).

PL_TOP=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
PL_BUILD=${PL_BUILD:-$PL_TOP/build}

# What each package is for, so the script can say why it installs it.
PL_PACKAGES=(
  "build-essential:C compiler" "pkg-config:finding libraries" "meson:build system" "ninja-build:build system"
  "libglib2.0-dev:GLib" "libgtk-4-dev:GTK 4 user interface" "libepoxy-dev:OpenGL loader" "libcjson-dev:JSON"
  "libcairo2-dev:plan and chart drawing"
  "libgl1-mesa-dri:software OpenGL (llvmpipe)" "libegl1:headless OpenGL" "libegl-dev:headless OpenGL" "libgles2:OpenGL"
  "xvfb:virtual display for UI tests" "xauth:virtual display for UI tests" "x11-utils:virtual display tools"
  "libxtst-dev:synthetic input in UI tests" "fonts-dejavu-core:fonts" "adwaita-icon-theme:icons"
  "librsvg2-common:SVG icons" "gettext:translations" "appstream:metainfo validation"
  "desktop-file-utils:.desktop validation" "imagemagick:screenshots"
)

pl_missing_packages () {
  local missing=() entry pkg
  for entry in "${PL_PACKAGES[@]}"; do
    pkg=${entry%%:*}
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  echo "${missing[@]}"
}

pl_install_packages () {
  local missing entry pkg sudo=""
  missing=$(pl_missing_packages)
  [ -z "$missing" ] && return 0
  if ! command -v apt-get >/dev/null 2>&1; then
    echo "portolan: missing packages ($missing) and no apt-get to install them" >&2
    return 1
  fi
  if [ "$(id -u)" != 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo=sudo; else
      echo "portolan: missing packages ($missing); run as root or install sudo" >&2
      return 1
    fi
  fi
  echo "portolan: installing Debian packages the build and tests need:"
  for entry in "${PL_PACKAGES[@]}"; do
    pkg=${entry%%:*}
    case " $missing " in *" $pkg "*) echo "  $pkg — ${entry#*:}";; esac
  done
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q >/dev/null || return 1
  # shellcheck disable=SC2086
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing >/dev/null || return 1
}

pl_build () {
  if [ ! -f "$PL_BUILD/build.ninja" ]; then
    meson setup "$PL_BUILD" "$PL_TOP" ${PL_MESON_ARGS:-} >/dev/null || {
      echo "portolan: meson setup failed; see $PL_BUILD/meson-logs/meson-log.txt" >&2; return 1; }
  fi
  ninja -C "$PL_BUILD" >"$PL_BUILD/ninja.log" 2>&1 || { tail -n 40 "$PL_BUILD/ninja.log" >&2; return 1; }
}
