// The scene in the URL fragment: compact, versioned, never sent to a server.
//   #s=1z.<base64url(deflate-raw(state JSON))>   (1 = format version, z = deflate)
//   #s=1j.<base64url(state JSON)>                (where the browser has no deflate-raw stream)
// decode() refuses garbage with a message; the module validates the JSON itself.
// An exercise travels the same way in #x= (web/site/exercise-page.js): decode's
// `what` names it in the messages.
(function () {
  'use strict';
  const MAX_FRAGMENT = 400000;   // characters of the encoded value
  const MAX_JSON = 1 << 20;      // bytes of decoded JSON, the module's own limit
  // The page's translations (i18n.js); without them (the SCORM run-time's
  // unit test runs this file alone) the English texts.
  const i18n = () => globalThis.SplineLabI18n;
  const t = (msgid) => (i18n() ? i18n().t(msgid) : msgid);
  const format = (text, values = {}) => (i18n() ? i18n().format(text, values)
    : text.replace(/\{(\w+)\}/g, (all, name) => (name in values ? values[name] : all)));
  // What is wrong with a link, one whole sentence per kind of content (a
  // scene, or an exercise), in the page's language.
  const problem = (what, kind, values) => {
    const texts = what === 'exercise' ? {
      damaged: t('the exercise in the link is damaged or cut off'),
      large: t('the exercise in the link is too large'),
      long: t('the exercise in the link is too long'),
      text: t('the exercise in the link is not valid text'),
      format: t('the link uses an unknown exercise format "{format}"'),
    } : {
      damaged: t('the state in the link is damaged or cut off'),
      large: t('the state in the link is too large'),
      long: t('the state in the link is too long'),
      text: t('the state in the link is not valid text'),
      format: t('the link uses an unknown state format "{format}"'),
    };
    return new Error(format(texts[kind], values));
  };
  const TOO_LARGE = 'splinelab:too-large';

  const toB64url = (bytes) => {
    let bin = '';
    for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  };
  const fromB64url = (text, what) => {
    if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error(t('the link contains characters that are not base64url'));
    let bin;
    try {
      bin = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    } catch {  // a length of 4k+1 characters is no base64 (atob throws a DOMException)
      throw problem(what, 'damaged');
    }
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  };

  async function pipe(bytes, transform, limit, what = 'state') {
    const reader = new Blob([bytes]).stream().pipeThrough(transform).getReader();
    const chunks = [];
    let total = 0;
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      total += value.length;
      if (total > limit) {
        reader.cancel();
        const error = problem(what, 'large');
        error.cause = TOO_LARGE;
        throw error;
      }
      chunks.push(value);
    }
    const out = new Uint8Array(total);
    let at = 0;
    for (const c of chunks) { out.set(c, at); at += c.length; }
    return out;
  }

  // A stream of the format, or null where the browser lacks it: 'deflate-raw'
  // came after 'gzip' and 'deflate' (Chrome 103, Safari 16.4; node 21).
  const stream = (Kind) => {
    try {
      return typeof Kind === 'function' ? new Kind('deflate-raw') : null;
    } catch {
      return null;
    }
  };

  async function encode(json) {
    const bytes = new TextEncoder().encode(json);
    const deflate = stream(globalThis.CompressionStream);
    if (deflate) return '1z.' + toB64url(await pipe(bytes, deflate, MAX_JSON * 2));
    return '1j.' + toB64url(bytes);
  }

  async function decode(value, what = 'state') {
    if (value.length > MAX_FRAGMENT) throw problem(what, 'long');
    const dot = value.indexOf('.');
    const kind = dot > 0 ? value.slice(0, dot) : '';
    const body = value.slice(dot + 1);
    let bytes;
    if (kind === '1z') {
      const inflate = stream(globalThis.DecompressionStream);
      if (!inflate) throw new Error(t('the link is compressed, and this browser cannot unpack it'));
      try {
        bytes = await pipe(fromB64url(body, what), inflate, MAX_JSON, what);
      } catch (e) {
        throw e.cause === TOO_LARGE ? e : problem(what, 'damaged');
      }
    } else if (kind === '1j') {
      bytes = fromB64url(body, what);
      if (bytes.length > MAX_JSON) throw problem(what, 'large');
    } else {
      throw problem(what, 'format', { format: kind.slice(0, 8) });
    }
    try {
      return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
    } catch {
      throw problem(what, 'text');
    }
  }

  // The encoded state of the current location, or null.
  function fromLocation() {
    const m = /(?:^#|&)s=([^&]*)/.exec(location.hash);
    return m ? m[1] : null;
  }

  // Replaces (not pushes) the history entry: editing does not flood Back.
  function writeLocation(encoded) {
    const url = new URL(location.href);
    url.hash = 's=' + encoded;
    history.replaceState(history.state, '', url);
  }

  globalThis.SplineLabUrlState = { encode, decode, fromLocation, writeLocation };
})();
