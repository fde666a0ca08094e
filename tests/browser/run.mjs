// Browser tests of the generated site in Debian's headless chromium.
//   node tests/browser/run.mjs --site build/wasm/site --out build/native/screenshots/browser
import assert from 'node:assert/strict';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { chromiumArgs, launchBrowser, serveSite, watchPage, waitFrames, canvasShot, colourStats, changedPixels, pixel, runTests } from './harness.mjs';

const opt = (name, fallback) => {
  const i = process.argv.indexOf(name);
  return i >= 0 ? process.argv[i + 1] : fallback;
};
const site = path.resolve(opt('--site', 'build/wasm/site'));
const out = path.resolve(opt('--out', 'build/screenshots/browser'));

const server = await serveSite(site);
const browser = await launchBrowser();

async function openDemo(id, viewport = { width: 1200, height: 800 }, extra = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1, ...extra });
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  await page.goto(`${server.url}${id}.html`);
  await waitFrames(page, 5);
  return { page, context, problems };
}

// Presses on handle `index` and drags it by (dx, dy) CSS pixels in steps.
async function dragHandle(page, index, dx, dy) {
  const box = await page.locator('#canvas').boundingBox();
  const [hx, hy] = (await page.evaluate(() => globalThis.splinelabPage.handles()))[index];
  const x = box.x + hx, y = box.y + hy;
  await page.mouse.move(x, y);
  await waitFrames(page, 2);
  await page.mouse.down();
  await waitFrames(page, 2);
  for (let k = 1; k <= 8; ++k) {
    await page.mouse.move(x + (dx * k) / 8, y + (dy * k) / 8);
    await waitFrames(page, 1);
  }
  await page.mouse.up();
  await waitFrames(page, 3);
  return { from: [hx, hy], to: [hx + dx, hy + dy] };
}

// The same drag with a finger, through the DevTools protocol's touch events.
async function touchDragHandle(page, index, dx, dy) {
  const cdp = await page.context().newCDPSession(page);
  const box = await page.locator('#canvas').boundingBox();
  const [hx, hy] = (await page.evaluate(() => globalThis.splinelabPage.handles()))[index];
  const x = box.x + hx, y = box.y + hy;
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y }] });
  await waitFrames(page, 2);
  for (let k = 1; k <= 8; ++k) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: x + (dx * k) / 8, y: y + (dy * k) / 8 }] });
    await waitFrames(page, 1);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await waitFrames(page, 3);
  return { from: [hx, hy], to: [hx + dx, hy + dy] };
}

const canvasBackingSize = (page) => page.evaluate(() => {
  const c = document.getElementById('canvas');
  const r = c.getBoundingClientRect();
  return { width: c.width, height: c.height, cssWidth: r.width, cssHeight: r.height };
});

const ok = await runTests([
  ['index lists the demos with links to their pages', async () => {
    const context = await browser.newContext();
    const page = await context.newPage();
    const problems = watchPage(page, server.url);
    await page.goto(server.url + 'index.html');
    const links = await page.locator('.gallery a').evaluateAll((as) => as.map((a) => a.getAttribute('href')));
    assert.ok(links.includes('bezier.html'), `gallery links: ${links}`);
    await page.screenshot({ path: path.join(out, 'index.png'), fullPage: true });
    assert.deepEqual(problems, []);
    await context.close();
  }],
  ['bezier.html loads without console errors and draws a non-blank canvas', async () => {
    const { page, context, problems } = await openDemo('bezier');
    const png = await canvasShot(page, path.join(out, 'bezier.png'));
    const stats = colourStats(png);
    assert.ok(stats.distinct > 50, `only ${stats.distinct} colours on the canvas`);
    assert.ok(stats.nonBackground > 0.02 * png.width * png.height, `only ${stats.nonBackground} drawn pixels`);
    const state = await page.evaluate(() => globalThis.splinelabPage.getState());
    assert.equal(state.demo, 'bezier');
    assert.equal(state.version, 1);
    assert.equal(state.points.length, 4);
    assert.deepEqual(problems, []);
    await context.close();
  }],
  ['dragging a control point moves it in the state and in the pixels', async () => {
    const { page, context, problems } = await openDemo('bezier');
    const before = await page.evaluate(() => globalThis.splinelabPage.getState());
    const shotBefore = await canvasShot(page);
    const { from, to } = await dragHandle(page, 1, 90, 70);
    const after = await page.evaluate(() => globalThis.splinelabPage.getState());
    const shotAfter = await canvasShot(page, path.join(out, 'bezier-dragged.png'));
    // State: P1 moved right and down on screen = +x, -y in world (y up); the others stayed.
    assert.ok(after.points[1][0] > before.points[1][0] + 0.1, `x ${before.points[1][0]} -> ${after.points[1][0]}`);
    assert.ok(after.points[1][1] < before.points[1][1] - 0.1, `y ${before.points[1][1]} -> ${after.points[1][1]}`);
    for (const i of [0, 2, 3]) assert.deepEqual(after.points[i], before.points[i]);
    // The handle is now where the mouse let go.
    const [hx, hy] = (await page.evaluate(() => globalThis.splinelabPage.handles()))[1];
    assert.ok(Math.hypot(hx - to[0], hy - to[1]) < 2, `handle at ${hx},${hy}, expected ${to}`);
    // Pixels: the point's blue is drawn at the new place, and the old place changed.
    // Still under the mouse, it shows the hover highlight (orange in the light theme)...
    const [r, g, b] = pixel(shotAfter, to[0], to[1]);
    assert.ok(r > 200 && g > 100 && g < 180 && b < 60, `hover colour at the new handle position: ${r},${g},${b}`);
    // ...and its normal blue once the mouse leaves.
    const canvasBox = await page.locator('#canvas').boundingBox();
    await page.mouse.move(canvasBox.x + canvasBox.width - 5, canvasBox.y + canvasBox.height - 5);
    await waitFrames(page, 3);
    const [r2, g2, b2] = pixel(await canvasShot(page), to[0], to[1]);
    assert.ok(b2 > 150 && r2 < 80, `colour at the new handle position: ${r2},${g2},${b2}`);
    const box = (p) => ({ x: Math.round(p[0]) - 8, y: Math.round(p[1]) - 8, w: 16, h: 16 });
    assert.ok(changedPixels(shotBefore, shotAfter, box(from)) > 40, 'the old handle position did not change');
    assert.ok(changedPixels(shotBefore, shotAfter, box(to)) > 40, 'the new handle position did not change');
    assert.deepEqual(problems, []);
    await context.close();
  }],
  ['an invalid shared state shows a notice and keeps the default scene', async () => {
    const { page, context, problems } = await openDemo('bezier');
    const err = await page.evaluate(() => globalThis.splinelabPage.setState('{"version":1,"demo":"bezier","points":[[0,"x"]]}'));
    assert.match(err, /points.*\[0\].*pair of numbers/);
    const state = await page.evaluate(() => globalThis.splinelabPage.getState());
    assert.equal(state.points.length, 4);
    assert.deepEqual(problems, []);
    await context.close();
  }],
  ['a touch drag moves a control point', async () => {
    const { page, context, problems } = await openDemo('bezier', { width: 800, height: 1000 }, { hasTouch: true, isMobile: true });
    const before = await page.evaluate(() => globalThis.splinelabPage.getState());
    const { to } = await touchDragHandle(page, 2, -60, 50);
    const after = await page.evaluate(() => globalThis.splinelabPage.getState());
    assert.ok(after.points[2][0] < before.points[2][0] - 0.05, `x ${before.points[2][0]} -> ${after.points[2][0]}`);
    assert.ok(after.points[2][1] < before.points[2][1] - 0.05, `y ${before.points[2][1]} -> ${after.points[2][1]}`);
    const [hx, hy] = (await page.evaluate(() => globalThis.splinelabPage.handles()))[2];
    assert.ok(Math.hypot(hx - to[0], hy - to[1]) < 2, `handle at ${hx},${hy}, expected ${to}`);
    await canvasShot(page, path.join(out, 'bezier-touch.png'));
    assert.deepEqual(problems, []);
    await context.close();
  }],
  ['the canvas is sharp on high-DPI screens and follows resizes', async () => {
    const { page, context, problems } = await openDemo('bezier', { width: 1000, height: 700 }, { deviceScaleFactor: 2 });
    let s = await canvasBackingSize(page);
    assert.equal(s.width, Math.floor(s.cssWidth) * 2, JSON.stringify(s));
    assert.equal(s.height, Math.floor(s.cssHeight) * 2, JSON.stringify(s));
    await page.setViewportSize({ width: 700, height: 500 });
    await waitFrames(page, 4);
    const s2 = await canvasBackingSize(page);
    assert.ok(s2.cssWidth < s.cssWidth - 100, `css width ${s.cssWidth} -> ${s2.cssWidth}`);
    assert.equal(s2.width, Math.floor(s2.cssWidth) * 2, JSON.stringify(s2));
    assert.equal(s2.height, Math.floor(s2.cssHeight) * 2, JSON.stringify(s2));
    const png = await canvasShot(page, path.join(out, 'bezier-hidpi-resized.png'));
    assert.ok(colourStats(png).distinct > 50);
    assert.deepEqual(problems, []);
    await context.close();
  }],
  ['without WebGL the page says so instead of showing a blank canvas', async () => {
    const noGl = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: [...chromiumArgs, '--disable-webgl', '--disable-webgl2'] });
    const page = await noGl.newPage();
    await page.goto(`${server.url}bezier.html`);
    const status = page.locator('#status');
    await status.waitFor({ state: 'visible' });
    assert.match(await status.textContent(), /WebGL 2/);
    assert.equal(await status.getAttribute('class'), 'error');
    await page.screenshot({ path: path.join(out, 'bezier-no-webgl.png') });
    await noGl.close();
  }],
]);

await browser.close();
await server.close();
process.exit(ok ? 0 : 1);
