import path from 'node:path';
// Turns the JSON lines of the native and the wasm bench (several runs each)
// into BENCHMARKS.md on stdout. Called by scripts/bench.sh, which passes the
// machine description in BENCH_* environment variables.
//
//   node scripts/bench_report.mjs native.jsonl wasm.jsonl [native-cold.jsonl wasm-cold.jsonl] > BENCHMARKS.md
//
// The cold files hold one line per fresh process (`splinelab_bench --cold natural`).
import fs, { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const wasmGoalRatio = 2.0;  // wasm within 2x of native
const env = process.env;

function load(file) {
  const cases = new Map();  // name -> best record over all runs
  let memory = null;
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    if (!line.startsWith('{')) continue;
    const r = JSON.parse(line);
    if (r.case === 'memory') {
      const mb = r.peak_rss_mb ?? r.heap_mb;
      if (!memory || mb > memory.mb) memory = { mb, kind: r.peak_rss_mb !== undefined ? 'peak RSS' : 'heap size' };
      continue;
    }
    const seen = cases.get(r.case);
    if (!seen) cases.set(r.case, { ...r, runs: 1 });
    else {
      const runs = seen.runs + 1;
      cases.set(r.case, r.best_ms < seen.best_ms ? { ...r, runs } : { ...seen, runs });
    }
  }
  return { cases, memory };
}

const [nativeFile, wasmFile, nativeColdFile, wasmColdFile] = process.argv.slice(2);
const native = load(nativeFile);
const wasm = load(wasmFile);

// One record per fresh process: its first build (cold) and, in the same
// process under the same load, the best of its warm builds.
function loadCold(file) {
  if (!file || !fs.existsSync(file)) return [];
  return readFileSync(file, 'utf8').split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l));
}
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length === 0 ? NaN : s.length % 2 ? s[(s.length - 1) / 2] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
};
const coldGoalRatio = 2.0;  // a one-shot build within 2x of one with memory reused
function coldSection() {
  const platforms = [['native', loadCold(nativeColdFile)], ['wasm', loadCold(wasmColdFile)]].filter(([, r]) => r.length);
  if (platforms.length === 0) return [];
  const out = ['', '## Cold natural cubic build', '',
    'The natural cubic build of 10^6 2D points (chord length) done once, first in a fresh process',
    '(`splinelab_bench --cold natural`, started once per sample): the one-shot overload without a workspace,',
    "glibc's allocator at its defaults, so every page of the result and of the solver's scratch is new and faults",
    'on first touch. "warm" is the same build repeated in that process with the workspace and the freed memory',
    'reused (best of k). Medians over the processes; the ratio is taken per process (same load for both), then',
    'its median. Goal: cold at most 2x warm.', '',
    '| platform | processes | cold, wall | cold, cpu | warm, wall (best of k) | warm, cpu | cold / warm, wall | cpu | fresh memory in the build | status | checksums |',
    '|---|---|---|---|---|---|---|---|---|---|---|'];
  for (const [name, records] of platforms) {
    const wall = median(records.map((r) => r.cold_ms / r.warm_best_ms));
    const cpu = median(records.map((r) => r.cold_cpu_ms / r.warm_best_cpu_ms));
    const faults = records[0].page_faults >= 0 ? `${median(records.map((r) => r.page_faults)).toFixed(0)} page faults`
      : records[0].heap_growth_mb >= 0 ? `heap grew ${median(records.map((r) => r.heap_growth_mb)).toFixed(0)} MB` : '-';
    const sums = new Set(records.map((r) => r.checksum));
    const warmSum = native.cases.get(`natural_cubic_build/${records[0].points}`)?.checksum;
    const same = sums.size === 1 && (warmSum === undefined || sums.has(warmSum)) ? 'equal' : 'differ';
    const status = wall <= coldGoalRatio ? 'met'
      : cpu <= coldGoalRatio ? '**MISSED** (wall time; the CPU-time ratio meets it)' : '**MISSED**';
    out.push(`| ${name} | ${records.length} | ${fmtMs(median(records.map((r) => r.cold_ms)))} ms | ` +
      `${fmtMs(median(records.map((r) => r.cold_cpu_ms)))} ms | ${fmtMs(median(records.map((r) => r.warm_best_ms)))} ms | ` +
      `${fmtMs(median(records.map((r) => r.warm_best_cpu_ms)))} ms | ${wall.toFixed(2)}x | ${cpu.toFixed(2)}x | ${faults} | ${status} | ${same} |`);
  }
  out.push('', '"checksums": every cold build gave the tangents of the warm builds (the bench refuses to report otherwise),',
    'and the same sum as the main table\'s native 10^6 build.');
  return out;
}

const titles = {
  sample_uniform: 'uniform sampling, cubic B-spline, 1,000 control points, 10^6 points',
  evaluate_random: 'evaluation at 10^6 random parameters (same curve)',
  subdivision_cubic_5: '5 levels cubic subdivision, closed 10^5-point polygon (3.2 M points out)',
};
const title = (name) => {
  const m = name.match(/^natural_cubic_build\/(\d+)$/);
  if (m) return `natural cubic build, 2D chord length, n = 10^${Math.round(Math.log10(Number(m[1])))}`;
  return titles[name] ?? name;
};
const isThroughputCase = (r) => !r.case.startsWith('natural_cubic_build');

const fmtMs = (ms) => (ms >= 100 ? ms.toFixed(0) : ms >= 10 ? ms.toFixed(1) : ms >= 1 ? ms.toFixed(2) : ms.toFixed(3));
const cell = (r) =>
  isThroughputCase(r)
    ? `${fmtMs(r.best_ms)} ms (${r.mpoints_per_s.toFixed(0)} M pts/s); cpu ${fmtMs(r.best_cpu_ms)} ms`
    : `${fmtMs(r.best_ms)} ms (${r.ns_per_point.toFixed(1)} ns/pt); cpu ${fmtMs(r.best_cpu_ms)} ms`;
const goalText = (r) => {
  const parts = [];
  if (r.goal_metric === 'mpoints_per_s') parts.push(`native >= ${r.goal_value} M pts/s`);
  else if (r.goal_metric === 'best_ms') parts.push(`native <= ${r.goal_value} ms`);
  parts.push(`wasm <= ${wasmGoalRatio}x native`);
  return parts.join('; ');
};
const metric = (r) => (r.goal_metric === 'best_ms' ? r.best_ms : r.mpoints_per_s);
const cpuMetric = (r) => (r.goal_metric === 'best_ms' ? r.best_cpu_ms : r.points / (r.best_cpu_ms * 1e3));
const meets = (r, v) => (r.goal_at_least ? v >= r.goal_value : v <= r.goal_value);

const rows = [];
const missed = [];
for (const [name, n] of native.cases) {
  if (name.startsWith('cli_')) continue;  // their own section, per point
  const w = wasm.cases.get(name);
  const problems = [];
  if (n.goal_metric) {
    if (!meets(n, metric(n))) {
      problems.push(meets(n, cpuMetric(n)) ? 'native wall time; its CPU time meets the goal, so the machine load' : 'native');
    }
  }
  let ratio = '-';
  if (w) {
    const x = w.best_ms / n.best_ms;
    const xc = w.best_cpu_ms / n.best_cpu_ms;
    ratio = `${x.toFixed(2)}x (cpu ${xc.toFixed(2)}x)`;
    if (x > wasmGoalRatio) problems.push(xc <= wasmGoalRatio ? 'wasm wall time; the CPU-time ratio meets it' : 'wasm');
  } else problems.push('wasm (no result)');
  const status = problems.length === 0 ? 'met' : `**MISSED** (${problems.join(', ')})`;
  if (problems.length) missed.push(`${title(name)}: ${problems.join(', ')}`);
  const same = w && w.checksum === n.checksum ? 'equal' : 'differ';
  rows.push(`| ${title(name)} | ${goalText(n)} | ${cell(n)} | ${w ? cell(w) : '-'} | ${ratio} | ${status} | ${same} |`);
}

// The CLI path (tests/bench/bench_cli_path.hpp): ns per control point at each
// size, native and wasm, and how the cost per point at 10^6 compares with 10^3.
function cliSection() {
  const sizes = [1000, 10000, 100000, 1000000];
  const keys = [...new Set([...native.cases.keys()].filter((k) => k.startsWith('cli_')).map((k) => k.replace(/\/\d+$/, '')))];
  if (keys.length === 0) return [];
  // CPU time, not wall time: these repetitions take seconds, longer than a
  // time slice, so on a shared machine the wall time mostly measures the load.
  const ns = (cases, key, size) => {
    const r = cases.get(`${key}/${size}`);
    return r ? (r.best_cpu_ms * 1e6) / r.points : undefined;
  };
  const fmt = (v) => (v === undefined ? '-' : v >= 100 ? v.toFixed(0) : v.toFixed(1));
  const ratio = (cases, key) => {
    const a = ns(cases, key, 1000), b = ns(cases, key, 1000000);
    return a && b ? `${(b / a).toFixed(2)}x` : '-';
  };
  const out = ['', '## CLI path: cost per control point', '',
    'A state document\'s text through the CLI\'s own commands (native/cli/commands.cpp, output to',
    '/dev/null): parse, validate, build the curve, then `info` (domain, parameters, every joint\'s',
    'continuity, as JSON) or `sample` with as many samples as control points. Nanoseconds of CPU time',
    'per control point (least CPU time of a repetition / points; a repetition at 10^6 takes seconds, so',
    'its wall time on a shared machine mostly measures the load); the last columns divide the cost per point at 10^6 by that at',
    '10^3 (goal: within 2x, i.e. linear cost). A single Bezier or Lagrange curve of n points is one',
    'polynomial of degree n-1 (each evaluation costs O(n)), so only the piecewise families are here.', '',
    '| command / family | native 10^3 | 10^4 | 10^5 | 10^6 | wasm 10^3 | 10^4 | 10^5 | 10^6 | 10^6 / 10^3 native | wasm |',
    '|---|---|---|---|---|---|---|---|---|---|---|'];
  for (const key of keys) {
    const cells = [...sizes.map((n) => fmt(ns(native.cases, key, n))), ...sizes.map((n) => fmt(ns(wasm.cases, key, n)))];
    out.push(`| ${key.replace(/^cli_/, '').replace('/', ' ')} | ${cells.join(' | ')} | ${ratio(native.cases, key)} | ${ratio(wasm.cases, key)} |`);
  }
  return out;
}

const mem = (m) => (m ? `${m.mb.toFixed(0)} MB (${m.kind})` : 'not reported');
const out = [];
out.push('# Benchmarks');
out.push('');
out.push('Generated by `scripts/bench.sh` (do not edit by hand). The benchmark is a program,');
out.push('not a timed test: `tests/bench/bench_main.cpp`, built in every normal build.');
out.push('Each cell is the best wall time (std::chrono::steady_clock) over all repetitions');
out.push(`of ${env.BENCH_RUNS ?? '?'} alternating native/wasm runs, after one untimed warm-up per case`);
out.push('(the status is judged on it), then the least CPU time of any repetition (thread CPU time');
out.push('natively, node process.cpuUsage() in wasm). Where the two differ a lot, the scheduler gave the');
out.push('CPU to other processes during even the best repetition: see the load average below.');
out.push('Buffers, the natural cubic workspace and the result memory are reused between repetitions.');
out.push('');
out.push('| case | goal | native | wasm | wasm/native | status | checksums |');
out.push('|---|---|---|---|---|---|---|');
out.push(...rows);
out.push('');
out.push(missed.length ? `**Missed goals:** ${missed.join('; ')}.` : 'All goals met.');
out.push('');
out.push(`Memory: native ${mem(native.memory)}, wasm ${mem(wasm.memory)}.`);
out.push('"checksums" compares the sums of every output point of the two builds: equal means both did');
out.push('exactly the same arithmetic (inputs come from SplitMix64, not from std:: distributions).');
out.push('');
out.push(...coldSection());
out.push(...cliSection());
out.push('');
out.push('## Machine');
out.push('');
out.push(`- Date: ${env.BENCH_DATE ?? '?'}`);
out.push(`- CPU: ${env.BENCH_CPU ?? '?'}, nproc = ${env.BENCH_NPROC ?? '?'}`);
out.push(`- Load average (1, 5, 15 min) before: ${env.BENCH_LOAD_BEFORE ?? '?'}, after: ${env.BENCH_LOAD_AFTER ?? '?'}`);
out.push('  (the machine is shared; best-of-k is what makes numbers under load usable, and');
out.push('  a high load still makes every number here an upper bound on the true time)');
out.push(`- Native compiler: ${env.BENCH_CXX ?? '?'} (CMake Release: -O3, x86-64 baseline, no -march=native)`);
out.push(`- Wasm compiler: ${env.BENCH_EMXX ?? '?'} (-O3), run under node ${env.BENCH_NODE ?? '?'}`);
out.push('');
out.push('## Commands');
out.push('');
out.push('```sh');
out.push('scripts/bench.sh          # builds and runs both, writes this file');
out.push('# which does:');
out.push('cmake --preset native && cmake --build build/native --target splinelab_bench');
out.push('cmake --preset wasm && cmake --build build/wasm --target splinelab_bench');
out.push(env.BENCH_NATIVE_CMD ?? 'build/native/tests/bench/splinelab_bench');
out.push(env.BENCH_WASM_CMD ?? 'node --no-experimental-fetch build/wasm/tests/bench/splinelab_bench.js');
out.push('```');
// ---- the web budgets and the monkey test's heap peaks, from the last test run
// (ctest tests web-budgets and browser-monkey write them into build/native/).
const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const budgets = path.join(root, 'build/native/budgets.md');
const monkey = path.join(root, 'build/native/monkey.json');
out.push('');
out.push('## Web budgets');
out.push('');
out.push('Measured in headless chromium (SwiftShader, no GPU) on this machine by `tests/browser/budgets.mjs`,');
out.push('the ctest test `web-budgets` of `scripts/test.sh`. Byte budgets fail the test when missed; times');
out.push('are reported, never asserted. Bytes are on the wire, gzip, headers included; the second page re-uses');
out.push('the module through ETag revalidation (a 304 of a few hundred bytes each).');
out.push('');
if (fs.existsSync(budgets)) out.push(fs.readFileSync(budgets, 'utf8').trim());
else out.push('(not measured yet: run scripts/test.sh, then scripts/bench.sh)');
out.push('');
out.push('Each demo page loads a module of its own, its demo and the shared shell (web/CMakeLists.txt), so a');
out.push('second page brings its own page and module, and only those: the shared scripts and styles come from the');
out.push('cache (the budget row "shared scripts and styles again"). "Web module bytes by part" below has why.');
if (fs.existsSync(monkey)) {
  const m = JSON.parse(fs.readFileSync(monkey, 'utf8'));
  out.push('');
  out.push('Monkey test (`browser-monkey`, 10 s of random input per page unless SPLINELAB_MONKEY_SECONDS says');
  out.push('otherwise): peak wasm heap per page.');
  out.push('');
  out.push('| page | actions | peak heap |');
  out.push('|---|---|---|');
  for (const [id, r] of Object.entries(m)) out.push(`| ${id} | ${r.actions} | ${r.peak_heap_mib} MiB |`);
}
// Sections written by hand (the web module's bytes and load time)
// follow this marker in BENCHMARKS.md and are carried over unchanged.
const marker = '<!-- hand-written sections below: kept by scripts/bench_report.mjs -->';
const previous = path.join(root, 'BENCHMARKS.md');
const kept = fs.existsSync(previous) ? fs.readFileSync(previous, 'utf8').split(marker)[1] : undefined;
if (kept !== undefined) out.push('', marker + kept.replace(/\n+$/, ''));
console.log(out.join('\n'));
