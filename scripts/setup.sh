#!/usr/bin/env bash
# Installs everything Spline Lab needs on a Debian 12 machine, and does nothing
# (quickly) when it is all present already:
#   1. apt packages (toolchains, headers, browser, X server, fonts);
#   2. the Dear ImGui sources, from Debian's *source* package, via a private
#      deb-src list so that the system's apt configuration is never touched;
#   3. npm packages from the committed package-lock.json.
# (SDL2 is Debian's libsdl2-dev, for the desktop app only: the web build has
# its own small platform layer, web/html5_input.cpp, and needs no SDL.)
# Everything third-party lives under $SPLINELAB_CACHE (default ~/.cache/splinelab),
# outside the work tree.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cache=${SPLINELAB_CACHE:-$HOME/.cache/splinelab}
imgui_version=1.86
mkdir -p "$cache"

log() { printf '[setup] %s\n' "$*"; }

# ---------------------------------------------------------------- 1. apt
apt_packages=(
  build-essential cmake ninja-build pkg-config dpkg-dev ccache
  clang-14 libclang-rt-14-dev
  emscripten nodejs npm
  libsdl2-dev libglm-dev doctest-dev nlohmann-json3-dev libstb-dev
  fonts-dejavu-core fonts-nanum fonttools gettext time
  chromium xvfb xauth libgl1-mesa-dri
)
missing=()
for p in "${apt_packages[@]}"; do
  # nodejs may come from another repository with npm bundled in it.
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  if [ "$p" = nodejs ] && command -v node >/dev/null; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing apt packages: ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# ---------------------------------------------------------------- 2. sources
src="$cache/src"
imgui_dir="$src/imgui-$imgui_version"
if [ ! -f "$imgui_dir/imgui.cpp" ]; then
  log "fetching the Debian source package imgui"
  apt_dir="$cache/apt"
  mkdir -p "$apt_dir/sources.list.d" "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$src"
  cat > "$apt_dir/sources.list.d/debian-src.sources" <<SRC
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  apt_opts=(-o Dir::Etc::SourceList=/dev/null
            -o "Dir::Etc::SourceParts=$apt_dir/sources.list.d"
            -o "Dir::State::Lists=$apt_dir/lists"
            -o "Dir::Cache=$apt_dir/cache")
  apt-get "${apt_opts[@]}" update -q
  work=$(mktemp -d "$src/fetch.XXXXXX")
  (cd "$work" && apt-get "${apt_opts[@]}" source -q imgui)
  rm -rf "$imgui_dir"
  mv "$work"/imgui-"$imgui_version"* "$imgui_dir"
  rm -rf "$work"
fi

# ---------------------------------------------------------------- 3. npm
stamp="$root/node_modules/.splinelab-lock"
if [ ! -f "$stamp" ] || ! cmp -s "$root/package-lock.json" "$stamp"; then
  log "installing npm packages"
  (cd "$root" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$root/package-lock.json" "$stamp"
fi
log "ready (third-party sources and builds in $cache)"
