// Reads a GNU MO file, the binary form gettext's msgfmt compiles a PO file
// into. msgfmt is the PO reader here: it parses, checks and drops what a
// catalog must not ship; this side only walks its two string tables.
// Layout (gettext manual, "The Format of GNU MO Files"): a magic number,
// the revision, the count N, then the offsets of the original and the
// translation tables, each N (length, offset) pairs of 32-bit integers.
// A key is "context\x04msgid"; a plural entry's original is
// "singular\0plural" and its translation the forms joined by \0.

export function readMo(buffer) {
  const view = new DataView(buffer.buffer, buffer.byteOffset, buffer.byteLength);
  const magic = view.getUint32(0, true);
  const little = magic === 0x950412de;
  if (!little && magic !== 0xde120495) throw new Error('not a GNU MO file');
  const u32 = (at) => view.getUint32(at, little);
  const count = u32(8), originals = u32(12), translations = u32(16);
  const text = (table, i) => {
    const length = u32(table + 8 * i), offset = u32(table + 8 * i + 4);
    return buffer.subarray(offset, offset + length).toString('utf8');
  };
  const entries = [];
  let header = '';
  for (let i = 0; i < count; i++) {
    const original = text(originals, i), translation = text(translations, i);
    if (original === '') { header = translation; continue; }
    const [key, plural] = original.split('\0');
    const forms = translation.split('\0');
    const ctx = key.indexOf('\x04');
    entries.push({
      key,
      context: ctx < 0 ? null : key.slice(0, ctx),
      msgid: ctx < 0 ? key : key.slice(ctx + 1),
      plural: plural ?? null,
      forms,
    });
  }
  return { header, entries };
}

// The header's "Plural-Forms: nplurals=N; plural=EXPR;" as a table of the
// form for n = 0..199 (core/i18n/catalog.hpp says why a table suffices).
// The formula is C syntax; it is checked to be only arithmetic on n before
// it is evaluated, at build time, on our own PO files.
export function pluralTable(header) {
  const m = /Plural-Forms:\s*nplurals\s*=\s*(\d+)\s*;\s*plural\s*=\s*([^;\n]+);?/i.exec(header);
  const nplurals = m ? Number(m[1]) : 2;
  const expr = m ? m[2].trim() : 'n != 1';
  if (!/^[n0-9\s()?:<>=!&|%+\-*/]+$/.test(expr)) throw new Error(`unexpected plural formula: ${expr}`);
  const rule = new Function('n', `return Number(${expr});`);
  const table = [];
  for (let n = 0; n < 200; n++) {
    const form = rule(n);
    if (!(form >= 0 && form < nplurals)) throw new Error(`plural formula gives form ${form} for n = ${n}`);
    table.push(form);
  }
  return { nplurals, table };
}

// {name} placeholders of a text, sorted, without the {{ }} escapes.
export function placeholders(text) {
  return [...text.replace(/\{\{|\}\}/g, '').matchAll(/\{([A-Za-z_][A-Za-z0-9_]*)\}/g)].map((m) => m[1]).sort();
}
