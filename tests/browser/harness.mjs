// Shared plumbing for the browser tests: Debian's chromium driven by
// playwright-core (never a downloaded browser), the site served on loopback,
// console-error capture, and PNG pixel access.
import fs from 'node:fs';
import path from 'node:path';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';
import { createStaticServer, listen } from '../../scripts/static_server.mjs';

export const chromiumArgs = [
  '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--disable-quic',
];

export async function launchBrowser() {
  // playwright-core gives every launch a fresh, temporary --user-data-dir.
  return chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: chromiumArgs });
}

export async function serveSite(root, host = '127.0.0.1') {
  const server = createStaticServer(root);
  const where = await listen(server, host, 0);
  return { ...where, close: () => new Promise((r) => server.close(r)) };
}

// Records console errors, page errors and requests that leave the origin.
export function watchPage(page, origin) {
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) problems.push(`foreign request: ${u}`);
  });
  page.on('requestfailed', (r) => problems.push(`failed request: ${r.url()}`));
  return problems;
}

// Waits until the demo has drawn `frames` more frames.
export async function waitFrames(page, frames = 3) {
  await page.waitForFunction(() => globalThis.splinelabPage && globalThis.splinelabPage.ready, null, { timeout: 20000 });
  const start = await page.evaluate(() => globalThis.splinelabPage.frameCount());
  await page.waitForFunction((n) => globalThis.splinelabPage.frameCount() >= n, start + frames, { timeout: 20000 });
}

export async function canvasShot(page, file) {
  const buf = await page.locator('#canvas').screenshot();
  if (file) {
    fs.mkdirSync(path.dirname(file), { recursive: true });
    fs.writeFileSync(file, buf);
  }
  return PNG.sync.read(buf);
}

export function pixel(png, x, y) {
  const i = (png.width * Math.round(y) + Math.round(x)) * 4;
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

// How many distinct colours, and how many pixels differ from the most common one.
export function colourStats(png) {
  const counts = new Map();
  for (let i = 0; i < png.data.length; i += 4) {
    const key = (png.data[i] << 16) | (png.data[i + 1] << 8) | png.data[i + 2];
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const top = Math.max(...counts.values());
  return { distinct: counts.size, nonBackground: png.width * png.height - top };
}

// Pixels whose colour differs between two same-sized images, inside a box.
export function changedPixels(a, b, box = { x: 0, y: 0, w: a.width, h: a.height }) {
  let n = 0;
  for (let y = Math.max(0, box.y); y < Math.min(a.height, box.y + box.h); ++y)
    for (let x = Math.max(0, box.x); x < Math.min(a.width, box.x + box.w); ++x) {
      const i = (a.width * y + x) * 4;
      if (Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) + Math.abs(a.data[i + 2] - b.data[i + 2]) > 30) ++n;
    }
  return n;
}

export function option(name, fallback) {
  const i = process.argv.indexOf(name);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

export function readDemos(site) {
  return JSON.parse(fs.readFileSync(path.join(site, 'demos.json'), 'utf8'));
}

// Opens a page in a fresh context and waits for the demo's first frames.
export async function openPage(browser, url, contextOptions = {}) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, deviceScaleFactor: 1, ...contextOptions });
  const page = await context.newPage();
  const problems = watchPage(page, new URL(url).origin + '/');
  await page.goto(url);
  await waitFrames(page, 3);
  return { page, context, problems };
}

export const getState = (page) => page.evaluate(() => globalThis.splinelabPage.getState());
export const getHandles = (page) => page.evaluate(() => globalThis.splinelabPage.handles());

// The handle nearest the canvas centre that is well inside the canvas.
export async function pickHandle(page) {
  const box = await page.locator('#canvas').boundingBox();
  const handles = await getHandles(page);
  let best = -1, bestD = Infinity;
  handles.forEach(([x, y], i) => {
    const inside = x > 30 && y > 40 && x < box.width - 30 && y < box.height - 30;
    const d = Math.hypot(x - box.width * 0.6, y - box.height * 0.5);
    if (inside && d < bestD) { best = i; bestD = d; }
  });
  if (best < 0) throw new Error(`no handle inside the canvas: ${JSON.stringify(handles)}`);
  return best;
}

// Presses on handle `index` and drags it by (dx, dy) CSS pixels, with the
// mouse or (touch = true) a finger through the DevTools protocol.
export async function dragHandle(page, index, dx, dy, { touch = false, steps = 6 } = {}) {
  const box = await page.locator('#canvas').boundingBox();
  const [hx, hy] = (await getHandles(page))[index];
  const x = box.x + hx, y = box.y + hy;
  const cdp = touch ? await page.context().newCDPSession(page) : null;
  const at = (k) => ({ x: x + (dx * k) / steps, y: y + (dy * k) / steps });
  if (touch) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [at(0)] });
  } else {
    await page.mouse.move(x, y);
    await waitFrames(page, 1);
    await page.mouse.down();
  }
  await waitFrames(page, 2);
  for (let k = 1; k <= steps; ++k) {
    if (touch) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [at(k)] });
    else await page.mouse.move(at(k).x, at(k).y);
    await waitFrames(page, 1);
  }
  if (touch) await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  else await page.mouse.up();
  await waitFrames(page, 3);
  return { from: [hx, hy], to: [hx + dx, hy + dy] };
}

// A tiny runner: sequential named tests, a closing "N passed, N failed" line.
export async function runTests(tests) {
  let passed = 0, failed = 0;
  for (const [name, fn] of tests) {
    const t0 = Date.now();
    try {
      await fn();
      ++passed;
      console.log(`ok   ${name} (${Date.now() - t0} ms)`);
    } catch (e) {
      ++failed;
      console.log(`FAIL ${name}: ${e && e.stack ? e.stack : e}`);
    }
  }
  console.log(`${passed} passed, ${failed} failed`);
  return failed === 0;
}
