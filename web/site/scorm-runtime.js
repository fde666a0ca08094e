// The SCORM 1.2 side of an exercise's launch page (scripts/make_scorm.mjs
// writes one per exercise into build/wasm/site/scorm/<set>.zip). It finds the
// LMS's API object, has the page open its exercise on this learner's variant,
// reports each Check to the gradebook, keeps the learner's progress in
// cmi.suspend_data and resumes from it. Without an LMS the page is a plain
// exercise page. It talks to the page only through globalThis.SplineLabExercises
// (web/site/exercise-page.js).
(function () {
  'use strict';
  const MAX_SUSPEND = 4096;  // SCORM 1.2 RTE: cmi.suspend_data is a CMIString4096
  const MAX_PARENTS = 7;     // the RTE's API discovery gives up after 7 parents
  const SAVE_EVERY_MS = 1000;

  // The RTE's FindAPI: this window, then up to 7 parents, then the same walk
  // from window.opener (an LMS that opens the SCO in a new window). A frame of
  // another origin cannot be read; the walk goes past it.
  function apiOf(win) {
    try {
      const api = win.API;
      return api && typeof api.LMSInitialize === 'function' ? api : null;
    } catch {
      return null;
    }
  }
  function findApiFrom(win) {
    for (let tries = 0; win; ++tries) {
      const api = apiOf(win);
      if (api) return api;
      let parent = null;
      try { parent = win.parent; } catch { /* a detached frame */ }
      if (tries >= MAX_PARENTS || !parent || parent === win) return null;
      win = parent;
    }
    return null;
  }
  function findApi(win) {
    let opener = null;
    try { opener = win.opener; } catch { /* no access */ }
    return findApiFrom(win) || (opener ? findApiFrom(opener) : null);
  }

  // A learner id as a seed, bit for bit as the core's seed_from_text
  // (core/exercise/seeded_random.hpp): 64-bit FNV-1a of the UTF-8 bytes,
  // masked to 53 bits so that the seed is an exact JavaScript number.
  function seedFromText(text) {
    const mask64 = (1n << 64n) - 1n;
    let hash = 0xcbf29ce484222325n;  // FNV-1a 64 offset basis
    for (const byte of new TextEncoder().encode(text)) hash = ((hash ^ BigInt(byte)) * 0x100000001b3n) & mask64;
    return Number(hash & ((1n << 53n) - 1n));
  }

  // The progress as suspend_data: the page's own compact form (url-state.js,
  // base64url of deflate-raw). What does not fit SCORM 1.2's 4,096 characters
  // is left out, least needed first: the last Check's report (the feedback
  // the panel showed; the LMS has the score), then the scene (the learner then
  // resumes at the start scene), then the answers; the variant and the
  // attempts always stay. Nothing longer is ever written ('' when even that
  // does not fit).
  async function packProgress(progress, encode) {
    const { report, state, answers, ...core } = progress;
    for (const form of [progress, { ...core, answers, state }, { ...core, answers }, core]) {
      const text = await encode(JSON.stringify(form));
      if (text.length <= MAX_SUSPEND) return text;
    }
    return '';
  }
  async function unpackProgress(text, decode) {
    if (!text) return null;
    try {
      const progress = JSON.parse(await decode(text));
      return progress && typeof progress === 'object' && !Array.isArray(progress) ? progress : null;
    } catch {
      return null;  // damaged data from the LMS: start afresh
    }
  }

  // SCORM 1.2 scores are read as a percentage by Moodle and Canvas: raw on
  // 0..100 with min 0 and max 100, whatever the exercise's points are.
  function scoreFields(result) {
    const max = Number(result.max) || 0;
    const share = max > 0 ? Math.min(1, Math.max(0, Number(result.score) / max)) : (result.passed ? 1 : 0);
    return {
      'cmi.core.score.raw': String(Math.round(share * 10000) / 100),
      'cmi.core.score.min': '0',
      'cmi.core.score.max': '100',
      'cmi.core.lesson_status': result.passed ? 'passed' : 'failed',
    };
  }

  // CMITimespan, HHHH:MM:SS.SS.
  function timespan(ms) {
    const s = Math.max(0, ms) / 1000;
    const two = (n) => String(Math.floor(n)).padStart(2, '0');
    return `${two(s / 3600)}:${two((s / 60) % 60)}:${two(s % 60)}.${two((s * 100) % 100)}`;
  }

  // ---- the session with the LMS: LMSInitialize now, LMSFinish when the page goes.
  function startSession(api) {
    const started = Date.now();
    let finished = false;
    const get = (name) => String(api.LMSGetValue(name) || '');
    const set = (name, value) => {
      if (!finished && String(api.LMSSetValue(name, value)) !== 'true')
        console.warn(`the LMS refused ${name}: error ${api.LMSGetLastError()}`);
    };
    const commit = () => { if (!finished) api.LMSCommit(''); };
    const finish = () => {
      if (finished) return;
      // "suspend": the learner may come back, and the LMS keeps suspend_data for them.
      set('cmi.core.exit', 'suspend');
      set('cmi.core.session_time', timespan(Date.now() - started));
      api.LMSFinish('');
      finished = true;
    };
    addEventListener('pagehide', finish);
    addEventListener('unload', finish);
    return { get, set, commit, finish };
  }

  // The learner's own progress, from another variant if "New variant" drew
  // one; a progress saved without its scene goes on from the start scene.
  async function resumeProgress(exercises, text, progress) {
    if (Number.isSafeInteger(progress.seed) && String(progress.seed) !== exercises.seed) {
      const error = await exercises.open(text, String(progress.seed));
      if (error) return console.warn('the saved variant could not be opened: ' + error);
    }
    const start = exercises.progress();
    const error = exercises.resume(progress.state || !start ? progress : { ...progress, state: start.state });
    if (error) console.warn('the saved progress was not resumed: ' + error);
  }

  // exercise-page.js opens the page's exercise block itself once the demo has
  // started. Without an LMS that is all: a plain page, its progress kept in
  // localStorage. Under an LMS the page is told first (this runs before the
  // demo starts) to keep nothing in this browser and to open the learner's variant.
  async function run(exercises, text, api) {
    const lms = api && String(api.LMSInitialize('')) === 'true' ? startSession(api) : null;
    if (!lms) {
      if (api) console.warn(`the LMS did not start the session: error ${api.LMSGetLastError()}`);
      return;
    }
    exercises.persist = false;
    exercises.seed = String(seedFromText(lms.get('cmi.core.student_id')));
    const suspended = lms.get('cmi.core.entry') === 'ab-initio' ? '' : lms.get('cmi.suspend_data');
    const refused = await exercises.ready;
    if (refused) return console.error('the exercise of this page could not be opened: ' + refused);
    const url = globalThis.SplineLabUrlState;

    // One save at a time, in order; each writes the progress only if it changed.
    let saved = null;
    let queue = Promise.resolve();
    const save = (result) => {
      queue = queue.then(async () => {
        const progress = exercises.progress();
        const now = JSON.stringify(progress);
        if (!progress || (now === saved && !result)) return;
        const data = await packProgress(progress, url.encode);
        if (result) for (const [name, value] of Object.entries(scoreFields(result))) lms.set(name, value);
        if (data) lms.set('cmi.suspend_data', data);
        saved = now;
        lms.commit();
      }).catch((e) => console.warn('saving the progress failed: ' + e.message));
    };
    exercises.onResult((result) => save(result && result.checked ? result : null));

    const resumed = await unpackProgress(suspended, url.decode);
    if (resumed) await resumeProgress(exercises, text, resumed);
    if (['', 'not attempted'].includes(lms.get('cmi.core.lesson_status'))) {
      lms.set('cmi.core.lesson_status', 'incomplete');
      lms.commit();
    }
    // A scene moved but not checked is kept too, so the learner comes back to it.
    setInterval(() => save(null), SAVE_EVERY_MS);
    addEventListener('visibilitychange', () => { if (document.visibilityState === 'hidden') save(null); });
  }

  globalThis.SplineLabScorm = { findApi, seedFromText, packProgress, unpackProgress, scoreFields, timespan };
  if (typeof document === 'undefined') return;  // loaded by the unit test
  const block = document.getElementById('splinelab-exercise');
  const exercises = globalThis.SplineLabExercises;
  if (!block || !exercises) return;
  run(exercises, block.textContent, findApi(window)).catch((e) => console.error('the SCORM run-time failed: ' + e.message));
})();
