#!/usr/bin/env node
// Collects the shipped exercises' texts a student reads into a POT file
// (argv[2], else stdout), each with msgctxt "exercise": the core looks them
// up with trc("exercise", text) when it resolves a variant, before putting
// the variant's {name} values in (core/exercise/variant.cpp), so a
// translation keeps {name} and $…$ as written and gets the values.
//   node scripts/i18n/extract_exercises.mjs [out.pot]
// The texts: an exercise's title, topic and prompt; each goal's label, pass
// and fail; each hint's text; each question's prompt, pass and fail and its
// options' texts; and the sets' titles (exercises/sets.json), which the
// exercise list shows. Not the mistakes' notes: only authors read them.
// A text without a word (pure notation such as "C2" or "p′(0) = ({tx}, {ty})")
// is left out: it reads the same in every language.
// One entry per distinct text, its references and translator comments
// merged, in the order the files (sorted by name) first give them.
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const dir = join(root, 'exercises');
const CONTEXT = 'exercise';

// Words outside $…$ math and {name} placeholders: two letters in a row.
export function hasWords(text) {
  const bare = text.replace(/\$[^$]*\$/g, ' ').replace(/\{[a-z_][a-z0-9_]*\}/g, ' ');
  return /\p{L}{2}/u.test(bare);
}

// The texts of one exercise document, in the order of the format's fields:
// [{text, field}], field as docs/exercise-format.md names it ("goals[0].fail").
export function exerciseTexts(doc) {
  const out = [];
  const add = (text, field) => {
    if (typeof text === 'string' && text !== '' && hasWords(text)) out.push({ text, field });
  };
  add(doc.title, 'title');
  add(doc.topic, 'topic');
  add(doc.prompt, 'prompt');
  (doc.goals ?? []).forEach((g, i) => {
    for (const key of ['label', 'pass', 'fail']) add(g?.[key], `goals[${i}].${key}`);
  });
  (doc.hints ?? []).forEach((h, i) => add(h?.text, `hints[${i}].text`));
  (doc.questions ?? []).forEach((q, i) => {
    add(q?.prompt, `questions[${i}].prompt`);
    (q?.options ?? []).forEach((o, k) => add(o?.text, `questions[${i}].options[${k}].text`));
    for (const key of ['pass', 'fail']) add(q?.[key], `questions[${i}].${key}`);
  });
  return out;
}

// A PO string literal: backslash, quote and control characters escaped.
export function poString(text) {
  return '"' + text.replace(/[\\"\n\r\t]/g, (c) => ({ '\\': '\\\\', '"': '\\"', '\n': '\\n', '\r': '\\r', '\t': '\\t' })[c]) + '"';
}

// msgid "text", or for a text of several lines one literal per line, as gettext writes them.
function poField(keyword, text) {
  if (!text.includes('\n') || text.indexOf('\n') === text.length - 1) return `${keyword} ${poString(text)}`;
  const lines = text.split(/(?<=\n)/);
  return [`${keyword} ""`, ...lines.map(poString)].join('\n');
}

export function collect() {
  const entries = new Map();  // text -> {refs: [], comments: []}
  const note = (text, ref, comment) => {
    let e = entries.get(text);
    if (!e) entries.set(text, (e = { refs: [], comments: [] }));
    if (!e.refs.includes(ref)) e.refs.push(ref);
    if (!e.comments.includes(comment)) e.comments.push(comment);
  };
  const files = readdirSync(dir).filter((f) => f.endsWith('.json')).sort();
  for (const file of files) {
    const ref = `exercises/${file}`;
    let doc;
    try {
      doc = JSON.parse(readFileSync(join(dir, file), 'utf8'));
    } catch (e) {
      console.error(`extract_exercises: ${ref}: ${e.message}`);
      process.exit(2);
    }
    if (file === 'sets.json') {
      for (const set of Array.isArray(doc) ? doc : []) {
        if (typeof set?.title === 'string' && hasWords(set.title)) note(set.title, ref, `exercise set ${set.id}: title`);
      }
      continue;
    }
    if (doc?.format !== 'splinelab-exercise') continue;
    for (const { text, field } of exerciseTexts(doc)) note(text, ref, `exercise ${doc.id}: ${field}`);
  }
  return entries;
}

export function potText(entries) {
  const header = [
    '# The shipped exercises\' texts, made by scripts/i18n/extract_exercises.mjs.',
    'msgid ""',
    'msgstr ""',
    '"MIME-Version: 1.0\\n"',
    '"Content-Type: text/plain; charset=UTF-8\\n"',
    '"Content-Transfer-Encoding: 8bit\\n"',
    '',
  ].join('\n');
  const blocks = [];
  for (const [text, e] of entries) {
    blocks.push([
      ...e.comments.map((c) => `#. ${c}`),
      `#: ${e.refs.join(' ')}`,
      `msgctxt ${poString(CONTEXT)}`,
      poField('msgid', text),
      'msgstr ""',
    ].join('\n'));
  }
  return header + '\n' + blocks.join('\n\n') + '\n';
}

const isMain = process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1];
if (isMain) {
  const pot = potText(collect());
  if (process.argv[2]) writeFileSync(process.argv[2], pot);
  else process.stdout.write(pot);
}
