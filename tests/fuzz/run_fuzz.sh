#!/usr/bin/env bash
# One bounded libFuzzer run, as a ctest: replays the seeds (made from the
# examples in docs/state-format.md) and the regression corpus of inputs that
# once crashed, then fuzzes for SECONDS. Fails on any crash, sanitizer
# report, leak, timeout or out-of-memory; the input is left in ARTIFACTS.
#   run_fuzz.sh TARGET SEEDS DICT REGRESSION SECONDS ARTIFACTS
set -euo pipefail
target=${1:?usage: run_fuzz.sh TARGET SEEDS DICT REGRESSION SECONDS ARTIFACTS}
seeds=$2 dict=$3 regression=$4 seconds=$5 artifacts=$6
mkdir -p "$artifacts"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A target without regressions yet has no folder in the tree (git keeps no empty ones).
if [[ ! -d "$regression" ]]; then regression="$work-none"; mkdir -p "$regression"; trap 'rm -rf "$work" "$regression"' EXIT; fi
# The first corpus directory receives new inputs: a fresh one, so that the
# source tree and the seeds are only read.
status=0
"$target" -max_total_time="$seconds" -dict="$dict" -timeout=20 -rss_limit_mb=2560 -max_len=8192 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "$seeds" "$regression" >"$work.log" 2>&1 || status=$?
# The start, the last progress lines, and any report in full.
grep -E '^INFO: (Seed|Loaded|seed corpus)|^#[0-9]+.*(INITED|DONE|cov:)' "$work.log" | sed -n '1,4p;$p'
grep -E '^stat::' "$work.log" || true
if [[ $status -ne 0 ]]; then grep -vE '^#[0-9]+' "$work.log" | tail -60; fi
rm -f "$work.log"
echo "run_fuzz: $(basename "$target") exit $status"
exit "$status"
