#!/usr/bin/env node
// Fails on a user-visible English literal that no catalog can translate:
// a string of words in the core, the two shells' C++ or the pages that
// xgettext does not extract (it is not inside tr/trc/trn/trcn/N_/NC_, or a
// page text without data-i18n / t()).
//   node scripts/i18n/lint_literals.mjs
// A literal that people never see (a log line, a JSON key with spaces, a
// test id) says so on its line, or the line before: // i18n: not shown
// The CLI (native/cli) stays English and is not looked at.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { cppKeywords, cppSources } from './extract.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const words = /[A-Za-z]{2,}[,.:;!?)]? +\(?[A-Za-z]{2,}/;  // two words: text for people
// Terminal output (the desktop app's stderr, like the CLI) stays English.
const exempt = /i18n: not shown|fprintf\(stderr|std::cerr|\bprintf\(|static_assert\(/;

// The string literals of a C++ source with the line each starts on, with
// adjacent literals joined as the compiler (and xgettext) joins them.
export function cppLiterals(source) {
  const out = [];
  let i = 0, line = 1, last = null;
  const n = source.length;
  while (i < n) {
    const c = source[i];
    if (c === '\n') { line++; i++; continue; }
    if (c === '/' && source[i + 1] === '/') { while (i < n && source[i] !== '\n') i++; continue; }
    if (c === '/' && source[i + 1] === '*') {
      const end = source.indexOf('*/', i + 2);
      const stop = end < 0 ? n : end + 2;
      for (; i < stop; i++) if (source[i] === '\n') line++;
      continue;
    }
    if (c === 'R' && source[i + 1] === '"' && !/[A-Za-z0-9_]/.test(source[i - 1] ?? '')) {  // raw string: data, skipped
      const open = source.indexOf('(', i);
      const delim = ')' + source.slice(i + 2, open) + '"';
      const end = source.indexOf(delim, open);
      const stop = end < 0 ? n : end + delim.length;
      for (; i < stop; i++) if (source[i] === '\n') line++;
      last = null;
      continue;
    }
    if (c === "'") {  // a character literal
      i += source[i + 1] === '\\' ? 4 : 3;
      while (i < n && source[i - 1] !== "'") i++;
      continue;
    }
    if (c === '"') {
      let j = i + 1, text = '';
      while (j < n && source[j] !== '"') {
        if (source[j] === '\\') { text += source.slice(j, j + 2); j += 2; } else text += source[j++];
      }
      if (last && last.end === 'adjacent') last.text += text;
      else { last = { line, text, end: null }; out.push(last); }
      i = j + 1;
      // Another literal follows after only blanks: the same string.
      let k = i;
      while (k < n && /\s/.test(source[k])) k++;
      last.end = source[k] === '"' ? 'adjacent' : null;
      continue;
    }
    if (!/\s/.test(c)) last = last && last.end === 'adjacent' ? last : null;
    i++;
  }
  return out;
}

// The messages xgettext extracts from `files`, as "file\0text" keys.
function extracted(files) {
  const dir = mkdtempSync(join(tmpdir(), 'splinelab-lint-'));
  try {
    const pot = join(dir, 'lint.pot');
    execFileSync('xgettext', ['-L', 'C++', '--from-code=UTF-8', ...cppKeywords, '--no-wrap', '--force-po', '-o', pot, ...files],
      { cwd: root });
    const keys = new Set();
    const text = readFileSync(pot, 'utf8');
    for (const entry of text.split('\n\n')) {
      const refs = [...entry.matchAll(/^#: (.*)$/gm)].flatMap((m) => m[1].split(' ')).map((r) => r.replace(/:\d+$/, ''));
      // msgctxt, msgid and msgid_plural, each with its continuation lines.
      const ids = [...entry.matchAll(/^(?:msgctxt|msgid|msgid_plural) ("(?:.*)"(?:\n".*")*)/gm)]
        .map((m) => m[1].split('\n').map((l) => l.slice(1, -1)).join(''));
      for (const f of refs) for (const id of ids) keys.add(`${f}\0${id}`);
    }
    return keys;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

export function lintCpp(files = cppSources()) {
  const known = extracted(files);
  const problems = [];
  for (const file of files) {
    const source = readFileSync(join(root, file), 'utf8');
    const lines = source.split('\n');
    for (const { line, text } of cppLiterals(source)) {
      if (!words.test(text.replace(/\\n/g, ' '))) continue;
      if (known.has(`${file}\0${text}`)) continue;
      if ([1, 2, 3].some((back) => exempt.test(lines[line - back] ?? ''))) continue;
      problems.push(`${file}:${line}: "${text.length > 70 ? text.slice(0, 70) + '…' : text}"`);
    }
  }
  return problems;
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const problems = lintCpp();
  for (const p of problems) console.error(p);
  console.log(`${problems.length} user-visible literal(s) outside the catalogs`);
  process.exit(problems.length ? 1 : 0);
}
