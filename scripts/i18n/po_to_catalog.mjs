#!/usr/bin/env node
// Compiles a locale's PO file into the JSON catalog that the module
// (core/i18n/catalog.hpp) and the page script (web/site/i18n.js) read:
//   node po_to_catalog.mjs --po po/ko.po --out build/locale/ko.json
//   node po_to_catalog.mjs --pseudo --pot po/splinelab.pot --out build/locale/en-XA.json
// and, with --locales, the list the language switch shows, each with the
// share of the template it translates.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pluralTable, readMo } from './mo.mjs';
import { pseudoTranslate } from './pseudo_locale.mjs';

const args = process.argv.slice(2);
const opt = (name) => { const i = args.indexOf(name); return i < 0 ? null : args[i + 1]; };
const flag = (name) => args.includes(name);

// msgfmt checks the file (-c: header, plural forms, format strings) and
// keeps the entries marked fuzzy: translations still waiting for a native
// speaker's review ship, marked as such in the PO file (docs/translating.md).
export function compile(poPath, { english = false } = {}) {
  const dir = mkdtempSync(join(tmpdir(), 'splinelab-po-'));
  try {
    let source = poPath;
    if (english) {  // the template with every message its own translation
      source = join(dir, 'en.po');
      execFileSync('msgen', ['-o', source, poPath]);
    }
    const mo = join(dir, 'out.mo');
    // Its warnings (a header field the template leaves out) are noise here;
    // an error fails the build with msgfmt's own message.
    try {
      execFileSync('msgfmt', ['--use-fuzzy', '-c', '-o', mo, source], { stdio: ['ignore', 'ignore', 'pipe'] });
    } catch (e) {
      throw new Error(`msgfmt ${poPath}: ${e.stderr}`);
    }
    return readMo(readFileSync(mo));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

export function catalogJson({ locale, name, header, entries }) {
  const messages = {};
  for (const e of [...entries].sort((a, b) => (a.key < b.key ? -1 : a.key > b.key ? 1 : 0)))
    messages[e.key] = e.plural === null ? e.forms[0] : e.forms;
  return { format: 'splinelab-catalog', version: 1, locale, name, plural: pluralTable(header).table, messages };
}

function headerField(header, field) {
  const m = new RegExp(`^${field}:\\s*(.*)$`, 'mi').exec(header);
  return m ? m[1].trim() : '';
}

// The characters a locale's font must draw: those of its messages from
// `first` (a code point) up, once each; below it the UI font's glyphs serve.
function writeGlyphs(catalog, path, first) {
  const chars = new Set();
  for (const value of Object.values(catalog.messages))
    for (const text of [value].flat()) for (const c of text) if (c.codePointAt(0) >= first) chars.add(c);
  writeFileSync(path, [...chars].sort().join(''));
}

function write(catalog) {
  writeFileSync(opt('--out'), JSON.stringify(catalog));
  if (opt('--glyphs')) writeGlyphs(catalog, opt('--glyphs'), Number(opt('--glyphs-from') ?? 0x100));
}

function main() {
  const out = opt('--out');
  if (flag('--pseudo')) {
    const { header, entries } = compile(opt('--pot'), { english: true });
    const pseudo = entries.map((e) => ({ ...e, forms: e.forms.map(pseudoTranslate) }));
    write(catalogJson({ locale: 'en-XA', name: 'Ƥşḗŭḓǿ', header, entries: pseudo }));
    return;
  }
  if (flag('--locales')) {
    // --locales --pot P --out locales.json ko=po/ko.po ...
    const total = compile(opt('--pot'), { english: true }).entries.length;
    const list = [{ locale: 'en', name: 'English', complete: 1 }];
    for (const spec of args.filter((a) => a.includes('='))) {
      const [locale, po] = spec.split('=');
      const { header, entries } = compile(po);
      list.push({ locale, name: headerField(header, 'X-Language-Name') || locale, complete: Math.min(1, entries.length / total) });
    }
    writeFileSync(out, JSON.stringify(list));
    return;
  }
  const po = opt('--po');
  const { header, entries } = compile(po);
  const locale = headerField(header, 'Language');
  const name = headerField(header, 'X-Language-Name') || locale;
  write(catalogJson({ locale, name, header, entries }));
}

if (import.meta.url === `file://${process.argv[1]}`) main();
