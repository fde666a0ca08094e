// Generates the static site from the demo registry: the wasm module is loaded
// under node (main is not run) and asked for its demos, then one page per demo
// and the gallery are filled from the templates in web/site/.
//   node --no-experimental-fetch scripts/make_site.mjs --module build/wasm/web/splinelab.js \
//        --templates web/site --out build/wasm/site
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';

function arg(name) {
  const i = process.argv.indexOf(name);
  if (i < 0 || i + 1 >= process.argv.length) throw new Error(`missing ${name}`);
  return path.resolve(process.argv[i + 1]);
}
const modulePath = arg('--module');
const templates = arg('--templates');
const out = arg('--out');

const escapeHtml = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
const fill = (template, values) => template.replace(/\{\{(\w+)\}\}/g, (_, k) => {
  if (!(k in values)) throw new Error(`template field {{${k}}} has no value`);
  return values[k];
});

const require = createRequire(import.meta.url);
const createSplineLab = require(modulePath);
const mod = await createSplineLab({ print: () => {}, printErr: () => {} });
const demos = JSON.parse(mod.ccall('splinelab_demos', 'string', [], []));
if (!demos.length) throw new Error('the registry has no demos');

fs.mkdirSync(out, { recursive: true });
const pageTemplate = fs.readFileSync(path.join(templates, 'demo.html'), 'utf8');
// The explanation is the demo's own text (the same as its in-app panel);
// formulas are LaTeX rendered to MathML now, so pages need no math library.
const katex = require('katex');
const paragraphs = (text) => String(text || '').split(/\n\s*\n/).filter((p) => p.trim())
  .map((p) => `    <p>${escapeHtml(p.trim())}</p>`).join('\n');
const formulas = (list) => (list || []).length === 0 ? '' : '    <div class="formulas">\n' + list.map((tex) =>
  '      <div class="formula">' + katex.renderToString(tex, { output: 'mathml', displayMode: true, throwOnError: true }) + '</div>').join('\n') + '\n    </div>';
for (const d of demos) {
  fs.writeFileSync(path.join(out, `${d.id}.html`), fill(pageTemplate, {
    id: escapeHtml(d.id), title: escapeHtml(d.title),
    explanation: paragraphs(d.explanation), formulas: formulas(d.formulas),
  }));
}
// Thumbnails: each demo's default scene drawn by the same code as the app,
// recorded as SVG without a window (core/ui/thumbnail.hpp).
fs.mkdirSync(path.join(out, 'thumbs'), { recursive: true });
for (const d of demos) {
  const svg = mod.ccall('splinelab_thumbnail_svg', 'string', ['string'], [d.id]);
  if (!svg.startsWith('<?xml')) throw new Error(`no thumbnail for ${d.id}`);
  fs.writeFileSync(path.join(out, 'thumbs', `${d.id}.svg`), svg);
}
const cards = demos.map((d) =>
  `    <li><a href="${escapeHtml(d.id)}.html"><img src="thumbs/${escapeHtml(d.id)}.svg" alt="" width="480" height="300" loading="lazy">` +
  `<h2>${escapeHtml(d.title)}</h2><p>${escapeHtml(d.summary)}</p></a></li>`).join('\n');
fs.writeFileSync(path.join(out, 'index.html'), fill(fs.readFileSync(path.join(templates, 'index.html'), 'utf8'), { cards }));

for (const f of ['style.css', 'splinelab-page.js', 'url-state.js', 'embed-bridge.js', 'share-panel.js']) fs.copyFileSync(path.join(templates, f), path.join(out, f));
const moduleDir = path.dirname(modulePath);
for (const f of ['splinelab.js', 'splinelab.wasm']) fs.copyFileSync(path.join(moduleDir, f), path.join(out, f));
fs.writeFileSync(path.join(out, 'demos.json'), JSON.stringify(demos, null, 2) + '\n');
console.log(`site: ${demos.length} demo page(s) + index.html in ${out}`);
