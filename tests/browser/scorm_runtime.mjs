// Unit tests of the SCORM 1.2 run-time of the launch pages
// (web/site/scorm-runtime.js) under node, without a browser: the API
// discovery walk, the learner-id seed against the core's values, suspend_data
// within 4,096 characters, the score fields, and whole sessions against the
// LMS side of the npm package scorm-again, each page a realm of its own as a
// frame is. The browser test (scorm.mjs) runs the real package in chromium.
//   node tests/browser/scorm_runtime.mjs
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import vm from 'node:vm';
import zlib from 'node:zlib';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { runTests } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const source = (rel) => fs.readFileSync(path.join(here, '../..', rel), 'utf8');
const runtimeCode = source('web/site/scorm-runtime.js');
const urlStateCode = source('web/site/url-state.js');
const scormAgainCode = fs.readFileSync(createRequire(import.meta.url).resolve('scorm-again/scorm12'), 'utf8');

vm.runInThisContext(runtimeCode);  // no document: only the pieces, as globalThis.SplineLabScorm
const { findApi, seedFromText, packProgress, unpackProgress, scoreFields, timespan } = globalThis.SplineLabScorm;
// The page's form of suspend_data, base64url of deflate-raw, by node's zlib.
const encode = async (text) => '1z.' + zlib.deflateRawSync(Buffer.from(text)).toString('base64url');
const decode = async (text) => zlib.inflateRawSync(Buffer.from(text.slice(3), 'base64url')).toString();
// The page writes 1j. (plain base64url) where its browser has no deflate-raw stream (node 18).
const decodeEither = (text) => (text.startsWith('1j.') ? Buffer.from(text.slice(3), 'base64url').toString() : decode(text));
const plain = (value) => JSON.parse(JSON.stringify(value));  // across realms, for deepEqual

// Bytes that deflate cannot shrink, as base64 text.
function noise(bytes, seed) {
  const out = Buffer.alloc(bytes);
  let x = seed >>> 0;
  for (let i = 0; i < bytes; ++i) { x = (Math.imul(x, 1664525) + 1013904223) >>> 0; out[i] = x >>> 24; }
  return out.toString('base64');
}

// A chain of windows: chain(3) is a frame 3 levels below the window with the API.
function chain(levels, api = { LMSInitialize() {} }) {
  let win = { API: api };
  win.parent = win;
  for (let i = 0; i < levels; ++i) win = { parent: win };
  return win;
}

// ---- a launch page and its LMS, each a realm (as a frame and its parent are)
function lmsWindow(cmi) {
  const lms = vm.createContext({ console });
  lms.window = lms;
  lms.parent = lms;
  vm.runInContext(scormAgainCode, lms);
  lms.API = vm.runInContext('new Scorm12API({ logLevel: 4 })', lms);
  // JSON of the LMS's own realm: scorm-again tells objects by their constructor.
  if (cmi) lms.API.loadFromJSON(vm.runInContext('JSON.parse', lms)(JSON.stringify(cmi)));
  lms.calls = [];
  for (const name of ['LMSInitialize', 'LMSCommit', 'LMSFinish']) lms.API.on(name, () => lms.calls.push(name));
  return lms;
}
const lmsData = (lms) => plain(lms.API.renderCMIToJSONObject().cmi);

// The page side of the exercise API (web/site/exercise-page.js), as the
// run-time sees it: install() is the demo starting, which opens the page's
// exercise block on the seed a page script set (else a random one).
function fakeExercises() {
  const listeners = [];
  let started;
  const ex = {
    opened: [], resumed: [], persist: true, seed: null, ready: new Promise((r) => { started = r; }),
    state: { version: 1, demo: 'bezier', points: [[0, 0], [2, -1], [4, 1], [6, 0]] },
    attempt: 0, checked: false, passed: false, answers: { 'joint-1': 2 },
    install() { ex.open('{"id": "ex-1"}', ex.seed === null ? '12345' : ex.seed).then(started); },
    open(text, seed) { ex.opened.push({ id: JSON.parse(text).id, seed }); return Promise.resolve(''); },
    result: () => ({ exercise: 'ex-1', attempt: ex.attempt, score: ex.passed ? 4 : 1, max: 4, passed: ex.passed, checked: ex.checked }),
    progress: () => ({ exercise: 'ex-1', seed: Number(ex.opened.at(-1).seed), attempt: ex.attempt, failed: ex.attempt - (ex.passed ? 1 : 0),
      hints: 0, answers: ex.answers, state: ex.state }),
    resume(progress) {
      ex.resumed.push(plain(progress));
      ex.attempt = progress.attempt;
      if (progress.state) ex.state = progress.state;
      return '';
    },
    onResult: (fn) => listeners.push(fn),
    check(pass) { ++ex.attempt; ex.checked = true; ex.passed = pass; listeners.forEach((fn) => fn(ex.result())); },
  };
  return ex;
}

function launchPage(exercises, parent) {
  const listeners = {}, intervals = [], errors = [];
  const page = vm.createContext({
    TextEncoder, TextDecoder, CompressionStream, DecompressionStream, Blob, btoa, atob,
    console: { ...console, error: (...a) => errors.push(a.join(' ')), warn: (...a) => errors.push('warning: ' + a.join(' ')) },
    document: { visibilityState: 'visible', getElementById: (id) => (id === 'splinelab-exercise' ? { textContent: '{"id": "ex-1"}' } : null) },
    addEventListener: (type, fn) => (listeners[type] ||= []).push(fn),
    setInterval: (fn) => intervals.push(fn),
    SplineLabExercises: exercises,
  });
  page.window = page;
  page.parent = parent || page;
  vm.runInContext(urlStateCode, page);
  vm.runInContext(runtimeCode, page);
  exercises.install();
  return {
    errors,
    leave: () => ['pagehide', 'unload'].forEach((type) => (listeners[type] || []).forEach((fn) => fn())),
    tick: () => intervals.forEach((fn) => fn()),
  };
}

// The run-time is asynchronous (deflate streams): waits for a condition, bounded.
async function until(condition, what) {
  for (let i = 0; i < 2000; ++i) {
    if (condition()) return;
    await new Promise((r) => setTimeout(r, 5));
  }
  throw new Error(`never happened: ${what}`);
}

const STUDENT = 'student-42';
const tests = [
  ['seedFromText gives the core\'s seed_from_text values (FNV-1a 64, masked to 53 bits)', () => {
    // Printed by a C++ program against core/exercise/seeded_random.cpp, and
    // equal to a Python FNV-1a written from the FNV reference.
    assert.equal(seedFromText(STUDENT), 5705494848953105);
    assert.equal(seedFromText(''), 5239054864098085);
    assert.equal(seedFromText('é-ü 学生'), 4733272086216417);  // UTF-8 bytes, not UTF-16 units
    assert.ok(Number.isSafeInteger(seedFromText('x'.repeat(1000))));
  }],
  ['findApi walks up to 7 parents, past a frame it may not read, then the opener', () => {
    const api = { LMSInitialize() {} };
    assert.equal(findApi(chain(0, api)), api, 'the window itself');
    assert.equal(findApi(chain(7, api)), api, '7 parents up');
    assert.equal(findApi(chain(8, api)), null, '8 parents up is beyond the walk');
    assert.equal(findApi(chain(2, { LMSInitialize: 'no' })), null, 'an API without LMSInitialize');
    const foreign = { parent: chain(0, api) };
    Object.defineProperty(foreign, 'API', { get() { throw new Error('SecurityError'); } });
    assert.equal(findApi({ parent: foreign }), api, 'past a frame of another origin');
    const popup = { opener: chain(3, api) };
    popup.parent = popup;
    assert.equal(findApi(popup), api, 'through the opener');
    const alone = {};
    alone.parent = alone;
    assert.equal(findApi(alone), null);
  }],
  ['packProgress keeps a lecture scene; what does not fit 4,096 characters goes: the report, the scene, the answers', async () => {
    const core = { exercise: 'ex-1', seed: 5, attempt: 2, failed: 1, hints: 1 };
    const small = { ...core, answers: { q: 1 }, report: { score: 1, max: 2 }, state: { version: 1, points: [[0, 0], [1, 2]] } };
    const text = await packProgress(small, encode);
    assert.ok(text.length <= 4096);
    assert.deepEqual(await unpackProgress(text, decode), small);

    const longReport = { ...small, report: { feedback: noise(4000, 1) } };
    assert.deepEqual(await unpackProgress(await packProgress(longReport, encode), decode), { ...core, answers: small.answers, state: small.state });
    const big = { ...longReport, state: { version: 1, blob: noise(4000, 2) } };
    assert.deepEqual(await unpackProgress(await packProgress(big, encode), decode), { ...core, answers: small.answers });
    const huge = { ...big, answers: { q: noise(4000, 3) } };
    const least = await packProgress(huge, encode);
    assert.ok(least.length <= 4096);
    assert.deepEqual(await unpackProgress(least, decode), core);
    assert.equal(await packProgress({ ...huge, exercise: noise(4000, 4) }, encode), '', 'nothing fits: nothing is written');
  }],
  ['unpackProgress gives null for no data, damaged data and data that is no object', async () => {
    assert.equal(await unpackProgress('', decode), null);
    assert.equal(await unpackProgress('1z.@@@', decode), null);
    assert.equal(await unpackProgress(await encode('[1, 2]'), decode), null);
    assert.equal(await unpackProgress(await encode('not json'), decode), null);
  }],
  ['scoreFields reports a percentage with the status; timespan is CMITimespan', () => {
    assert.deepEqual(scoreFields({ score: 3, max: 4, passed: false }), {
      'cmi.core.score.raw': '75', 'cmi.core.score.min': '0', 'cmi.core.score.max': '100', 'cmi.core.lesson_status': 'failed' });
    assert.equal(scoreFields({ score: 2, max: 3, passed: true })['cmi.core.score.raw'], '66.67');
    assert.equal(scoreFields({ score: 0, max: 0, passed: true })['cmi.core.score.raw'], '100');
    assert.equal(timespan(3723456), '01:02:03.45');
  }],
  ['under scorm-again: the learner\'s variant, the score and status after each Check, suspend_data, LMSFinish; a second launch resumes', async () => {
    const lms = lmsWindow({ core: { student_id: STUDENT, student_name: 'Learner, Test' } });
    const ex = fakeExercises();
    const page = launchPage(ex, { parent: lms });  // the SCO in a frame inside the LMS's frame
    await until(() => ex.opened.length === 1, 'the exercise opened');
    assert.deepEqual(ex.opened, [{ id: 'ex-1', seed: '5705494848953105' }]);
    assert.equal(ex.persist, false, 'localStorage is used under an LMS');
    assert.equal(ex.resumed.length, 0, 'a first launch resumed');
    await until(() => lmsData(lms).core.lesson_status === 'incomplete', 'the status "incomplete" before a Check');

    ex.state = { ...ex.state, points: [[0, 0], [1, 1], [4, 1], [6, 0]] };
    ex.check(false);
    await until(() => lmsData(lms).core.lesson_status === 'failed', 'a failed check recorded');
    assert.deepEqual(lmsData(lms).core.score, { raw: '25', min: '0', max: '100' });
    ex.state = { ...ex.state, points: [[0, 0], [1, 2], [4, 1], [6, 0]] };
    ex.check(true);
    await until(() => lmsData(lms).core.lesson_status === 'passed', 'a passed check recorded');
    assert.deepEqual(lmsData(lms).core.score, { raw: '100', min: '0', max: '100' });
    const saved = lmsData(lms).suspend_data;
    assert.ok(saved.length > 0 && saved.length <= 4096, `suspend_data of ${saved.length} characters`);
    assert.deepEqual(await unpackProgress(saved, decodeEither), plain(ex.progress()));

    ex.state = { ...ex.state, points: [[0, 0], [1, 2], [4, 2], [6, 0]] };  // moved, not checked
    page.tick();
    await until(() => lmsData(lms).suspend_data !== saved, 'an unchecked edit saved');
    assert.equal(lmsData(lms).core.lesson_status, 'passed', 'an edit without Check changed the status');
    page.leave();
    await until(() => lms.calls.includes('LMSFinish'), 'LMSFinish');
    const first = lmsData(lms);
    assert.equal(first.core.exit, 'suspend');
    assert.match(first.core.session_time, /^\d{2,4}:\d\d:\d\d(\.\d\d?)?$/);
    assert.deepEqual(page.errors, []);

    // The LMS's next launch for this learner: entry "resume" with the data kept.
    const again = lmsWindow({ core: { student_id: STUDENT, entry: 'resume', lesson_status: first.core.lesson_status, score: first.core.score },
      suspend_data: first.suspend_data });
    const ex2 = fakeExercises();
    const page2 = launchPage(ex2, again);
    await until(() => ex2.resumed.length === 1, 'the progress resumed');
    assert.deepEqual(ex2.opened, [{ id: 'ex-1', seed: '5705494848953105' }]);
    assert.equal(ex2.resumed[0].attempt, 2);
    assert.deepEqual(ex2.resumed[0].state.points, [[0, 0], [1, 2], [4, 2], [6, 0]]);
    assert.equal(lmsData(again).core.lesson_status, 'passed', 'a resumed launch lost the status');
    assert.deepEqual(page2.errors, []);
  }],
  ['damaged suspend_data starts afresh with the learner\'s variant', async () => {
    const lms = lmsWindow({ core: { student_id: STUDENT, entry: 'resume' }, suspend_data: '1z.garbage' });
    const ex = fakeExercises();
    const page = launchPage(ex, lms);
    await until(() => ex.opened.length === 1, 'the exercise opened');
    assert.deepEqual(ex.opened, [{ id: 'ex-1', seed: '5705494848953105' }]);
    assert.equal(ex.resumed.length, 0);
    assert.deepEqual(page.errors, []);
  }],
  ['a progress saved on another variant ("New variant") reopens that variant, then resumes', async () => {
    const progress = { exercise: 'ex-1', seed: 99, attempt: 3, failed: 3, hints: 1, answers: {}, state: { version: 1, demo: 'bezier', points: [[1, 1]] } };
    const lms = lmsWindow({ core: { student_id: STUDENT, entry: 'resume' }, suspend_data: await encode(JSON.stringify(progress)) });
    const ex = fakeExercises();
    const page = launchPage(ex, lms);
    await until(() => ex.resumed.length === 1, 'the progress resumed');
    assert.deepEqual(ex.opened, [{ id: 'ex-1', seed: '5705494848953105' }, { id: 'ex-1', seed: '99' }]);
    assert.deepEqual(ex.resumed, [progress]);
    assert.deepEqual(page.errors, []);
  }],
  ['a progress saved without its scene resumes on the start scene', async () => {
    const progress = { exercise: 'ex-1', seed: 5705494848953105, attempt: 4, failed: 4, hints: 0 };
    const lms = lmsWindow({ core: { student_id: STUDENT, entry: 'resume' }, suspend_data: await encode(JSON.stringify(progress)) });
    const ex = fakeExercises();
    const startScene = ex.state;
    const page = launchPage(ex, lms);
    await until(() => ex.resumed.length === 1, 'the progress resumed');
    assert.equal(ex.opened.length, 1);
    assert.deepEqual(ex.resumed, [{ ...progress, state: startScene }]);
    assert.deepEqual(page.errors, []);
  }],
  ['without an LMS: nothing but the page itself (its own seed and localStorage), no error', async () => {
    const ex = fakeExercises();
    const page = launchPage(ex, null);
    await until(() => ex.opened.length === 1, 'the exercise opened');
    assert.deepEqual(ex.opened, [{ id: 'ex-1', seed: '12345' }]);
    assert.equal(ex.persist, true);
    ex.check(true);
    page.tick();
    page.leave();
    assert.deepEqual(page.errors, []);
  }],
  ['an LMS that refuses LMSInitialize leaves a plain page', async () => {
    const ex = fakeExercises();
    const api = { LMSInitialize: () => 'false', LMSGetLastError: () => '101' };
    const parent = { API: api };
    parent.parent = parent;
    const page = launchPage(ex, parent);
    await until(() => ex.opened.length === 1, 'the exercise opened');
    assert.equal(ex.persist, true);
    assert.deepEqual(page.errors, ['warning: the LMS did not start the session: error 101']);
  }],
];

process.exit((await runTests(tests)) ? 0 : 1);
