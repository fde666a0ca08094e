// Generates the static site from the demo registry: the build-time module
// (web/site_data.cpp) is loaded under node and asked for the demos and their
// thumbnails, then one page per demo and the gallery are filled from the
// templates in web/site/, and each page's own module (splinelab-NAME.js and
// .wasm from --modules, NAME being the demo's `module`) is copied beside them.
// The shipped exercises (--exercises, default exercises/ of this tree) are
// copied to exercises/ beside the pages and listed in exercises.html.
//   node --no-experimental-fetch scripts/make_site.mjs --modules build/wasm/web \
//        --site-data build/wasm/web/splinelab_site_data.js --templates web/site --out build/wasm/site \
//        [--exercises exercises] [--locales build/wasm/locale] [--terser TERSER.js]
// With --terser (emscripten's copy, third_party/terser/terser.js) the page's
// scripts and its style sheet are minified (scripts/minify.mjs), online and
// in the offline copies.
// With --locales (the catalogs' build folder, cmake/Catalogs.cmake: <locale>.json,
// locales.json, fonts/<locale>.ttf) the catalogs are copied to i18n/ and the
// fonts to fonts/ beside the pages; without it, an i18n/locales.json already
// in --out is used. Each online page carries the list of locales for its
// language switch (web/site/i18n.js), so an English visit fetches nothing more.
// The pages stay English HTML: every text to translate is marked with
// data-i18n (scripts/i18n/extract_site.mjs collects them), and i18n.js
// translates them in the browser from the same catalog the module reads.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { readExercises, copyExercises, exerciseSections } from './exercise_list.mjs';
import { scriptMinifier, minifyCss } from './minify.mjs';

function arg(name) {
  const i = process.argv.indexOf(name);
  if (i < 0 || i + 1 >= process.argv.length) throw new Error(`missing ${name}`);
  return path.resolve(process.argv[i + 1]);
}
const moduleDir = arg('--modules');
const siteDataPath = arg('--site-data');
const templates = arg('--templates');
const out = arg('--out');
const exerciseDir = process.argv.includes('--exercises') ? arg('--exercises')
  : path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', 'exercises');
const localeDir = process.argv.includes('--locales') ? arg('--locales') : null;
const minifyScript = process.argv.includes('--terser') ? scriptMinifier(arg('--terser')) : null;

const escapeHtml = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
const fill = (template, values) => template.replace(/\{\{(\w+)\}\}/g, (_, k) => {
  if (!(k in values)) throw new Error(`template field {{${k}}} has no value`);
  return values[k];
});

const require = createRequire(import.meta.url);
const createSplineLabSiteData = require(siteDataPath);
const mod = await createSplineLabSiteData({ print: () => {}, printErr: () => {} });
const demos = JSON.parse(mod.ccall('splinelab_demos', 'string', [], []));
if (!demos.length) throw new Error('the registry has no demos');
const moduleFiles = (d) => {
  if (!d.module) throw new Error(`demo ${d.id} names no module`);
  return { js: `splinelab-${d.module}.js`, wasm: `splinelab-${d.module}.wasm` };
};

fs.mkdirSync(path.join(out, 'offline'), { recursive: true });
// ---- the locales: the catalogs and fonts beside the pages, and their list in each page.
if (localeDir) {
  fs.mkdirSync(path.join(out, 'i18n'), { recursive: true });
  for (const f of fs.readdirSync(localeDir).filter((n) => n.endsWith('.json')))
    fs.copyFileSync(path.join(localeDir, f), path.join(out, 'i18n', f));
  const fonts = path.join(localeDir, 'fonts');
  if (fs.existsSync(fonts)) {
    fs.mkdirSync(path.join(out, 'fonts'), { recursive: true });
    for (const f of fs.readdirSync(fonts).filter((n) => n.endsWith('.ttf'))) fs.copyFileSync(path.join(fonts, f), path.join(out, 'fonts', f));
  }
}
const localesFile = path.join(out, 'i18n', 'locales.json');
const localeList = fs.existsSync(localesFile) ? JSON.parse(fs.readFileSync(localesFile, 'utf8')) : [];
if (!Array.isArray(localeList)) throw new Error(`${localesFile} must be an array of locales`);
// Whether a locale has a font of its own (its glyphs beyond the UI font's),
// so that the page fetches none that is not there.
const withFonts = localeList.map((l) => ('font' in l ? l : { ...l, font: fs.existsSync(path.join(out, 'fonts', `${l.locale}.ttf`)) }));
const localesBlock = localeList.length > 1
  ? `<script type="application/json" id="splinelab-locales">${JSON.stringify(withFonts).replace(/</g, '\\u003c')}</script>\n` : '';
const pageTemplate = fs.readFileSync(path.join(templates, 'demo.html'), 'utf8');
// The explanation is the demo's own text (the same as its in-app panel);
// formulas are LaTeX rendered to MathML now, so pages need no math library.
const katex = require('katex');
const paragraphs = (text) => String(text || '').split(/\n\s*\n/).filter((p) => p.trim())
  .map((p) => `    <p>${escapeHtml(p.trim())}</p>`).join('\n');
const formulas = (list) => (list || []).length === 0 ? '' : '    <div class="formulas">\n' + list.map((tex) =>
  '      <div class="formula">' + katex.renderToString(tex, { output: 'mathml', displayMode: true, throwOnError: true }) + '</div>').join('\n') + '\n    </div>';

// ---- the two forms of a demo page. Online: files the browser caches across
// pages, the module fetched early (preload) and compiled while it streams in,
// scripts deferred so nothing blocks the first paint. Offline: one file with
// everything inside, and a CSP that allows only what the file itself carries.
const pageScripts = ['i18n.js', 'url-state.js', 'embed-bridge.js', 'share-panel.js', 'exercise-page.js', 'exercise-bar.js', 'a11y-exercise.js',
  'a11y-mirror.js', 'splinelab-page.js'];
const read = (dir, f) => fs.readFileSync(path.join(dir, f), 'utf8');
// A page script or style sheet of the templates as the site ships it.
const minified = new Map();
const readAsset = (f) => {
  if (!minified.has(f)) {
    const text = read(templates, f);
    minified.set(f, !minifyScript ? text : f.endsWith('.css') ? minifyCss(text) : minifyScript(text));
  }
  return minified.get(f);
};
const shareLinks = '  <label><span data-i18n>Link to this scene</span> <input id="share-link" type="text" readonly></label>\n' +
  '  <button type="button" data-copy="#share-link" data-i18n>Copy</button>\n' +
  '  <label><span data-i18n>Embed in a course page</span> <textarea id="share-iframe" rows="3" readonly></textarea></label>\n' +
  '  <button type="button" data-copy="#share-iframe" data-i18n>Copy</button>\n';
// A text of the C++ catalog (a demo's title) as a data-i18n-args value.
const trArgs = (values) => escapeHtml(JSON.stringify(Object.fromEntries(Object.entries(values).map(([k, v]) => [k, { tr: v }]))));
const online = (d) => ({
  csp: "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'; img-src 'self' data: blob:; " +
       "connect-src 'self'; base-uri 'none'; form-action 'none'",
  head_assets: `<link rel="preload" href="${moduleFiles(d).wasm}" as="fetch" type="application/wasm" crossorigin>\n` +
               `<link rel="preload" href="${moduleFiles(d).js}" as="script">\n<link rel="stylesheet" href="style.css">\n${localesBlock}`.trimEnd(),
  share_links: shareLinks,
  // The pages beside this one, where a scene saved on another page opens (web/site/splinelab-page.js).
  site_demos: demos.map((other) => escapeHtml(other.id)).join(' '),
  offline_link: `<a class="offline-link" href="offline/${escapeHtml(d.id)}.html" download="spline-lab-${escapeHtml(d.id)}.html" data-i18n>Download for offline use</a>`,
  body_scripts: [moduleFiles(d).js, ...pageScripts].map((f) => `<script src="${f}" defer></script>`).join('\n'),
});
const sha256 = (text) => "'sha256-" + crypto.createHash('sha256').update(text, 'utf8').digest('base64') + "'";
// Inline code must not close its own element early.
const inlineSafe = (text) => {
  if (/<\/(script|style)/i.test(text)) throw new Error('inline code contains a closing tag');
  return text;
};
const offlineStyle = inlineSafe(readAsset('style.css'));
const offline = (d) => {
  const scripts = [read(moduleDir, moduleFiles(d).js), readAsset('i18n.js'), readAsset('offline-module.js'),
    ...pageScripts.filter((f) => f !== 'i18n.js').map(readAsset)].map(inlineSafe);
  const wasmPacked = zlib.gzipSync(fs.readFileSync(path.join(moduleDir, moduleFiles(d).wasm)), { level: 9 }).toString('base64');
  return {
    csp: `default-src 'none'; script-src ${scripts.map(sha256).join(' ')} 'wasm-unsafe-eval'; ` +
         `style-src ${sha256(offlineStyle)}; img-src data: blob:; base-uri 'none'; form-action 'none'`,
    head_assets: `<style>${offlineStyle}</style>`,
    share_links: '',
    site_demos: '',  // a single file may have no pages beside it
    offline_link: '',
    body_scripts: `<script type="application/octet-stream" id="splinelab-wasm">${wasmPacked}</script>\n` +
                  scripts.map((code) => `<script>${code}</script>`).join('\n'),
  };
};
for (const d of demos) {
  const values = { id: escapeHtml(d.id), title: escapeHtml(d.title), title_args: trArgs({ title: d.title }),
    explanation: paragraphs(d.explanation), explanation_text: escapeHtml(String(d.explanation || '').trim()), formulas: formulas(d.formulas) };
  fs.writeFileSync(path.join(out, `${d.id}.html`), fill(pageTemplate, { ...values, ...online(d) }));
  fs.writeFileSync(path.join(out, 'offline', `${d.id}.html`), fill(pageTemplate, { ...values, ...offline(d) }));
}
// Thumbnails: each demo's default scene drawn by the same code as the app,
// recorded as SVG without a window (core/ui/thumbnail.hpp).
fs.mkdirSync(path.join(out, 'thumbs'), { recursive: true });
for (const d of demos) {
  const svg = mod.ccall('splinelab_thumbnail_svg', 'string', ['string'], [d.id]);
  if (!svg.startsWith('<?xml')) throw new Error(`no thumbnail for ${d.id}`);
  fs.writeFileSync(path.join(out, 'thumbs', `${d.id}.svg`), svg);
}
// The gallery, online and as the offline folder's index (thumbnails inline).
const galleryTemplate = fs.readFileSync(path.join(templates, 'index.html'), 'utf8');
const thumb = (d, inline) => inline
  ? 'data:image/svg+xml;base64,' + fs.readFileSync(path.join(out, 'thumbs', `${d.id}.svg`)).toString('base64')
  : `thumbs/${escapeHtml(d.id)}.svg`;
const cards = (inline) => demos.map((d) =>
  `    <li><a href="${escapeHtml(d.id)}.html"><img src="${thumb(d, inline)}" alt="" width="480" height="300" loading="lazy">` +
  `<h2 data-i18n="${escapeHtml(d.title)}">${escapeHtml(d.title)}</h2><p data-i18n="${escapeHtml(d.summary)}">${escapeHtml(d.summary)}</p></a></li>`).join('\n');
const archiveName = 'spline-lab-offline.zip';
const offlineIndex = fill(galleryTemplate, {
  csp: `default-src 'none'; style-src ${sha256(offlineStyle)}; img-src data:; base-uri 'none'; form-action 'none'`,
  head_assets: `<style>${offlineStyle}</style>`,
  offline_note: '  <p class="lead">Offline copies: each page is one file that runs from disk, without a network.</p>',
  cards: cards(true),
  body_scripts: '',
});
fs.writeFileSync(path.join(out, 'offline', 'index.html'), offlineIndex);
// One archive of every offline page, for a course's file area (fflate from npm).
const { zipSync, strToU8 } = require('fflate');
const files = { 'spline-lab/index.html': strToU8(offlineIndex) };
for (const d of demos) files[`spline-lab/${d.id}.html`] = fs.readFileSync(path.join(out, 'offline', `${d.id}.html`));
const archive = zipSync(files, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
fs.writeFileSync(path.join(out, archiveName), archive);
// The exercises: their documents beside the pages, and their list.
const exerciseList = readExercises(exerciseDir, demos.map((d) => d.id));
copyExercises(exerciseList, out);
fs.writeFileSync(path.join(out, 'exercises.html'), fill(fs.readFileSync(path.join(templates, 'exercises.html'), 'utf8'), {
  csp: "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; base-uri 'none'; form-action 'none'",
  head_assets: `<link rel="stylesheet" href="style.css">\n${localesBlock}`.trimEnd(),
  sets: exerciseSections(exerciseList, demos, escapeHtml, katex),
  body_scripts: ['i18n.js', 'share-panel.js', 'exercise-list.js'].map((f) => `<script src="${f}" defer></script>`).join('\n'),
}));
const exerciseCount = exerciseList.exercises.length;
fs.writeFileSync(path.join(out, 'index.html'), fill(galleryTemplate, {
  csp: "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; base-uri 'none'; form-action 'none'",
  head_assets: `<link rel="stylesheet" href="style.css">\n${localesBlock}`.trimEnd(),
  // Sentences with a link inside: the link is a part the translation places ({link}).
  offline_note: `  <p class="exercises-link" data-i18n="{link}: {count} task that the demos check, with feedback and a score for a course site" ` +
                `data-i18n-plural="{link}: {count} tasks that the demos check, with feedback and a score for a course site" data-i18n-n="${exerciseCount}">` +
                `<a href="exercises.html" data-i18n-part="link" data-i18n>Exercises</a>: ${exerciseCount} task${exerciseCount === 1 ? '' : 's'} ` +
                'that the demos check, with feedback and a score for a course site</p>\n' +
                `  <p class="offline-all" data-i18n="{link} (zip, {size} MB: one HTML file per demo that runs from disk, without a network)" ` +
                `data-i18n-args="${escapeHtml(JSON.stringify({ size: (archive.length / 1048576).toFixed(1) }))}">` +
                `<a href="${archiveName}" download data-i18n-part="link" data-i18n>Download every demo for offline use</a> ` +
                `(zip, ${(archive.length / 1048576).toFixed(1)} MB: one HTML file per demo that runs from disk, without a network)</p>`,
  cards: cards(false),
  body_scripts: '<script src="i18n.js" defer></script>',
}));

for (const f of ['style.css', 'exercise-list.js', ...pageScripts]) fs.writeFileSync(path.join(out, f), readAsset(f));
for (const d of demos) for (const f of Object.values(moduleFiles(d))) fs.copyFileSync(path.join(moduleDir, f), path.join(out, f));
// With each page's module files, so the tests need not know how they are named.
fs.writeFileSync(path.join(out, 'demos.json'), JSON.stringify(demos.map((d) => ({ ...d, files: moduleFiles(d) })), null, 2) + '\n');
console.log(`site: ${demos.length} demo page(s) + index.html + exercises.html (${exerciseCount} exercises) in ${out}, ` +
            `offline copies in ${path.join(out, 'offline')}`);
