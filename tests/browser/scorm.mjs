// The SCORM 1.2 packages (scripts/make_scorm.mjs) in a test LMS built on the
// npm package scorm-again (host/scorm-lms.html), the LMS page and the unzipped
// package served from one origin, as an LMS serves them. A test set
// (fixtures/scorm) is packed from this site's offline copies; its first
// exercise is solved and checked, the LMS must record the score, the status
// and suspend_data (at most 4,096 characters), and a second launch with the
// kept data must resume the scene and the attempts. Each shipped package is
// checked for its manifest, and its launch pages open alone without an error.
//   node tests/browser/scorm.mjs --site build/wasm/site [--exercises exercises]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import crypto from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath } from 'node:url';
import { launchBrowser, serveSite, watchPage, waitFrames, runTests, option, getState } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.join(here, '../..');
const site = path.resolve(option('--site', 'build/wasm/site'));
const require = createRequire(import.meta.url);
const { unzipSync, strFromU8 } = require('fflate');
const STUDENT = 'student-42';
const STUDENT_SEED = 5705494848953105;  // the core's seed_from_text("student-42") (scorm_runtime.mjs)

// ---- one origin: the test LMS, scorm-again's browser build, and package/
const root = fs.mkdtempSync(path.join(os.tmpdir(), 'splinelab-scorm-'));
for (const f of ['scorm-lms.html', 'scorm-lms.js']) fs.copyFileSync(path.join(here, 'host', f), path.join(root, f));
fs.copyFileSync(require.resolve('scorm-again/scorm12'), path.join(root, 'scorm12.js'));
execFileSync(process.execPath, [path.join(repo, 'scripts/make_scorm.mjs'), '--site', site,
  '--exercises', path.join(here, 'fixtures/scorm'), '--out', path.join(root, 'built')], { stdio: 'inherit' });
const unpack = (zip, dir) => {
  const files = unzipSync(fs.readFileSync(zip));
  for (const [name, bytes] of Object.entries(files)) {
    fs.mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    fs.writeFileSync(path.join(dir, name), bytes);
  }
  return files;
};
unpack(path.join(root, 'built', 'scorm-test.zip'), path.join(root, 'package'));
const fixture = JSON.parse(fs.readFileSync(path.join(here, 'fixtures/scorm/scorm-bezier-tangent.json'), 'utf8'));
const server = await serveSite(root);
const browser = await launchBrowser();

async function newPage() {
  const context = await browser.newContext({ viewport: { width: 1100, height: 800 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  return { page, context, problems: watchPage(page, server.url) };
}
// The exercise API's result, in a frame or a page, once the exercise is open.
const opened = (frame, id) => frame.waitForFunction((want) => {
  const ex = globalThis.SplineLabExercises;
  const r = ex && globalThis.splinelabPage && globalThis.splinelabPage.ready ? ex.result() : null;
  const result = typeof r === 'string' ? JSON.parse(r) : r;
  return result && result.exercise === want ? result : null;
}, id, { timeout: 30000 }).then((h) => h.jsonValue());
async function launch(page, cmi) {
  await page.goto(`${server.url}scorm-lms.html`);
  await page.evaluate(([src, data]) => window.lms.launch(src, data), [`package/${fixture.id}.html`, cmi]);
  const frame = await (await page.waitForSelector('#sco')).contentFrame();
  await frame.waitForURL(/package\//);
  await waitFrames(frame, 3);
  await opened(frame, fixture.id);
  return frame;
}
const lmsData = (page) => page.evaluate(() => window.lms.cmi());
// suspend_data as the page writes it (web/site/url-state.js): 1z. deflate-raw, 1j. plain.
const progressOf = (text) => JSON.parse(text.startsWith('1z.')
  ? zlib.inflateRawSync(Buffer.from(text.slice(3), 'base64url')).toString() : Buffer.from(text.slice(3), 'base64url').toString());

const tests = [];
let kept = null;  // the CMI data of the first launch, for the second
tests.push(['a launch in the LMS: the learner\'s variant, a Check recorded as score, status and suspend_data, LMSFinish on leaving', async () => {
  const { page, context, problems } = await newPage();
  const frame = await launch(page, { core: { student_id: STUDENT, student_name: 'Learner, Test' } });
  await page.waitForFunction(() => window.lms.cmi().core.lesson_status === 'incomplete', null, { timeout: 10000 });
  const start = await getState(frame);
  assert.deepEqual(start.points[1], fixture.start.points[1], 'the exercise did not start at its start scene');
  // The solution's P1 (the lock lets the page's set-state move only P1), then Check.
  const solved = { ...start, points: start.points.map((p, i) => (i === 1 ? fixture.solution.points[1] : p)) };
  assert.equal(await frame.evaluate((s) => globalThis.splinelabPage.setState(s), solved), '');
  // Check through the accessible mirror's button, by keyboard.
  await frame.getByRole('button', { name: 'Check', exact: true }).focus();
  await frame.page().keyboard.press('Enter');
  await page.waitForFunction(() => window.lms.cmi().core.lesson_status === 'passed' && window.lms.cmi().suspend_data, null, { timeout: 15000 });
  const data = await lmsData(page);
  assert.deepEqual(data.core.score, { raw: '100', min: '0', max: '100' });
  assert.ok(data.suspend_data.length <= 4096, `suspend_data of ${data.suspend_data.length} characters`);
  console.log(`     suspend_data after a Check: ${data.suspend_data.length} characters`);
  const progress = progressOf(data.suspend_data);
  assert.equal(progress.exercise, fixture.id);
  assert.equal(progress.seed, STUDENT_SEED, 'the variant is not the learner\'s');
  assert.equal(progress.attempt, 1);
  assert.deepEqual(progress.state.points[1], fixture.solution.points[1], 'suspend_data does not hold the scene');

  await page.evaluate(() => window.lms.leave());
  await page.waitForFunction(() => window.lms.calls.includes('LMSFinish'), null, { timeout: 10000 });
  kept = await lmsData(page);
  assert.equal(kept.core.exit, 'suspend');
  assert.deepEqual(problems, []);
  await context.close();
}]);
tests.push(['a second launch with the kept data resumes the scene and the attempts', async () => {
  assert.ok(kept, 'no first launch');
  const { page, context, problems } = await newPage();
  const frame = await launch(page, {
    core: { student_id: STUDENT, entry: 'resume', lesson_status: kept.core.lesson_status, score: kept.core.score },
    suspend_data: kept.suspend_data,
  });
  await frame.waitForFunction((p) => JSON.stringify(globalThis.splinelabPage.getState().points[1]) === JSON.stringify(p),
    fixture.solution.points[1], { timeout: 10000 });
  const result = await opened(frame, fixture.id);
  assert.equal(result.attempt, 1, 'the attempts were not resumed');
  assert.equal((await lmsData(page)).core.lesson_status, 'passed');
  assert.deepEqual(problems, []);
  await context.close();
}]);

// A launch page alone, as a plain page: no LMS, no error.
async function openAlone(url, id) {
  const { page, context, problems } = await newPage();
  await page.goto(url);
  await waitFrames(page, 3);
  await opened(page, id);
  assert.deepEqual(problems, [], `${url}`);
  await context.close();
}
tests.push(['the launch page opened alone runs the exercise with no error', () =>
  openAlone(`${server.url}package/${fixture.id}.html`, fixture.id)]);

// The shipped packages: one per set of exercises/sets.json, a well-formed
// SCORM 1.2 manifest with an item and a SCO per exercise, each launch page
// carrying its exercise and the run-time its CSP allows; the first opened alone.
const runtimeHash = "'sha256-" + crypto.createHash('sha256').update(fs.readFileSync(path.join(repo, 'web/site/scorm-runtime.js'))).digest('base64') + "'";
const setsFile = path.join(path.resolve(option('--exercises', path.join(repo, 'exercises'))), 'sets.json');
const sets = fs.existsSync(setsFile) ? JSON.parse(fs.readFileSync(setsFile, 'utf8')) : [];
if (!sets.length) tests.push(['shipped packages', () => assert.fail(`${setsFile} lists no exercise set`)]);
for (const set of sets) {
  tests.push([`shipped package ${set.id}: manifest, launch pages, the first opened alone`, async () => {
    const dir = path.join(root, 'shipped', set.id);
    const files = unpack(path.join(site, 'scorm', `${set.id}.zip`), dir);
    const { page, context } = await newPage();
    const manifest = await page.evaluate((text) => {
      const doc = new DOMParser().parseFromString(text, 'application/xml');
      if (doc.querySelector('parsererror')) return { error: doc.querySelector('parsererror').textContent };
      const adlcp = 'http://www.adlnet.org/xsd/adlcp_rootv1p2';
      const items = [...doc.getElementsByTagName('item')].map((i) => i.getAttribute('identifierref'));
      const scos = Object.fromEntries([...doc.getElementsByTagName('resource')]
        .filter((r) => r.getAttributeNS(adlcp, 'scormtype') === 'sco').map((r) => [r.getAttribute('identifier'), r.getAttribute('href')]));
      return { root: doc.documentElement.namespaceURI, version: doc.getElementsByTagName('schemaversion')[0].textContent, items, scos };
    }, strFromU8(files['imsmanifest.xml']));
    await context.close();
    assert.equal(manifest.error, undefined, manifest.error);
    assert.equal(manifest.root, 'http://www.imsproject.org/xsd/imscp_rootv1p1p2');
    assert.equal(manifest.version, '1.2');
    assert.deepEqual(manifest.items.map((ref) => manifest.scos[ref]), set.exercises.map((id) => `${id}.html`));
    for (const id of set.exercises) {
      assert.ok(files[`${id}.html`], `${id}.html is not in the package`);
      const html = strFromU8(files[`${id}.html`]);
      const block = /<script type="application\/json" id="splinelab-exercise">([^<]*)<\/script>/.exec(html);
      assert.ok(block, `${id}.html carries no exercise`);
      assert.equal(JSON.parse(block[1]).id, id);
      const scriptSrc = /http-equiv="Content-Security-Policy" content="[^"]*?(script-src [^;"]*)/.exec(html);
      assert.ok(scriptSrc && scriptSrc[1].includes(runtimeHash), `${id}.html: the CSP does not allow the run-time`);
    }
    await openAlone(`${server.url}shipped/${set.id}/${set.exercises[0]}.html`, set.exercises[0]);
  }]);
}

const ok = await runTests(tests);
await browser.close();
await server.close();
fs.rmSync(root, { recursive: true, force: true });
process.exit(ok ? 0 : 1);
