#!/usr/bin/env node
// The catalogs' test (ctest i18n-catalogs):
//   1. po/splinelab.pot is what the sources say, and every PO file is
//      merged with it (extract.mjs --check);
//   2. no user-visible literal is left outside the catalogs (lint_literals.mjs);
//   3. each locale's PO file compiles (msgfmt -c), has no untranslated and
//      no obsolete entry, and keeps every {placeholder} of the source in
//      every translation and plural form, with none added;
//   4. the pseudo-locale covers the whole template.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { locales } from './extract.mjs';
import { lintCpp } from './lint_literals.mjs';
import { placeholders } from './mo.mjs';
import { compile } from './po_to_catalog.mjs';
import { pseudoTranslate } from './pseudo_locale.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, '..', '..');
const pot = join(root, 'po', 'splinelab.pot');
let failures = 0, checks = 0;
const fail = (text) => { failures++; console.error(`FAIL ${text}`); };
const pass = (text) => { checks++; console.log(`ok   ${text}`); };

function run(name, fn) {
  const before = failures;
  try { fn(); } catch (e) { fail(`${name}: ${e.message}`); }
  if (failures === before) pass(name);
}

run('the template and the PO files are current', () => {
  try {
    execFileSync(process.execPath, [join(here, 'extract.mjs'), '--check'], { stdio: ['ignore', 'inherit', 'inherit'] });
  } catch { fail('po/ is stale'); }
});

run('no user-visible literal outside the catalogs', () => {
  const problems = lintCpp();
  for (const p of problems.slice(0, 40)) console.error(`  ${p}`);
  if (problems.length) fail(`${problems.length} literal(s) not extracted (mark them, or say "i18n: not shown")`);
});

const source = compile(pot, { english: true }).entries;
const sourceKeys = new Set(source.map((e) => e.key));

for (const file of locales()) {
  const name = relative(root, file);
  run(`${name}: no untranslated or obsolete entry`, () => {
    const untranslated = execFileSync('msgattrib', ['--untranslated', '--no-obsolete', '--no-wrap', file], { encoding: 'utf8' });
    const count = (untranslated.match(/^msgid /gm) || []).length;
    if (count > 0) fail(`${name}: ${count - (untranslated.includes('msgid ""') ? 1 : 0)} untranslated entr(ies)`);
    if (/^#~ /m.test(readFileSync(file, 'utf8'))) fail(`${name}: obsolete entries (#~): msgattrib --no-obsolete`);
  });
  run(`${name}: every message of the template, with its placeholders`, () => {
    const { entries } = compile(file);
    const got = new Map(entries.map((e) => [e.key, e]));
    for (const e of source) {
      const t = got.get(e.key);
      if (!t) { fail(`${name}: no translation of "${e.msgid}"`); continue; }
      const want = [...new Set(placeholders(e.msgid).concat(placeholders(e.plural ?? '')))].sort().join(',');
      t.forms.forEach((form, i) => {
        const have = [...new Set(placeholders(form))].sort().join(',');
        if (have !== want) fail(`${name}: "${e.msgid}" form ${i}: placeholders {${have}} instead of {${want}}`);
      });
    }
    for (const e of entries) if (!sourceKeys.has(e.key)) fail(`${name}: "${e.msgid}" is not in the template`);
  });
}

run('the pseudo-locale keeps every placeholder and is longer', () => {
  for (const e of source)
    for (const text of [e.msgid, e.plural].filter(Boolean)) {
      const p = pseudoTranslate(text);
      if (placeholders(p).join() !== placeholders(text).join()) fail(`pseudo: placeholders of "${text}"`);
      if (/[A-Za-z]{2}/.test(text.replace(/\{[^}]*\}|\$[^$]*\$|\[[^\]]*\]/g, '')) && p.length < text.length * 1.3)
        fail(`pseudo: "${text}" is not longer`);
    }
});

console.log(`${checks} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
