#!/usr/bin/env bash
# Builds everything (wasm and native) and runs every test through one ctest:
# unit tests natively and as wasm under node, the browser tests in headless
# chromium, the native app's screenshot test under Xvfb, and, from one clang
# tree with ASan + UBSan (build/sanitize), the unit, UI and CLI tests again and
# the libFuzzer targets for a bounded time each.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
export NODE_PATH=/usr/share/nodejs
# ccache (when installed) keys on paths relative to the checkout, so a fresh
# clone in another folder (CI) reuses what an earlier run compiled.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$root}"
jobs=$(nproc)
cmake --preset wasm >/dev/null
cmake --build --preset wasm -j"$jobs"
# One clang tree with ASan + UBSan: the unit, UI and CLI binaries (the native
# ctest runs them as sanitizers-unit, -ui, -cli) and the libFuzzer targets
# (fuzz-state-cli, fuzz-app-load), so the sanitized code is compiled once.
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$jobs"
cmake --preset native -DSPLINELAB_WASM_BUILD_DIR="$root/build/wasm" \
  -DSPLINELAB_SANITIZE_BUILD_DIR="$root/build/sanitize" -DSPLINELAB_FUZZ_BUILD_DIR="$root/build/sanitize" >/dev/null
cmake --build --preset native -j"$jobs"
cd build/native
ctest --output-on-failure -j"$jobs"
