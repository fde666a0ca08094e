// The build-time side of translation, against independent computations:
// the MO reader against a file msgfmt wrote from a PO text made here, the
// plural table against the formulas evaluated directly, the pseudo-locale's
// promises (placeholders kept, 40% longer, notation untouched) and the
// literal scanner on a source whose literals are known.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { placeholders, pluralTable } from '../../scripts/i18n/mo.mjs';
import { catalogJson, compile } from '../../scripts/i18n/po_to_catalog.mjs';
import { pseudoTranslate } from '../../scripts/i18n/pseudo_locale.mjs';
import { cppLiterals } from '../../scripts/i18n/lint_literals.mjs';

const po = `msgid ""
msgstr ""
"Language: xx\\n"
"Content-Type: text/plain; charset=UTF-8\\n"
"Plural-Forms: nplurals=3; plural=(n%10==1 && n%100!=11 ? 0 : n%10>=2 && n%10<=4 && (n%100<10 || n%100>=20) ? 1 : 2);\\n"

msgid "Closed curve"
msgstr "Zamknięta \\"krzywa\\""

#, fuzzy
msgctxt "overlay"
msgid "Points"
msgstr "Punkty"

msgid "{count} point"
msgid_plural "{count} points"
msgstr[0] "{count} punkt"
msgstr[1] "{count} punkty"
msgstr[2] "{count} punktów"

msgid "Untranslated"
msgstr ""
`;

test('msgfmt output is read back: plain, fuzzy (kept), context, plural; untranslated dropped', () => {
  const dir = mkdtempSync(join(tmpdir(), 'i18n-test-'));
  try {
    writeFileSync(join(dir, 'xx.po'), po);
    const { header, entries } = compile(join(dir, 'xx.po'));
    const json = catalogJson({ locale: 'xx', name: 'X', header, entries });
    assert.deepEqual(json.messages, {
      'Closed curve': 'Zamknięta "krzywa"',
      'overlay\x04Points': 'Punkty',
      '{count} point': ['{count} punkt', '{count} punkty', '{count} punktów'],
    });
    const direct = (n) => (n % 10 === 1 && n % 100 !== 11 ? 0 : n % 10 >= 2 && n % 10 <= 4 && (n % 100 < 10 || n % 100 >= 20) ? 1 : 2);
    json.plural.forEach((form, n) => assert.equal(form, direct(n), `n = ${n}`));
    // The table's rule past 199 (100 + n % 100) agrees with the formula.
    for (let n = 200; n < 5000; n++) assert.equal(json.plural[100 + (n % 100)], direct(n), `n = ${n}`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a plural formula that is not arithmetic on n is refused', () => {
  assert.throws(() => pluralTable('Plural-Forms: nplurals=2; plural=process.exit(1);'));
  assert.throws(() => pluralTable('Plural-Forms: nplurals=2; plural=n+5;'), /form/);
  assert.deepEqual(pluralTable('Plural-Forms: nplurals=1; plural=0;').table, new Array(200).fill(0));
});

test('the pseudo-locale keeps placeholders, math and keys, and is 40% longer', () => {
  for (const text of ['Closed curve  [o]', 'P{index} moved to ({x}, {y}).', 'With $u = s^{-1}(L t / T)$ the speed is constant.']) {
    const p = pseudoTranslate(text);
    assert.deepEqual(placeholders(p), placeholders(text));
    assert.ok(p.length >= text.length * 1.4, `${p} is 40% longer than ${text}`);
    assert.doesNotMatch(p, /[a-z]{2}/i.test(text) ? /Closed|moved|speed/ : /^$/);
  }
  assert.match(pseudoTranslate('Closed curve  [o]'), /\[o\]/);
  assert.match(pseudoTranslate('With $u = s^{-1}$ here'), /\$u = s\^\{-1\}\$/);
  assert.equal(pseudoTranslate('t³'), 't³');  // notation only
  assert.deepEqual(placeholders('{{not}} {a} {b_2} {a}'), ['a', 'a', 'b_2']);
});

test('the scanner finds each literal once, joins adjacent ones, skips comments and raw strings', () => {
  const source = [
    'const char* a = "first text"; // "in a comment"',
    '/* "in a block',
    ' comment" */ auto b = "joined "',
    '    "across lines";',
    "char c = '\"'; auto d = R\"(raw \"text\" here)\"; auto e = \"after \\\"escaped\\\" quote\";",
  ].join('\n');
  assert.deepEqual(cppLiterals(source).map(({ line, text }) => [line, text]), [
    [1, 'first text'], [3, 'joined across lines'], [5, 'after \\"escaped\\" quote'],
  ]);
});
