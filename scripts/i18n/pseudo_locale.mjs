// The pseudo-locale en-XA: every message accented and 40% longer, with its
// placeholders, markup and math intact. A page in en-XA shows at a glance a
// string that skipped the catalogs (it stays plain English) and a label
// that a longer language would clip.
const accents = {
  a: 'á', b: 'ƀ', c: 'ç', d: 'ḓ', e: 'é', f: 'ƒ', g: 'ğ', h: 'ĥ', i: 'í', j: 'ĵ', k: 'ķ', l: 'ļ', m: 'ɱ',
  n: 'ñ', o: 'ó', p: 'þ', q: 'ʠ', r: 'ŕ', s: 'š', t: 'ţ', u: 'ú', v: 'ṽ', w: 'ŵ', x: 'ẋ', y: 'ý', z: 'ž',
  A: 'Á', B: 'Ɓ', C: 'Ç', D: 'Ḓ', E: 'É', F: 'Ƒ', G: 'Ğ', H: 'Ĥ', I: 'Í', J: 'Ĵ', K: 'Ķ', L: 'Ļ', M: 'Ṁ',
  N: 'Ñ', O: 'Ó', P: 'Þ', Q: 'Ǫ', R: 'Ŕ', S: 'Š', T: 'Ţ', U: 'Ú', V: 'Ṽ', W: 'Ŵ', X: 'Ẋ', Y: 'Ý', Z: 'Ž',
};

// Kept as written: {placeholders}, $…$ math, [key] hints, <tags>, &entities;
// and %-formats, and single-letter or digit-led tokens (P2, t, C1).
const verbatim = /(\{[^{}]*\}|\$[^$]*\$|\[[^\]]*\]|<[^>]*>|&[a-z#0-9]+;|%[-+ #0-9.]*[a-zA-Z])/;

export function pseudoTranslate(text) {
  if (text === '') return text;
  const parts = text.split(verbatim);
  let letters = 0;
  const out = parts.map((part, i) => {
    if (i % 2 === 1) return part;
    return part.replace(/[A-Za-z]{2,}/g, (word) => {
      letters += word.length;
      return [...word].map((c) => accents[c] ?? c).join('');
    });
  }).join('');
  if (letters === 0) return out;  // notation only: "t³", "P₀"
  const extra = Math.ceil(text.length * 0.4);
  return `[${out}${' ~'.repeat(Math.ceil(extra / 2)).slice(0, Math.max(0, extra - 2))}]`;
}
