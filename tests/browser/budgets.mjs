// Web budgets (lecture-hall ready), measured in headless chromium:
//   - bytes transferred for a first visit to one demo page (gzip)  enforced at
//     FIRST_VISIT_KIB; the goal is 450 KiB
//   - the same in Korean (?lang=ko: the catalog and the font too)  <= 650 KiB;
//     then a second Korean page: catalog and font from the cache   <= 8 KiB
//   - each page's wasm module alone (gzip, level 9), the largest    enforced at
//     MODULE_KIB; the goal is 400 KiB
//   - a second demo page after the first: its own HTML and module are new,
//     everything else (scripts, styles) comes from the cache         <= 8 KiB
//   - one offline copy (offline/<id>.html, on disk)                 <= 1.2 MiB
//   - navigation to the first drawn frame, empty cache (in a running
//     browser, see below): its commands issued                       goal 1.0 s
//     and carried out by the GPU, a fence later (the stricter measure) reported
//   - CPU time of a frame's own work (update + tessellation + ImGui), mean
//     over 120 frames, B-spline demo with all overlays: 1,000 points <= 8 ms,
//     10,000 points <= 16 ms
// Byte budgets are deterministic and fail the test when missed; the enforced
// byte limits sit a little above what the build reaches now, so that a regression fails,
// and the goals are reported beside them. Times depend on the machine and its
// load, so they are reported (and marked) but never fail a test: speed is
// for BENCHMARKS.md, not for timed tests.
//   node tests/browser/budgets.mjs --site build/wasm/site [--report budgets.json] [--markdown budgets.md]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { launchBrowser, serveSite, option, readDemos, waitFrames } from './harness.mjs';

const site = path.resolve(option('--site', 'build/wasm/site'));
const reportPath = option('--report', '');
const markdownPath = option('--markdown', '');
const demoList = readDemos(site);
const demos = demoList.map((d) => d.id);
const filesOf = (id) => demoList.find((d) => d.id === id).files;  // the page's module (make_site.mjs)
const server = await serveSite(site);
const browser = await launchBrowser();

// Sums the bytes on the wire (compressed, with headers) of every response,
// in all and by path.
async function transferred(page, action) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Network.enable');
  let bytes = 0;
  const urls = [];
  const pathOf = new Map();
  const byPath = {};
  cdp.on('Network.responseReceived', (e) => {
    const where = e.response.url.replace(server.url, '');
    pathOf.set(e.requestId, where);
    urls.push(`${e.response.status} ${where}`);
  });
  cdp.on('Network.loadingFinished', (e) => {
    bytes += e.encodedDataLength;
    const where = pathOf.get(e.requestId) || '?';
    byPath[where] = (byPath[where] || 0) + e.encodedDataLength;
  });
  await action();
  await page.waitForLoadState('networkidle');
  await cdp.detach();
  return { bytes, urls, byPath };
}

// 353 / 321 KiB (the largest page module, bezier's) since each page loads a
// module with its own demo only (web/CMakeLists.txt); with all 16 demos in one
// module it was 566 / 534, 694 / 631 with the trimmed SDL2, 702 / 638 with
// all of SDL (BENCHMARKS.md, "Web module bytes by part"). Exercises (the
// reader, variants, grading and the checks of the page's own scene: each demo
// registers its scene support, core/exercise/scene_support.hpp) brought them
// to about 436 / 401 KiB on the wire (the largest module, bspline's); the
// exercise documents themselves load on demand. Enforced just above the
// build, so a regression shows, and below the goals of 450 / 400 + 10.
// The language switch and the pages' translation runtime (web/site/i18n.js,
// 5 KiB) took the first visit to 443 KiB with the old module; it is now
// enforced at the goal itself, 450 KiB.
const FIRST_VISIT_KIB = 450;
const MODULE_KIB = 410;
const rows = [];
const add = (name, value, unit, goal, enforced) => {
  const met = value <= goal;
  rows.push({ name, value, unit, goal, met, enforced });
  console.log(`${met ? 'met   ' : 'MISSED'} ${name}: ${value} ${unit} (budget ${goal} ${unit})${enforced ? '' : ' [reported]'}`);
};

// A student clicks the course link in a browser that is already running: its
// GPU process is up. A browser launched a moment ago starts it (SwiftShader's
// too) on the page's first WebGL context, which added 300 to 700 ms to the
// first frame here. So a throwaway context, sharing no cache with the
// measured one, makes one WebGL context first; the first visit's HTTP cache
// is still empty.
{
  const warm = await browser.newContext();
  const blank = await warm.newPage();
  await blank.setContent('<canvas></canvas>');
  assert.ok(await blank.evaluate(() => !!document.querySelector('canvas').getContext('webgl2')), 'no WebGL 2 in this browser');
  await warm.close();
}
const context = await browser.newContext({ viewport: { width: 1200, height: 800 } });
const page = await context.newPage();

// A new window of Chromium 156 loads its own omnibox popup, a WebUI page
// (chrome://omnibox-popup.top-chrome) in a renderer of its own: about 1.6 s
// of CPU on this two-core machine, and compositor frames on the GPU thread the
// demo's WebGL waits for. Measured straight after the window opened, the demo
// shared the machine with it: the first frame took 1062 ms (median of 16
// fresh browsers, 865 to 1394), and 595 ms (494 to 668) once it had finished.
// A student's window has long finished that when the link is clicked, so the
// visit starts once the browser's processes have gone quiet: two windows of
// IDLE_WINDOW_MS in a row in which they used less than a fifth of one core.
const IDLE_WINDOW_MS = 250;
async function browserQuiet(timeoutMs = 10000) {
  const cdp = await browser.newBrowserCDPSession();
  try {
    return await watchUntilQuiet(cdp, timeoutMs);
  } catch (e) {  // a browser without SystemInfo.getProcessInfo: measured as it is
    return { waitedMs: 0, quiet: false, why: e.message.split('\n')[0] };
  } finally {
    await cdp.detach();
  }
}
async function watchUntilQuiet(cdp, timeoutMs) {
  const cpuSeconds = async () => (await cdp.send('SystemInfo.getProcessInfo')).processInfo.reduce((sum, p) => sum + p.cpuTime, 0);
  const start = Date.now();
  let last = await cpuSeconds();
  let quietWindows = 0;
  while (quietWindows < 2 && Date.now() - start < timeoutMs) {
    await new Promise((resolve) => setTimeout(resolve, IDLE_WINDOW_MS));
    const now = await cpuSeconds();
    quietWindows = now - last < 0.2 * IDLE_WINDOW_MS / 1000 ? quietWindows + 1 : 0;
    last = now;
  }
  return { waitedMs: Date.now() - start, quiet: quietWindows >= 2 };
}
const settled = await browserQuiet();
console.log(settled.quiet ? `the new window went quiet after ${settled.waitedMs} ms`
  : `the browser was still busy after ${settled.waitedMs} ms${settled.why ? ` (${settled.why})` : ''}; the first frame below shares the machine with it`);
const first = demos.includes('bezier') ? 'bezier' : demos[0];
const second = demos.find((d) => d !== first) || first;
const visit1 = await transferred(page, () => page.goto(`${server.url}${first}.html`));
await waitFrames(page, 3);
add(`first visit to ${first}.html`, Math.round(visit1.bytes / 1024), 'KiB', FIRST_VISIT_KIB, true);
add(`first visit to ${first}.html, goal`, Math.round(visit1.bytes / 1024), 'KiB', 450, false);
// Every page's module, not only the first page's: the largest is the budget.
const moduleGzip = (id) => zlib.gzipSync(fs.readFileSync(path.join(site, filesOf(id).wasm)), { level: 9 }).length;
const sizes = demos.map((id) => [id, moduleGzip(id)]).sort((a, b) => b[1] - a[1]);
console.log('page modules, gzip KiB:', sizes.map(([id, n]) => `${id} ${(n / 1024).toFixed(1)}`).join(', '));
add(`largest page module, ${sizes[0][0]} (gzip)`, Math.round(sizes[0][1] / 1024), 'KiB', MODULE_KIB, true);
add('largest page module (gzip), goal', Math.round(sizes[0][1] / 1024), 'KiB', 400, false);
const offlineBytes = fs.statSync(path.join(site, 'offline', `${first}.html`)).size;
add(`offline copy offline/${first}.html (on disk)`, Math.round(offlineBytes / 1024), 'KiB', 1229, true);
// The first frame's two milestones (web/site/splinelab-page.js): its commands
// issued, the goal's measure since the test began, and carried out by the GPU.
await page.waitForFunction(() => globalThis.splinelabPage.firstFrameDrawnMs > 0, null, { timeout: 30000 });
const firstFrameMs = await page.evaluate(() => globalThis.splinelabPage.firstFrameMs);
const firstFrameDrawnMs = await page.evaluate(() => globalThis.splinelabPage.firstFrameDrawnMs);
const timing = await page.evaluate(() => ({ ...globalThis.splinelabPage.timing,
  responseEndMs: performance.getEntriesByType('navigation')[0].responseEnd,
  domContentLoadedMs: performance.getEntriesByType('navigation')[0].domContentLoadedEventEnd,
  wasmResponseEndMs: (performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm')) || {}).responseEnd }));
console.log('first visit milestones (ms since navigation start):', JSON.stringify(timing, (k, v) => (typeof v === 'number' ? Math.round(v) : v)));
const visit2 = await transferred(page, () => page.goto(`${server.url}${second}.html`));
await waitFrames(page, 3);
const ownFiles = [`${second}.html`, filesOf(second).js, filesOf(second).wasm];
const shared = Object.entries(visit2.byPath).filter(([where]) => !ownFiles.includes(where));
console.log(`then ${second}.html: ${Math.round(visit2.bytes / 1024)} KiB in all; shared files again:`,
  shared.map(([where, n]) => `${where} ${n} B`).join(', ') || 'none');
add(`then ${second}.html: shared scripts and styles again`, Math.round(shared.reduce((n, [, b]) => n + b, 0) / 1024), 'KiB', 8, true);
add('navigation to first drawn frame, empty cache', Math.round(firstFrameMs), 'ms', 1000, false);
add('navigation to first frame carried out by the GPU (fence)', Math.round(firstFrameDrawnMs), 'ms', 1000, false);

// Frame cost with many points and every overlay on.
async function frameCost(count) {
  if (!demos.includes('bspline')) return null;
  await page.goto(`${server.url}bspline.html`);
  await waitFrames(page, 3);
  const points = Array.from({ length: count }, (_, i) => {
    const a = (i / count) * Math.PI * 6;
    return [Math.cos(a) * (1 + i / count) * 3, Math.sin(a) * (1 + i / count) * 3];
  });
  const err = await page.evaluate((pts) => {
    const s = globalThis.splinelabPage.getState();
    s.points = pts;
    s.knots = 'open-uniform';
    if (s.overlays) for (const k of Object.keys(s.overlays)) s.overlays[k] = true;
    return globalThis.splinelabPage.setState(s);
  }, points);
  assert.equal(err, '', `loading ${count} points: ${err}`);
  await waitFrames(page, 130);
  return page.evaluate(() => globalThis.splinelabPage.frameMs());
}
// The same first visit in Korean (?lang=ko), in a context of its own with an
// empty cache: the page, its module, the catalog (i18n/ko.json) and the
// locale's font (fonts/ko.ttf, the glyphs the catalog uses); then another
// page, which gets the catalog and the font from the cache.
const KOREAN_FIRST_VISIT_KIB = 650;
if (fs.existsSync(path.join(site, 'i18n', 'ko.json'))) {
  const koContext = await browser.newContext({ viewport: { width: 1200, height: 800 } });
  const koPage = await koContext.newPage();
  const ko1 = await transferred(koPage, () => koPage.goto(`${server.url}${first}.html?lang=ko`));
  await waitFrames(koPage, 3);
  assert.equal(await koPage.evaluate(() => document.documentElement.lang), 'ko', 'the Korean visit is not in Korean');
  const localeFiles = Object.entries(ko1.byPath).filter(([where]) => /^(i18n|fonts)\//.test(where));
  console.log(`Korean first visit: locale files ${localeFiles.map(([where, n]) => `${where} ${(n / 1024).toFixed(1)} KiB`).join(', ')}`);
  add(`first visit to ${first}.html?lang=ko`, Math.round(ko1.bytes / 1024), 'KiB', KOREAN_FIRST_VISIT_KIB, true);
  const ko2 = await transferred(koPage, () => koPage.goto(`${server.url}${second}.html?lang=ko`));
  await waitFrames(koPage, 3);
  const koShared = Object.entries(ko2.byPath).filter(([where]) => !ownFiles.includes(where.replace(/\?.*$/, '')));
  add(`then ${second}.html?lang=ko: shared scripts, styles, catalog and font again`,
    Math.round(koShared.reduce((n, [, b]) => n + b, 0) / 1024), 'KiB', 8, true);
  await koContext.close();
} else {
  console.log('no Korean catalog in the site (i18n/ko.json): the Korean first visit is not measured');
}

for (const [count, goal] of [[1000, 8], [10000, 16]]) {
  // A time is never a failure: a machine too loaded to draw 130 frames within
  // the harness's wait gets a note in the report instead of a number.
  let ms;
  try {
    ms = await frameCost(count);
  } catch (e) {
    if (e.name !== 'TimeoutError') throw e;
    console.log(`not measured: frame work with ${count} points (${e.message.split('\n')[0]})`);
    continue;
  }
  if (ms === null) console.log('skipped frame cost: no bspline demo');
  else add(`frame work, B-spline with ${count} points, all overlays`, +ms.toFixed(2), 'ms', goal, false);
}

await browser.close();
await server.close();

const load = fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
if (reportPath) fs.writeFileSync(reportPath, JSON.stringify({ load, rows, timing, settled, first_visit: visit1.urls, second_visit: visit2.urls }, null, 2) + '\n');
if (markdownPath) {
  const md = ['| budget | measured | limit | status |', '| --- | --- | --- | --- |',
    ...rows.map((r) => `| ${r.name} | ${r.value} ${r.unit} | ${r.goal} ${r.unit} | ${r.met ? 'met' : '**MISSED**'} |`),
    '', `Load average during the run: ${load}. The first visit began ${settled.quiet ? `when the new window had gone quiet, ${settled.waitedMs} ms after it opened`
      : `while the browser was still busy, ${settled.waitedMs} ms after the window opened`}.`, ''].join('\n');
  fs.writeFileSync(markdownPath, md);
}
const failed = rows.filter((r) => r.enforced && !r.met);
console.log(`${rows.length - failed.length} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
