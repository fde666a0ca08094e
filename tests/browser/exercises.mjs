// Exercises in the browser (web/site/exercise-page.js, a11y-exercise.js,
// embed-bridge.js): solved by mouse on three pages, by keyboard alone through
// the accessible mirror with the result spoken, reported to a host page on
// another origin, kept across a reload (variant, scene, checks) and started
// over; a locked point holds against a drag, the mirror and the points
// table; bad links, files and ids give a notice while the demo runs on; the
// exercise list links every shipped exercise. The exercises solved here are
// the test's own (fixtures/exercises/), so the expected values are known.
//   node tests/browser/exercises.mjs --site build/wasm/site [--out DIR]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  launchBrowser, serveSite, watchPage, waitFrames, runTests, option, openPage, getState, getHandles,
} from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(option('--site', 'build/wasm/site'));
const out = path.resolve(option('--out', 'build/screenshots/exercises'));
fs.mkdirSync(out, { recursive: true });
const fixture = (id) => JSON.parse(fs.readFileSync(path.join(here, 'fixtures', 'exercises', `${id}.json`), 'utf8'));

const server = await serveSite(site);
const hostA = await serveSite(path.join(here, 'host'));
const browser = await launchBrowser();

const exerciseOf = (page) => page.evaluate(() => globalThis.SplineLabExercises.current());
const notice = (page) => page.evaluate(() => globalThis.splinelabPage.notice());
const fragment = (page, doc) => page.evaluate((t) => SplineLabUrlState.encode(t), JSON.stringify(doc));

// Opens `url` and waits until the page has handled its exercise route.
async function openExercisePage(url, contextOptions) {
  const opened = await openPage(browser, url, contextOptions);
  await opened.page.evaluate(() => globalThis.SplineLabExercises.ready);
  await waitFrames(opened.page, 2);
  return opened;
}

// The page's link to `doc` in a #x= fragment (encoded in a page of the site).
async function linkTo(doc, query = '') {
  const { page, context } = await openPage(browser, `${server.url}${doc.demo}.html`);
  const hash = await fragment(page, doc);
  await context.close();
  return `${server.url}${doc.demo}.html${query}#x=${hash}`;
}

// A fixture opened from its #x= link, checked to be open.
async function openFixture(id) {
  const doc = fixture(id);
  const opened = await openExercisePage(await linkTo(doc));
  assert.equal((await exerciseOf(opened.page))?.id, doc.id, await notice(opened.page));
  return { doc, ...opened };
}

// Screen position of a world point, from the mirror's points (world) and the
// module's handles (canvas pixels) of the same role: the 2D views are axis-aligned.
async function screenOf(frame, world) {
  const model = JSON.parse(await frame.evaluate(() => globalThis.splinelabPage.module.ccall('splinelab_a11y', 'string', [], [])));
  const handles = await getHandles(frame);
  const pts = model.points.filter((p) => p.role === model.points[0].role).map((p) => ({ w: [p.x, p.y], s: handles[p.index] }));
  const axis = (k) => {
    const [a, b] = [...pts].sort((p, q) => p.w[k] - q.w[k]).filter((p, i, all) => i === 0 || i === all.length - 1);
    const scale = (b.s[k] - a.s[k]) / (b.w[k] - a.w[k]);
    return (v) => a.s[k] + (v - a.w[k]) * scale;
  };
  return [axis(0)(world[0]), axis(1)(world[1])];
}

// Drags handle `index` of the demo in `frame` (a page, or an iframe of `page`) by (dx, dy) CSS pixels.
async function dragBy(frame, page, index, dx, dy) {
  const box = await frame.locator('#canvas').boundingBox();  // in the top page's pixels
  const [hx, hy] = (await getHandles(frame))[index];
  await page.mouse.move(box.x + hx, box.y + hy);
  await waitFrames(frame, 1);
  await page.mouse.down();
  await waitFrames(frame, 2);
  for (let k = 1; k <= 6; ++k) {
    await page.mouse.move(box.x + hx + (dx * k) / 6, box.y + hy + (dy * k) / 6);
    await waitFrames(frame, 1);
  }
  await page.mouse.up();
  await waitFrames(frame, 3);
}

// Drags point `index` of the state to `target` (world), correcting once for rounding.
async function dragPointTo(frame, index, target, page = frame) {
  for (let pass = 0; pass < 2; ++pass) {
    const from = (await getHandles(frame))[index];
    const to = await screenOf(frame, target);
    if (Math.hypot(to[0] - from[0], to[1] - from[1]) < 0.5) return;
    await dragBy(frame, page, index, to[0] - from[0], to[1] - from[1]);
  }
}

const near = (a, b, eps) => Math.hypot(a[0] - b[0], a[1] - b[1]) <= eps;
// The mirror's exercise part (text), for messages.
const mirrorText = (frame) => frame.evaluate(() => document.getElementById('a11y-exercise').textContent);

const tests = [];

// ---- solved by mouse on three pages
const byMouse = [
  ['w1-bezier-tangent', 1, [1, 1.5]],
  ['w1-bspline-hull', 2, [0, 0]],
  ['w1-hermite-through', 1, [0, -1]],
];
for (const [id, index, target] of byMouse) {
  const doc = fixture(id);
  tests.push([`${doc.demo}: the exercise is solved by mouse, and Check passes it with the score in the mirror`, async () => {
    const { page, context, problems } = await openFixture(id);
    assert.equal((await exerciseOf(page)).checked, false);
    assert.deepEqual((await getState(page)).points, doc.start.points, 'the exercise did not load its start');
    // A check of the start fails.
    assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.command({ action: 'check' })), '');
    await waitFrames(page, 2);
    assert.equal((await exerciseOf(page)).passed, false, 'the start passed');
    await dragPointTo(page, index, target);
    const moved = (await getState(page)).points[index];
    assert.ok(near(moved, target, 0.06), `the drag left the point at ${moved}, not at ${target}`);
    // Check by the canvas panel's key, then the result is in the mirror.
    await page.locator('#canvas').focus();
    await page.keyboard.type('!');
    await page.waitForFunction(() => (globalThis.SplineLabExercises.current() || {}).attempt === 2, null, { timeout: 10000 });
    const ex = await exerciseOf(page);
    assert.equal(ex.passed, true, `not passed: ${JSON.stringify(ex.goals)}`);
    assert.equal(ex.score, ex.max);
    await page.waitForFunction((max) => document.getElementById('a11y-exercise-status').textContent.includes(`Score ${max} of ${max}`),
      ex.max, { timeout: 5000 }).catch(async () => { throw new Error(`no score in the mirror: ${await mirrorText(page)}`); });
    assert.equal(await page.locator(`#a11y-exercise-goals li[data-pass="true"]`).count(), doc.goals.length);
    await page.screenshot({ path: path.join(out, `${doc.demo}-solved.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

// ---- by keyboard alone, through the mirror
tests.push(['bezier: solved by keyboard alone through the mirror, the result spoken in the live region', async () => {
  const { doc, page, context, problems } = await openFixture('w1-bezier-keyboard');
  const focused = () => page.evaluate(() => document.activeElement.id);
  const tabTo = async (id, key = 'Tab') => {
    for (let i = 0; i < 120; ++i) {
      await page.keyboard.press(key);
      if ((await focused()) === id) return;
    }
    throw new Error(`${id} not reached by ${key}`);
  };
  await page.evaluate(() => { const h = document.querySelector('header'); h.tabIndex = -1; h.focus(); h.removeAttribute('tabindex'); });
  await tabTo('canvas');
  // The points table, a grid of one Tab stop: P1 to (1, 1.5), its cells
  // reached with the arrow keys and typed.
  await tabTo('a11y-cell-0-x');
  for (const [axis, value, key] of [['x', '1', 'ArrowDown'], ['y', '1.5', 'ArrowRight']]) {
    await page.keyboard.press(key);
    assert.equal(await focused(), `a11y-cell-1-${axis}`);
    await page.keyboard.press('Control+A');
    await page.keyboard.type(value);
    await page.keyboard.press('Enter');
    // The mirror reads the move back before the next cell (a person is slower than its 250 ms poll).
    await page.waitForFunction(([a, v]) => globalThis.splinelabPage.mirror().points[1][a] === Number(v), [axis, value], { timeout: 5000 });
  }
  const points = (await getState(page)).points;
  assert.ok(near(points[1], [1, 1.5], 1e-9), `P1 is at ${points[1]}`);
  // The question: C(0.5) of the cubic, (P0 + 3 P1 + 3 P2 + P3) / 8 (de Casteljau at 1/2).
  const x = (points[0][0] + 3 * points[1][0] + 3 * points[2][0] + points[3][0]) / 8;
  await tabTo('a11y-exercise-q0', 'Shift+Tab');
  await page.keyboard.type(String(x));
  await page.keyboard.press('Enter');
  await tabTo('a11y-exercise-check');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /Check 1\b.*points/.test(document.getElementById('a11y-live').textContent), null, { timeout: 10000 })
    .catch(async () => { throw new Error(`no result spoken: "${await page.locator('#a11y-live').textContent()}"`); });
  const ex = await exerciseOf(page);
  assert.equal(ex.passed, true, JSON.stringify(ex));
  assert.equal(ex.questions[0].pass, true);
  assert.match(await page.locator('#a11y-exercise-status').textContent(), new RegExp(`Score ${ex.max} of ${ex.max}`));
  await page.screenshot({ path: path.join(out, 'keyboard-solved.png') });
  assert.deepEqual(problems, []);
  await context.close();
}]);

// ---- a host page on another origin
tests.push(['a host page on another origin sets the exercise and seed, receives splinelab:exercise, and get-result answers', async () => {
  const doc = fixture('w1-bezier-tangent');
  const embedUrl = `${server.url}bezier.html?embed=1&origins=${encodeURIComponent(hostA.url.replace(/\/$/, ''))}`;
  const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
  const page = await context.newPage();
  const problems = watchPage(page, 'http://127.0.0.1');
  await page.goto(`${hostA.url}index.html?src=${encodeURIComponent(embedUrl)}`);
  await page.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
  const frame = await (await page.locator('#demo').elementHandle()).contentFrame();
  assert.equal((await page.evaluate(() => window.host.request({ type: 'splinelab:get-result' }))).type, 'splinelab:error');
  for (const bad of [{ type: 'splinelab:set-exercise' }, { type: 'splinelab:set-exercise', exercise: 'x', seed: -1 },
                     { type: 'splinelab:set-exercise', exercise: 42 }, { type: 'splinelab:get-result', extra: 1 }]) {
    const reply = await page.evaluate((m) => window.host.request(m), bad);
    assert.equal(reply.type, 'splinelab:error', JSON.stringify(bad));
  }
  const refused = await page.evaluate(() => window.host.request({ type: 'splinelab:set-exercise', exercise: { format: 'splinelab-exercise' } }, 5000));
  assert.equal(refused.ok, false);
  assert.ok(refused.error.length > 5);
  // Hostile documents as JSON text: refused with a message, nothing opened.
  const text = JSON.stringify(doc);
  const hostile = ['['.repeat(5000) + ']'.repeat(5000), text.replace('"version":1', '"version":1e999'),
    text.replace('"start":', '"padding":"' + 'x'.repeat(300000) + '","start":'), text.replace('[2,-1]', '[NaN,-1]'), '"bezier-end-tangent"'];
  assert.ok(hostile.every((h) => h !== text), 'a hostile case is the valid document');
  for (const h of hostile) {
    const reply = await page.evaluate((t) => window.host.request({ type: 'splinelab:set-exercise', exercise: t }, 5000), h);
    assert.ok(reply.type === 'splinelab:error' || reply.ok === false, `accepted: ${h.slice(0, 60)}`);
    assert.ok(reply.error.length > 5 && reply.error.length < 400, reply.error);
  }
  assert.equal((await page.evaluate(() => window.host.request({ type: 'splinelab:get-result' }))).type, 'splinelab:error', 'a hostile document opened');
  const set = await page.evaluate((d) => window.host.request({ type: 'splinelab:set-exercise', exercise: d, seed: 4711 }, 5000), doc);
  assert.deepEqual(set, { type: 'splinelab:result', id: set.id, ok: true });
  const before = await page.evaluate(() => window.host.request({ type: 'splinelab:get-result' }));
  assert.equal(before.type, 'splinelab:exercise');
  assert.equal(before.exercise, doc.id);
  assert.equal(before.seed, 4711);
  assert.equal(before.checked, false);
  await waitFrames(frame, 2);
  await dragPointTo(frame, 1, [1, 1.5], page);
  await frame.locator('#canvas').focus();
  await page.keyboard.type('!');
  // The event, not the replies to get-result (which carry the request's id).
  const isEvent = "(e) => e && e.type === 'splinelab:exercise' && !('id' in e)";
  await page.waitForFunction(`window.host.events.some(${isEvent})`, null, { timeout: 10000 });
  const event = await page.evaluate(`window.host.events.find(${isEvent})`);
  assert.equal(event.exercise, doc.id);
  assert.equal(event.seed, 4711);
  assert.equal(event.attempt, 1);
  assert.equal(event.passed, true, JSON.stringify(event));
  assert.equal(event.score, event.max);
  assert.deepEqual(event.goals.map((g) => [g.id, g.pass]), [['tangent', true]]);
  assert.equal(typeof event.goals[0].measured, 'number');
  const after = await page.evaluate(() => window.host.request({ type: 'splinelab:get-result' }));
  const { id, ...rest } = after;
  assert.equal(typeof id, 'number');
  assert.deepEqual(rest, event, 'get-result differs from the event');
  await page.screenshot({ path: path.join(out, 'host.png') });
  assert.deepEqual(problems, []);
  await context.close();
}]);

// ---- a reload keeps the variant, the scene and the checks; Start over forgets them
tests.push(['a reload keeps the variant, the scene and the checks; ?seed= picks the variant; Start over starts afresh', async () => {
  const doc = fixture('w1-bezier-vary');
  const link = await linkTo(doc);
  const { page, context, problems } = await openExercisePage(link);
  const first = await exerciseOf(page);
  assert.equal(first.id, doc.id, await notice(page));
  await page.locator('#a11y-cell-1-y').fill('0.25');
  await page.locator('#a11y-cell-1-y').press('Enter');
  await waitFrames(page, 2);
  assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.command({ action: 'check' })), '');
  await waitFrames(page, 2);
  const scene = await getState(page);
  assert.equal(scene.points[1][1], 0.25);
  assert.equal((await exerciseOf(page)).attempt, 1);
  assert.ok((await page.evaluate(() => location.hash)).startsWith('#x='), 'the edit replaced the exercise link');
  await page.reload();
  await waitFrames(page, 3);
  await page.evaluate(() => globalThis.SplineLabExercises.ready);
  const again = await exerciseOf(page);
  assert.equal(again.seed, first.seed, 'the reload drew another variant');
  assert.equal(again.attempt, 1, 'the reload lost the checks');
  assert.deepEqual(await getState(page), scene, 'the reload lost the scene');
  assert.deepEqual(again.goals.map((g) => g.label), first.goals.map((g) => g.label));
  await page.screenshot({ path: path.join(out, 'reloaded.png') });
  // Share gives the exercise (each follower draws a variant), not the student's scene.
  await page.locator('#share-button').click();
  await page.waitForFunction(() => document.getElementById('share-link').value.length > 0);
  const shared = new URL(await page.locator('#share-link').inputValue());
  assert.ok(shared.hash.startsWith('#x=') && !shared.searchParams.has('seed'), `shared ${shared.href.slice(0, 80)}`);
  await page.locator('#share-close').click();
  // Start over: the start scene and no checks, on a new variant.
  assert.ok(await page.locator('#exercise-start-over').isVisible(), 'no visible Start over');
  await page.locator('#exercise-start-over').click();
  await page.waitForFunction(() => (globalThis.SplineLabExercises.current() || {}).attempt === 0, null, { timeout: 5000 });
  assert.deepEqual((await getState(page)).points, doc.start.points);
  assert.notEqual((await exerciseOf(page)).seed, first.seed, 'Start over kept the variant');
  assert.deepEqual(problems, []);
  await context.close();
  // A seed in the link is the variant's; the same seed gives the same variant.
  const seeded = await openExercisePage(link.replace('#', '?seed=12345#'));
  assert.equal((await exerciseOf(seeded.page)).seed, 12345);
  const label = (await exerciseOf(seeded.page)).goals[0].label;
  await seeded.context.close();
  const same = await openExercisePage(link.replace('#', '?seed=12345#'));
  assert.equal((await exerciseOf(same.page)).goals[0].label, label);
  await same.context.close();
}]);

tests.push(['?exercise=ID fetches exercises/ID.json beside the page; an unknown id gives a notice', async () => {
  const doc = fixture('w1-bezier-vary');
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  await context.route('**/exercises/w1-bezier-vary.json', (route) => route.fulfill({ contentType: 'application/json', body: JSON.stringify(doc) }));
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  await page.goto(`${server.url}bezier.html?exercise=w1-bezier-vary&seed=3`);
  await waitFrames(page, 3);
  assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.ready), '');
  const ex = await exerciseOf(page);
  assert.equal(ex.id, doc.id);
  assert.equal(ex.seed, 3);
  // An exercise of another demo goes on to its page.
  await page.goto(`${server.url}bspline.html?exercise=w1-bezier-vary`);
  await page.waitForURL((u) => u.pathname.endsWith('/bezier.html'), { timeout: 10000 });
  await waitFrames(page, 3);
  await page.evaluate(() => globalThis.SplineLabExercises.ready);
  assert.equal((await exerciseOf(page)).id, doc.id);
  assert.deepEqual(problems, []);
  await context.close();
  const missing = await openExercisePage(`${server.url}bezier.html?exercise=no-such-exercise`);
  assert.match(await notice(missing.page), /no-such-exercise/);
  assert.equal(await exerciseOf(missing.page), null);
  await missing.context.close();
}]);

// ---- the inline route of a launch page (a SCORM package's): the document in
// the page, a page script that keeps no progress of its own
tests.push(['an exercise inline in the page opens with its data-seed, and persist false keeps nothing in localStorage', async () => {
  const doc = fixture('w1-bezier-vary');
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  await context.route('**/bezier.html', async (route) => {
    const page = await (await route.fetch()).text();
    const inline = `<script type="application/json" id="splinelab-exercise" data-seed="learner-7">${JSON.stringify(doc)}</script>\n`;
    const script = '<script src="exercise-page.js" defer></script>';
    assert.ok(page.includes(script));
    await route.fulfill({ contentType: 'text/html', body: page.replace(script, `${inline}${script}\n<script src="persist-off.js" defer></script>`) });
  });
  // A launch page's own script, after exercise-page.js and before the demo starts.
  await context.route('**/persist-off.js', (route) => route.fulfill({ contentType: 'text/javascript', body: 'SplineLabExercises.persist = false;' }));
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  await page.goto(`${server.url}bezier.html`);
  await waitFrames(page, 3);
  assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.ready), '');
  const ex = await exerciseOf(page);
  assert.equal(ex.id, doc.id);
  const again = await page.evaluate(async (d) => {
    await globalThis.SplineLabExercises.open(d, 'learner-7');
    return globalThis.SplineLabExercises.current().seed;
  }, doc);
  assert.equal(again, ex.seed, 'the text seed gave another variant');
  assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.command({ action: 'check' })), '');
  await waitFrames(page, 2);
  const progress = await page.evaluate(() => globalThis.SplineLabExercises.progress());
  assert.equal(progress.exercise, doc.id);
  assert.equal(progress.attempt, 1);
  assert.equal(await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('splinelab:exercise:')).length), 0);
  // resume() restores a progress, as an LMS's suspend_data gives it back.
  assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.command({ action: 'reset' })), '');
  assert.equal(await page.evaluate((p) => globalThis.SplineLabExercises.resume(p), progress), '');
  assert.equal((await exerciseOf(page)).attempt, 1);
  assert.deepEqual(problems, []);
  await context.close();
}]);

// ---- locks
tests.push(['a locked point cannot be moved by a drag, the mirror or the points table', async () => {
  const { doc, page, context, problems } = await openFixture('w1-bezier-tangent');
  const start = await getState(page);
  await dragBy(page, page, 0, 60, -40);
  assert.deepEqual((await getState(page)).points[0], start.points[0], 'the drag moved the locked P0');
  assert.ok((await notice(page)).length > 5, 'no notice for the locked point');
  await page.locator('#a11y-point-0').focus();
  await page.keyboard.press('ArrowRight');
  await waitFrames(page, 3);
  assert.deepEqual((await getState(page)).points[0], start.points[0], 'the arrow key moved the locked P0');
  await page.locator('#a11y-cell-0-x').fill('2');
  await page.locator('#a11y-cell-0-x').press('Enter');
  await waitFrames(page, 3);
  assert.deepEqual((await getState(page)).points[0], start.points[0], 'the points table moved the locked P0');
  // The free point still moves.
  await page.locator('#a11y-point-1').focus();
  await page.keyboard.press('ArrowRight');
  await page.waitForFunction((x) => globalThis.splinelabPage.getState().points[1][0] !== x, start.points[1][0], { timeout: 5000 });
  assert.deepEqual(problems, []);
  await context.close();
}]);

// ---- bad links and files
tests.push(['a bad #x= fragment, document or file gives a notice and the demo runs on', async () => {
  const fresh = await openPage(browser, `${server.url}bezier.html`);
  const defaults = await getState(fresh.page);
  const encoded = await fragment(fresh.page, fixture('w1-bezier-tangent'));
  const invalid = await fragment(fresh.page, { format: 'splinelab-exercise', version: 1, id: 'broken', demo: 'bezier' });
  await fresh.context.close();
  const cases = { garbled: '1z.@@@@not-base64@@@@', truncated: encoded.slice(0, Math.floor(encoded.length / 2)), unknown: '9q.' + encoded.slice(3), invalid };
  for (const [name, value] of Object.entries(cases)) {
    const { page, context, problems } = await openExercisePage(`${server.url}bezier.html#x=${value}`);
    assert.ok((await notice(page)).length > 10, `${name}: no notice`);
    assert.ok(await page.locator('#status').isHidden(), `${name}: the page shows an error instead of the demo`);
    assert.equal(await exerciseOf(page), null, `${name}: an exercise is open`);
    assert.deepEqual(await getState(page), defaults, `${name}: not the default scene`);
    if (name === 'garbled') await page.screenshot({ path: path.join(out, 'bad-fragment.png') });
    await waitFrames(page, 3);
    assert.deepEqual(problems, [], name);
    await context.close();
  }
  // "Open exercise…" with a file that is no exercise: a notice, the scene kept.
  const { page, context, problems } = await openExercisePage(`${server.url}bezier.html`);
  await page.locator('#share-button').click();
  const chooser = page.waitForEvent('filechooser');
  await page.locator('#share-open-exercise').click();
  await (await chooser).setFiles({ name: 'x.json', mimeType: 'application/json', buffer: Buffer.from('{"format": "splinelab-exercise", "version": 7}') });
  await page.waitForFunction(() => globalThis.splinelabPage.notice().length > 10, null, { timeout: 10000 });
  assert.deepEqual(await getState(page), defaults);
  assert.equal(await exerciseOf(page), null);
  await waitFrames(page, 3);
  assert.deepEqual(problems, []);
  await context.close();
}]);

// ---- the list of shipped exercises
tests.push(['exercises.html lists every shipped exercise with a link and an embed snippet; the gallery links to it', async () => {
  const dir = path.join(site, 'exercises');
  const ids = fs.existsSync(dir) ? fs.readdirSync(dir).filter((f) => f.endsWith('.json') && f !== 'sets.json').map((f) => f.slice(0, -5)).sort() : [];
  const context = await browser.newContext();
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  assert.match(fs.readFileSync(path.join(site, 'index.html'), 'utf8'), /<a href="exercises.html"[ >]/, 'the gallery does not link to exercises.html');
  await page.goto(server.url + 'exercises.html');
  const links = await page.locator('.exercise-list li > a').evaluateAll((as) => as.map((a) => a.getAttribute('href')));
  assert.deepEqual(links.map((h) => new URLSearchParams(h.split('?')[1]).get('exercise')).sort(), ids);
  for (const box of await page.locator('.exercise-list textarea').all()) {
    assert.match(await box.inputValue(), new RegExp(`^<iframe src="${server.url.replace(/[./]/g, '\\$&')}[a-z-]+\\.html\\?embed=1&amp;exercise=[a-z0-9-]+"`));
  }
  await page.screenshot({ path: path.join(out, 'exercises-list.png'), fullPage: true });
  assert.deepEqual(problems, []);
  // The first shipped exercise opens on its page without a notice.
  if (links.length) {
    const { page: demo, context: c2, problems: p2 } = await openExercisePage(new URL(links[0], server.url).href);
    assert.equal(await demo.evaluate(() => globalThis.SplineLabExercises.ready), '');
    assert.ok(await exerciseOf(demo), `${links[0]} opened no exercise: ${await notice(demo)}`);
    await demo.screenshot({ path: path.join(out, 'shipped.png') });
    assert.deepEqual(p2, []);
    await c2.close();
  }
  await context.close();
}]);

const ok = await runTests(tests);
await browser.close();
await Promise.all([server.close(), hostA.close()]);
process.exit(ok ? 0 : 1);
