#!/usr/bin/env bash
# Builds the benchmark natively and as wasm, runs both in the same session
# (alternating, BENCH_RUNS times each; the best run of every case counts),
# and writes BENCHMARKS.md. Times are reported, never checked: this is a
# benchmark, not a test.
#
#   scripts/bench.sh            # BENCH_RUNS=3 by default
#   BENCH_RUNS=5 scripts/bench.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
runs=${BENCH_RUNS:-3}
jobs=$(nproc)
export NODE_PATH=/usr/share/nodejs

native_bench=build/native/tests/bench/splinelab_bench
wasm_bench=build/wasm/tests/bench/splinelab_bench.js
native_cmd="$native_bench"
wasm_cmd="node --no-experimental-fetch $wasm_bench"

cmake --preset native >/dev/null
cmake --build build/native --target splinelab_bench -j"$jobs"
cmake --preset wasm >/dev/null
cmake --build build/wasm --target splinelab_bench -j"$jobs"

# The machine may be shared: wait (up to BENCH_WAIT seconds) for the 1-minute
# load to drop below the core count, so that fewer repetitions are preempted.
wait_max=${BENCH_WAIT:-180}
for ((waited = 0; waited < wait_max; waited += 10)); do
  awk -v n="$jobs" '{ exit !($1 < n) }' /proc/loadavg && break
  echo "[bench] load $(cut -d' ' -f1 /proc/loadavg) >= $jobs, waiting"
  sleep 10
done

out=build/bench
mkdir -p "$out"
: >"$out/native.jsonl"
: >"$out/wasm.jsonl"
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
for ((r = 1; r <= runs; ++r)); do
  echo "[bench] run $r/$runs: native"
  $native_cmd | tee "$out/native-$r.txt" | grep '^{' >>"$out/native.jsonl"
  echo "[bench] run $r/$runs: wasm"
  $wasm_cmd | tee "$out/wasm-$r.txt" | grep '^{' >>"$out/wasm.jsonl"
done
# The cold build: one sample per fresh process (fresh pages), BENCH_COLD_RUNS
# processes each, alternating.
cold_runs=${BENCH_COLD_RUNS:-9}
: >"$out/native-cold.jsonl"
: >"$out/wasm-cold.jsonl"
for ((r = 1; r <= cold_runs; ++r)); do
  $native_cmd --cold natural >>"$out/native-cold.jsonl"
  $wasm_cmd --cold natural >>"$out/wasm-cold.jsonl"
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
cat "$out/native-$runs.txt" "$out/wasm-$runs.txt" | grep -v '^{'

BENCH_NPROC=$(nproc) \
BENCH_CPU=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//') \
BENCH_DATE=$(date -u '+%Y-%m-%d %H:%M UTC') \
BENCH_CXX=$(grep -m1 '^CMAKE_CXX_COMPILER:' build/native/CMakeCache.txt | cut -d= -f2- | xargs -I{} sh -c '{} --version | sed -n 1p') \
BENCH_EMXX=$(em++ --version | sed -n 1p) \
BENCH_NODE=$(node --version) \
BENCH_LOAD_BEFORE=$load_before BENCH_LOAD_AFTER=$load_after BENCH_RUNS=$runs \
BENCH_NATIVE_CMD=$native_cmd BENCH_WASM_CMD=$wasm_cmd \
  node scripts/bench_report.mjs "$out/native.jsonl" "$out/wasm.jsonl" "$out/native-cold.jsonl" "$out/wasm-cold.jsonl" >"$out/BENCHMARKS.md"
mv "$out/BENCHMARKS.md" BENCHMARKS.md  # after the report has read the hand-written part
echo "[bench] wrote BENCHMARKS.md"
