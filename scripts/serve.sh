#!/usr/bin/env bash
# Builds the web demos and serves them, by default on http://127.0.0.1:8000.
#   scripts/serve.sh [--port N] [--host ADDRESS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
export NODE_PATH=/usr/share/nodejs
cmake --preset wasm >/dev/null
cmake --build --preset wasm -j"$(nproc)"
exec node scripts/static_server.mjs --root build/wasm/site "$@"
