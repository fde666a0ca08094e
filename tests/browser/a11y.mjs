// Accessibility (WCAG 2.1 AA) in headless chromium, for every demo page in the
// registry (demos.json) and its embed view inside a host page. One page load
// per page and one per embed view carries every check:
//   - axe-core with the WCAG 2.0/2.1 A and AA rules: no violation
//   - keyboard only, from the top of the page, no mouse event: Tab reaches the
//     canvas, then the mirror's points (arrow keys move one, the module's state
//     changes, the live region speaks), a panel control changes through its
//     HTML mirror, and Tab leaves the demo; Shift+Tab and Escape leave the
//     canvas too; every focused element shows a focus indicator
//   - the points table (a grid): a typed coordinate moves the point, a bad one
//     gets the app's notice and leaves the scene as it was (the walk's length
//     and Escape from every group are tests/browser/keyboard_walk.mjs)
//   - prefers-reduced-motion: nothing moves by itself
//   - the page reflows at 320 CSS px wide; at 400% zoom (320 x 200 CSS px at a
//     device pixel ratio of 4) nothing scrolls sideways and a control is
//     reached, seen whole and operated by keyboard
//   - sync (every embed): random edits by mouse, keyboard, mirror and
//     postMessage, then the mirror's names and values equal the module's
//   - an exercise open (the panel's mirror, before and after a check, on a
//     page and in an embed), the exercise list and the gallery: axe clean
//   - every page with a shipped exercise open: axe clean, and Check reached
//     and pressed by keyboard alone, its result announced
//   node tests/browser/a11y.mjs --site build/wasm/site --out /tmp/a11y-shots [--only id,id] [--sync id,id]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import AxeBuilderModule from '@axe-core/playwright';
import { launchBrowser, serveSite, watchPage, waitFrames, runTests, option, readDemos, getState } from './harness.mjs';

const AxeBuilder = AxeBuilderModule.default || AxeBuilderModule;
const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(option('--site', 'build/wasm/site'));
const out = path.resolve(option('--out', 'build/screenshots/a11y'));
const only = option('--only', '');
const demos = readDemos(site).filter((d) => !only || only.split(',').includes(d.id));
// The sync test runs on every embed view unless --sync names a few.
const syncOption = option('--sync', '');
const syncs = (id) => !syncOption || syncOption.split(',').includes(id);
const WCAG = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

const server = await serveSite(site);
const host = await serveSite(path.join(here, 'host'));
const browser = await launchBrowser();
// Every context prefers reduced motion: the demos must start still.
const newContext = (viewport) => browser.newContext({ viewport, deviceScaleFactor: 1, reducedMotion: 'reduce' });

async function axeClean(page, what) {
  const result = await new AxeBuilder({ page }).withTags(WCAG).analyze();
  const found = result.violations.map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.map((n) => n.target.join(' ')).slice(0, 3).join(', ')}`);
  assert.deepEqual(found, [], `${what}: axe found violations`);
}

// What has the focus in `frame` (a Page or a Frame): id, role, whether it sits
// in the demo's stage, and whether a focus indicator is drawn for it.
const focusInfo = (frame) => frame.evaluate(() => {
  const e = document.activeElement;
  if (!e || e === document.body) return { id: '', inStage: false, visible: false };
  const style = getComputedStyle(e);
  const ring = document.getElementById('a11y-ring');
  const outlined = style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) >= 2;
  const slider = e.getAttribute('role') === 'slider';
  const stage = document.getElementById('stage');
  return {
    id: e.id, tag: e.tagName, type: e.type || '', role: e.getAttribute('role') || '',
    inStage: !!stage && stage.contains(e), inControls: !!e.closest('#a11y-controls'),
    visible: outlined || (slider && ring && !ring.hidden) || (e.tagName === 'IFRAME'),
  };
});

// Module truth, straight from the wasm exports (not the page's DOM).
const moduleModel = (frame) => frame.evaluate(() => JSON.parse(globalThis.splinelabPage.module.ccall('splinelab_a11y', 'string', [], [])));

// Tabs (or Shift+Tabs) until `until(info)` holds; every stop must show focus.
async function tabUntil(page, frame, until, what, max = 80, key = 'Tab') {
  for (let i = 0; i < max; ++i) {
    await page.keyboard.press(key);
    const info = await focusInfo(frame);
    if (info.id || info.tag) assert.ok(info.visible, `${what}: no visible focus on ${JSON.stringify(info)}`);
    if (await until(info)) return info;
  }
  throw new Error(`${what}: not reached after ${max} presses of ${key}`);
}

// Changes the focused mirror control with keys only; returns the key used.
async function operateControl(page, info) {
  if (info.type === 'checkbox') await page.keyboard.press('Space');
  else if (info.type === 'radio' || info.type === 'range' || info.tag === 'SELECT') await page.keyboard.press('ArrowRight');
  else if (info.type === 'number') { await page.keyboard.press('ArrowUp'); await page.keyboard.press('Enter'); }
  else if (info.tag === 'BUTTON') await page.keyboard.press('Enter');
  if (info.tag === 'SELECT') await page.keyboard.press('ArrowDown');
}

const controlValues = (model) => JSON.stringify(model.controls.map((c) => [c.name, c.value]));

// The keyboard walk shared by the page and its embed: from a start, through
// the canvas, a point, a control, and out. `frame` is where the demo lives.
async function keyboardWalk(page, frame, what, leftDemo, { controls = true } = {}) {
  await tabUntil(page, frame, (i) => i.id === 'canvas', `${what}: Tab to the canvas`, 12);
  const stateBefore = await getState(frame);
  const point = await tabUntil(page, frame, (i) => i.role === 'slider', `${what}: Tab to a point`, 3);
  const name = (await moduleModel(frame)).points[Number(point.id.slice('a11y-point-'.length))].name;
  // What the module says, each announcement once, as the mirror's poll takes it.
  await frame.evaluate(() => {
    const page = globalThis.splinelabPage;
    const take = page.takeAnnouncement;
    globalThis.moduleSaid = [];
    page.takeAnnouncement = () => { const text = take(); if (text) globalThis.moduleSaid.push(text); return text; };
  });
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  // The core applies the edits one a frame, so on a busy machine the second
  // move may still be on its way when the control below is operated: its
  // words must then come as well as the move's (they used to be replaced by
  // them, before the live region read them).
  await frame.waitForFunction((n) => globalThis.moduleSaid.some((t) => t.includes(`${n} moved to`)), name, { timeout: 10000 })
    .catch(async () => { throw new Error(`${what}: the module did not say that ${name} moved: ${JSON.stringify(await frame.evaluate(() => globalThis.moduleSaid))}`); });
  // The first move may change nothing: a point on a constrained handle (a
  // skinning joint, turned about its base) moved along its bone stays put.
  // The second, across it, does; the state is the module's, read until then.
  await frame.waitForFunction((before) => JSON.stringify(globalThis.splinelabPage.getState()) !== before,
    JSON.stringify(stateBefore), { timeout: 10000 })
    .catch(() => { throw new Error(`${what}: arrow keys on ${point.id} did not change the state`); });
  // The live region speaks them.
  await frame.waitForFunction((n) => document.getElementById('a11y-live').textContent.includes(`${n} moved to`), name, { timeout: 10000 })
    .catch(async () => { throw new Error(`${what}: no announcement in the live region: "${await frame.locator('#a11y-live').textContent()}"`); });
  // A control through its mirror; Play is left alone (reduced motion).
  const usable = (i) => i.inControls && !/play/.test(i.id) && i.tag !== 'BUTTON';
  const hasUsable = await frame.evaluate(() => [...document.querySelectorAll('#a11y-controls input, #a11y-controls select')]
    .some((e) => !e.disabled && !/play/.test(e.id)));
  if (controls && hasUsable) {
    const control = await tabUntil(page, frame, usable, `${what}: Tab to a control`);
    const before = controlValues(await moduleModel(frame));
    // Every text the live region says from now on: a screen reader hears
    // each, so a later announcement (a point's held move) that replaces the
    // region's text does not unsay this one.
    await frame.evaluate(() => {
      const live = document.getElementById('a11y-live');
      globalThis.liveSaid = [];
      new MutationObserver(() => globalThis.liveSaid.push(live.textContent))
        .observe(live, { childList: true, characterData: true, subtree: true });
    });
    await operateControl(page, control);
    await waitFrames(frame, 2);
    const after = await moduleModel(frame);
    assert.notEqual(controlValues(after), before, `${what}: keys on ${control.id} changed no control`);
    // The core announces the change with the control's label ("Degree p set to 4.", "Closed curve on.").
    const declared = after.controls.find((c) => control.id === `a11y-control-${c.name}` || control.id.startsWith(`a11y-control-${c.name}-`));
    assert.ok(declared, `${what}: ${control.id} is no declared control`);
    await frame.waitForFunction((label) => globalThis.liveSaid.some((t) => t.toLowerCase().includes(label)),
                                declared.label.toLowerCase(), { timeout: 10000 })
      .catch(async () => {
        const heard = await frame.evaluate(() => ({ live: globalThis.liveSaid, module: globalThis.moduleSaid }));
        throw new Error(`${what}: no announcement of ${declared.label}: the live region said ${JSON.stringify(heard.live)}, the module ${JSON.stringify(heard.module)}`);
      });
  }
  // The rest of the points table is more of the same: from its last cell
  // (focused by script, not by a mouse), Tab leaves the demo.
  await frame.locator('#a11y-points-table input').last().focus();
  await tabUntil(page, frame, leftDemo, `${what}: Tab out of the demo`, 3);
}

const tests = [];
for (const demo of demos) {
  const url = `${server.url}${demo.id}.html`;
  tests.push([`${demo.id}: axe clean, keyboard only in and out, points table, reduced motion, 320 px reflow`, async () => {
    const context = await newContext({ width: 1000, height: 700 });
    const page = await context.newPage();
    const problems = watchPage(page, server.url);
    await page.goto(url);
    await waitFrames(page, 3);
    await page.waitForSelector('#a11y-points [role=slider]', { state: 'attached' });
    assert.ok(await page.locator('#status').isHidden(), await page.locator('#status').textContent());
    // Reduced motion: no frame changes the scene by itself, nothing plays.
    const still = await getState(page);
    await waitFrames(page, 10);
    assert.deepEqual(await getState(page), still, 'the scene moved by itself');
    assert.ok((await moduleModel(page)).controls.every((c) => c.name !== 'play' || c.value === 0), 'Play is on at start');
    await axeClean(page, demo.id);
    // What the mirror holds, for docs/accessibility.md and for a reader of a failure.
    fs.mkdirSync(out, { recursive: true });
    fs.writeFileSync(path.join(out, `${demo.id}-mirror.json`), JSON.stringify(await moduleModel(page), null, 1));

    // The points table: a typed value moves the point, a bad one is refused.
    // A free point lands on the typed value; a point held by the scene (a
    // joint at the end of a rigid bone) moves as near to it as it can.
    const p0 = (await moduleModel(page)).points[0];
    const wantY = Math.round((p0.y + 0.75) * 100) / 100;
    const cell = page.locator('#a11y-cell-0-y');
    await cell.focus();
    await page.keyboard.press('Control+A');
    await page.keyboard.type(String(wantY));
    await page.keyboard.press('Enter');
    await waitFrames(page, 2);
    // (A 3D demo's handle is a projection: equal to rounding.)
    const moved = (await moduleModel(page)).points[0];
    const exact = Math.abs(moved.y - wantY) < 1e-9 && Math.abs(moved.x - p0.x) < 1e-9;
    const nearer = Math.hypot(moved.x - p0.x, moved.y - wantY) < Math.abs(p0.y - wantY) - 1e-3;
    assert.ok(exact || nearer, `typing y = ${wantY} did not move P0 from ${JSON.stringify(p0)}: now ${JSON.stringify(moved)}`);
    await page.screenshot({ path: path.join(out, `${demo.id}-points-table.png`) });
    const kept = await getState(page);
    await page.keyboard.press('Control+A');
    await page.keyboard.type('1e999');
    await page.keyboard.press('Enter');
    await waitFrames(page, 2);
    assert.deepEqual(await getState(page), kept, 'a bad coordinate changed the scene');
    assert.ok((await page.evaluate(() => globalThis.splinelabPage.notice())).length > 5, 'a bad coordinate gave no notice');
    assert.match(await page.locator('#a11y-live').textContent(), /Not changed/);
    const shown = Number((await cell.inputValue()).replace('\u2212', '-'));
    assert.ok(Math.abs(shown - (await moduleModel(page)).points[0].y) < 0.01, `the refused cell shows ${shown}, not the point`);

    // Keyboard only, from the top of the page.
    // (Chrome resumes Tab from where the focus last was: start it at the header.)
    await page.evaluate(() => { const h = document.querySelector('header'); h.tabIndex = -1; h.focus(); h.removeAttribute('tabindex'); });
    await keyboardWalk(page, page, demo.id, (i) => !i.inStage && i.id !== 'canvas');
    await page.locator('#canvas').focus();
    await page.keyboard.press('Shift+Tab');
    assert.notEqual((await focusInfo(page)).id, 'canvas', 'Shift+Tab stayed on the canvas');
    await page.locator('#canvas').focus();
    await page.keyboard.press('Escape');
    await waitFrames(page, 2);
    assert.notEqual((await focusInfo(page)).id, 'canvas', 'Escape stayed on the canvas');

    // A canvas key that only selects (a point, a knot) edits no state, yet
    // the controls that follow the selection change: the mirror follows.
    const keys = (await moduleModel(page)).keys.map((k) => k.key);
    await page.locator('#canvas').focus();
    for (const key of [']', '}'].filter((k) => keys.includes(k))) await page.keyboard.type(key);
    await waitFrames(page, 2);
    const knot = (await moduleModel(page)).controls.find((c) => c.name === 'knot');
    if (knot) assert.equal(knot.value, 0, '} on the canvas did not select the first knot');
    await mirrorInSync(page, `${demo.id} after canvas keys`);

    // Reflow at 320 CSS px, with the mirror open.
    await page.setViewportSize({ width: 320, height: 640 });
    await waitFrames(page, 3);
    await page.locator('#a11y-point-0').focus();
    const width = await page.evaluate(() => document.documentElement.scrollWidth);
    assert.ok(width <= 320, `the page is ${width} px wide at 320 px`);
    await page.screenshot({ path: path.join(out, `${demo.id}-320.png`), fullPage: true });
    assert.deepEqual(problems, []);
    await context.close();
  }]);

  tests.push([`${demo.id}: 400% zoom (a 1280 px window at 4 device pixels per CSS px): no horizontal scroll, controls reachable`, async () => {
    // What a browser does at 400% zoom of a 1280 x 800 window: 320 x 200 CSS
    // px at a device pixel ratio of 4 (the 320 px reflow above keeps ratio 1).
    const context = await browser.newContext({ viewport: { width: 320, height: 200 }, deviceScaleFactor: 4, reducedMotion: 'reduce' });
    const page = await context.newPage();
    const problems = watchPage(page, server.url);
    await page.goto(url);
    await waitFrames(page, 3);
    await page.waitForSelector('#a11y-points [role=slider]', { state: 'attached' });
    assert.equal(await page.evaluate(() => devicePixelRatio), 4);
    const noScroll = async (where) => {
      const width = await page.evaluate(() => document.documentElement.scrollWidth);
      assert.ok(width <= 320, `${where}: the page is ${width} CSS px wide in a 320 px viewport`);
    };
    await noScroll('at 400%');
    await page.evaluate(() => { const h = document.querySelector('header'); h.tabIndex = -1; h.focus(); h.removeAttribute('tabindex'); });
    await tabUntil(page, page, (i) => i.id === 'canvas', `${demo.id} at 400%: Tab to the canvas`, 12);
    const usable = (i) => i.inControls && !/play/.test(i.id) && i.tag !== 'BUTTON';
    const hasUsable = await page.evaluate(() => [...document.querySelectorAll('#a11y-controls input, #a11y-controls select')]
      .some((e) => !e.disabled && !/play/.test(e.id)));
    if (hasUsable) {
      const control = await tabUntil(page, page, usable, `${demo.id} at 400%: Tab to a control`);
      // The focused control is on screen, whole, and the keys operate it.
      const box = await page.evaluate(() => { const r = document.activeElement.getBoundingClientRect(); return [r.left, r.top, r.right, r.bottom]; });
      assert.ok(box[0] >= 0 && box[2] <= 320 && box[2] > box[0] && box[1] >= 0 && box[3] <= 200,
        `${control.id} at 400% lies at ${JSON.stringify(box)}, not inside the 320 x 200 viewport`);
      const before = controlValues(await moduleModel(page));
      await operateControl(page, control);
      await waitFrames(page, 2);
      assert.notEqual(controlValues(await moduleModel(page)), before, `${demo.id} at 400%: keys on ${control.id} changed no control`);
      await noScroll('at 400% with the mirror open');
    }
    await page.screenshot({ path: path.join(out, `${demo.id}-400.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  }]);

  tests.push([`${demo.id}: embed view in a host page: axe clean, keyboard in and out${syncs(demo.id) ? ', mirror in sync' : ''}`, async () => {
    const context = await newContext({ width: 800, height: 600 });
    const page = await context.newPage();
    const problems = watchPage(page, 'http://127.0.0.1');
    await page.goto(`${host.url}a11y.html?src=${encodeURIComponent(url + '?embed=1')}`);
    await page.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
    const frame = page.frame({ url: (u) => u.pathname.endsWith(`${demo.id}.html`) });
    await waitFrames(frame, 3);
    await frame.waitForSelector('#a11y-points [role=slider]', { state: 'attached' });
    await axeClean(page, `${demo.id} embed`);
    await page.locator('#before').focus();
    // Leaving the frame is seen from the host: the focus is on #after.
    // (The controls were walked on the page; the embed's mirror is the same code.)
    await keyboardWalk(page, frame, `${demo.id} embed`, async () => (await page.evaluate(() => document.activeElement.id)) === 'after',
      { controls: false });
    assert.equal(await page.evaluate(() => document.activeElement.id), 'after', 'Tab did not leave the embed');
    await frame.locator('#canvas').focus();
    await page.keyboard.press('Escape');
    await waitFrames(frame, 2);
    assert.notEqual((await focusInfo(frame)).id, 'canvas', 'Escape stayed on the canvas in the embed');
    await page.screenshot({ path: path.join(out, `${demo.id}-embed.png`) });
    if (syncs(demo.id)) await syncCheck(page, frame, demo.id);
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

// An exercise open on a page and in an embed: the panel's mirror (prompt,
// goals, a question, the buttons) and its results after a Check, axe clean.
const exerciseFixture = fs.readFileSync(path.join(here, 'fixtures', 'exercises', 'w1-bezier-keyboard.json'), 'utf8');
if (demos.some((d) => d.id === 'bezier')) {
  tests.push(['bezier with an exercise open: axe clean before and after a check, on the page and in an embed', async () => {
    const context = await newContext({ width: 1000, height: 700 });
    const encoder = await context.newPage();
    await encoder.goto(`${server.url}bezier.html`);
    const hash = await encoder.evaluate((t) => SplineLabUrlState.encode(t), exerciseFixture);
    await encoder.close();
    const page = await context.newPage();
    const problems = watchPage(page, server.url);
    await page.goto(`${server.url}bezier.html#x=${hash}`);
    await waitFrames(page, 3);
    assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.ready), '', await page.evaluate(() => globalThis.splinelabPage.notice()));
    await page.waitForSelector('#a11y-exercise-check', { state: 'attached' });
    await page.locator('#a11y-exercise-q0').focus();  // the mirror shows itself while it has the focus
    await axeClean(page, 'bezier exercise');
    await page.screenshot({ path: path.join(out, 'bezier-exercise-mirror.png') });
    await page.locator('#a11y-exercise-check').focus();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => /Check 1/.test(document.getElementById('a11y-live').textContent), null, { timeout: 10000 });
    await axeClean(page, 'bezier exercise after a check');
    await page.screenshot({ path: path.join(out, 'bezier-exercise-checked.png') });
    assert.deepEqual(problems, []);

    const embed = await context.newPage();
    const embedProblems = watchPage(embed, 'http://127.0.0.1');
    await embed.goto(`${host.url}a11y.html?src=${encodeURIComponent(`${server.url}bezier.html?embed=1`)}`);
    await embed.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
    const reply = await embed.evaluate((t) => window.host.request({ type: 'splinelab:set-exercise', exercise: t, seed: 2 }, 5000), exerciseFixture);
    assert.equal(reply.ok, true, JSON.stringify(reply));
    const frame = embed.frame({ url: (u) => u.pathname.endsWith('bezier.html') });
    await frame.waitForSelector('#a11y-exercise-check', { state: 'attached' });
    await axeClean(embed, 'bezier exercise embed');
    assert.deepEqual(embedProblems, []);
    await context.close();
  }]);
}

// Every page with one of its shipped exercises open: axe clean before and
// after a check, and by keyboard alone, from the top of the page, Tab reaches
// the exercise's Check button, Enter checks, and the live region says the
// result. Every page has shipped exercises; a page without one fails here.
const exerciseDir = path.join(site, 'exercises');
const shipped = fs.existsSync(exerciseDir)
  ? fs.readdirSync(exerciseDir).filter((f) => f.endsWith('.json') && f !== 'sets.json').sort()
    .map((f) => JSON.parse(fs.readFileSync(path.join(exerciseDir, f), 'utf8')))
  : [];
for (const demo of demos) {
  const exercise = shipped.find((e) => e.demo === demo.id);
  tests.push([`${demo.id} with a shipped exercise open: axe clean, Check by keyboard alone and announced`, async () => {
    assert.ok(exercise, `${demo.id}: no shipped exercise in ${exerciseDir}`);
    const context = await newContext({ width: 1000, height: 700 });
    const page = await context.newPage();
    const problems = watchPage(page, server.url);
    await page.goto(`${server.url}${demo.id}.html?exercise=${exercise.id}&seed=1`);
    await waitFrames(page, 3);
    assert.equal(await page.evaluate(() => globalThis.SplineLabExercises.ready), '', `${exercise.id} did not open`);
    await page.waitForSelector('#a11y-exercise-check', { state: 'attached' });
    await tabUntil(page, page, (i) => i.id === 'a11y-exercise-check', `${demo.id}: Tab to the exercise's Check`, 400);
    await axeClean(page, `${demo.id} exercise ${exercise.id}`);
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => /Check 1/.test(document.getElementById('a11y-live').textContent), null, { timeout: 10000 })
      .catch(async () => { throw new Error(`${demo.id}: no announcement of the check: "${await page.locator('#a11y-live').textContent()}"`); });
    await axeClean(page, `${demo.id} exercise ${exercise.id} after a check`);
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

tests.push(['exercises.html and the gallery: axe clean', async () => {
  const context = await newContext({ width: 1000, height: 700 });
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  await page.goto(`${server.url}exercises.html`);
  await axeClean(page, 'exercises.html');
  await page.goto(`${server.url}index.html`);
  await axeClean(page, 'index.html');
  assert.deepEqual(problems, []);
  await context.close();
}]);

// What the mirror's DOM shows: each point's name and value text, each
// control's value (a radio group: the checked index; a button: null) and
// whether it is enabled.
function mirrorDom() {
  return {
    points: [...document.querySelectorAll('#a11y-points [role=slider]')].map((e) => [e.getAttribute('aria-label'), e.getAttribute('aria-valuetext')]),
    controls: [...document.querySelectorAll('#a11y-controls [id^=a11y-control-]')].filter((e) => !e.closest('fieldset') || e.tagName === 'FIELDSET')
      .map((e) => [e.id.slice(13), e.tagName === 'FIELDSET' ? [...e.querySelectorAll('input')].findIndex((r) => r.checked)
        : e.type === 'checkbox' ? (e.checked ? 1 : 0) : e.tagName === 'BUTTON' ? null : Number(e.value),
      !(e.tagName === 'FIELDSET' ? e.querySelector('input').disabled : e.disabled)]),
  };
}

// Where the DOM differs from the module's model (names, value texts, control
// values; a range input shows its value on its own step grid, which need not
// end at its max): a list of messages, empty when in sync.
function mirrorDifferences(model, dom) {
  const found = [];
  const want = model.points.map((p) => [`${p.name}, ${p.role}`, p.value]);
  if (JSON.stringify(dom.points) !== JSON.stringify(want)) found.push(`points: mirror ${JSON.stringify(dom.points)}, module ${JSON.stringify(want)}`);
  for (const c of model.controls) {
    const seen = dom.controls.find(([n]) => n === c.name);
    const tolerance = c.kind === 'slider' ? c.step + 1e-9 : 1e-9;
    if (!seen) found.push(`control ${c.name} missing from the mirror`);
    else if (seen[2] !== c.enabled) found.push(`${c.name} is ${seen[2] ? 'enabled' : 'disabled'} in the mirror, not in the module`);
    else if (c.kind !== 'button' && c.value !== undefined && !(Math.abs(seen[1] - c.value) <= tolerance))
      found.push(`${c.name} is ${seen[1]} in the mirror, ${c.value} in the module`);
  }
  return found;
}

// Waits for the mirror's DOM to equal the module's model: it may take the
// mirror a poll or two to catch up (it polls every 250 ms), never longer.
async function mirrorInSync(frame, what) {
  // One expression string (not eval inside the page, which its CSP may refuse).
  const differences = `(${mirrorDifferences})(JSON.parse(globalThis.splinelabPage.module.ccall('splinelab_a11y', 'string', [], [])), (${mirrorDom})())`;
  let found = await frame.evaluate(differences);
  for (let poll = 0; poll < 40 && found.length; ++poll) {
    await waitFrames(frame, 3);
    found = await frame.evaluate(differences);
  }
  assert.deepEqual(found, [], `${what}: the mirror differs from the module`);
}

// Random edits through four doors (the mouse, the keyboard on a mirror point,
// a points-table cell, the host's postMessage), then the mirror must equal the
// module: it may take the mirror a poll or two to catch up, so wait for it.
async function syncCheck(page, frame, id) {
  let seed = 9;
  for (const ch of id) seed = (seed * 31 + ch.charCodeAt(0)) % 2147483648;
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const iframe = await page.locator('#demo').boundingBox();
  for (let step = 0; step < 8; ++step) {
    const door = step % 4;
    const n = (await moduleModel(frame)).points.length;
    if (n === 0) break;
    const i = Math.floor(random() * n);
    if (door === 0) {
      const [hx, hy] = (await frame.evaluate(() => globalThis.splinelabPage.handles()))[i];
      await page.mouse.move(iframe.x + hx, iframe.y + hy);
      await waitFrames(frame, 1);
      await page.mouse.down();
      await page.mouse.move(iframe.x + hx + 20 * (random() - 0.5), iframe.y + hy + 20 * (random() - 0.5), { steps: 4 });
      await page.mouse.up();
    } else if (door === 1) {
      await frame.locator(`#a11y-point-${i}`).focus();
      await page.keyboard.press(random() < 0.5 ? 'ArrowLeft' : 'ArrowDown');
    } else if (door === 2) {
      await frame.locator(`#a11y-cell-${i}-y`).fill(String((random() * 2 - 1).toFixed(2)));
      await frame.locator(`#a11y-cell-${i}-y`).press('Enter');
    } else {
      const state = (await page.evaluate(() => window.host.request({ type: 'splinelab:get-state' }))).state;
      if (Array.isArray(state.points) && Array.isArray(state.points[i])) state.points[i][0] += 0.5;
      const reply = await page.evaluate((s) => window.host.request({ type: 'splinelab:set-state', state: s }), state);
      assert.equal(reply.ok, true, JSON.stringify(reply));
    }
    await waitFrames(frame, 2);
  }
  await frame.evaluate(() => document.activeElement && document.activeElement.blur());  // a focused input keeps its typed text
  await mirrorInSync(frame, id);
  // Where the first group of handles is the state's 2D points, the value texts match the document too.
  const model = await moduleModel(frame);
  const state = await getState(frame);
  const first = model.points.filter((p) => p.role === model.points[0].role);
  if (Array.isArray(state.points) && state.points.length === first.length && state.points.every((q) => Array.isArray(q) && q.length === 2)) {
    const fmt = (v) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2).replace('-', '\u2212');
    assert.deepEqual(first.map((p) => p.value), state.points.map(([x, y]) => `x ${fmt(x)}, y ${fmt(y)}`), `${id}: point values differ from the state document`);
  }
}

const ok = await runTests(tests);
await browser.close();
await Promise.all([server.close(), host.close()]);
process.exit(ok ? 0 : 1);
