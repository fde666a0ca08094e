// Hostile documents through every way in: a shared link (#s=), an import (a
// file through the page's file chooser) and postMessage from an embedding
// host. Each one gives a notice (or a refusal reply), keeps the scene the
// page had, and leaves the page drawing frames with no console error.
//   node hostile_input.mjs --site build/wasm/site
import assert from 'node:assert/strict';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, serveSite, watchPage, waitFrames, openPage, getState, runTests, option } from './harness.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const site = option('--site', 'build/wasm/site');
const server = await serveSite(site);
const host = await serveSite(path.join(here, 'host'));
const browser = await launchBrowser();

// Two representative pages (every way in, every document, on each): one
// polynomial, one with knots and weights. --pages names others.
const pages = option('--pages', 'bezier,nurbs').split(',');

// Documents as JSON text, so that literals JSON.stringify cannot write
// (1e999, NaN) are part of the attack.
function hostileDocuments(demo) {
  const doc = (fields) => JSON.stringify({ version: 1, demo, ...fields });
  const deep = '['.repeat(5000) + ']'.repeat(5000);
  return {
    'beyond the coordinate limit': doc({ points: [[2e6, 0], [0, 1], [1, 0], [1, 1]] }),
    '1e308 coordinates': doc({ points: [[1e308, -1e308], [-1e308, 1e308], [1e308, 1e308], [0, 0]] }),
    'overflowing literal': `{"version": 1, "demo": "${demo}", "points": [[1e999, 0], [0, 1], [1, 0]]}`,
    'NaN literal': `{"version": 1, "demo": "${demo}", "points": [[NaN, 0], [0, 1], [1, 0]]}`,
    'NaN-ish strings': doc({ points: [['NaN', 'Infinity'], ['-inf', '1e400'], [0, 0]] }),
    'deep nesting': `{"version": 1, "demo": "${demo}", "points": ${deep}}`,
    'more points than the limit': doc({ points: Array.from({ length: 100001 }, (_, i) => [i % 10, 0]) }),
    'larger than 1 MiB': doc({ points: Array.from({ length: 150000 }, () => [0.123456789, 0.987654321]) }),
    'wrong types': doc({ points: 'abc', closed: 1, degree: '3', levels: [], weights: {} }),
    'huge tangents and weights': doc({ points: [[0, 0], [1, 1], [2, 0]], tangents: [[1e300, 0], [0, 0], [0, 0]],
                                       weights: [1e300, 1, 1] }),
  };
}

const tests = [];
const running = async (page) => {
  await waitFrames(page, 3);
  assert.ok(await page.locator('#status').isHidden(), 'the page shows an error instead of the demo');
};

for (const demo of pages) {
  tests.push([`${demo}: hostile links show a notice and the default scene`, async () => {
    const fresh = await openPage(browser, `${server.url}${demo}.html`);
    const defaults = await getState(fresh.page);
    // A link is decoded and then read like an import, which the next test
    // tries with every document; a fresh page load per document is costly, so
    // links carry one document of each kind of attack (numbers, syntax, depth, size).
    const encoded = {};
    const viaLink = ['1e308 coordinates', 'NaN literal', 'deep nesting', 'larger than 1 MiB'];
    for (const [name, text] of Object.entries(hostileDocuments(demo)).filter(([n]) => viaLink.includes(n)))
      encoded[name] = await fresh.page.evaluate((t) => SplineLabUrlState.encode(t), text);
    await fresh.context.close();
    for (const [name, value] of Object.entries(encoded)) {
      const { page, context, problems } = await openPage(browser, `${server.url}${demo}.html#s=${value}`);
      const notice = await page.evaluate(() => globalThis.splinelabPage.notice());
      assert.ok(notice.length > 10, `${name}: no notice`);
      assert.deepEqual(await getState(page), defaults, `${name}: not the default scene`);
      await running(page);
      assert.deepEqual(problems, [], name);
      await context.close();
    }
  }]);

  tests.push([`${demo}: hostile imports show a notice and keep the scene`, async () => {
    const { page, context, problems } = await openPage(browser, `${server.url}${demo}.html`);
    const before = await getState(page);
    for (const [name, text] of Object.entries(hostileDocuments(demo))) {
      const chooser = page.waitForEvent('filechooser');
      await page.evaluate(() => globalThis.splinelabPage.importState());
      await (await chooser).setFiles({ name: 'scene.json', mimeType: 'application/json', buffer: Buffer.from(text) });
      await page.waitForFunction(() => globalThis.splinelabPage.notice().length > 10, null, { timeout: 10000 });
      assert.deepEqual(await getState(page), before, `${name}: the scene changed`);
      await running(page);
      // Clear the notice with a valid import of the same scene before the next case.
      await page.evaluate((s) => globalThis.splinelabPage.setState(s), before);
    }
    assert.deepEqual(problems, []);
    await context.close();
  }]);

  tests.push([`${demo}: hostile set-state messages are refused and keep the scene`, async () => {
    const embedUrl = `${server.url}${demo}.html?embed=1&origins=${encodeURIComponent(host.url.replace(/\/$/, ''))}`;
    const context = await browser.newContext({ viewport: { width: 800, height: 600 } });
    const page = await context.newPage();
    const problems = watchPage(page, 'http://127.0.0.1');
    await page.goto(`${host.url}index.html?src=${encodeURIComponent(embedUrl)}`);
    await page.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
    const before = (await page.evaluate(() => window.host.request({ type: 'splinelab:get-state' }))).state;
    for (const [name, text] of Object.entries(hostileDocuments(demo))) {
      const reply = await page.evaluate((t) => window.host.request({ type: 'splinelab:set-state', state: t }, 5000), text);
      assert.notEqual(reply, 'timeout', `${name}: no reply`);
      // Refused either by the bridge's checks (a splinelab:error reply) or by
      // the state reader (a splinelab:result with ok false).
      assert.ok(reply.type === 'splinelab:error' || reply.ok === false, `${name}: accepted`);
      assert.ok(typeof reply.error === 'string' && reply.error.length > 10 && reply.error.length < 400, `${name}: ${reply.error}`);
      const now = await page.evaluate(() => window.host.request({ type: 'splinelab:get-state' }));
      assert.deepEqual(now.state, before, `${name}: the scene changed`);
    }
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

const ok = await runTests(tests);
await browser.close();
await server.close();
await host.close();
process.exit(ok ? 0 : 1);
