// Starts the Spline Lab module on a demo page: checks WebGL 2, passes the URL
// options to main, shows a readable message instead of a blank canvas when
// anything fails, and exposes a small API (window.splinelabPage) for the embed
// bridge and the browser tests.
(function () {
  'use strict';
  const status = document.getElementById('status');
  const canvas = document.getElementById('canvas');
  const demo = document.body.dataset.demo;

  function fail(message) {
    status.textContent = message;  // text, never HTML
    status.className = 'error';
    status.hidden = false;
  }
  const page = { ready: false, fail };
  globalThis.splinelabPage = page;

  const probe = document.createElement('canvas');
  if (!probe.getContext('webgl2')) {
    fail('Spline Lab needs WebGL 2, which this browser does not provide (or has turned off).');
    return;
  }
  if (typeof createSplineLab !== 'function') {
    fail('The demo code (splinelab.js) could not be loaded.');
    return;
  }

  const args = ['demo=' + demo];
  const query = new URLSearchParams(location.search);
  for (const key of ['scale', 'theme', 'embed']) {
    if (query.has(key)) args.push(key + '=' + query.get(key));
  }

  canvas.addEventListener('pointerdown', () => canvas.focus());
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());

  createSplineLab({
    canvas,
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    onAbort: (what) => fail('The demo stopped unexpectedly (' + what + '). Reload the page to start again.'),
  }).then((mod) => {
    const call = (name, ...a) => mod.ccall(name, 'string', a.map(() => 'string'), a);
    page.module = mod;
    page.getState = () => JSON.parse(call('splinelab_get_state'));
    page.setState = (state) => call('splinelab_set_state', typeof state === 'string' ? state : JSON.stringify(state));
    page.handles = () => JSON.parse(call('splinelab_handles'));
    page.frameCount = () => mod.ccall('splinelab_frame_count', 'number', [], []);
    mod.callMain(args);
    if (!status.classList.contains('error')) status.hidden = true;
    page.ready = true;
  }).catch((err) => fail('The demo could not start: ' + (err && err.message ? err.message : err)));
})();
