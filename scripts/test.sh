#!/usr/bin/env bash
# Builds everything (wasm and native) and runs every test through one ctest:
# unit tests natively and as wasm under node, the browser tests in headless
# chromium, the native app's screenshot test under Xvfb, the unit, UI and CLI
# tests of a sanitizer build, and the libFuzzer targets of a clang tree
# (build/fuzz) for a bounded time each.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
export NODE_PATH=/usr/share/nodejs
jobs=$(nproc)
cmake --preset wasm >/dev/null
cmake --build --preset wasm -j"$jobs"
# The ASan + UBSan tree: only the unit, UI and CLI binaries, whose tests
# (sanitizers-unit, -ui, -cli) the native ctest runs.
cmake --preset sanitize >/dev/null
cmake --build --preset sanitize -j"$jobs"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$jobs"
cmake --preset native -DSPLINELAB_WASM_BUILD_DIR="$root/build/wasm" \
  -DSPLINELAB_SANITIZE_BUILD_DIR="$root/build/sanitize" -DSPLINELAB_FUZZ_BUILD_DIR="$root/build/fuzz" >/dev/null
cmake --build --preset native -j"$jobs"
cd build/native
ctest --output-on-failure
