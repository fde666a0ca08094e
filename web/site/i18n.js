// The pages' language. English is the source: a message's English text is
// its key, as in the module (core/i18n/translate.hpp), and the page reads the
// same catalog file as the module, i18n/<locale>.json (core/i18n/catalog.hpp).
//   t(msgid), tc(context, msgid), tn(singular, plural, n), format(text, {name: value})
// HTML text is marked with data-i18n (the element's text; empty: its English
// text as written) and data-i18n-<attribute> for aria-label, title,
// placeholder and alt; data-i18n-args holds named values ({"tr": msgid} is
// translated), data-i18n-plural and data-i18n-n a plural, and a child with
// data-i18n-part="name" stands where {name} is in the translation.
// The locale, in order: ?lang=, the host's splinelab:set-locale message
// (embed-bridge.js), the switch's remembered choice, navigator.languages,
// English. An English visit fetches no catalog and no font.
(function () {
  'use strict';
  const STORE = 'splinelab:locale';
  const TAG = /^[A-Za-z]{2,3}(-[A-Za-z0-9]{1,8}){0,3}$/;
  const PSEUDO = 'en-XA';  // accented and longer English, for tests: reached by ?lang= only
  const ATTRS = ['aria-label', 'title', 'placeholder', 'alt'];

  let catalog = null;   // the active locale's parsed catalog; null: English
  let active = { locale: 'en', text: '', font: null };
  const loads = new Map();
  const listeners = [];

  // ---- lookup
  const message = (key) => (catalog && Object.prototype.hasOwnProperty.call(catalog.messages, key) ? catalog.messages[key] : null);
  const t = (msgid) => {
    const m = message(msgid);
    return typeof m === 'string' && m ? m : msgid;
  };
  const tc = (context, msgid) => {
    const m = message(context + '\u0004' + msgid);
    return typeof m === 'string' && m ? m : msgid;
  };
  // The plural form for n: the catalog's table (n >= 200 as 100 + n mod 100), English n == 1.
  const pluralIndex = (n) => {
    const table = catalog && Array.isArray(catalog.plural) ? catalog.plural : null;
    if (!table) return n === 1 ? 0 : 1;
    const k = n < 200 ? n : 100 + (n % 100);
    return Number(table[k]) || 0;
  };
  const tn = (singular, plural, n) => {
    const m = message(singular);
    const forms = Array.isArray(m) ? m : null;
    const i = pluralIndex(Math.abs(Math.trunc(Number(n) || 0)));
    if (forms && typeof forms[i] === 'string' && forms[i]) return forms[i];
    return n === 1 ? singular : plural;
  };
  // {name} by its value; {{ and }} are braces; a placeholder with no value stays as written.
  function format(text, values = {}) {
    return String(text).replace(/\{\{|\}\}|\{([A-Za-z_][A-Za-z0-9_]*)\}/g, (all, name) => {
      if (all === '{{') return '{';
      if (all === '}}') return '}';
      return Object.prototype.hasOwnProperty.call(values, name) ? String(values[name]) : all;
    });
  }

  // ---- the locales this site has (scripts/make_site.mjs writes i18n/locales.json into the page)
  function locales() {
    const block = document.getElementById('splinelab-locales');
    let list = [];
    try { list = block ? JSON.parse(block.textContent) : []; } catch { list = []; }
    list = Array.isArray(list) ? list.filter((l) => l && typeof l.locale === 'string' && TAG.test(l.locale)) : [];
    if (!list.some((l) => l.locale === 'en')) list.unshift({ locale: 'en', name: 'English', complete: 1 });
    return list;
  }
  // The site's locale for a language tag: exact, else by its primary subtag; null for none.
  function match(tag, list = locales()) {
    if (typeof tag !== 'string' || !TAG.test(tag)) return null;
    const lower = tag.toLowerCase();
    if (lower === PSEUDO.toLowerCase()) return PSEUDO;
    const exact = list.find((l) => l.locale.toLowerCase() === lower);
    if (exact) return exact.locale;
    const primary = lower.split('-')[0];
    const near = list.find((l) => l.locale.toLowerCase().split('-')[0] === primary);
    return near ? near.locale : null;
  }
  const storage = (() => {
    try { return globalThis.localStorage; } catch { return null; }
  })();
  const remembered = () => { try { return storage ? storage.getItem(STORE) : null; } catch { return null; } };
  const remember = (locale) => { try { if (storage) storage.setItem(STORE, locale); } catch { /* refused: not remembered */ } };
  const asked = () => new URLSearchParams(location.search).get('lang');

  function choose() {
    const list = locales();
    const fromUrl = asked();
    if (fromUrl !== null) return { locale: match(fromUrl, list), tag: fromUrl };
    const saved = match(remembered(), list);
    if (saved && saved !== PSEUDO) return { locale: saved };
    for (const tag of navigator.languages || [navigator.language]) {
      const found = match(tag, list);
      if (found && found !== PSEUDO) return { locale: found };
    }
    return { locale: 'en' };
  }

  // ---- loading: the catalog, and on a page with the module its font; each
  // once per page (and from the browser's HTTP cache on the next page).
  const wantsFont = () => Boolean(document.getElementById('canvas'));
  function load(locale) {
    if (!loads.has(locale)) {
      const entry = locales().find((l) => l.locale === locale) || {};
      const fontUrl = typeof entry.font === 'string' ? entry.font : `fonts/${locale}.ttf`;
      const font = wantsFont() && entry.font !== false
        ? fetch(fontUrl).then((r) => (r.ok ? r.arrayBuffer() : null), () => null) : Promise.resolve(null);
      const job = Promise.all([fetch(`i18n/${locale}.json`), font]).then(async ([response, bytes]) => {
        if (!response.ok) throw new Error(`i18n/${locale}.json: HTTP ${response.status}`);
        const text = await response.text();
        const parsed = JSON.parse(text);
        if (!parsed || parsed.format !== 'splinelab-catalog' || typeof parsed.messages !== 'object' || !parsed.messages)
          throw new Error(`i18n/${locale}.json is no Spline Lab catalog`);
        return { locale, text, catalog: parsed, font: bytes ? new Uint8Array(bytes) : null };
      });
      job.catch(() => loads.delete(locale));  // a later try fetches again
      loads.set(locale, job);
    }
    return loads.get(locale);
  }

  // ---- notices: on a demo page the module's (the canvas and the live region), elsewhere a status line.
  let noticeSink = null;
  const pending = [];
  function notice(text) {
    if (noticeSink) return noticeSink(text);
    pending.push(text);
    if (document.getElementById('canvas')) return undefined;  // the demo page shows it once the module runs
    let line = document.getElementById('i18n-notice');
    if (!line) {
      line = document.createElement('p');
      line.id = 'i18n-notice';
      line.className = 'i18n-notice';
      line.setAttribute('role', 'status');
      (document.querySelector('main') || document.body).prepend(line);
    }
    line.textContent = text;
    return undefined;
  }
  function setNoticeSink(fn) {
    noticeSink = fn;
    if (fn) for (const text of pending.splice(0)) fn(text);
  }

  // ---- the HTML's marked texts
  function value(v) {
    return v && typeof v === 'object' && typeof v.tr === 'string' ? t(v.tr) : String(v);
  }
  function argsOf(el) {
    let args = {};
    try { args = JSON.parse(el.getAttribute('data-i18n-args') || '{}') || {}; } catch { args = {}; }
    const out = {};
    for (const [k, v] of Object.entries(args)) out[k] = value(v);
    if (el.hasAttribute('data-i18n-n') && !('count' in out)) out.count = el.getAttribute('data-i18n-n');
    return out;
  }
  // The element's text, with its parts (child elements) where the translation names them.
  function fill(el, text, args) {
    const parts = new Map([...el.children].filter((c) => c.dataset.i18nPart).map((c) => [c.dataset.i18nPart, c]));
    if (!parts.size) { el.textContent = format(text, args); return; }
    const nodes = [];
    for (const piece of String(text).split(/(\{[A-Za-z_][A-Za-z0-9_]*\})/)) {
      const part = /^\{(\w+)\}$/.exec(piece);
      if (part && parts.has(part[1])) nodes.push(parts.get(part[1]));
      else if (piece) nodes.push(document.createTextNode(format(piece, args)));
    }
    el.replaceChildren(...nodes);
  }
  function translateElement(el) {
    const args = argsOf(el);
    if (el.hasAttribute('data-i18n')) {
      let id = el.getAttribute('data-i18n');
      if (!id) { id = el.textContent.replace(/\s+/g, ' ').trim(); el.setAttribute('data-i18n', id); }
      const plural = el.getAttribute('data-i18n-plural');
      const ctx = el.getAttribute('data-i18n-ctx');
      fill(el, plural !== null ? tn(id, plural, Number(el.getAttribute('data-i18n-n'))) : ctx ? tc(ctx, id) : t(id), args);
    }
    if (el.getAttribute('data-i18n-paragraphs')) {
      // A demo's explanation: one message, its paragraphs separated by blank lines.
      const old = [...el.children].filter((c) => c.tagName === 'P');
      const paragraphs = t(el.getAttribute('data-i18n-paragraphs')).split(/\n\s*\n/).filter((p) => p.trim())
        .map((p) => { const e = document.createElement('p'); e.textContent = p.trim(); return e; });
      if (old.length) old[0].before(...paragraphs);
      else el.prepend(...paragraphs);
      for (const p of old) p.remove();
    }
    for (const attr of ATTRS) {
      const key = 'data-i18n-' + attr;
      if (!el.hasAttribute(key)) continue;
      let id = el.getAttribute(key);
      if (!id) { id = el.getAttribute(attr) || ''; el.setAttribute(key, id); }
      el.setAttribute(attr, format(t(id), args));
    }
  }
  const SELECTOR = '[data-i18n], [data-i18n-paragraphs], ' + ATTRS.map((a) => `[data-i18n-${a}]`).join(', ');
  function apply(root = document) {
    if (root.matches && root.matches(SELECTOR)) translateElement(root);
    for (const el of root.querySelectorAll(SELECTOR)) translateElement(el);
  }
  // An element the page script makes, with a text that follows the locale.
  function label(el, msgid, attr) {
    el.setAttribute(attr ? 'data-i18n-' + attr : 'data-i18n', msgid);
    if (attr) el.setAttribute(attr, t(msgid));
    else el.textContent = t(msgid);
    return el;
  }

  // ---- the switch: in the header, or (an embed, which has none) compact at the stage's corner
  let select = null;
  const percent = (l) => `${Math.floor((Number(l.complete) || 0) * 100 + 1e-9)}%`;
  function makeSwitch() {
    const list = locales();
    if (list.length < 2) return;  // an offline copy, or a site with English only
    const wrap = document.createElement('label');
    wrap.className = 'lang-switch';
    const caption = label(document.createElement('span'), 'Language');
    caption.className = 'lang-caption';
    select = document.createElement('select');
    select.id = 'lang-switch';
    for (const l of list) {
      const option = document.createElement('option');
      option.value = l.locale;
      option.lang = l.locale;
      // TRANSLATORS: not translated: each language's name in its own language and how complete it is.
      option.textContent = `${l.name} — ${percent(l)}`;
      select.append(option);
    }
    select.value = list.some((l) => l.locale === active.locale) ? active.locale : 'en';
    select.addEventListener('change', () => {
      remember(select.value);
      // A ?lang= in the address would choose the old language again on a reload.
      if (asked() !== null) {
        const url = new URL(location.href);
        url.searchParams.set('lang', select.value);
        history.replaceState(history.state, '', url);
      }
      setLocale(select.value);
    });
    wrap.append(caption, select);
    const embed = ['1', 'true'].includes(new URLSearchParams(location.search).get('embed'));  // as splinelab-page.js reads it
    const stage = document.getElementById('stage');
    if (embed && stage) {
      wrap.classList.add('compact');
      stage.prepend(wrap);
    } else {
      const bar = document.querySelector('.bar');
      (bar || document.body).append(wrap);
    }
  }

  // ---- switching
  function installCatalog(loaded) {
    catalog = loaded ? loaded.catalog : null;
    active = loaded ? { locale: loaded.locale, text: loaded.text, font: loaded.font } : { locale: 'en', text: '', font: null };
    document.documentElement.lang = active.locale;
    if (select && select.value !== active.locale && [...select.options].some((o) => o.value === active.locale)) select.value = active.locale;
    apply(document);
  }
  // Resolves with '' or why the locale could not be had (English stays, with a notice).
  let latest = 0;
  async function setLocale(tag) {
    const locale = tag === 'en' ? 'en' : match(tag);
    const run = ++latest;
    if (!locale) return format(t('there is no translation for "{locale}"'), { locale: String(tag).slice(0, 35) });
    if (locale === active.locale) return '';
    let loaded = null;
    if (locale !== 'en') {
      try {
        loaded = await load(locale);
      } catch (e) {
        const entry = locales().find((l) => l.locale === locale);
        // TRANSLATORS: {language} is the language's name in its own language, {reason} what went wrong (English).
        notice(format(t('The {language} translation could not be loaded ({reason}); the page stays in English.'),
          { language: entry ? entry.name : locale, reason: e.message }));
        return e.message;
      }
    }
    if (run !== latest) return '';  // a newer choice came meanwhile
    installCatalog(loaded);
    for (const fn of listeners) {
      try { fn(active); } catch (e) { console.error('locale listener: ' + e.message); }
    }
    return '';
  }
  function onChange(fn) { if (typeof fn === 'function') listeners.push(fn); }

  const first = choose();
  if (first.tag !== undefined && !first.locale) {
    notice(format(t('There is no translation for "{locale}"; the page is in English.'), { locale: first.tag.slice(0, 35) }));
  }
  const ready = (first.locale && first.locale !== 'en' ? setLocale(first.locale) : Promise.resolve('')).then(() => active);
  makeSwitch();

  globalThis.SplineLabI18n = {
    t, tc, tn, format, apply, label,
    match, notice, setNoticeSink, onChange, ready,
    N_: (msgid) => msgid,  // marks a msgid for extraction where it is stored; label() translates it
    set: setLocale,
    locale: () => active.locale,
    // What the module is to be given: the catalog's text ("" for English) and the font's bytes (or null).
    current: () => active,
    locales,
  };
})();
