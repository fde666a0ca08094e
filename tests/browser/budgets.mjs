// Web budgets (issue: "within measured budgets"), measured in headless chromium:
//   - bytes transferred for a first visit to one demo page     <= 1 MB (gzip)
//   - new bytes for a second demo page after the first          <= 100 KB
//   - navigation to the first drawn frame                       <= 1.5 s
//   - CPU time of a frame's own work (update + tessellation + ImGui), mean
//     over 120 frames, B-spline demo with all overlays: 1,000 points <= 8 ms,
//     10,000 points <= 16 ms
// Byte budgets are deterministic and fail the test when missed. Times depend
// on the machine and its load, so they are reported (and marked) but never
// fail a test: speed is for BENCHMARKS.md, not for timed tests.
//   node tests/browser/budgets.mjs --site build/wasm/site [--report budgets.json] [--markdown budgets.md]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, serveSite, option, readDemos, waitFrames } from './harness.mjs';

const site = path.resolve(option('--site', 'build/wasm/site'));
const reportPath = option('--report', '');
const markdownPath = option('--markdown', '');
const demos = readDemos(site).map((d) => d.id);
const server = await serveSite(site);
const browser = await launchBrowser();

// Sums the bytes on the wire (compressed, with headers) of every response.
async function transferred(page, action) {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Network.enable');
  let bytes = 0;
  const urls = [];
  cdp.on('Network.loadingFinished', (e) => { bytes += e.encodedDataLength; });
  cdp.on('Network.responseReceived', (e) => urls.push(`${e.response.status} ${e.response.url.replace(server.url, '')}`));
  await action();
  await page.waitForLoadState('networkidle');
  await cdp.detach();
  return { bytes, urls };
}

const rows = [];
const add = (name, value, unit, goal, enforced) => {
  const met = value <= goal;
  rows.push({ name, value, unit, goal, met, enforced });
  console.log(`${met ? 'met   ' : 'MISSED'} ${name}: ${value} ${unit} (budget ${goal} ${unit})${enforced ? '' : ' [reported]'}`);
};

const context = await browser.newContext({ viewport: { width: 1200, height: 800 } });
const page = await context.newPage();
const first = demos.includes('bezier') ? 'bezier' : demos[0];
const second = demos.find((d) => d !== first) || first;
const visit1 = await transferred(page, () => page.goto(`${server.url}${first}.html`));
await waitFrames(page, 3);
add(`first visit to ${first}.html`, Math.round(visit1.bytes / 1024), 'KiB', 1000, true);
const firstFrameMs = await page.evaluate(() => globalThis.splinelabPage.firstFrameMs);
const visit2 = await transferred(page, () => page.goto(`${server.url}${second}.html`));
await waitFrames(page, 3);
add(`then ${second}.html (new bytes)`, Math.round(visit2.bytes / 1024), 'KiB', 100, true);
add('navigation to first drawn frame', Math.round(firstFrameMs), 'ms', 1500, false);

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
for (const [count, goal] of [[1000, 8], [10000, 16]]) {
  const ms = await frameCost(count);
  if (ms === null) console.log('skipped frame cost: no bspline demo');
  else add(`frame work, B-spline with ${count} points, all overlays`, +ms.toFixed(2), 'ms', goal, false);
}

await browser.close();
await server.close();

const load = fs.readFileSync('/proc/loadavg', 'utf8').split(' ').slice(0, 3).join(' ');
if (reportPath) fs.writeFileSync(reportPath, JSON.stringify({ load, rows, first_visit: visit1.urls, second_visit: visit2.urls }, null, 2) + '\n');
if (markdownPath) {
  const md = ['| budget | measured | limit | status |', '| --- | --- | --- | --- |',
    ...rows.map((r) => `| ${r.name} | ${r.value} ${r.unit} | ${r.goal} ${r.unit} | ${r.met ? 'met' : '**MISSED**'} |`),
    '', `Load average during the run: ${load}.`, ''].join('\n');
  fs.writeFileSync(markdownPath, md);
}
const failed = rows.filter((r) => r.enforced && !r.met);
console.log(`${rows.length - failed.length} passed, ${failed.length} failed`);
process.exit(failed.length ? 1 : 0);
