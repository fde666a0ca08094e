// Monkey test: random drags, clicks, double-clicks, wheel and keys on every
// demo page for a while (10 s each by default, about three minutes in all). It
// passes with no console error, no abort and a bounded wasm heap, and reports
// each page's peak heap.
//   node tests/browser/monkey.mjs --site build/wasm/site [--seconds 10] [--only id] [--report out.json]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, serveSite, runTests, option, readDemos, openPage } from './harness.mjs';

const site = path.resolve(option('--site', 'build/wasm/site'));
const seconds = Number(option('--seconds', process.env.SPLINELAB_MONKEY_SECONDS || '10'));
const only = option('--only', '');
const report = option('--report', '');
const HEAP_LIMIT = 256 << 20;

// A small deterministic generator, so a failure can be replayed by seed.
function rng(seed) {
  let s = seed >>> 0;
  return () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32);
}

const server = await serveSite(site);
const browser = await launchBrowser();
const results = {};
const keys = ['p', 'h', 'c', 't', 'k', 'w', 'n', 'l', 'e', 'i', 's', 'r', 'a', 'm', 'o', 'x', '1', '2', ' ', 'b', '?',
              'Escape', '+', '-', 'ArrowLeft', 'Delete'];

const tests = readDemos(site).filter((d) => !only || only.split(',').includes(d.id)).map((demo, n) => [
  `${demo.id}: ${seconds} s of random input`, async () => {
    const { page, context, problems } = await openPage(browser, `${server.url}${demo.id}.html`, { viewport: { width: 900, height: 640 } });
    page.on('filechooser', () => {});  // "Import state…" may be clicked at random
    page.on('download', (d) => d.cancel().catch(() => {}));
    const box = await page.locator('#canvas').boundingBox();
    const random = rng(1000 + n);
    const at = () => [box.x + random() * box.width, box.y + random() * box.height];
    let peak = 0, actions = 0;
    const end = Date.now() + seconds * 1000;
    while (Date.now() < end) {
      const r = random();
      const [x, y] = at();
      if (r < 0.35) {
        await page.mouse.move(x, y);
        await page.mouse.down();
        for (let k = 0; k < 4; ++k) await page.mouse.move(x + (random() - 0.5) * 200, y + (random() - 0.5) * 200);
        await page.mouse.up();
      } else if (r < 0.5) {
        await page.mouse.click(x, y, { button: random() < 0.7 ? 'left' : 'right' });
      } else if (r < 0.58) {
        await page.mouse.dblclick(x, y);
      } else if (r < 0.7) {
        await page.mouse.move(x, y);
        await page.mouse.wheel(0, (random() - 0.5) * 600);
      } else if (r < 0.93) {
        await page.keyboard.press(keys[Math.floor(random() * keys.length)]);
      } else {
        await page.keyboard.press(random() < 0.5 ? 'Control+z' : 'Control+Shift+z');
      }
      ++actions;
      if (actions % 10 === 0) {
        const heap = await page.evaluate(() => globalThis.splinelabPage.heapBytes());
        peak = Math.max(peak, heap);
        assert.ok(heap < HEAP_LIMIT, `heap ${heap} bytes`);
        assert.ok(await page.locator('#status').isHidden(), 'the page shows an error');
      }
    }
    peak = Math.max(peak, await page.evaluate(() => globalThis.splinelabPage.heapBytes()));
    const state = await page.evaluate(() => globalThis.splinelabPage.getState());
    assert.equal(state.demo, demo.id);
    results[demo.id] = { actions, peak_heap_mib: +(peak / 2 ** 20).toFixed(1) };
    console.log(`     ${demo.id}: ${actions} actions, peak wasm heap ${(peak / 2 ** 20).toFixed(1)} MiB`);
    assert.deepEqual(problems, []);
    await context.close();
  }]);

const ok = await runTests(tests);
if (report) fs.writeFileSync(report, JSON.stringify(results, null, 2) + '\n');
await browser.close();
await server.close();
process.exit(ok ? 0 : 1);
