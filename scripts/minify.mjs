// Smaller page scripts and styles, with the tools emscripten itself ships
// (Debian has no closure compiler, and its copy of Terser has no compressor):
// acorn parses, Terser shortens the names local to each function and prints
// without comments or white space. Names at the top of a script are shared
// by the page's scripts (and the module's glue defines createSplineLab there),
// so they stay, as do properties and strings. The page's scripts are about a
// third of a first visit's bytes besides the module; this takes 40 % of them.
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);

// The minifier for scripts, given emscripten's copy of Terser
// (EMSCRIPTEN_ROOT/third_party/terser/terser.js).
export function scriptMinifier(terserPath) {
  const terser = require(terserPath);
  const acorn = require('acorn');  // Debian's node-acorn, emscripten's own parser
  return (code) => {
    const ast = terser.AST_Node.from_mozilla_ast(acorn.parse(code, { ecmaVersion: 2022 }));
    ast.figure_out_scope();
    // Shorter names for the letters used most: the gzip of the result is smaller.
    ast.compute_char_frequency();
    ast.mangle_names();
    const out = ast.print_to_string({ beautify: false });
    acorn.parse(out, { ecmaVersion: 2022 });  // what Terser prints must still parse
    return out;
  };
}

// A style sheet without comments and with no white space beside the
// characters that need none ({ } ; , > and after ':'); strings stay as they
// are. White space before ':' stays: in a selector "a :focus" and "a:focus"
// differ, while a ':' followed by a space is a declaration's.
export function minifyCss(css) {
  return css.replace(/\/\*[\s\S]*?\*\//g, '').split(/("(?:[^"\\\n]|\\.)*"|'(?:[^'\\\n]|\\.)*')/)
    .map((part, i) => (i % 2 ? part : part.replace(/\s+/g, ' ').replace(/\s*([{};,>])\s*/g, '$1').replace(/:\s+/g, ':').replace(/;}/g, '}')))
    .join('').trim() + '\n';
}
