// Packs every exercise set of exercises/sets.json as a SCORM 1.2 content
// package, <out>/<set>.zip, for an LMS (Moodle, Canvas) to import as static
// files: imsmanifest.xml and one launch page per exercise. A launch page is
// the demo's single-file offline copy (scripts/make_site.mjs) with the
// exercise document and the SCORM run-time (web/site/scorm-runtime.js) inside,
// so the LMS serves everything from its own origin and nothing is fetched.
//   node scripts/make_scorm.mjs --site build/wasm/site [--exercises exercises] [--out build/wasm/site/scorm]
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { fileURLToPath } from 'node:url';

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const option = (name, fallback) => {
  const i = process.argv.indexOf(name);
  if (i >= 0 && i + 1 < process.argv.length) return path.resolve(process.argv[i + 1]);
  if (fallback === undefined) throw new Error(`missing ${name}`);
  return fallback;
};
const site = option('--site');
const exerciseDir = option('--exercises', path.join(repo, 'exercises'));
const out = option('--out', path.join(site, 'scorm'));
const runtime = fs.readFileSync(path.join(repo, 'web/site/scorm-runtime.js'), 'utf8');

const fail = (message) => { throw new Error(`make_scorm: ${message}`); };
const readJson = (file, what) => {
  let text;
  try { text = fs.readFileSync(file, 'utf8'); } catch { fail(`${what} ${file} is missing`); }
  try { return JSON.parse(text); } catch (e) { return fail(`${what} ${file} is not JSON: ${e.message}`); }
};
const xml = (s) => String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&apos;' })[c]);
const ID = /^[a-z0-9-]{1,64}$/;  // the exercise format's ids; prefixed below, as an XML ID cannot start with a digit

// ---- one launch page: the offline copy, its CSP allowing the run-time's hash
// (the exercise is a data block, which no CSP governs), both before </body> so
// that they come after the page's own scripts.
const runtimeHash = "'sha256-" + crypto.createHash('sha256').update(runtime, 'utf8').digest('base64') + "'";
if (/<\/script/i.test(runtime)) fail('scorm-runtime.js contains a closing script tag');
const offlinePages = new Map();
function offlinePage(demo) {
  if (!offlinePages.has(demo)) {
    const file = path.join(site, 'offline', `${demo}.html`);
    if (!fs.existsSync(file)) fail(`no offline copy ${file} for demo "${demo}" (build the site first)`);
    const html = fs.readFileSync(file, 'utf8');
    if (!html.includes('SplineLabExercises')) fail(`the offline copy ${file} carries no exercise page script`);
    offlinePages.set(demo, html);
  }
  return offlinePages.get(demo);
}
function launchPage(exercise) {
  const csp = /(<meta http-equiv="Content-Security-Policy" content="[^"]*script-src )/;
  const html = offlinePage(exercise.demo).replace(csp, `$1${runtimeHash} `);
  if (!csp.test(html)) fail(`the offline copy of ${exercise.demo} has no script-src in its Content-Security-Policy`);
  const end = html.lastIndexOf('</body>');
  if (end < 0) fail(`the offline copy of ${exercise.demo} has no </body>`);
  // Every "<" escaped, so no text in the document can end the block early.
  const data = JSON.stringify(exercise).replace(/</g, '\\u003c');
  return html.slice(0, end) + `<script type="application/json" id="splinelab-exercise">${data}</script>\n` +
    `<script>${runtime}</script>\n` + html.slice(end);
}

// ---- the manifest: SCORM 1.2 (IMS Content Packaging 1.1.2 with ADL's
// adlcp:scormtype), one organization, one item and one SCO per exercise.
function manifest(set, exercises) {
  const items = exercises.map((e) =>
    `      <item identifier="item-${e.id}" identifierref="sco-${e.id}" isvisible="true">\n` +
    `        <title>${xml(e.title)}</title>\n      </item>`).join('\n');
  const resources = exercises.map((e) =>
    `    <resource identifier="sco-${e.id}" type="webcontent" adlcp:scormtype="sco" href="${e.id}.html">\n` +
    `      <file href="${e.id}.html"/>\n    </resource>`).join('\n') +
    // The launch pages' header links ("Spline Lab", "All demos") go to
    // index.html, which here lists the set's exercises.
    `\n    <resource identifier="index-${set.id}" type="webcontent" adlcp:scormtype="asset" href="index.html">\n` +
    `      <file href="index.html"/>\n    </resource>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="splinelab-${set.id}" version="1.0"
    xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
    xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="org-${set.id}">
    <organization identifier="org-${set.id}">
      <title>${xml(set.title)}</title>
${items}
    </organization>
  </organizations>
  <resources>
${resources}
  </resources>
</manifest>
`;
}

// The package's own index.html, where a launch page's header links lead:
// the set's exercises, as a plain page (no script, so no policy to keep).
function indexPage(set, exercises) {
  const html = (t) => String(t).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
  const items = exercises.map((e) => `    <li><a href="${e.id}.html">${html(e.title)}</a></li>`).join('\n');
  return `<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n` +
    `<meta name="viewport" content="width=device-width, initial-scale=1">\n<title>${html(set.title)} · Spline Lab</title>\n` +
    `<style>body{font:16px/1.5 system-ui,sans-serif;max-width:48rem;margin:2rem auto;padding:0 1rem;color:#1a1a1a}a{color:#0b57a4}</style>\n` +
    `</head>\n<body>\n<main>\n  <h1>${html(set.title)}</h1>\n  <ul>\n${items}\n  </ul>\n</main>\n</body>\n</html>\n`;
}

function main() {
  const sets = readJson(path.join(exerciseDir, 'sets.json'), 'the set list');
  if (!Array.isArray(sets) || sets.length === 0) fail('sets.json must be a non-empty array of sets');
  const require = createRequire(import.meta.url);
  const { zipSync, strToU8 } = require('fflate');
  fs.mkdirSync(out, { recursive: true });
  for (const [i, set] of sets.entries()) {
    if (!set || typeof set.id !== 'string' || !ID.test(set.id)) fail(`sets.json[${i}].id must be 1 to 64 characters a-z 0-9 -`);
    if (typeof set.title !== 'string' || !set.title) fail(`sets.json[${i}].title must be a non-empty string`);
    if (!Array.isArray(set.exercises) || set.exercises.length === 0) fail(`sets.json[${i}].exercises must be a non-empty array`);
    const exercises = set.exercises.map((id, k) => {
      if (typeof id !== 'string' || !ID.test(id)) fail(`sets.json[${i}].exercises[${k}] is not an exercise id`);
      const exercise = readJson(path.join(exerciseDir, `${id}.json`), 'the exercise');
      if (exercise.id !== id) fail(`exercise ${id}.json has the id "${exercise.id}"`);
      if (typeof exercise.demo !== 'string' || !ID.test(exercise.demo)) fail(`exercise ${id}.json: "demo" is not a demo id`);
      if (typeof exercise.title !== 'string') fail(`exercise ${id}.json: "title" must be a string`);
      return exercise;
    });
    const files = { 'imsmanifest.xml': strToU8(manifest(set, exercises)) };
    for (const e of exercises) files[`${e.id}.html`] = strToU8(launchPage(e));
    files['index.html'] = strToU8(indexPage(set, exercises));
    const archive = zipSync(files, { level: 9, mtime: new Date('2026-01-01T00:00:00Z') });
    fs.writeFileSync(path.join(out, `${set.id}.zip`), archive);
  }
  return sets.length;
}

try {
  console.log(`scorm: ${main()} SCORM 1.2 package(s) in ${out}`);
} catch (e) {
  console.error(e.message);
  process.exit(1);
}
