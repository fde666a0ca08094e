#!/usr/bin/env bash
# Installs everything Spline Lab needs on a Debian 12 machine, and does nothing
# (quickly) when it is all present already:
#   1. apt packages (toolchains, headers, browser, X server, fonts);
#   2. Dear ImGui and SDL2 sources, from Debian *source* packages, via a private
#      deb-src list so that the system's apt configuration is never touched;
#   3. SDL2 compiled for WebAssembly, once, cached by version;
#   4. npm packages from the committed package-lock.json.
# Everything third-party lives under $SPLINELAB_CACHE (default ~/.cache/splinelab),
# outside the work tree.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cache=${SPLINELAB_CACHE:-$HOME/.cache/splinelab}
imgui_version=1.86
sdl_version=2.26.5
mkdir -p "$cache"

log() { printf '[setup] %s\n' "$*"; }

# ---------------------------------------------------------------- 1. apt
apt_packages=(
  build-essential cmake ninja-build pkg-config dpkg-dev ccache
  clang-14 libclang-rt-14-dev
  emscripten nodejs npm
  libsdl2-dev libglm-dev doctest-dev nlohmann-json3-dev libstb-dev
  fonts-dejavu-core fonttools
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
sdl_dir="$src/libsdl2-$sdl_version"
if [ ! -f "$imgui_dir/imgui.cpp" ] || [ ! -f "$sdl_dir/CMakeLists.txt" ]; then
  log "fetching Debian source packages imgui and libsdl2"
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
  (cd "$work" && apt-get "${apt_opts[@]}" source -q imgui libsdl2)
  rm -rf "$imgui_dir" "$sdl_dir"
  mv "$work"/imgui-"$imgui_version"* "$imgui_dir"
  mv "$work"/libsdl2-"$sdl_version"* "$sdl_dir"
  rm -rf "$work"
fi

# ---------------------------------------------------------------- 3. SDL2 for wasm
# The page uses SDL's window, GL context, events and timer only. Every other
# subsystem off and MinSizeRel take 18 KiB off the gzipped module and 2 KiB
# off its JS (issue 11); the folder's suffix names this configuration, and
# cmake/Dependencies.cmake (SPLINELAB_SDL_WASM_PREFIX) expects the same name.
sdl_wasm="$cache/sdl2-wasm-$sdl_version-video"
if [ ! -f "$sdl_wasm/lib/libSDL2.a" ]; then
  log "building SDL2 $sdl_version for WebAssembly (a few minutes, cached in $sdl_wasm)"
  export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}
  b="$cache/build/sdl2-wasm-$sdl_version-video"
  rm -rf "$b"
  emcmake cmake -S "$sdl_dir" -B "$b" -G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel \
    -DSDL_STATIC=ON -DSDL_SHARED=OFF -DSDL_TEST=OFF \
    -DSDL_AUDIO=OFF -DSDL_JOYSTICK=OFF -DSDL_HAPTIC=OFF -DSDL_HIDAPI=OFF -DSDL_POWER=OFF -DSDL_SENSOR=OFF \
    -DSDL_LOCALE=OFF -DSDL_MISC=OFF -DSDL_FILESYSTEM=OFF -DSDL_RENDER=OFF \
    -DCMAKE_INSTALL_PREFIX="$sdl_wasm" >"$cache/sdl2-wasm.log" 2>&1
  cmake --build "$b" -j"$(nproc)" >>"$cache/sdl2-wasm.log" 2>&1
  cmake --install "$b" >>"$cache/sdl2-wasm.log" 2>&1
  rm -rf "$b"
fi

# ---------------------------------------------------------------- 4. npm
stamp="$root/node_modules/.splinelab-lock"
if [ ! -f "$stamp" ] || ! cmp -s "$root/package-lock.json" "$stamp"; then
  log "installing npm packages"
  (cd "$root" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$root/package-lock.json" "$stamp"
fi
log "ready (third-party sources and builds in $cache)"
