#!/usr/bin/env node
// Collects every translatable message into the template po/splinelab.pot,
// and brings each locale's PO file up to date with it (msgmerge):
//   node scripts/i18n/extract.mjs            update po/
//   node scripts/i18n/extract.mjs --check    fail if po/ is not current
// Three sources: the C++ of the core and the two shells (xgettext with the
// keywords of core/i18n/translate.hpp), the pages (extract_site.mjs) and
// the shipped exercises' texts (extract_exercises.mjs, msgctxt "exercise").
// The CLI (native/cli) stays English and is not extracted.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const po = join(root, 'po');
const template = join(po, 'splinelab.pot');
const check = process.argv.includes('--check');

// count_phrase(singular, plural, n) is the descriptions' trn for a phrase inside a sentence.
export const cppKeywords = ['-k', '-ktr', '-ktrc:1c,2', '-ktrn:1,2', '-ktrcn:1c,2,3', '-kN_', '-kNC_:1c,2', '-kcount_phrase:1,2'];

function walk(dir, keep) {
  const out = [];
  for (const entry of readdirSync(dir, { withFileTypes: true })) {
    const path = join(dir, entry.name);
    if (entry.isDirectory()) out.push(...walk(path, keep));
    else if (keep(path)) out.push(path);
  }
  return out.sort();
}

export function cppSources() {
  const cpp = (p) => /\.(cpp|hpp)$/.test(p);
  return [
    ...walk(join(root, 'core'), cpp),
    ...walk(join(root, 'web'), (p) => cpp(p) && dirname(p) === join(root, 'web')),
    ...walk(join(root, 'native'), (p) => cpp(p) && dirname(p) === join(root, 'native')),
  ].map((p) => relative(root, p));
}

// The template's header without a creation date, so that extracting twice
// gives the same file and --check compares content only.
const header = `# Spline Lab's messages: the template every locale's PO file follows.
# Made by scripts/i18n/extract.mjs from the sources; do not edit by hand.
msgid ""
msgstr ""
"Project-Id-Version: Spline Lab\\n"
"Report-Msgid-Bugs-To: \\n"
"MIME-Version: 1.0\\n"
"Content-Type: text/plain; charset=UTF-8\\n"
"Content-Transfer-Encoding: 8bit\\n"
"Plural-Forms: nplurals=2; plural=(n != 1);\\n"
`;

function stripHeader(potText) {
  // Drop everything up to the first blank line after the header entry.
  const at = potText.indexOf('\n\n');
  return at < 0 ? '' : potText.slice(at + 2);
}

export function buildTemplate(dir) {
  const parts = [];
  const cppPot = join(dir, 'cpp.pot');
  // References name the file only: a line number would make the template
  // stale at every edit above a message.
  execFileSync('xgettext', ['-L', 'C++', '--from-code=UTF-8', '--add-comments=TRANSLATORS:', ...cppKeywords,
    '--no-wrap', '--add-location=file', '--sort-by-file', '-o', cppPot, ...cppSources()], { cwd: root, stdio: ['ignore', 'inherit', 'inherit'] });
  if (existsSync(cppPot)) parts.push(cppPot);
  for (const [script, name] of [['extract_site.mjs', 'site.pot'], ['extract_exercises.mjs', 'exercises.pot']]) {
    const path = join(root, 'scripts', 'i18n', script);
    if (!existsSync(path)) continue;
    execFileSync(process.execPath, [path, join(dir, name)], { cwd: root, stdio: ['ignore', 'inherit', 'inherit'] });
    if (existsSync(join(dir, name))) parts.push(join(dir, name));
  }
  const merged = join(dir, 'all.pot');
  execFileSync('msgcat', ['--no-wrap', '--add-location=file', '--use-first', '--sort-by-file', '-o', merged, ...parts]);
  return header + '\n' + stripHeader(readFileSync(merged, 'utf8'));
}

export function locales() {
  return readdirSync(po).filter((f) => f.endsWith('.po')).sort().map((f) => join(po, f));
}

function main() {
  const dir = mkdtempSync(join(tmpdir(), 'splinelab-extract-'));
  try {
    const pot = buildTemplate(dir);
    const current = existsSync(template) ? readFileSync(template, 'utf8') : '';
    if (check) {
      let stale = pot !== current;
      if (stale) console.error('po/splinelab.pot is not what the sources say: run node scripts/i18n/extract.mjs');
      for (const file of locales()) {
        const merged = join(dir, 'merged.po');
        execFileSync('msgmerge', ['--quiet', '--no-wrap', '--add-location=file', '--no-fuzzy-matching', '-o', merged, file, template]);
        if (readFileSync(merged, 'utf8') !== readFileSync(file, 'utf8')) {
          console.error(`${relative(root, file)} is not merged with the template: run node scripts/i18n/extract.mjs`);
          stale = true;
        }
      }
      process.exit(stale ? 1 : 0);
    }
    writeFileSync(template, pot);
    for (const file of locales())
      execFileSync('msgmerge', ['--quiet', '--no-wrap', '--add-location=file', '--no-fuzzy-matching', '--backup=none', '--update', file, template]);
    console.log(`po/splinelab.pot: ${(pot.match(/^msgid /gm) || []).length - 1} messages`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

if (import.meta.url === `file://${process.argv[1]}`) main();
