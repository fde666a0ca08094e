// The wasm module of an offline copy (scripts/make_site.mjs writes
// offline/<id>.html): it travels inside the page as base64 of its gzip, a
// third larger than the gzip but half the size of base64 of the raw module,
// in a <script type="application/octet-stream"> block that never runs. The
// browser's own DecompressionStream restores the bytes; nothing is fetched.
(function () {
  'use strict';
  async function wasmBinary() {
    const block = document.getElementById('splinelab-wasm');
    const { t } = globalThis.SplineLabI18n;
    if (!block) throw new Error(t('this offline copy carries no module'));
    if (typeof DecompressionStream !== 'function') throw new Error(t('this browser cannot unpack the offline module (no DecompressionStream)'));
    const text = atob(block.textContent.trim());
    const packed = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) packed[i] = text.charCodeAt(i);
    const stream = new Blob([packed]).stream().pipeThrough(new DecompressionStream('gzip'));
    return new Response(stream).arrayBuffer();
  }
  globalThis.SplineLabOffline = { wasmBinary };
})();
