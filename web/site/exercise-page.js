// Exercises on a demo page (docs/exercise-format.md): opens one by its routes
// (an inline <script type="application/json" id="splinelab-exercise"> block,
// ?exercise=ID from exercises/ID.json beside the page, a #x= fragment written
// like #s=, or "Open exercise…" with a file), chooses the variant's seed, keeps
// the student's progress in localStorage across reloads (seed, attempts,
// answers, scene), and tells listeners (the embed bridge, a SCORM runtime)
// about every Check. The module checks and grades; this file only routes.
// globalThis.SplineLabExercises is the API; its object exists as soon as this
// script runs, so a page script that runs after it and before the demo starts
// may set `persist` (false: no localStorage) or `seed` (the variant's).
(function () {
  'use strict';
  const MAX_TEXT = 1 << 20;          // characters held before the module's own, smaller limit refuses it
  const ID = /^[a-z0-9-]{1,64}$/;    // an exercise id, as the format defines it: also a safe file name
  const STORE = 'splinelab:exercise:';
  const { t, format } = globalThis.SplineLabI18n;

  let page = null;
  let installed;
  const started = new Promise((resolve) => { installed = resolve; });
  const listeners = [];
  let opened = null;   // {id, text, shipped: its id if fetched, seedText: the variant's, given: the seed the caller or link gave}
  let lastAttempt = 0;
  let savedText = '';

  // localStorage, or null where the browser refuses it (a third-party iframe
  // with storage partitioned off throws on the first access).
  const storage = (() => {
    try {
      const s = globalThis.localStorage;
      s.setItem(STORE + 'probe', '1');
      s.removeItem(STORE + 'probe');
      return s;
    } catch {
      return null;
    }
  })();
  const keeps = () => api.persist !== false && storage !== null;
  const load = (id) => {
    if (!keeps()) return null;
    try {
      const v = JSON.parse(storage.getItem(STORE + id) || 'null');
      return v && typeof v === 'object' && typeof v.seed === 'string' && typeof v.given === 'string' ? v : null;
    } catch {
      return null;
    }
  };
  const store = (id, value) => {
    if (!keeps()) return;
    try {
      if (value) storage.setItem(STORE + id, JSON.stringify(value));
      else storage.removeItem(STORE + id);
    } catch { /* full or refused: the page goes on without saving */ }
  };

  const call = (name, ...a) => page.module.ccall(name, 'string', a.map(() => 'string'), a);
  const current = () => (page && page.ready ? JSON.parse(call('splinelab_exercise')) : null);
  const revision = () => page.module.ccall('splinelab_exercise_revision', 'number', [], []);

  // A refusal found here (the module shows its own on the canvas): shown and spoken.
  function notify(text, shown = false) {
    if (!shown && page.showNotice) page.showNotice(text);
    if (page.say) page.say(text);
  }

  // A seed drawn by the browser's cryptographic generator, once per
  // exercise: six digits, short enough for a student to tell a teacher.
  function randomSeed() {
    return String(100000 + (crypto.getRandomValues(new Uint32Array(1))[0] % 900000));
  }
  const seedText = (seed) => (seed === undefined || seed === null || seed === '' ? '' : String(seed).slice(0, 256));

  // The page of the exercise's demo (this page's options kept), or null where
  // this page's module is to refuse it: an embed stays the demo its host chose.
  function pageFor(demo) {
    const sites = (document.body.dataset.siteDemos || '').split(' ').filter(Boolean);
    if (page.embedded || typeof demo !== 'string' || demo === document.body.dataset.demo || !sites.includes(demo)) return null;
    return new URL(demo + '.html' + location.search, location.href);
  }

  const fetchShipped = async (id) => {
    if (!ID.test(id)) throw new Error(format(t('"{id}" is not an exercise id (a-z, 0-9 and -)'), { id: id.slice(0, 64) }));
    let response;
    try {
      response = await fetch(new URL('exercises/' + id + '.json', location.href), { cache: 'no-cache' });
    } catch {
      throw new Error(format(location.protocol === 'file:'
        ? t('exercise "{id}" could not be fetched (an offline copy opens exercises from files only)')
        : t('exercise "{id}" could not be fetched'), { id }));
    }
    if (!response.ok) throw new Error(format(t('there is no shipped exercise "{id}"'), { id }));
    return response.text();
  };

  // Opens a document (an object, its JSON text, or a shipped exercise's id)
  // with a seed (a number or text; none: the saved or a new random one).
  // Resolves with '' or the reason it was refused; a refusal leaves the scene as it was.
  // `fromLink`: the page's own route, whose page is replaced in the history
  // where the exercise belongs on another demo's page.
  async function open(docOrText, seed, fromLink = false) {
    await started;
    let text, shipped = '';
    try {
      text = typeof docOrText === 'string' ? docOrText : JSON.stringify(docOrText);
      if (typeof text !== 'string') throw new Error(t('an exercise must be a document or its JSON text'));
      if (ID.test(text)) {
        shipped = text;
        text = await fetchShipped(text);
      }
      if (text.length > MAX_TEXT) throw new Error(t('the exercise is too large'));
    } catch (e) {
      return refuse(e.message);
    }
    let doc = null;
    try { doc = JSON.parse(text); } catch { /* the module names what is wrong */ }
    const id = doc && typeof doc.id === 'string' && ID.test(doc.id) ? doc.id : '';
    const there = doc ? pageFor(doc.demo) : null;
    if (there) return goTo(there, shipped, text, seed, fromLink);
    // The seed given by the caller, the page script, the link; else the saved
    // one, else a new one. A saved attempt that began from the same given seed
    // goes on (on the variant "New variant" drew since, too).
    const given = seedText(seed) || seedText(api.seed) || seedText(new URLSearchParams(location.search).get('seed'));
    let saved = id ? load(id) : null;
    if (saved && given && saved.given !== given) saved = null;
    const chosen = (saved && saved.seed) || given || randomSeed();
    const error = call('splinelab_open_exercise', text, chosen);
    if (error) return refuse(error, true);
    opened = { id, text, shipped, seedText: chosen, given };
    if (saved && saved.seed === chosen && saved.progress) {
      const resumed = resume(saved.progress);
      if (resumed) notify(format(t('The saved attempt could not be restored ({reason}); starting afresh.'), { reason: resumed }), true);
    }
    lastAttempt = attemptOf(current());
    savedText = '';
    save();
    showBar();
    return '';
  }

  function refuse(error, shown = false) {
    // TRANSLATORS: {reason} says what is wrong with the exercise.
    notify(format(t('Could not open the exercise: {reason}.'), { reason: error.replace(/\.$/, '') }), shown);
    return error;
  }

  // An exercise of another demo opens on that demo's page: a shipped one by
  // its id, any other carried in #x=.
  async function goTo(there, shipped, text, seed, fromLink) {
    there.searchParams.delete('exercise');
    if (shipped) there.searchParams.set('exercise', shipped);
    else there.hash = 'x=' + (await SplineLabUrlState.encode(text));
    if (seedText(seed)) there.searchParams.set('seed', seedText(seed));
    if (fromLink) location.replace(there.href);
    else location.assign(there.href);
    return '';
  }

  const attemptOf = (ex) => (ex && typeof ex.attempt === 'number' ? ex.attempt : 0);

  // The result a host or an LMS records: per goal its pass and measured value.
  function result() {
    const ex = current();
    if (!ex || typeof ex !== 'object') return null;
    const list = (v) => (Array.isArray(v) ? v : []);
    return {
      exercise: ex.id, title: ex.title, seed: ex.seed, attempt: ex.attempt, attempts: ex.attempts,
      checked: Boolean(ex.checked), score: ex.score, max: ex.max, passed: Boolean(ex.passed),
      goals: list(ex.goals).map((g) => ({ id: g.id, pass: Boolean(g.pass), points: g.points, max: g.max, measured: g.measured, feedback: g.feedback })),
      questions: list(ex.questions).map((q) => ({ id: q.id, pass: Boolean(q.pass), answer: q.answer === undefined ? null : q.answer })),
    };
  }

  function progress() {
    if (!page || !page.ready) return null;
    return JSON.parse(call('splinelab_exercise_progress'));
  }

  function resume(obj) {
    if (!page || !page.ready) return t('the demo is still starting');
    let text;
    try { text = typeof obj === 'string' ? obj : JSON.stringify(obj); } catch { return t('the progress could not be serialised'); }
    if (typeof text !== 'string' || text.length > MAX_TEXT) return t('the progress is too large');
    const error = call('splinelab_resume_exercise', text);
    if (!error) { lastAttempt = attemptOf(current()); save(); showBar(); }
    return error;
  }

  // Saves the progress when it changed (a drag, an answer, a Check).
  function save() {
    if (!opened || !opened.id || !keeps()) return;
    const now = call('splinelab_exercise_progress');
    if (now === savedText || now === 'null') return;
    savedText = now;
    store(opened.id, { seed: opened.seedText, given: opened.given, progress: JSON.parse(now) });
  }

  // A module command ({"action": "check"|"hint"|…}); '' or its refusal.
  function command(cmd) {
    if (!page || !page.ready) return t('the demo is still starting');
    const error = call('splinelab_exercise_command', JSON.stringify(cmd));
    follow();
    return error;
  }

  // "Start over": the saved attempt is forgotten and the exercise opens
  // afresh, on a new variant unless the seed was given by the link or host.
  async function startOver() {
    if (!opened) return '';
    store(opened.id, null);
    const { text, given } = opened;
    return open(text, given || randomSeed());
  }

  // The link to the open exercise for the Share panel (its start, no seed:
  // each student who follows it draws a variant), or null.
  async function link() {
    if (!opened || !current()) return null;
    const url = new URL(location.href);
    for (const key of ['exercise', 'seed']) url.searchParams.delete(key);
    url.hash = '';
    if (opened.shipped) url.searchParams.set('exercise', opened.shipped);
    else url.hash = 'x=' + (await SplineLabUrlState.encode(opened.text));
    return url.href;
  }

  function openFile() {
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = '.json,application/json';
    input.addEventListener('change', () => {
      const file = input.files && input.files[0];
      if (file) file.slice(0, MAX_TEXT + 1).text().then((text) => open(text));
    });
    input.click();
  }

  // Every Check bumps the module's exercise revision with one more attempt:
  // the listeners hear of it, from the canvas panel, the mirror or a host.
  let seenRevision = -1;
  function follow() {
    if (!page || !page.ready) return;
    const r = revision();
    if (r !== seenRevision) {
      seenRevision = r;
      const ex = current();
      const attempt = attemptOf(ex);
      if (ex && attempt > lastAttempt) {
        lastAttempt = attempt;
        const res = result();
        for (const fn of listeners) {
          try { fn(res); } catch (e) { console.error('exercise listener: ' + e.message); }
        }
      } else {
        lastAttempt = attempt;
      }
      if (ex && opened && ex.seed !== undefined && String(ex.seed) !== opened.seedText) opened.seedText = String(ex.seed);  // a new variant
      showBar();
    }
    save();
  }

  function onResult(fn) {
    if (typeof fn === 'function') listeners.push(fn);
    return () => { const i = listeners.indexOf(fn); if (i >= 0) listeners.splice(i, 1); };
  }

  // The page's own parts (web/site/exercise-bar.js): the bar above the
  // canvas with Start over, and "Open exercise…" in the Share panel.
  const showBar = () => { if (globalThis.SplineLabExerciseBar && !page.embedded) SplineLabExerciseBar.show(current()); };

  // The page's own route, in order: inline block, ?exercise=, #x=.
  async function openRoute() {
    const inline = document.getElementById('splinelab-exercise');
    if (inline && inline.type === 'application/json') return open(inline.textContent, inline.dataset.seed);
    const id = new URLSearchParams(location.search).get('exercise');
    if (id !== null) return open(id, undefined, true);
    const m = /(?:^#|&)x=([^&]*)/.exec(location.hash);
    if (!m) return '';
    let text;
    try {
      text = await SplineLabUrlState.decode(m[1], 'exercise');
    } catch (e) {
      return refuse(e.message);
    }
    return open(text, undefined, true);
  }

  let readyResolve;
  const api = {
    ready: new Promise((resolve) => { readyResolve = resolve; }),
    persist: true,
    seed: null,
    open: (docOrText, seed) => open(docOrText, seed),
    result, progress, resume, onResult,
    command, startOver, openFile, link,
    current: () => current(),
    active: () => Boolean(opened && current()),
    install(p) {
      page = p;
      if (globalThis.SplineLabExerciseBar) SplineLabExerciseBar.install(api);
      installed();
      openRoute().then(readyResolve, (e) => readyResolve(String(e && e.message ? e.message : e)));
      setInterval(follow, 300);
      addEventListener('pagehide', save);
    },
  };
  globalThis.SplineLabExercises = api;
})();
