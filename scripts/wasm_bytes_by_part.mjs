// Where a wasm module's bytes go: the code of each function (by its name in
// the "name" section, demangled with c++filt) grouped into the parts of Spline
// Lab, plus the data segments, raw and gzip. Needs a module linked with names
// (emcc --profiling-funcs); the shipped module has none, so measure a twin.
//   node scripts/wasm_bytes_by_part.mjs module.wasm --part ImGui=libimgui.a,... --part SDL=libSDL2.a [--top 30] [--markdown]
import fs from 'node:fs';
import zlib from 'node:zlib';
import { execFileSync } from 'node:child_process';

const file = process.argv[2];
const topIndex = process.argv.indexOf('--top');
const top = topIndex > 0 ? Number(process.argv[topIndex + 1]) : 0;
const markdown = process.argv.includes('--markdown');
const bytes = fs.readFileSync(file);

function reader(buf, at = 0) {
  return {
    get at() { return at; },
    set at(v) { at = v; },
    u8: () => buf[at++],
    leb() {
      let result = 0, shift = 0, b;
      do { b = buf[at++]; result += (b & 0x7f) * 2 ** shift; shift += 7; } while (b & 0x80);
      return result;
    },
    name() { const n = this.leb(); const s = buf.subarray(at, at + n).toString('utf8'); at += n; return s; },
  };
}

// ---- sections: imported function count, code bodies, data, names
const r = reader(bytes, 8);
let importedFunctions = 0;
const bodies = [];
const sections = {};
const names = new Map();
while (r.at < bytes.length) {
  const id = r.u8();
  const size = r.leb();
  const start = r.at;
  const end = start + size;
  if (id === 0) {
    const custom = r.name();
    sections[`custom:${custom}`] = (sections[`custom:${custom}`] || 0) + size;
    if (custom === 'name') {
      while (r.at < end) {
        const sub = r.u8();
        const subSize = r.leb();
        const subEnd = r.at + subSize;
        if (sub === 1) for (let n = r.leb(); n > 0; --n) { const idx = r.leb(); names.set(idx, r.name()); }
        r.at = subEnd;
      }
    }
  } else {
    sections[id] = size;
    if (id === 2) {
      for (let n = r.leb(); n > 0; --n) {
        r.name(); r.name();
        const kind = r.u8();
        if (kind === 0) { r.leb(); ++importedFunctions; }
        else if (kind === 1) { r.u8(); const f = r.u8(); r.leb(); if (f & 1) r.leb(); }
        else if (kind === 2) { const f = r.u8(); r.leb(); if (f & 1) r.leb(); }
        else if (kind === 3) { r.u8(); r.u8(); }
        else if (kind === 4) { r.u8(); r.leb(); }
      }
    } else if (id === 10) {
      for (let n = r.leb(), i = 0; i < n; ++i) {
        const bodySize = r.leb();
        bodies.push({ index: importedFunctions + i, start: r.at, size: bodySize });
        r.at += bodySize;
      }
    }
  }
  r.at = end;
}

// ---- demangle every name in one c++filt call
const raw = bodies.map((b) => names.get(b.index) || `func${b.index}`);
const demangled = execFileSync('c++filt', { input: raw.join('\n') + '\n', maxBuffer: 1 << 28 }).toString().split('\n');

// A function belongs to the part whose object files define it (llvm-nm),
// given as --part NAME=file,file...; nlohmann's templates, instantiated all
// over, count as JSON; what no part defines is the runtime (libc, libc++,
// emscripten's JS glue helpers).
const partArgs = process.argv.flatMap((a, i) => (a === '--part' ? [process.argv[i + 1]] : []));
const owner = new Map();
const partNames = ['JSON'];
for (const spec of partArgs) {
  const [part, list] = spec.split('=');
  partNames.push(part);
  const symbols = execFileSync('llvm-nm', ['--defined-only', '--format=just-symbols', ...list.split(',')],
    { maxBuffer: 1 << 28, stdio: ['ignore', 'pipe', 'ignore'] });
  const listing = execFileSync('c++filt', { input: symbols, maxBuffer: 1 << 28 }).toString();
  for (const sym of listing.split('\n')) {
    if (!sym || sym.endsWith(':')) continue;
    const was = owner.get(sym);
    owner.set(sym, was === undefined || was === part ? part : 'shared');
  }
}
partNames.push('runtime');
const partOf = (name) => {
  if (/nlohmann/.test(name)) return 'JSON';
  const o = owner.get(name);
  return o && o !== 'shared' ? o : 'runtime';
};
const groups = new Map(partNames.map((p) => [p, { bytes: 0, chunks: [], count: 0 }]));
const rows = bodies.map((b, i) => {
  const name = demangled[i] || raw[i];
  const part = partOf(name);
  const g = groups.get(part);
  g.bytes += b.size;
  g.count += 1;
  g.chunks.push(bytes.subarray(b.start, b.start + b.size));
  return { name, part, size: b.size };
});
const dataBytes = sections[11] || 0;
const gz = (buf) => zlib.gzipSync(buf, { level: 9 }).length;
const total = bytes.length;
const kib = (n) => (n / 1024).toFixed(1);

const table = [...groups].map(([part, g]) => ({ part, functions: g.count, raw: g.bytes, gzip: gz(Buffer.concat(g.chunks)) }));
table.push({ part: 'data (strings, font, tables)', functions: 0, raw: dataBytes, gzip: 0 });
if (markdown) {
  console.log('| part | functions | code KiB | code KiB gzip (alone) |');
  console.log('| --- | --- | --- | --- |');
  for (const t of table) console.log(`| ${t.part} | ${t.functions || ''} | ${kib(t.raw)} | ${t.gzip ? kib(t.gzip) : ''} |`);
  console.log(`| whole module | ${bodies.length} | ${kib(total)} | ${kib(gz(bytes))} |`);
} else {
  for (const t of table) console.log(`${t.part.padEnd(30)} ${String(t.functions).padStart(6)} fns  ${kib(t.raw).padStart(8)} KiB  gzip ${kib(t.gzip).padStart(7)} KiB`);
  console.log(`${'whole module'.padEnd(30)} ${String(bodies.length).padStart(6)} fns  ${kib(total).padStart(8)} KiB  gzip ${kib(gz(bytes)).padStart(7)} KiB`);
  console.log('sections:', JSON.stringify(sections));
}
if (top) {
  rows.sort((a, b) => b.size - a.size);
  for (const row of rows.slice(0, top)) console.log(`${String(row.size).padStart(8)}  ${row.part.padEnd(8)} ${row.name.slice(0, 140)}`);
}
