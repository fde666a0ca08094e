// Starts the Spline Lab module on a demo page: checks WebGL 2, reads the
// options from the query and the scene from the fragment, passes them to main,
// keeps the fragment in step with edits, and serves the module's requests
// (downloads, full screen, import, PNG), online and in an offline copy. Shows a readable message instead of a
// blank canvas when anything fails. window.splinelabPage is the API the embed
// bridge and the browser tests use.
(function () {
  'use strict';
  const status = document.getElementById('status');
  const canvas = document.getElementById('canvas');
  const demo = document.body.dataset.demo;
  const query = new URLSearchParams(location.search);
  const embedded = query.get('embed') === '1' || query.get('embed') === 'true';
  if (embedded) document.documentElement.classList.add('embed');

  const { t, format } = globalThis.SplineLabI18n;
  function fail(message) {
    status.removeAttribute('data-i18n');  // a switch of language must not bring "Loading…" back
    status.textContent = message;  // text, never HTML
    status.className = 'error';
    status.hidden = false;
  }
  const page = { ready: false, fail, embedded };
  globalThis.splinelabPage = page;

  // ---- services the module asks for (web/main.cpp: serve_requests)
  page.download = (name, mime, bytes) => {
    const url = URL.createObjectURL(bytes instanceof Blob ? bytes : new Blob([bytes], { type: mime }));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  };
  page.toggleFullscreen = () => {
    const stage = document.getElementById('stage');
    if (document.fullscreenElement) document.exitFullscreen();
    else if (stage.requestFullscreen) stage.requestFullscreen().catch(() => {});
  };
  page.importState = () => {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = '.json,application/json';
    input.addEventListener('change', () => {
      const file = input.files && input.files[0];
      // Read at most one byte past the module's limit: it then refuses the file
      // with a "too large" notice without the page holding a huge string.
      if (file) file.slice(0, (1 << 20) + 1).text().then((text) => page.openScene(text));
    });
    input.click();
  };
  // A scene of another demo, opened from a file or a link, belongs on that
  // demo's page: the module here carries its own demo only. The sibling page,
  // with this page's options, or null where the module is to read the scene
  // (and say whose it is, if not this demo's): an embed stays the demo its host
  // chose, and an offline copy may have no pages beside it (data-site-demos is
  // empty there).
  const siteDemos = (document.body.dataset.siteDemos || '').split(' ').filter(Boolean);
  function pageForScene(text) {
    let sceneDemo = null;
    try { sceneDemo = JSON.parse(text).demo; } catch { /* the module reports what is wrong with it */ }
    if (embedded || typeof sceneDemo !== 'string' || sceneDemo === demo || !siteDemos.includes(sceneDemo)) return null;
    return new URL(sceneDemo + '.html' + location.search, location.href);
  }
  page.openScene = async (text) => {
    const there = pageForScene(text);
    if (!there) return page.setState(text);
    there.hash = 's=' + (await SplineLabUrlState.encode(text));
    location.assign(there.href);
    return '';
  };
  page.savePng = (name, rgba, w, h) => {
    // glReadPixels rows run bottom-up; flip them into a 2D canvas.
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    const ctx = c.getContext('2d');
    const img = ctx.createImageData(w, h);
    const row = w * 4;
    for (let y = 0; y < h; ++y) img.data.set(rgba.subarray((h - 1 - y) * row, (h - y) * row), y * row);
    ctx.putImageData(img, 0, 0);
    c.toBlob((blob) => blob && page.download(name, 'image/png', blob), 'image/png');
  };

  // "Hear the curve": the module's samples (interleaved L/R) through Web Audio.
  let audio = null;
  page.playAudio = (rate, stereo) => {
    const Context = globalThis.AudioContext || globalThis.webkitAudioContext;
    if (!Context) return;
    audio = audio || new Context();
    const frames = stereo.length >> 1;
    const buffer = audio.createBuffer(2, frames, rate);
    const left = buffer.getChannelData(0), right = buffer.getChannelData(1);
    for (let i = 0; i < frames; ++i) { left[i] = stereo[2 * i]; right[i] = stereo[2 * i + 1]; }
    const source = audio.createBufferSource();
    source.buffer = buffer;
    source.connect(audio.destination);
    audio.resume().then(() => source.start()).catch(() => {});
    page.lastAudio = { rate, frames };  // for the tests
  };

  if (typeof createSplineLab !== 'function' || !globalThis.SplineLabUrlState) {
    fail(t('The demo code could not be loaded.'));
    return;
  }
  // Online, emscripten compiles the module while it downloads (streaming,
  // application/wasm, started early by the page's preload hint); an offline
  // copy hands it the bytes it carries inside (web/site/offline-module.js).
  // Started before the WebGL check below, so the compile runs off the main
  // thread while the check holds it.
  const offline = globalThis.SplineLabOffline;
  const moduleOptions = {
    canvas,
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    // TRANSLATORS: {reason} is the module's own (English) words for what stopped it.
    onAbort: (what) => fail(format(t('The demo stopped unexpectedly ({reason}). Reload the page to start again.'), { reason: what })),
  };
  const started = offline
    ? offline.wasmBinary().then((wasmBinary) => createSplineLab({ ...moduleOptions, wasmBinary }))
    : createSplineLab(moduleOptions);
  // The backing store the module's first frame asks for (web/canvas_surface.cpp:
  // follow_container), set before the context exists: resizing a WebGL canvas
  // later reallocates its drawing buffer. A mismatch only costs that resize.
  const stage = canvas.parentElement.getBoundingClientRect();
  const cssWidth = Math.max(1, Math.trunc(stage.width)), cssHeight = Math.max(1, Math.trunc(stage.height));
  canvas.width = Math.trunc(cssWidth * (globalThis.devicePixelRatio || 1));
  canvas.height = Math.trunc(cssHeight * (globalThis.devicePixelRatio || 1));
  canvas.style.width = cssWidth + 'px';
  canvas.style.height = cssHeight + 'px';
  // The check creates the page's one WebGL context, on the demo's canvas and
  // with the attributes of web/canvas_surface.cpp, so the module's
  // emscripten_webgl_create_context gets this context back: the first context
  // is the slow one (200-400 ms in SwiftShader before the first frame), and a
  // throwaway probe canvas made the module pay for a second.
  const context = canvas.getContext('webgl2', {
    alpha: false, depth: false, stencil: false, antialias: false,
    premultipliedAlpha: true, preserveDrawingBuffer: false, powerPreference: 'default', failIfMajorPerformanceCaveat: false,
  });
  if (!context) {
    fail(t('Spline Lab needs WebGL 2, which this browser does not provide (or has turned off).'));
    started.catch(() => {});  // the module is never run, so how its start ends does not matter
    return;
  }

  const args = ['demo=' + demo];
  for (const key of ['scale', 'theme']) if (query.has(key)) args.push(key + '=' + query.get(key));
  if (embedded) args.push('embed=1');
  // Focus for keyboard shortcuts, without scrolling the page under the finger.
  canvas.addEventListener('pointerdown', () => canvas.focus({ preventScroll: true }));
  // No keyboard trap (WCAG 2.1.2): the module never takes Tab
  // (web/html5_input.cpp), so Tab and Shift+Tab move on to the mirror and the page.
  // Escape with nothing to cancel (the module decides on the canvas, the
  // mirror in its grid): on to what follows the demo, the explanation on a
  // page; in an embed, whose host page is out of reach, the end marker after
  // the stage, from which Tab goes on to the host page.
  page.releaseFocus = () => {
    const next = document.getElementById(embedded ? 'demo-end' : 'explanation');
    // A Tab stop while focused: Chromium's Tab from an element of tabindex -1
    // at a frame's end wraps round the frame instead of going on to the host.
    next.tabIndex = 0;
    next.addEventListener('blur', () => { next.tabIndex = -1; }, { once: true });
    next.focus({ preventScroll: embedded });
  };
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  const bridge = globalThis.SplineLabEmbed ? SplineLabEmbed.install(page, query) : null;

  // Resolves true when the link's scene sends the page on to its own demo's
  // page (replacing this history entry, so Back does not bounce), which then
  // starts instead of this one.
  async function stateFromLink() {
    const encoded = SplineLabUrlState.fromLocation();
    if (encoded === null) return false;
    let text;
    try {
      text = await SplineLabUrlState.decode(encoded);
    } catch (e) {
      await i18nReady;  // the reason in the page's language (url-state.js translates it)
      const reason = e.message.charAt(0).toUpperCase() + e.message.slice(1);
      // TRANSLATORS: {reason} says what is wrong with the scene in the link, e.g. "The state in the link is too long".
      args.push('notice=' + format(t('{reason}; showing the default scene.'), { reason }));
      return false;
    }
    const there = pageForScene(text);
    if (!there) {
      args.push('state=' + text);
      return false;
    }
    there.hash = location.hash;
    location.replace(there.href);
    return true;
  }

  // Keeps the fragment (and an embedding host) in step with edits, at most
  // a few times a second.
  function followEdits() {
    let seen = page.stateRevision();
    setInterval(async () => {
      const now = page.stateRevision();
      if (now === seen) return;
      seen = now;
      const state = page.getState();
      // An exercise keeps its own link (?exercise=, #x=) and saves the scene itself.
      const exercise = globalThis.SplineLabExercises && SplineLabExercises.active();
      if (!exercise) SplineLabUrlState.writeLocation(await SplineLabUrlState.encode(JSON.stringify(state)));
      if (bridge) bridge.changed(state);
    }, 300);
  }

  // The page's language (web/site/i18n.js) goes to the module before main, so
  // that its first frame and notices are in it, and again on every switch.
  // The catalog's text and the font are copied into the module's heap.
  const i18nReady = SplineLabI18n.ready;
  function moduleLocale(mod, { text, font }) {
    const bytes = new TextEncoder().encode(text);
    const catalog = mod._malloc(bytes.length + 1);
    const fontBytes = font && font.length ? font : null;
    const fontAt = fontBytes ? mod._malloc(fontBytes.length) : 0;
    if (!catalog || (fontBytes && !fontAt)) return 'out of memory';
    mod.HEAPU8.set(bytes, catalog);
    mod.HEAPU8[catalog + bytes.length] = 0;
    if (fontBytes) mod.HEAPU8.set(fontBytes, fontAt);
    try {
      return mod.ccall('splinelab_set_locale', 'string', ['number', 'number', 'number'], [catalog, fontAt, fontBytes ? fontBytes.length : 0]);
    } finally {
      mod._free(catalog);
      if (fontAt) mod._free(fontAt);
    }
  }
  function giveLocale(mod, info) {
    let error;
    try { error = moduleLocale(mod, info); } catch (e) { error = e.message; }
    if (!error) return;
    SplineLabI18n.notice(format(t('The demo could not switch its language ({reason}); it stays in English.'), { reason: error }));
    if (info.locale !== 'en') SplineLabI18n.set('en');
  }

  Promise.all([stateFromLink(), started, i18nReady]).then(([leaving, mod]) => {
    if (leaving) return;
    const call = (name, ...a) => mod.ccall(name, 'string', a.map(() => 'string'), a);
    page.module = mod;
    page.getState = () => JSON.parse(call('splinelab_get_state'));
    page.setState = (state) => call('splinelab_set_state', typeof state === 'string' ? state : JSON.stringify(state));
    page.handles = () => JSON.parse(call('splinelab_handles'));
    page.frameCount = () => mod.ccall('splinelab_frame_count', 'number', [], []);
    page.stateRevision = () => mod.ccall('splinelab_state_revision', 'number', [], []);
    page.mirrorRevision = () => mod.ccall('splinelab_mirror_revision', 'number', [], []);
    page.notice = () => call('splinelab_notice');
    page.showNotice = (text) => call('splinelab_show_notice', text);
    page.takeAnnouncement = () => call('splinelab_take_announcement');
    page.frameMs = () => mod.ccall('splinelab_frame_ms', 'number', [], []);
    page.heapBytes = () => mod.ccall('splinelab_heap_bytes', 'number', [], []);
    // Milestones since navigation start, for the budget test's report.
    page.timing = { moduleReadyMs: performance.now() };
    const locale = SplineLabI18n.current();
    if (locale.locale !== 'en') giveLocale(mod, locale);
    SplineLabI18n.onChange((info) => giveLocale(mod, info));
    mod.callMain(args);
    SplineLabI18n.setNoticeSink((text) => page.showNotice(text));
    page.timing.mainDoneMs = performance.now();
    // Two milestones of the first frame, since navigation start: its commands
    // issued (firstFrameMs), and carried out by the GPU (firstFrameDrawnMs), seen
    // through a fence, whose status the browser updates between tasks.
    const firstFrame = () => {
      if (page.frameCount() === 0) {
        requestAnimationFrame(firstFrame);
        return;
      }
      page.firstFrameMs = performance.now();
      const fence = context.fenceSync(context.SYNC_GPU_COMMANDS_COMPLETE, 0);
      context.flush();
      const poll = () => {
        if (context.getSyncParameter(fence, context.SYNC_STATUS) !== context.SIGNALED) return setTimeout(poll, 1);
        page.firstFrameDrawnMs = performance.now();
        context.deleteSync(fence);
      };
      if (fence) poll();
    };
    firstFrame();
    if (!status.classList.contains('error')) status.hidden = true;
    page.ready = true;
    if (globalThis.SplineLabShare) SplineLabShare.install(page);
    // A fault in the mirror must not take the demo down with it.
    try { if (globalThis.SplineLabMirror) SplineLabMirror.install(page); } catch (e) { console.error('accessible mirror: ' + e.message); }
    if (globalThis.SplineLabExercises) SplineLabExercises.install(page);
    followEdits();
    if (bridge) bridge.ready(demo);
  }).catch((err) => fail(format(t('The demo could not start: {reason}'), { reason: err && err.message ? err.message : err })));
})();
