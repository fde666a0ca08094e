// The keyboard walk across a demo, on every page in the registry (demos.json)
// and its embed view inside a host page, and on a scene of many points by a
// link and by the host's set-state (WCAG 2.1.1 keyboard, 2.4.1 bypass blocks,
// 2.4.3 focus order):
//   - from the canvas, Tab leaves the demo in at most 40 presses, whatever the
//     point count: the points, the points table and the result tables are one
//     Tab stop each (roving tabindex), and so is each radio group
//   - each group is reached within 3 presses of the one before (nothing else
//     stands between them)
//   - Escape from each group, and from the canvas, moves the focus to what
//     follows the demo (the explanation on a page; in an embed the end marker,
//     whose next Tab is the host's link after the frame); inside a points-table
//     cell being edited, Escape first gives the cell its value back, and the
//     next Escape leaves
//   node tests/browser/keyboard_walk.mjs --site build/wasm/site [--only id,id]
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, serveSite, watchPage, waitFrames, runTests, option, readDemos, getState, openPage } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(option('--site', 'build/wasm/site'));
const only = option('--only', '');
const demos = readDemos(site).filter((d) => !only || only.split(',').includes(d.id));
const MAX_STOPS = 40;
const MAX_GAP = 3;
const MANY = 150;
// One Tab stop each, whatever they hold.
const COMPOSITE = /^(points|points-table|results|radio:.*)$/;

const server = await serveSite(site);
const host = await serveSite(path.join(here, 'host'));
const browser = await launchBrowser();
const newContext = (viewport) => browser.newContext({ viewport, deviceScaleFactor: 1, reducedMotion: 'reduce' });

// The focused element of `frame` and the group it belongs to ('' outside the stage).
const focused = (frame) => frame.evaluate(() => {
  const e = document.activeElement;
  const stage = document.getElementById('stage');
  if (!e || !stage || !stage.contains(e)) return { id: e ? e.id : '', group: '' };
  const within = (sel) => e.closest(sel);
  const group = e.id === 'canvas' ? 'canvas' : within('#a11y-points') ? 'points' : within('#a11y-points-table') ? 'points-table'
    : within('#a11y-tables') ? 'results' : within('fieldset') ? 'radio:' + within('fieldset').id
      : within('#a11y-controls, #a11y-exercise') ? 'control:' + e.id : 'other:' + e.id;
  return { id: e.id, group };
});

const model = (frame) => frame.evaluate(() => JSON.parse(globalThis.splinelabPage.module.ccall('splinelab_a11y', 'string', [], [])));

// Tab from the canvas until `left()` holds; the groups met, in order, with
// the presses at which each was first and last focused.
async function walk(page, frame, left, what) {
  await frame.locator('#canvas').focus();
  const stops = [];
  for (let press = 1; press <= MAX_STOPS + 1; ++press) {
    await page.keyboard.press('Tab');
    if (await left()) return { presses: press, stops };
    stops.push({ press, ...(await focused(frame)) });
  }
  throw new Error(`${what}: still in the demo after ${MAX_STOPS + 1} presses of Tab: ${stops.map((s) => s.group).join(' ')}`);
}

function checkWalk({ presses, stops }, m, what) {
  const trail = stops.map((s) => s.group).join(' → ');
  console.log(`     ${what}: ${presses} presses of Tab from the canvas out of the demo, ${m.point_count} points`);
  assert.ok(presses <= MAX_STOPS, `${what}: ${presses} presses of Tab cross the demo (at most ${MAX_STOPS}): ${trail}`);
  assert.ok(stops.every((s) => s.group), `${what}: Tab left the stage and came back: ${trail}`);
  const groups = [];
  for (const s of stops) {
    const g = groups.find((x) => x.group === s.group);
    if (g) { assert.equal(g.last, s.press - 1, `${what}: ${s.group} is reached twice: ${trail}`); g.last = s.press; }
    else if (!s.group.startsWith('other:')) groups.push({ group: s.group, first: s.press, last: s.press, id: s.id });
  }
  for (const g of groups) if (COMPOSITE.test(g.group)) assert.equal(g.last, g.first, `${what}: ${g.group} takes ${g.last - g.first + 1} Tab stops: ${trail}`);
  let previous = 0;  // the canvas
  for (const g of groups) {
    assert.ok(g.first - previous <= MAX_GAP, `${what}: ${g.group} comes ${g.first - previous} presses after the group before it: ${trail}`);
    previous = g.last;
  }
  assert.ok(presses - previous <= MAX_GAP, `${what}: the demo is left ${presses - previous} presses after its last group: ${trail}`);
  const want = [];
  if (m.points.length) want.push('points', 'points-table');
  if (m.tables.length) want.push('results');
  for (const c of m.controls) if (c.kind === 'choice' && c.enabled) want.push(`radio:a11y-control-${c.name}`);
  for (const w of want) assert.ok(groups.some((g) => g.group === w), `${what}: Tab never reaches ${w}: ${trail}`);
  return groups;
}

// Escape from each group's stop (and the canvas, where the module decides)
// lands after the demo; so does a second Escape inside a cell being edited.
async function checkEscapes(page, frame, groups, isAfter, what, enter = async () => {}) {
  for (const g of [{ group: 'canvas', id: 'canvas' }, ...groups]) {
    await enter();
    await frame.locator(`[id="${g.id}"]`).focus();
    await page.keyboard.press('Escape');
    await frame.waitForFunction(() => document.activeElement && !document.getElementById('stage').contains(document.activeElement),
      null, { timeout: 5000 }).catch(() => {});
    assert.ok(await isAfter(), `${what}: Escape on ${g.group} (${g.id}) left the focus on ${JSON.stringify(await focused(frame))}`);
  }
  const cell = frame.locator('#a11y-points-table input').first();
  if (!(await cell.count())) return;
  const before = await getState(frame);
  await enter();
  await cell.focus();
  const shown = await cell.inputValue();
  await page.keyboard.press('Enter');
  await page.keyboard.type('9');
  await page.keyboard.press('Escape');
  assert.equal(await cell.inputValue(), shown, `${what}: Escape in a cell being edited did not give it its value back`);
  assert.equal((await focused(frame)).group, 'points-table', `${what}: the first Escape in a cell editor left the grid`);
  await page.keyboard.press('Escape');
  assert.ok(await isAfter(), `${what}: a second Escape in the grid did not leave the demo`);
  await waitFrames(frame, 2);
  assert.deepEqual(await getState(frame), before, `${what}: a cancelled cell edit changed the scene`);
}

// A page: after the demo is the explanation.
async function onPage(url, what, check = () => {}) {
  const { page, context, problems } = await openPage(browser, url, { reducedMotion: 'reduce' });
  await page.waitForSelector('#a11y-points [role=slider]', { state: 'attached' });
  const m = await model(page);
  check(m);
  const left = async () => !(await focused(page)).group;
  const groups = checkWalk(await walk(page, page, left, what), m, what);
  await checkEscapes(page, page, groups, async () => (await focused(page)).id === 'explanation', what);
  assert.deepEqual(problems, []);
  await context.close();
}

// An embed: the host page's link after the frame follows the demo.
async function inEmbed(src, what, state, check = () => {}) {
  const context = await newContext({ width: 800, height: 600 });
  const page = await context.newPage();
  const problems = watchPage(page, 'http://127.0.0.1');
  await page.goto(`${host.url}a11y.html?src=${encodeURIComponent(src)}`);
  await page.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
  const frame = page.frame({ url: (u) => u.pathname.endsWith('.html') && u.searchParams.get('embed') === '1' });
  if (state) {
    const reply = await page.evaluate((s) => window.host.request({ type: 'splinelab:set-state', state: s }, 5000), state);
    assert.equal(reply.ok, true, JSON.stringify(reply));
    await frame.waitForFunction((n) => document.querySelectorAll('#a11y-points [role=slider]').length === n, state.points.length, { timeout: 10000 });
  }
  await waitFrames(frame, 3);
  await frame.waitForSelector('#a11y-points [role=slider]', { state: 'attached' });
  const m = await model(frame);
  check(m);
  const hostFocus = () => page.evaluate(() => document.activeElement.id);
  const groups = checkWalk(await walk(page, frame, async () => (await hostFocus()) === 'after', what), m, what);
  assert.equal(await hostFocus(), 'after', `${what}: Tab did not go on to the host page's link after the frame`);
  // From the end marker, the next Tab is the host's link.
  const isAfter = async () => {
    if ((await focused(frame)).id !== 'demo-end') return false;
    await page.keyboard.press('Tab');
    const after = (await hostFocus()) === 'after';
    await page.keyboard.press('Shift+Tab');  // back into the frame, for the next check
    return after;
  };
  // The frame gets the host's focus first, as a Tab into it would give it.
  await checkEscapes(page, frame, groups, isAfter, what, () => page.locator('#demo').focus());
  assert.deepEqual(problems, []);
  await context.close();
}

const tests = [];
for (const demo of demos) {
  const url = `${server.url}${demo.id}.html`;
  tests.push([`${demo.id}: at most ${MAX_STOPS} Tab stops across the demo, groups ${MAX_GAP} apart, Escape leaves from each`,
    () => onPage(url, demo.id)]);
  tests.push([`${demo.id} embed: at most ${MAX_STOPS} Tab stops across the frame, groups ${MAX_GAP} apart, Escape leaves from each`,
    () => inEmbed(`${url}?embed=1`, `${demo.id} embed`)]);
}

// A scene of many points, by a link and by the host's set-state.
if (!only || only.split(',').includes('catmull-rom')) {
  const many = { version: 1, demo: 'catmull-rom', points: Array.from({ length: MANY }, (_, i) => [Number((i / 15 - 5).toFixed(3)), Number(Math.sin(i / 7).toFixed(3))]) };
  const count = (m) => assert.equal(m.point_count, MANY, `the scene has ${m.point_count} points, not ${MANY}`);
  tests.push([`catmull-rom with ${MANY} points from a link: at most ${MAX_STOPS} Tab stops, Escape leaves from each group`, async () => {
    const context = await newContext({ width: 1000, height: 700 });
    const encoder = await context.newPage();
    await encoder.goto(`${server.url}catmull-rom.html`);
    const hash = await encoder.evaluate((t) => SplineLabUrlState.encode(t), JSON.stringify(many));
    await context.close();
    await onPage(`${server.url}catmull-rom.html#s=${hash}`, `catmull-rom, ${MANY} points`, count);
  }]);
  tests.push([`catmull-rom embed with ${MANY} points from the host: at most ${MAX_STOPS} Tab stops, Escape leaves from each group`,
    () => inEmbed(`${server.url}catmull-rom.html?embed=1`, `catmull-rom embed, ${MANY} points`, many, count)]);
}

const ok = await runTests(tests);
await browser.close();
await Promise.all([server.close(), host.close()]);
process.exit(ok ? 0 : 1);
