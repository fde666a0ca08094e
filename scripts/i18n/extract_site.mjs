#!/usr/bin/env node
// Collects the pages' own texts into a POT file (argv[2], else stdout):
//   - HTML marked with data-i18n in web/site/*.html and in the HTML that
//     scripts/make_site.mjs and scripts/exercise_list.mjs write: the
//     element's text (data-i18n with no value) or the value itself, with
//     data-i18n-plural and a literal data-i18n-ctx, and data-i18n-aria-label,
//     -title, -placeholder and -alt (empty: the attribute's own English);
//   - the page scripts' t(), tc(), tn(), label(el, msgid) and N_() calls,
//     by xgettext's JavaScript parser, with their TRANSLATORS: comments.
// A value computed in the generator (${…}) is not the page's text: the demos'
// titles and summaries come from the C++ catalog, the exercises' texts from
// scripts/i18n/extract_exercises.mjs.
//   node scripts/i18n/extract_site.mjs [out.pot]
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const site = join(root, 'web', 'site');
const ATTRS = ['aria-label', 'title', 'placeholder', 'alt'];

const unescapeHtml = (s) => s.replace(/&(amp|lt|gt|quot|#39|apos);/g, (_, e) =>
  ({ amp: '&', lt: '<', gt: '>', quot: '"', '#39': "'", apos: "'" })[e]);
const attr = (tag, name) => {
  const m = new RegExp(`\\s${name}(?:="([^"]*)")?(?=[\\s>/]|$)`).exec(tag);
  return m ? unescapeHtml(m[1] === undefined ? '' : m[1]) : null;
};
// A value the generator or the template fills in (${…}, {{field}}) is no text of the page's own.
const computed = (s) => s.includes('${') || /\{\{\w+\}\}/.test(s);

// The marked texts of one HTML text: [{msgid, plural, ctx, line}].
function htmlMessages(text) {
  const out = [];
  const lineOf = (at) => text.slice(0, at).split('\n').length;
  for (const m of text.matchAll(/<([a-z][a-z0-9]*)(\s[^<>]*?\bdata-i18n[^<>]*)>/g)) {
    const tag = m[2];
    const line = lineOf(m.index);
    const ctx = attr(tag, 'data-i18n-ctx');
    if (ctx !== null && computed(ctx)) continue;
    let id = attr(tag, 'data-i18n');
    if (id === '') {  // the element's own text, up to its first tag
      const rest = text.slice(m.index + m[0].length);
      id = unescapeHtml(rest.slice(0, rest.search(/</)).replace(/\s+/g, ' ').trim());
    }
    if (id && !computed(id)) out.push({ msgid: id, plural: attr(tag, 'data-i18n-plural'), ctx, line });
    for (const a of ATTRS) {
      let v = attr(tag, `data-i18n-${a}`);
      if (v === '') v = attr(tag, a);
      if (v && !computed(v)) out.push({ msgid: v, plural: null, ctx: null, line });
    }
  }
  return out;
}

// The generators' HTML sits in string literals joined with +: joined here
// so a tag split over lines reads whole.
const joinLiterals = (source) => source.replace(/(['`])\s*\+\s*\n\s*(['`])/g, '');

const poString = (s) => '"' + s.replace(/\\/g, '\\\\').replace(/"/g, '\\"').replace(/\n/g, '\\n').replace(/\t/g, '\\t') + '"';
function potEntries(list) {
  const byKey = new Map();
  for (const e of list) {
    const key = (e.ctx || '') + '\u0004' + e.msgid;
    if (!byKey.has(key)) byKey.set(key, { ...e, refs: [] });
    byKey.get(key).refs.push(`${e.file}:${e.line}`);
  }
  return [...byKey.values()].map((e) => [
    `#: ${e.refs.join(' ')}`,
    ...(e.ctx ? [`msgctxt ${poString(e.ctx)}`] : []),
    `msgid ${poString(e.msgid)}`,
    ...(e.plural ? [`msgid_plural ${poString(e.plural)}`, 'msgstr[0] ""', 'msgstr[1] ""'] : ['msgstr ""']),
  ].join('\n')).join('\n\n');
}
const HEADER = 'msgid ""\nmsgstr ""\n"Content-Type: text/plain; charset=UTF-8\\n"\n"Content-Transfer-Encoding: 8bit\\n"\n';

const html = [];
const sources = [
  ...readdirSync(site).filter((f) => f.endsWith('.html')).sort().map((f) => join(site, f)),
  join(root, 'scripts', 'make_site.mjs'), join(root, 'scripts', 'exercise_list.mjs'),
];
for (const file of sources) {
  const raw = readFileSync(file, 'utf8');
  // Line numbers of a generator are those of the joined text: near enough to find the tag.
  for (const e of htmlMessages(file.endsWith('.mjs') ? joinLiterals(raw) : raw)) html.push({ ...e, file: relative(root, file) });
}

const dir = mkdtempSync(join(tmpdir(), 'splinelab-site-pot-'));
try {
  const htmlPot = join(dir, 'html.pot');
  writeFileSync(htmlPot, HEADER + '\n' + potEntries(html) + '\n');
  const jsPot = join(dir, 'js.pot');
  // The scripts that translate anything (xgettext's JavaScript reader trips on some regular expressions of the others).
  const scripts = readdirSync(site).filter((f) => f.endsWith('.js')).sort().map((f) => join(site, f))
    .filter((f) => /\b(t|tc|tn|label|N_)\(/.test(readFileSync(f, 'utf8'))).map((f) => relative(root, f));
  execFileSync('xgettext', ['-L', 'JavaScript', '--from-code=UTF-8', '--add-comments=TRANSLATORS:', '--no-wrap',
    '-k', '-kt', '-ktc:1c,2', '-ktn:1,2', '-klabel:2', '-kN_', '--force-po', '-o', jsPot, ...scripts], { cwd: root });
  const merged = join(dir, 'site.pot');
  execFileSync('msgcat', ['--no-wrap', '--use-first', '-o', merged, htmlPot, jsPot]);
  const text = readFileSync(merged, 'utf8');
  if (process.argv[2]) writeFileSync(process.argv[2], text);
  else process.stdout.write(text);
} finally {
  rmSync(dir, { recursive: true, force: true });
}
