// Shortens the local names in emscripten's JS glue (splinelab.js), in place:
// what Terser's name mangler does, done with what emscripten itself runs on
// its output (tools/acorn-optimizer.js): acorn parses, and emscripten's copy
// of Terser analyses the scopes, mangles and prints (Debian's copy has no
// compressor, and Debian ships no closure compiler). Emscripten
// 3.1.6 without closure keeps every name of its runtime, and the module's
// glue is all one MODULARIZE factory, so every name inside it is local and
// safe to rename; top-level names (createSplineLab), properties
// (Module['ccall']) and strings stay as they are. It saves the page's bytes.
//   NODE_PATH=/usr/share/nodejs node scripts/mangle_js.mjs \
//     --terser /usr/share/emscripten/third_party/terser/terser.js FILE.js
import { createRequire } from 'node:module';
import fs from 'node:fs';

const args = process.argv.slice(2);
const at = args.indexOf('--terser');
if (at < 0 || at + 1 >= args.length || args.length !== 3) {
  console.error('usage: mangle_js.mjs --terser TERSER.js FILE.js');
  process.exit(2);
}
const require = createRequire(import.meta.url);
const terser = require(args[at + 1]);
const acorn = require('acorn');  // Debian's node-acorn, emscripten's own parser
const file = args.filter((_, i) => i !== at && i !== at + 1)[0];

const code = fs.readFileSync(file, 'utf8');
const ast = terser.AST_Node.from_mozilla_ast(acorn.parse(code, { ecmaVersion: 2021 }));
ast.figure_out_scope();
// Shorter names for the letters used most: the gzip of the result is smaller.
ast.compute_char_frequency();
ast.mangle_names();
const out = ast.print_to_string({ beautify: false });
fs.writeFileSync(file, out);
console.log(`mangle_js: ${file} ${code.length} -> ${out.length} bytes`);
