// Property test of the URL-fragment decoder (web/site/url-state.js), the
// JavaScript stand-in for a libFuzzer target: random and mutated fragments.
// For every input, decode() must settle, never throw synchronously and never
// leave an unhandled rejection, and either
//   - resolve to text of at most 1 MiB (the module then validates it), equal
//     to the original document when the fragment came from encode() intact, or
//   - reject with an Error carrying one of the decoder's own messages (one
//     sentence about the link), never a TypeError, RangeError or DOMException.
//
//   node url_state_property.mjs DOC [--runs N] [--seconds S] [--seed K]
import fs from 'node:fs';
import path from 'node:path';
import vm from 'node:vm';
import zlib from 'node:zlib';
import { Duplex } from 'node:stream';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? Number(args[i + 1]) : fallback;
};
const docPath = args[0] || path.join(here, '../../docs/state-format.md');
const runs = option('--runs', 20000);
const seconds = option('--seconds', 60);
let seed = option('--seed', Date.now() % 1e9) >>> 0;
const firstSeed = seed;

// Node 18 (Debian 12's) has CompressionStream for 'gzip' and 'deflate' only;
// 'deflate-raw' came in node 21. Where it is missing, the same format from
// node's zlib stands in, so the decoder's inflate path is fuzzed as a browser
// runs it (its fallback for such browsers has a case of its own below).
const nativeDeflateRaw = (() => {
  try { return !!new CompressionStream('deflate-raw'); } catch { return false; }
})();
const NativeCompression = globalThis.CompressionStream;
const NativeDecompression = globalThis.DecompressionStream;
if (!nativeDeflateRaw) {
  const zlibStream = (make) => class {
    constructor(format) {
      if (format !== 'deflate-raw') throw new TypeError(`unsupported format ${format}`);
      return Duplex.toWeb(make());
    }
  };
  globalThis.CompressionStream = zlibStream(() => zlib.createDeflateRaw());
  globalThis.DecompressionStream = zlibStream(() => zlib.createInflateRaw());
}
vm.runInThisContext(fs.readFileSync(path.join(here, '../../web/site/url-state.js'), 'utf8'));
const { encode, decode } = globalThis.SplineLabUrlState;

// The decoder's own messages: anything else leaking out is a finding.
const ownMessages = [
  /^the state in the link is too long$/,
  /^the state in the link is too large$/,
  /^the state in the link is damaged or cut off$/,
  /^the state in the link is not valid text$/,
  /^the link contains characters that are not base64url$/,
  /^the link uses an unknown state format "[^]{0,8}"$/,
  /^the link is compressed, and this browser cannot unpack it$/,
];
const MAX_JSON = 1 << 20;

// Mulberry32: reproducible from the printed seed.
const random = () => {
  seed = (seed + 0x6d2b79f5) >>> 0;
  let t = seed;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};
const below = (n) => Math.floor(random() * n);
const pick = (list) => list[below(list.length)];

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const ODD = ['.', '=', '+', '/', '&', '%', ' ', '\n', '\u00e9', '\ud83d\ude00', '\ud800', '\0', '1z', '1j', 's='];
const randomText = (n, alphabet) => Array.from({ length: n }, () => pick(alphabet)).join('');

function mutate(value) {
  let v = value;
  for (let k = 1 + below(4); k > 0; --k) {
    const at = below(v.length + 1);
    switch (below(7)) {
      case 0: v = v.slice(0, at); break;                                            // cut off
      case 1: v = v.slice(0, at) + pick(B64) + v.slice(at + 1); break;              // flip a character
      case 2: v = v.slice(0, at) + randomText(1 + below(8), B64) + v.slice(at); break;  // insert
      case 3: v = v.slice(0, at) + v.slice(at + 1 + below(16)); break;              // delete
      case 4: v = v.slice(0, at) + pick(ODD) + v.slice(at); break;                  // a character from outside
      case 5: v = v + v.slice(below(v.length + 1)); break;                          // repeat a tail
      default: v = pick(['1z.', '1j.', '2z.', '', '1z', '.']) + v.slice(v.indexOf('.') + 1); break;  // change the kind
    }
  }
  return v;
}

// A deflate bomb: 4 MiB of spaces in a few kilobytes of fragment.
async function bomb() {
  const spaces = new Uint8Array(4 << 20).fill(32);
  const chunks = [];
  const reader = new Blob([spaces]).stream().pipeThrough(new CompressionStream('deflate-raw')).getReader();
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    chunks.push(...value);
  }
  return '1z.' + Buffer.from(chunks).toString('base64url');
}

let unhandled = null;
process.on('unhandledRejection', (reason) => { unhandled = reason; });

const failures = [];
let decoded = 0;
let refused = 0;
async function check(value, original) {
  let result;
  let error = null;
  try {
    result = await decode(value);
  } catch (e) {
    error = e;
  }
  const show = JSON.stringify(value.length > 120 ? value.slice(0, 120) + '...' : value);
  if (error) {
    ++refused;
    const own = error instanceof Error && error.constructor === Error && ownMessages.some((re) => re.test(error.message));
    if (!own) failures.push(`${show}: rejected with ${error && error.constructor && error.constructor.name}: ${error && error.message}`);
  } else {
    ++decoded;
    if (typeof result !== 'string') failures.push(`${show}: resolved to a ${typeof result}`);
    else if (Buffer.byteLength(result) > MAX_JSON) failures.push(`${show}: resolved to ${Buffer.byteLength(result)} bytes`);
    else if (original !== undefined && result !== original) failures.push(`${show}: the round trip changed the document`);
  }
}

const docs = [...fs.readFileSync(docPath, 'utf8').matchAll(/```json\n([\s\S]*?)```/g)].map((m) => m[1]);
if (docs.length === 0) throw new Error('no ```json examples in ' + docPath);
const encoded = [];
for (const text of docs) {
  const z = await encode(text);
  const j = '1j.' + Buffer.from(text).toString('base64url');
  await check(z, text);
  await check(j, text);
  encoded.push(z, j);
}
for (const v of ['', '.', '1z.', '1j.', '1z', 'x'.repeat(400001), '1j.' + 'A'.repeat(400000), '1j.A', '1z.A',
                 await bomb(), '1j.' + Buffer.from('\xff\xfe', 'latin1').toString('base64url')]) {
  await check(v);
}

// A browser whose streams know 'gzip' and 'deflate' but not 'deflate-raw'
// (Chrome before 103, Safari before 16.4): links are written uncompressed and
// still read back, and a compressed link is refused with its own message.
{
  const compress = globalThis.CompressionStream, decompress = globalThis.DecompressionStream;
  const older = (Kind) => class extends Kind {
    constructor(format) {
      if (format === 'deflate-raw') throw new TypeError(`Unsupported compression format: '${format}'`);
      super(format);
    }
  };
  globalThis.CompressionStream = older(NativeCompression);
  globalThis.DecompressionStream = older(NativeDecompression);
  const plain = await encode(docs[0]);
  if (!plain.startsWith('1j.')) failures.push(`without deflate-raw, encode wrote ${plain.slice(0, 3)}, not 1j.`);
  await check(plain, docs[0]);
  const refusedBefore = refused;
  await check(encoded[0]);
  if (refused === refusedBefore) failures.push('without deflate-raw, a compressed link was not refused');
  globalThis.CompressionStream = compress;
  globalThis.DecompressionStream = decompress;
}

// Fragments are decoded a batch at a time: each decode waits on stream
// callbacks, so one at a time leaves the process idle between them.
const started = Date.now();
let n = 0;
while (n < runs && Date.now() - started < seconds * 1000 && failures.length < 20) {
  const batch = [];
  for (const end = Math.min(runs, n + 64); n < end; ++n) {
    const r = below(10);
    if (r < 6) batch.push(check(mutate(pick(encoded))));
    else if (r < 8) batch.push(check(pick(['1z.', '1j.']) + randomText(below(200), B64)));
    else batch.push(check(randomText(below(60), B64 + ODD.join(''))));
  }
  await Promise.all(batch);
}
await new Promise((done) => setTimeout(done, 50));  // let a stray rejection surface
if (unhandled) failures.push(`unhandled rejection: ${unhandled && unhandled.message}`);

console.log(`url-state property: seed ${firstSeed}, ${docs.length} doc examples, ${n} random and mutated fragments ` +
            `after the fixed ones; ${decoded} decoded, ${refused} refused`);
for (const f of failures.slice(0, 20)) console.log('FAIL: ' + f);
console.log(`${failures.length === 0 ? 1 : 0} passed, ${failures.length === 0 ? 0 : 1} failed`);
process.exit(failures.length === 0 ? 0 : 1);
