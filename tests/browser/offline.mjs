// The offline copies (build/wasm/site/offline/<id>.html), opened from disk as
// a teacher would open a downloaded file: file:// URLs, every http(s) request
// refused. Each must start without console errors (a CSP refusal is one),
// draw, follow a drag and save the scene as a JSON download. The parts that
// are the same code on every page (the fragment restoring a scene, opening a
// scene file) are checked on the first demo, to keep the test short.
//   node tests/browser/offline.mjs --site build/wasm/site [--only id,id]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import {
  launchBrowser, watchPage, waitFrames, canvasShot, colourStats, runTests, option, readDemos, getState, pickHandle, dragHandle,
} from './harness.mjs';

const site = path.resolve(option('--site', 'build/wasm/site'));
const only = option('--only', '');
const demos = readDemos(site).filter((d) => !only || only.split(',').includes(d.id));
const browser = await launchBrowser();
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'splinelab-offline-'));

async function openOffline(url) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 }, deviceScaleFactor: 1, acceptDownloads: true });
  const refused = [];
  await context.route(/^https?:/, (route) => { refused.push(route.request().url()); return route.abort(); });
  const page = await context.newPage();
  const problems = watchPage(page, 'file://');
  await page.goto(url);
  await waitFrames(page, 3);
  return { page, context, problems, refused };
}

const tests = [];
for (const demo of demos) {
  const file = path.join(site, 'offline', `${demo.id}.html`);
  tests.push([`offline ${demo.id}: runs from disk without network, draws, a drag changes the scene, saves it as JSON`, async () => {
    assert.ok(fs.existsSync(file), `${file} is missing`);
    const url = pathToFileURL(file).href;
    const { page, context, problems, refused } = await openOffline(url);
    const png = await canvasShot(page);
    const stats = colourStats(png);
    assert.ok(stats.distinct > 30, `only ${stats.distinct} colours on the canvas`);
    assert.ok(stats.nonBackground > 0.01 * png.width * png.height, `only ${stats.nonBackground} drawn pixels`);

    const before = await getState(page);
    assert.equal(before.demo, demo.id);
    await dragHandle(page, await pickHandle(page), 70, 45);
    const after = await getState(page);
    assert.notDeepEqual(after, before, 'the drag did not change the state');

    await page.click('#share-button');
    assert.equal(await page.locator('#share-link').count(), 0, 'an offline copy offers a link');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#share-save')]);
    const saved = path.join(scratch, `${demo.id}.json`);
    await download.saveAs(saved);
    assert.deepEqual(JSON.parse(fs.readFileSync(saved, 'utf8')), after, 'the saved scene is not the current one');
    if (demo !== demos[0]) {
      assert.deepEqual([...problems, ...refused], []);
      await context.close();
      return;
    }

    // The fragment follows the edit, and opening the file with it restores the scene.
    await page.waitForFunction(() => /^#s=1[zj]\./.test(location.hash), null, { timeout: 10000 });
    const hash = await page.evaluate(() => location.hash);
    const reopened = await openOffline(url + hash);
    assert.deepEqual(await getState(reopened.page), after, 'the fragment did not restore the scene');
    assert.deepEqual([...reopened.problems, ...reopened.refused], []);
    await reopened.context.close();

    // Opening the saved file brings the scene back.
    await page.evaluate((s) => globalThis.splinelabPage.setState(s), before);
    assert.deepEqual(await getState(page), before);
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.click('#share-open')]);
    await chooser.setFiles(saved);
    await page.waitForFunction((want) => JSON.stringify(globalThis.splinelabPage.getState()) === want, JSON.stringify(after), { timeout: 10000 });

    assert.deepEqual(problems, []);
    assert.deepEqual(refused, [], 'the offline copy tried the network');
    await context.close();
  }]);
}

const ok = await runTests(tests);
await browser.close();
fs.rmSync(scratch, { recursive: true, force: true });
process.exit(ok ? 0 : 1);
