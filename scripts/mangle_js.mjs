// Shortens the local names in emscripten's JS glue (splinelab.js), in place:
// what Terser's name mangler does, done with what emscripten itself runs on
// its output (tools/acorn-optimizer.js), as scripts/minify.mjs does for the
// page's own scripts (Debian's Terser has no compressor, and Debian ships no
// closure compiler). Emscripten
// 3.1.6 without closure keeps every name of its runtime, and the module's
// glue is all one MODULARIZE factory, so every name inside it is local and
// safe to rename; top-level names (createSplineLab), properties
// (Module['ccall']) and strings stay as they are. It saves the page's bytes.
//   NODE_PATH=/usr/share/nodejs node scripts/mangle_js.mjs \
//     --terser /usr/share/emscripten/third_party/terser/terser.js FILE.js
import fs from 'node:fs';
import { scriptMinifier } from './minify.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--terser');
if (at < 0 || at + 1 >= args.length || args.length !== 3) {
  console.error('usage: mangle_js.mjs --terser TERSER.js FILE.js');
  process.exit(2);
}
const minify = scriptMinifier(args[at + 1]);
const file = args.filter((_, i) => i !== at && i !== at + 1)[0];

const code = fs.readFileSync(file, 'utf8');
const out = minify(code);
fs.writeFileSync(file, out);
console.log(`mangle_js: ${file} ${code.length} -> ${out.length} bytes`);
