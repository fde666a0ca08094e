// Browser tests of the generated site in Debian's headless chromium, for every
// demo page in the registry (demos.json), plus the gallery, the embed API from
// another origin, bad links, and pages without WebGL.
//   node tests/browser/run.mjs --site build/wasm/site --out build/native/screenshots/browser [--only id,id]
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import {
  chromiumArgs, launchBrowser, serveSite, watchPage, waitFrames, canvasShot, colourStats, runTests, option,
  readDemos, openPage, getState, getHandles, pickHandle, dragHandle,
} from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(option('--site', 'build/wasm/site'));
const out = path.resolve(option('--out', 'build/screenshots/browser'));
const only = option('--only', '');
const demos = readDemos(site).filter((d) => !only || only.split(',').includes(d.id));

const server = await serveSite(site);
const hostA = await serveSite(path.join(here, 'host'));   // allowed origin
const hostB = await serveSite(path.join(here, 'host'));   // not on the list
const browser = await launchBrowser();

const fragmentOf = (page) => page.evaluate(() => location.hash);
async function waitForFragment(page, previous) {
  await page.waitForFunction((p) => /^#s=1[zj]\./.test(location.hash) && location.hash !== p, previous, { timeout: 10000 });
  return fragmentOf(page);
}

const tests = [];

tests.push(['the gallery lists every demo and links to its page', async () => {
  const context = await browser.newContext();
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  await page.goto(server.url + 'index.html');
  const links = await page.locator('.gallery a').evaluateAll((as) => as.map((a) => a.getAttribute('href')));
  assert.deepEqual(links, readDemos(site).map((d) => `${d.id}.html`));
  await page.screenshot({ path: path.join(out, 'index.png'), fullPage: true });
  assert.deepEqual(problems, []);
  await context.close();
}]);

for (const demo of demos) {
  const url = `${server.url}${demo.id}.html`;
  tests.push([`${demo.id}: loads cleanly, draws, a drag changes the state, and the link round-trips it`, async () => {
    const { page, context, problems } = await openPage(browser, url);
    const png = await canvasShot(page, path.join(out, `${demo.id}.png`));
    const stats = colourStats(png);
    assert.ok(stats.distinct > 30, `only ${stats.distinct} colours on the canvas`);
    assert.ok(stats.nonBackground > 0.01 * png.width * png.height, `only ${stats.nonBackground} drawn pixels`);
    const before = await getState(page);
    assert.equal(before.demo, demo.id);
    assert.equal(before.version, 1);
    const hashBefore = await fragmentOf(page);
    await dragHandle(page, await pickHandle(page), 70, 45);
    const after = await getState(page);
    assert.notDeepEqual(after, before, 'the drag did not change the state');
    // The fragment follows the edit (replaceState, so no new history entries).
    const historyLength = await page.evaluate(() => history.length);
    const hash = await waitForFragment(page, hashBefore);
    assert.equal(await page.evaluate(() => history.length), historyLength);
    await canvasShot(page, path.join(out, `${demo.id}-dragged.png`));
    const shared = await openPage(browser, url + hash);
    assert.deepEqual(await getState(shared.page), after, 'opening the shared link gave another state');
    assert.equal(await shared.page.evaluate(() => globalThis.splinelabPage.notice()), '');
    assert.deepEqual([...problems, ...shared.problems], []);
    await shared.context.close();
    await context.close();
  }]);

  tests.push([`${demo.id}: usable on a phone: the canvas keeps its room and a touch drag edits`, async () => {
    const { page, context, problems } = await openPage(browser, url, {
      viewport: { width: 390, height: 740 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true,
    });
    const box = await page.locator('#canvas').boundingBox();
    assert.ok(box.width >= 380 && box.height >= 400, `canvas ${box.width}x${box.height}`);
    const before = await getState(page);
    await dragHandle(page, await pickHandle(page), -40, 30, { touch: true });
    assert.notDeepEqual(await getState(page), before, 'the touch drag did not change the state');
    await page.screenshot({ path: path.join(out, `${demo.id}-phone.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  }]);

  tests.push([`${demo.id}: embedded on another origin it answers get/set and ignores origins not on its list`, async () => {
    const embedUrl = `${url}?embed=1&origins=${encodeURIComponent(hostA.url.replace(/\/$/, ''))}`;
    const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
    const page = await context.newPage();
    const problems = watchPage(page, 'http://127.0.0.1');
    await page.goto(`${hostA.url}index.html?src=${encodeURIComponent(embedUrl)}`);
    await page.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
    const got = await page.evaluate(() => window.host.request({ type: 'splinelab:get-state' }));
    assert.equal(got.type, 'splinelab:state');
    assert.equal(got.state.demo, demo.id);
    const broken = await page.evaluate(() => window.host.request({ type: 'splinelab:set-state', state: { version: 1, demo: 'no-such-demo' } }));
    assert.equal(broken.ok, false);
    assert.match(broken.error, /unknown demo/);
    for (const msg of [{ type: 'splinelab:get-state', extra: '<b>' }, { type: 'splinelab:explode' },
                       { type: 'splinelab:set-state', state: 42 }, { type: 'splinelab:set-state', state: 'x'.repeat(2 << 20) }]) {
      const bad = await page.evaluate((m) => window.host.request(m), msg);
      assert.equal(bad.type, 'splinelab:error', JSON.stringify(msg).slice(0, 80));
      assert.ok(bad.error.length > 5);
    }
    const same = await page.evaluate((s) => window.host.request({ type: 'splinelab:set-state', state: s }), got.state);
    assert.equal(same.ok, true, JSON.stringify(same));
    const again = await page.evaluate(() => window.host.request({ type: 'splinelab:get-state' }));
    assert.deepEqual(again.state, got.state);
    // The smallest supported embed still draws the demo.
    await page.evaluate(() => { const f = document.getElementById('demo'); f.width = 320; f.height = 240; });
    await page.waitForTimeout(800);
    const small = PNG.sync.read(await page.locator('#demo').screenshot({ path: path.join(out, `${demo.id}-embed-320x240.png`) }));
    assert.ok(colourStats(small).distinct > 20, 'the 320x240 embed looks blank');
    // The same host page on an origin that is not on the list gets no answer.
    const other = await context.newPage();
    await other.goto(`${hostB.url}index.html?src=${encodeURIComponent(embedUrl)}`);
    await other.waitForFunction(() => document.getElementById('demo').contentWindow.splinelabPage?.ready === true, null, { timeout: 30000 }).catch(() => {});
    await other.waitForTimeout(500);
    assert.equal(await other.evaluate(() => window.host.request({ type: 'splinelab:get-state' }, 1500)), 'timeout');
    await page.screenshot({ path: path.join(out, `${demo.id}-embed.png`) });
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

tests.push(['a garbled, truncated, oversized or hostile link shows a notice and the default scene', async () => {
  const demo = demos[0].id;
  const fresh = await openPage(browser, `${server.url}${demo}.html`);
  const defaults = await getState(fresh.page);
  const good = await fresh.page.evaluate(async () => SplineLabUrlState.encode(JSON.stringify(globalThis.splinelabPage.getState())));
  await fresh.context.close();
  const hostile = await (async () => {
    const ctx = await browser.newContext();
    const p = await ctx.newPage();
    await p.goto(`${server.url}${demo}.html`);
    await waitFrames(p, 1);
    const enc = (obj) => p.evaluate((o) => SplineLabUrlState.encode(JSON.stringify(o)), obj);
    const list = [
      await enc({ version: 1, demo, points: [[0, '<img src=x onerror=alert(1)>']] }),
      await enc({ version: 99, demo }),
      await enc({ version: 1, demo, points: Array(5).fill([1e308 * 10, 0]) }),
      await enc({ version: 1, demo: 'surface', net: 'x'.repeat(100) }),
    ];
    await ctx.close();
    return list;
  })();
  const cases = {
    garbled: '1z.@@@@not-base64@@@@',
    truncated: good.slice(0, Math.floor(good.length / 2)),
    unknown: '7q.' + good.slice(3),
    oversized: '1j.' + 'A'.repeat(500000),
    ...Object.fromEntries(hostile.map((h, i) => [`hostile${i}`, h])),
  };
  for (const [name, value] of Object.entries(cases)) {
    const { page, context, problems } = await openPage(browser, `${server.url}${demo}.html#s=${value}`);
    const notice = await page.evaluate(() => globalThis.splinelabPage.notice());
    assert.ok(notice.length > 10, `${name}: no notice`);
    assert.ok(await page.locator('#status').isHidden(), `${name}: the page shows an error instead of the demo`);
    const state = await getState(page);
    if (name !== 'hostile3') assert.deepEqual(state, defaults, `${name}: not the default scene`);
    assert.equal(await page.evaluate(() => document.querySelectorAll('img').length), 0);
    if (name === 'garbled') await canvasShot(page, path.join(out, 'bad-link-notice.png'));
    assert.deepEqual(problems, [], name);
    await context.close();
  }
}]);

tests.push(['without WebGL the page says so instead of showing a blank canvas', async () => {
  const noGl = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: [...chromiumArgs, '--disable-webgl', '--disable-webgl2'] });
  const page = await noGl.newPage();
  await page.goto(`${server.url}${demos[0].id}.html`);
  const status = page.locator('#status');
  await status.waitFor({ state: 'visible' });
  assert.match(await status.textContent(), /WebGL 2/);
  assert.equal(await status.getAttribute('class'), 'error');
  await page.screenshot({ path: path.join(out, 'no-webgl.png') });
  await noGl.close();
}]);

tests.push(['the cursor follows what is under the pointer, and the wheel zooms about it', async () => {
  const { page, context, problems } = await openPage(browser, `${server.url}${demos[0].id}.html`);
  const box = await page.locator('#canvas').boundingBox();
  const cursor = () => page.evaluate(() => document.getElementById('canvas').style.cursor);
  const index = await pickHandle(page);
  const [hx, hy] = (await getHandles(page))[index];
  await page.mouse.move(box.x + hx, box.y + hy);
  await waitFrames(page, 3);
  assert.equal(await cursor(), 'pointer', 'no hand over a point');
  await page.mouse.down();
  await waitFrames(page, 2);  // pressed on the point, then moved (ImGui samples once a frame)
  await page.mouse.move(box.x + hx + 20, box.y + hy + 10);
  await waitFrames(page, 3);
  assert.equal(await cursor(), 'move', 'no move cursor while dragging a point');
  await page.mouse.up();
  // Zoom in about an empty spot of the canvas: every point moves away from it.
  const spot = [box.width - 40, box.height - 40];
  await page.mouse.move(box.x + spot[0], box.y + spot[1]);
  await waitFrames(page, 3);
  assert.equal(await cursor(), 'default');
  const before = await getHandles(page);
  await page.mouse.wheel(0, -100);
  await waitFrames(page, 3);
  const after = await getHandles(page);
  const far = (h) => Math.hypot(h[0] - spot[0], h[1] - spot[1]);
  assert.ok(after.every((h, i) => far(h) > far(before[i])), `wheel: ${JSON.stringify(before)} -> ${JSON.stringify(after)}`);
  assert.deepEqual(problems, []);
  await context.close();
}]);

// Drags a handle of the canvas in `frame` (the page itself, or an iframe in
// it) straight up or down to canvas y = `toY`, past the canvas's edge, checks
// that the point follows the pointer out there, releases it outside, and
// checks that the drag is over: back over the canvas, the pointer moves nothing.
async function dragPastEdge(page, frame, toY) {
  const box = await frame.locator('#canvas').boundingBox();
  const index = await pickHandle(frame);
  const [hx, hy] = (await getHandles(frame))[index];
  const steps = 6;
  await page.mouse.move(box.x + hx, box.y + hy);
  await waitFrames(frame, 1);
  await page.mouse.down();
  await waitFrames(frame, 2);
  for (let k = 1; k <= steps; ++k) {
    await page.mouse.move(box.x + hx, box.y + hy + ((toY - hy) * k) / steps);
    await waitFrames(frame, 1);
  }
  await waitFrames(frame, 2);
  // The last move inside the canvas is ~40 px from the edge, so a drag that
  // stops at the edge leaves the point inside.
  const held = (await getHandles(frame))[index];
  assert.ok(toY < 0 ? held[1] < 0 : held[1] > box.height, `held at canvas y = ${toY}, the point stayed inside, at y = ${held[1]}`);
  assert.ok(Math.abs(held[1] - toY) < 3, `the point is at y = ${held[1]}, the pointer at ${toY}`);
  await page.mouse.up();
  await waitFrames(frame, 3);
  const released = (await getHandles(frame))[index];
  await page.mouse.move(box.x + hx, box.y + hy);
  await waitFrames(frame, 3);
  assert.deepEqual((await getHandles(frame))[index], released, 'the drag went on after the release outside the canvas');
}

tests.push(['a drag follows the pointer past the canvas edge and ends on release outside it', async () => {
  const { page, context, problems } = await openPage(browser, `${server.url}${demos[0].id}.html`);
  const box = await page.locator('#canvas').boundingBox();
  assert.ok(box.y >= 30, `no page above the canvas to drag into: it starts at y = ${box.y}`);
  await dragPastEdge(page, page, -20);  // over the page's bar
  assert.deepEqual(problems, []);
  await context.close();
}]);

// A course page embeds the demo in an iframe: the browser keeps sending a
// drag's mouse events to the frame it began in, so the module's listeners on
// its document (web/html5_input.cpp) follow the pointer out over the host page.
tests.push(['in an embed, a drag follows the pointer out of the iframe and ends on release there', async () => {
  const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
  const page = await context.newPage();
  const problems = watchPage(page, 'http://127.0.0.1');
  await page.goto(`${hostA.url}index.html?src=${encodeURIComponent(`${server.url}${demos[0].id}.html?embed=1`)}`);
  const frame = await (await page.locator('#demo').elementHandle()).contentFrame();
  await waitFrames(frame, 3);
  const iframe = await page.locator('#demo').boundingBox();
  const canvas = await frame.locator('#canvas').boundingBox();
  const below = iframe.y + iframe.height + 30 - canvas.y;  // 30 px below the iframe, over the host page
  assert.ok(iframe.y + iframe.height + 30 < 600, 'no host page below the iframe to drag into');
  await dragPastEdge(page, frame, below);
  assert.deepEqual(problems, []);
  await context.close();
}]);

// "Open scene…" with a file saved on another demo's page, or a link to this
// page with such a scene: that page opens with the scene (each page's module
// has its own demo only). In an embed the page stays, and the module's notice
// names the scene's demo.
tests.push(['a scene of another demo, from a file or a link, opens on its page, and an embed refuses it with a notice', async () => {
  assert.ok(demos.length >= 2, 'needs two demo pages');
  const [here, there] = [demos[0].id, demos[1].id];
  const source = await openPage(browser, `${server.url}${there}.html`);
  await dragHandle(source.page, await pickHandle(source.page), 30, -25);
  const scene = await getState(source.page);
  const oneVisit = await source.page.evaluate(() => history.length);  // a visit's entries, before any is added
  await source.context.close();
  const file = { name: `${there}-scene.json`, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(scene, null, 2)) };
  const open = async (page) => {
    const chooser = page.waitForEvent('filechooser');
    await page.evaluate(() => globalThis.splinelabPage.importState());
    await (await chooser).setFiles(file);
  };

  const { page, context, problems } = await openPage(browser, `${server.url}${here}.html?theme=dark`);
  await open(page);
  await page.waitForURL((u) => u.pathname.endsWith(`/${there}.html`), { timeout: 10000 });
  await waitFrames(page, 3);
  assert.deepEqual(await getState(page), scene, `the scene did not arrive on ${there}.html`);
  assert.equal(new URL(page.url()).searchParams.get('theme'), 'dark', 'the page options were lost on the way');
  assert.equal(await page.evaluate(() => globalThis.splinelabPage.notice()), '');

  // A link to this page with that scene in its fragment goes on the same way,
  // in place of its own history entry.
  const link = `${server.url}${here}.html#s=${await page.evaluate((t) => SplineLabUrlState.encode(t), JSON.stringify(scene))}`;
  const linked = await openPage(browser, link);
  assert.ok(linked.page.url().includes(`/${there}.html#s=`), `the link stayed at ${linked.page.url().slice(0, 80)}`);
  assert.deepEqual(await getState(linked.page), scene, `the linked scene did not arrive on ${there}.html`);
  assert.equal(await linked.page.evaluate(() => history.length), oneVisit, 'the link left its own page in the history');
  assert.deepEqual(linked.problems, []);
  await linked.context.close();

  const embed = await openPage(browser, `${server.url}${here}.html?embed=1`);
  const before = await getState(embed.page);
  await open(embed.page);
  await embed.page.waitForFunction(() => globalThis.splinelabPage.notice().length > 0, null, { timeout: 10000 });
  const notice = await embed.page.evaluate(() => globalThis.splinelabPage.notice());
  assert.ok(notice.includes(`"${there}"`), `the notice does not name the scene's demo: ${notice}`);
  assert.ok(embed.page.url().includes(`/${here}.html`), 'the embed went to another page');
  assert.deepEqual(await getState(embed.page), before);
  assert.deepEqual([...problems, ...embed.problems], []);
  await embed.context.close();
  await context.close();
}]);

tests.push(['a touch drag follows the finger past the canvas edge', async () => {
  const { page, context, problems } = await openPage(browser, `${server.url}${demos[0].id}.html`, { hasTouch: true });
  const box = await page.locator('#canvas').boundingBox();
  const index = await pickHandle(page);
  const [hx, hy] = (await getHandles(page))[index];
  // A finger's events go to the element it touched first, wherever it moves.
  const cdp = await page.context().newCDPSession(page);
  const at = (y) => ({ touchPoints: [{ x: box.x + hx, y: box.y + y }] });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', ...at(hy) });
  await waitFrames(page, 2);
  for (let k = 1; k <= 6; ++k) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', ...at(hy + ((-20 - hy) * k) / 6) });
    await waitFrames(page, 1);
  }
  await waitFrames(page, 2);
  const held = (await getHandles(page))[index];
  assert.ok(held[1] < 0, `the finger is 20 px above the canvas, the point at y = ${held[1]}`);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await waitFrames(page, 3);
  assert.deepEqual(problems, []);
  await context.close();
}]);

tests.push(['the canvas is sharp on high-DPI screens and follows resizes', async () => {
  const { page, context, problems } = await openPage(browser, `${server.url}${demos[0].id}.html`, {
    viewport: { width: 1000, height: 700 }, deviceScaleFactor: 2,
  });
  const size = () => page.evaluate(() => {
    const c = document.getElementById('canvas');
    const r = c.getBoundingClientRect();
    return { width: c.width, height: c.height, cssWidth: r.width, cssHeight: r.height };
  });
  const s = await size();
  assert.equal(s.width, Math.floor(s.cssWidth) * 2, JSON.stringify(s));
  assert.equal(s.height, Math.floor(s.cssHeight) * 2, JSON.stringify(s));
  await page.setViewportSize({ width: 700, height: 500 });
  await waitFrames(page, 4);
  const s2 = await size();
  assert.ok(s2.cssWidth < s.cssWidth - 100, `css width ${s.cssWidth} -> ${s2.cssWidth}`);
  assert.equal(s2.width, Math.floor(s2.cssWidth) * 2, JSON.stringify(s2));
  assert.deepEqual(problems, []);
  await context.close();
}]);

const ok = await runTests(tests);
await browser.close();
await Promise.all([server.close(), hostA.close(), hostB.close()]);
process.exit(ok ? 0 : 1);
