// The shipped exercises as the site generator sees them: exercises/*.json
// (one exercise document each, docs/exercise-format.md) grouped by
// exercises/sets.json, read with the checks a page listing needs (the module
// reads every field when an exercise opens, and the CLI's --validate checks
// its solution). A malformed file stops the build with a message naming the
// file and the field. Also renders the exercises.html list.
import fs from 'node:fs';
import path from 'node:path';

const ID = /^[a-z0-9-]{1,64}$/;
const SET_KEYS = ['id', 'title', 'description', 'exercises'];

function fail(file, message) {
  throw new Error(`${file}: ${message}`);
}

function readJson(file) {
  let doc;
  try {
    doc = JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch (e) {
    fail(file, `not valid JSON (${e.message})`);
  }
  return doc;
}

const isText = (v) => typeof v === 'string' && v.trim().length > 0;

// The exercise documents in `dir` and their sets. `demoIds` are the site's
// demos; an exercise on no set is listed under "More exercises".
// Returns {sets: [{id, title, description, exercises: [doc]}], exercises: [doc], dir}.
export function readExercises(dir, demoIds) {
  if (!fs.existsSync(dir)) return { sets: [], exercises: [], dir };
  const files = fs.readdirSync(dir).filter((f) => f.endsWith('.json') && f !== 'sets.json').sort();
  const byId = new Map();
  for (const name of files) {
    const file = path.join(dir, name);
    const doc = readJson(file);
    if (doc === null || typeof doc !== 'object' || Array.isArray(doc)) fail(file, 'an exercise document must be a JSON object');
    if (doc.format !== 'splinelab-exercise') fail(file, '"format" must be "splinelab-exercise"');
    if (doc.version !== 1) fail(file, '"version" must be 1');
    if (typeof doc.id !== 'string' || !ID.test(doc.id)) fail(file, '"id" must be 1 to 64 characters a-z, 0-9 and -');
    if (`${doc.id}.json` !== name) fail(file, `"id" is "${doc.id}", but the file is named ${name}: a shipped exercise is exercises/<id>.json`);
    if (!demoIds.includes(doc.demo)) fail(file, `"demo" must be one of the site's demos (${demoIds.join(', ')}), not ${JSON.stringify(doc.demo)}`);
    if (!isText(doc.title)) fail(file, '"title" must be a non-empty text');
    if (!isText(doc.prompt)) fail(file, '"prompt" must be a non-empty text');
    if ('topic' in doc && !isText(doc.topic)) fail(file, '"topic" must be a non-empty text');
    byId.set(doc.id, doc);
  }
  const setsFile = path.join(dir, 'sets.json');
  const sets = [];
  const inSet = new Set();
  if (fs.existsSync(setsFile)) {
    const list = readJson(setsFile);
    if (!Array.isArray(list)) fail(setsFile, 'must be an array of sets');
    list.forEach((set, i) => {
      const where = `set ${i + 1}`;
      if (set === null || typeof set !== 'object' || Array.isArray(set)) fail(setsFile, `${where} must be an object`);
      for (const key of Object.keys(set)) if (!SET_KEYS.includes(key)) fail(setsFile, `${where} has an unknown field "${key}"`);
      if (typeof set.id !== 'string' || !ID.test(set.id)) fail(setsFile, `${where}: "id" must be 1 to 64 characters a-z, 0-9 and -`);
      if (sets.some((s) => s.id === set.id)) fail(setsFile, `the set id "${set.id}" is used twice`);
      if (!isText(set.title)) fail(setsFile, `set "${set.id}": "title" must be a non-empty text`);
      if ('description' in set && typeof set.description !== 'string') fail(setsFile, `set "${set.id}": "description" must be a text`);
      if (!Array.isArray(set.exercises) || set.exercises.length === 0) fail(setsFile, `set "${set.id}": "exercises" must be a non-empty array of exercise ids`);
      const docs = set.exercises.map((id, k) => {
        if (!byId.has(id)) fail(setsFile, `set "${set.id}": "exercises"[${k}] is ${JSON.stringify(id)}, which is no file in ${dir}`);
        inSet.add(id);
        return byId.get(id);
      });
      sets.push({ id: set.id, title: set.title, description: set.description || '', exercises: docs });
    });
  }
  const rest = [...byId.values()].filter((d) => !inSet.has(d.id));
  // `page`: the title is the page's own text (translated as such), not an exercise set's.
  if (rest.length) sets.push({ id: 'more', title: sets.length ? 'More exercises' : 'Exercises', description: '', exercises: rest, page: true });
  return { sets, exercises: [...byId.values()], dir };
}

// Copies the documents beside the pages, where ?exercise=ID fetches them.
export function copyExercises(list, out) {
  const to = path.join(out, 'exercises');
  fs.rmSync(to, { recursive: true, force: true });
  if (!list.exercises.length) return;
  fs.mkdirSync(to, { recursive: true });
  for (const d of list.exercises) fs.copyFileSync(path.join(list.dir, `${d.id}.json`), path.join(to, `${d.id}.json`));
  const sets = path.join(list.dir, 'sets.json');
  if (fs.existsSync(sets)) fs.copyFileSync(sets, path.join(to, 'sets.json'));
}

// A prompt as HTML: text escaped, $…$ as MathML (KaTeX, as the page
// formulas), {name} of a varied value shown as ⟨name⟩: each student's
// variant has its own number there (the card says so).
function promptHtml(doc, escapeHtml, katex) {
  const names = new Set((Array.isArray(doc.vary) ? doc.vary : []).map((v) => v && v.name));
  const variable = (tex) => tex.replace(/\{([A-Za-z_][A-Za-z0-9_]*)\}/g, (all, name) => (names.has(name) ? `\\langle\\textit{${name}}\\rangle` : all));
  return doc.prompt.split(/(\$[^$]*\$)/).map((part) => {
    if (part.length > 1 && part.startsWith('$') && part.endsWith('$')) {
      try {
        return katex.renderToString(variable(part.slice(1, -1)), { output: 'mathml', throwOnError: true, strict: 'ignore' });
      } catch (e) {
        throw new Error(`exercises/${doc.id}.json: "prompt" has math KaTeX cannot read: ${part} (${e.message})`);
      }
    }
    return escapeHtml(part).replace(/\{([A-Za-z_][A-Za-z0-9_]*)\}/g, (all, name) => (names.has(name) ? `<var>⟨${name}⟩</var>` : all));
  }).join('');
}

// Which values of the prompt each student's variant draws for itself.
function variedNote(doc, escapeHtml) {
  const names = (Array.isArray(doc.vary) ? doc.vary : []).map((v) => v && v.name).filter((n) => typeof n === 'string');
  if (!names.length) return '';
  return `        <p class="varied" data-i18n="Each student gets their own {names}."><span data-i18n-part="names">` +
    `${names.map((n) => `<var>⟨${escapeHtml(n)}⟩</var>`).join(', ')}</span>.</p>\n`;
}

// The <ul> entries of exercises.html, one <section> per set, grouped by topic
// (the demo's title where an exercise names none). `demos` are the registry's.
// Texts are marked for the page's translation (web/site/i18n.js): the page's
// own with data-i18n, the exercises' with the context "exercise" (their
// catalog entries, scripts/i18n/extract_exercises.mjs), the demos' titles as
// the C++ catalog has them. Prompts with math stay as written.
export function exerciseSections(list, demos, escapeHtml, katex) {
  if (!list.sets.length) return '  <p data-i18n>No exercises are shipped with this build.</p>';
  const ex = (text) => `data-i18n="${escapeHtml(text)}" data-i18n-ctx="exercise"`;
  const titleOf = (id) => demos.find((d) => d.id === id).title;
  return list.sets.map((set) => {
    const topics = new Map();
    for (const d of set.exercises) {
      const topic = d.topic || titleOf(d.demo);
      if (!topics.has(topic)) topics.set(topic, []);
      topics.get(topic).push(d);
    }
    const topicMark = (topic, docs) => (docs[0].topic ? ex(topic) : `data-i18n="${escapeHtml(topic)}"`);
    const groups = [...topics].map(([topic, docs]) => `    <h3 ${topicMark(topic, docs)}>${escapeHtml(topic)}</h3>\n    <ul class="exercise-list">\n` +
      docs.map((d) => {
        const page = `${d.demo}.html`;
        const embed = `${page}?embed=1&exercise=${d.id}`;
        const title = `${d.title} · Spline Lab`;
        // The snippet of the Share panel (web/site/share-panel.js), with a
        // relative address that web/site/exercise-list.js makes absolute.
        const snippet = `<iframe src="${escapeHtml(embed)}" width="800" height="500" style="border:0" allow="fullscreen" title="${escapeHtml(title)}"></iframe>`;
        // The demo is named where the topic does not say it already.
        const demoName = topic === titleOf(d.demo) ? ''
          : ` <span class="demo-name" data-i18n="({title})" data-i18n-args="${escapeHtml(JSON.stringify({ title: { tr: titleOf(d.demo) } }))}">(${escapeHtml(titleOf(d.demo))})</span>`;
        return `      <li id="exercise-${escapeHtml(d.id)}"><a href="${escapeHtml(`${page}?exercise=${d.id}`)}" ${ex(d.title)}>${escapeHtml(d.title)}</a>` +
          `${demoName}\n        <p>${promptHtml(d, escapeHtml, katex)}</p>\n${variedNote(d, escapeHtml)}` +
          `        <details><summary data-i18n>Embed in a course page</summary><label><span data-i18n>The embed snippet</span> ` +
          `<textarea rows="3" readonly data-embed="${escapeHtml(embed)}" data-title="${escapeHtml(title)}">` +
          `${escapeHtml(snippet)}</textarea></label></details></li>`;
      }).join('\n') + '\n    </ul>').join('\n');
    const about = set.description ? `    <p ${ex(set.description)}>${escapeHtml(set.description)}</p>\n` : '';
    const titleMark = set.page ? `data-i18n="${escapeHtml(set.title)}"` : ex(set.title);
    return `  <section id="set-${escapeHtml(set.id)}" aria-labelledby="set-${escapeHtml(set.id)}-title">\n` +
      `    <h2 id="set-${escapeHtml(set.id)}-title" ${titleMark}>${escapeHtml(set.title)}</h2>\n${about}${groups}\n  </section>`;
  }).join('\n');
}
