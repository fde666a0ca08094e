#!/usr/bin/env bash
# Peak memory of `splinelab info`, `sample` and `svg` on one document per
# piecewise curve family with N control points (default 10^6), natively and
# as wasm under node, measured with /usr/bin/time -v (apt package `time`).
# For wasm, the node process's peak RSS includes node itself; the wasm heap
# (the module's linear memory at exit, which only grows) is its own column.
# Prints a Markdown table (BENCHMARKS.md, "CLI memory"). A benchmark, not a
# test: nothing fails on a number.
#
#   scripts/cli_memory.sh [N] [FAMILY...]
#   NATIVE_CLI=build/x/native/splinelab WASM_CLI=build/y/tests/bench/splinelab_cli_wasm.js scripts/cli_memory.sh
#   BASELINE_CLI=/path/to/an/older/splinelab scripts/cli_memory.sh   # adds its RSS, and checks equal output
#   WASM_CLI=skip scripts/cli_memory.sh                               # native only
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
n=${1:-1000000}
shift || true
families=("$@")
[[ ${#families[@]} -gt 0 ]] || families=(bspline nurbs bezier-spline hermite catmull-rom natural-cubic subdivision)
export NODE_PATH=/usr/share/nodejs

if [[ -z ${NATIVE_CLI:-} ]]; then
  cmake --preset native >/dev/null
  cmake --build build/native --target splinelab -j"$(nproc)"
  NATIVE_CLI=build/native/native/splinelab
fi
if [[ -z ${WASM_CLI:-} ]]; then
  cmake --preset wasm >/dev/null
  cmake --build build/wasm --target splinelab_cli_wasm -j"$(nproc)"
  WASM_CLI=build/wasm/tests/bench/splinelab_cli_wasm.js
fi
[[ -x /usr/bin/time ]] || { echo "cli_memory: needs /usr/bin/time (apt-get install time)" >&2; exit 1; }

work=build/cli-memory
mkdir -p "$work"
python3 tests/cli/make_scenes.py "$n" "$work" "${families[@]}"

# measure OUT_PREFIX COMMAND...: runs it with stdout hashed, leaves the peak
# RSS (MB) in $rss and the output's SHA-256 in $sum.
measure() {
  local prefix=$1; shift
  /usr/bin/time -v -o "$prefix.time" "$@" 2>"$prefix.err" | sha256sum | cut -c1-64 >"$prefix.sum"
  grep -q 'Exit status: 0' "$prefix.time" || { echo "cli_memory: failed: $* ($(head -c 300 "$prefix.err"))" >&2; exit 1; }
  rss=$(awk -F: '/Maximum resident set size/ { printf "%.1f", $2 / 1024 }' "$prefix.time")
  sum=$(cat "$prefix.sum")
}
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

baseline_header="" baseline_rule=""
if [[ -n ${BASELINE_CLI:-} ]]; then baseline_header=" baseline native MB |"; baseline_rule="---|"; fi
echo "| command / family | input MB | native peak RSS MB | × input |${baseline_header} wasm: node peak RSS MB | × input | wasm heap MB | × input |"
echo "|---|---|---|---|${baseline_rule}---|---|---|---|"
mismatch=0
for family in "${families[@]}"; do
  input="$work/$family-$n.json"
  mb=$(awk -v b="$(stat -c %s "$input")" 'BEGIN { printf "%.1f", b / 1048576 }')
  for command in info sample svg; do
    options=()
    [[ $command == sample ]] && options=(--samples "$n")
    [[ $command == svg ]] && options=(--polygon)
    prefix="$work/$family-$command"
    label="$command${options[*]:+ ${options[*]}} / $family"
    measure "$prefix-native" "$NATIVE_CLI" "$command" "$input" "${options[@]}"
    native_rss=$rss native_sum=$sum
    baseline_cell=""
    if [[ -n ${BASELINE_CLI:-} ]]; then
      measure "$prefix-baseline" "$BASELINE_CLI" "$command" "$input" "${options[@]}"
      baseline_cell=" $rss |"
      [[ $sum == "$native_sum" ]] || { echo "cli_memory: $command $family: output differs from the baseline's" >&2; mismatch=1; }
    fi
    if [[ $WASM_CLI == skip ]]; then
      echo "| $label | $mb | $native_rss | $(ratio "$native_rss" "$mb")x |${baseline_cell} – | – | – | – |"
      continue
    fi
    WASM_HEAP_OUT="$prefix-wasm.heap" measure "$prefix-wasm" node --no-experimental-fetch \
      --require "$root/scripts/wasm_heap_probe.cjs" "$WASM_CLI" "$command" "$input" "${options[@]}"
    # Not a failure: musl's acos/atan2 may differ from glibc's in the last digit (info's tangent_angle).
    [[ $sum == "$native_sum" ]] || echo "cli_memory: $command $family: wasm output differs from native" >&2
    heap=$(awk -v b="$(cat "$prefix-wasm.heap")" 'BEGIN { printf "%.1f", b / 1048576 }')
    echo "| $label | $mb | $native_rss | $(ratio "$native_rss" "$mb")x |${baseline_cell} $rss | $(ratio "$rss" "$mb")x | $heap | $(ratio "$heap" "$mb")x |"
  done
done
if [[ $WASM_CLI != skip ]]; then
  # What node and the module take before any document: the part of the wasm
  # column that is not the command's.
  measure "$work/help-wasm" node --no-experimental-fetch "$WASM_CLI" --help
  echo
  echo "node with the module loaded (\`splinelab --help\`): peak RSS $rss MB."
fi
exit "$mismatch"
