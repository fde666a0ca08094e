// The pages in another language (web/site/i18n.js), in headless chromium:
//   - with ?lang=ko every page (each demo, the gallery, the exercise list)
//     loads with no console error, has <html lang="ko">, and axe (WCAG 2.0/2.1
//     A and AA, html-has-lang and valid-lang among them) finds no violation;
//     the page's own texts and the accessible mirror's are the catalog's
//     Korean, and the mirror carries lang="ko";
//   - the language switch is labelled and reached by keyboard, its choice
//     persists across a reload and onto another page;
//   - an embed with ?lang=ko stays Korean after the host sends a state and
//     after its fragment changes, and the Share link keeps ?lang=;
//   - the host's splinelab:set-locale message switches an embed, and a bad
//     locale is refused;
//   - a browser whose languages are ko-KR gets Korean unasked;
//   - an English visit requests nothing from i18n/ or fonts/.
// The catalog is the site's own (i18n/ko.json, made from po/ko.po by the
// build), so the test checks translations, not a fixed list of words.
//   node tests/browser/i18n.mjs --site build/wasm/site [--only bezier,bspline]
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import AxeBuilderModule from '@axe-core/playwright';
import { launchBrowser, serveSite, watchPage, waitFrames, runTests, option, readDemos, getState } from './harness.mjs';

const AxeBuilder = AxeBuilderModule.default || AxeBuilderModule;
const here = path.dirname(fileURLToPath(import.meta.url));
const site = path.resolve(option('--site', 'build/wasm/site'));
const only = option('--only', '');
const demos = readDemos(site).filter((d) => !only || only.split(',').includes(d.id));
const WCAG = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];
const LOCALE = 'ko';

const catalogFile = path.join(site, 'i18n', `${LOCALE}.json`);
assert.ok(fs.existsSync(catalogFile), `${catalogFile} is missing: the site build writes the catalogs to i18n/`);
const catalog = JSON.parse(fs.readFileSync(catalogFile, 'utf8'));
const locales = JSON.parse(fs.readFileSync(path.join(site, 'i18n', 'locales.json'), 'utf8'));
assert.ok(locales.some((l) => l.locale === LOCALE), `i18n/locales.json does not list ${LOCALE}`);
// The catalog's translation of an English text, or null.
const translation = (msgid) => (typeof catalog.messages[msgid] === 'string' && catalog.messages[msgid] ? catalog.messages[msgid] : null);
const HANGUL = /[\u1100-\u11ff\u3130-\u318f\uac00-\ud7af]/;

const server = await serveSite(site);
const host = await serveSite(path.join(here, 'host'));
const browser = await launchBrowser();
const newContext = (options = {}) => browser.newContext({ viewport: { width: 1000, height: 700 }, deviceScaleFactor: 1, locale: 'en-US', ...options });

async function axeClean(page, what) {
  const result = await new AxeBuilder({ page }).withTags(WCAG).analyze();
  const found = result.violations.map((v) => `${v.id} (${v.impact}): ${v.help} at ${v.nodes.map((n) => n.target.join(' ')).slice(0, 3).join(', ')}`);
  assert.deepEqual(found, [], `${what}: axe found violations`);
  const ran = new Set([...result.passes, ...result.violations, ...result.incomplete].map((r) => r.id));
  for (const rule of ['html-has-lang', 'valid-lang', 'html-lang-valid']) {
    if (rule === 'valid-lang' && !ran.has(rule)) continue;  // runs only where an element has a lang of its own
    assert.ok(ran.has(rule), `${what}: axe did not run ${rule}`);
  }
}

// The i18n/ and fonts/ files a page requested.
function localeRequests(page) {
  const seen = [];
  page.on('request', (r) => {
    const where = new URL(r.url()).pathname;
    if (/^\/(i18n|fonts)\//.test(where)) seen.push(where);
  });
  return seen;
}

const mirror = (frame) => frame.evaluate(() => globalThis.splinelabPage.mirror());
// The mirror rereads the module after a switch; its controls' labels then are the catalog's.
async function assertMirrorKorean(frame, english, what) {
  await frame.waitForFunction((lang) => document.getElementById('a11y') && document.getElementById('a11y').lang === lang, LOCALE, { timeout: 10000 });
  const translated = english.controls.map((c) => [c.label, translation(c.label)]).filter(([, ko]) => ko);
  if (!translated.length) return 0;
  await frame.waitForFunction((pairs) => {
    const m = globalThis.splinelabPage.mirror();
    return m && pairs.every(([, ko]) => m.controls.some((c) => c.label === ko));
  }, translated, { timeout: 10000 }).catch(async () => {
    throw new Error(`${what}: the mirror's controls are not the catalog's Korean: ${JSON.stringify((await mirror(frame)).controls.map((c) => c.label))}`);
  });
  // And the mirror's own DOM shows them.
  const shown = await frame.evaluate(() => document.getElementById('a11y-controls').textContent);
  assert.ok(translated.some(([, ko]) => shown.includes(ko)), `${what}: the mirror's controls show no Korean label`);
  return translated.length;
}

// A demo page in a fresh context, its first frames drawn.
async function openDemo(where, options) {
  const context = await newContext(options);
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  await page.goto(server.url + where);
  await waitFrames(page, 3);
  return { context, page, problems };
}

const tests = [];
let mirrorLabelsChecked = 0;

tests.push(['an English visit requests no catalog and no font, and shows the labelled switch', async () => {
  const context = await newContext();
  const page = await context.newPage();
  const problems = watchPage(page, server.url);
  const requested = localeRequests(page);
  for (const where of ['index.html', 'exercises.html', `${demos[0].id}.html`]) {
    await page.goto(server.url + where);
    if (where.endsWith(`${demos[0].id}.html`)) await waitFrames(page, 3);
    await page.waitForLoadState('load');
    // The page's choice of locale is made and, for another language, loaded when `ready` settles:
    // any catalog or font an English visit fetched would have been asked for by then.
    await page.evaluate(() => globalThis.SplineLabI18n.ready.then(() => true));
    assert.equal(await page.evaluate(() => document.documentElement.lang), 'en', `${where}: not English`);
    // The switch: a native select with a visible label, every listed language with its completeness.
    const options = await page.locator('#lang-switch option').allTextContents();
    assert.ok(options.length >= 2, `${where}: the switch lists ${JSON.stringify(options)}`);
    for (const l of locales) assert.ok(options.some((o) => o.startsWith(l.name) && /\d+%$/.test(o)), `${where}: no option for ${l.locale} with its completeness`);
    assert.ok(!options.some((o) => /en-XA/i.test(o)), `${where}: the pseudo-locale is listed`);
    assert.equal(await page.locator('label.lang-switch').filter({ has: page.locator('#lang-switch') }).count(), 1, `${where}: the switch has no label`);
    assert.ok(await page.locator('#lang-switch').isVisible(), `${where}: the switch is not visible`);
  }
  assert.deepEqual(requested, [], 'an English visit fetched locale files');
  assert.deepEqual(problems, []);
  await context.close();
}]);

for (const demo of demos) {
  tests.push([`${demo.id}.html?lang=${LOCALE}: no console error, <html lang>, axe clean, the page and the mirror in Korean`, async () => {
    // The English mirror first: its labels are the catalog's keys.
    const { context, page, problems } = await openDemo(`${demo.id}.html`);
    const english = await mirror(page);
    const requested = localeRequests(page);
    await page.goto(`${server.url}${demo.id}.html?lang=${LOCALE}`);
    await waitFrames(page, 3);
    assert.equal(await page.evaluate(() => document.documentElement.lang), LOCALE);
    assert.ok(requested.includes(`/i18n/${LOCALE}.json`), `the catalog was not fetched: ${JSON.stringify(requested)}`);
    assert.equal(requested.filter((r) => r === `/i18n/${LOCALE}.json`).length, 1, 'the catalog was fetched twice');
    // The page's own texts: the header's Share button, the demo's title where the catalog has it.
    const share = translation('Share');
    if (share) assert.equal((await page.locator('#share-button').textContent()).trim(), share);
    const title = translation(demo.title);
    if (title) assert.equal((await page.locator('h1').textContent()).trim(), title, 'the demo title is not the catalog\'s');
    mirrorLabelsChecked += await assertMirrorKorean(page, english, demo.id);
    // The notice a bad switch would show is not there, and the module took the catalog.
    assert.equal(await page.evaluate(() => globalThis.splinelabPage.notice()), '');
    await axeClean(page, `${demo.id}?lang=${LOCALE}`);
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

for (const where of ['index.html', 'exercises.html']) {
  tests.push([`${where}?lang=${LOCALE}: no console error, <html lang>, axe clean, Korean headings`, async () => {
    const context = await newContext();
    const page = await context.newPage();
    const problems = watchPage(page, server.url);
    await page.goto(`${server.url}${where}?lang=${LOCALE}`);
    await page.waitForFunction((l) => document.documentElement.lang === l, LOCALE, { timeout: 10000 });
    const h1 = (await page.locator('h1').textContent()).trim();
    const english = where === 'index.html' ? 'Interactive demos for teaching splines' : 'Exercises';
    if (translation(english)) assert.equal(h1, translation(english));
    if (where === 'index.html') {
      // Each card's title and summary from the C++ catalog, where it has them.
      const cards = await page.locator('.gallery h2').allTextContents();
      const demoTitles = readDemos(site).map((d) => translation(d.title)).filter(Boolean);
      for (const t of demoTitles) assert.ok(cards.includes(t), `the gallery does not show "${t}"`);
      // The sentence with a link inside keeps its link.
      assert.equal(await page.locator('.exercises-link a[href="exercises.html"]').count(), 1);
    }
    await axeClean(page, `${where}?lang=${LOCALE}`);
    assert.deepEqual(problems, []);
    await context.close();
  }]);
}

tests.push(['the switch: by keyboard, remembered across a reload and onto another page', async () => {
  const { context, page, problems } = await openDemo(`${demos[0].id}.html`);
  const english = await mirror(page);
  await page.locator('#lang-switch').focus();
  assert.equal(await page.evaluate(() => document.activeElement.id), 'lang-switch');
  await page.locator('#lang-switch').selectOption(LOCALE);
  await page.waitForFunction((l) => document.documentElement.lang === l, LOCALE, { timeout: 10000 });
  await assertMirrorKorean(page, english, 'after the switch');
  await page.reload();
  await waitFrames(page, 3);
  assert.equal(await page.evaluate(() => document.documentElement.lang), LOCALE, 'the choice was not remembered across a reload');
  assert.equal(await page.locator('#lang-switch').inputValue(), LOCALE);
  await page.goto(`${server.url}index.html`);
  await page.waitForFunction((l) => document.documentElement.lang === l, LOCALE, { timeout: 10000 });
  // Back to English, by the switch, without a reload.
  await page.locator('#lang-switch').selectOption('en');
  await page.waitForFunction(() => document.documentElement.lang === 'en', null, { timeout: 10000 });
  assert.equal((await page.locator('h1').textContent()).trim(), 'Interactive demos for teaching splines');
  assert.deepEqual(problems, []);
  await context.close();
}]);

tests.push(['a browser that prefers ko-KR gets Korean; ?lang=en still gives English', async () => {
  const { context, page, problems } = await openDemo(`${demos[0].id}.html`, { locale: 'ko-KR' });
  assert.equal((await page.evaluate(() => navigator.languages))[0], 'ko-KR');
  assert.equal(await page.evaluate(() => document.documentElement.lang), LOCALE);
  await page.goto(`${server.url}${demos[0].id}.html?lang=en`);
  await waitFrames(page, 3);
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
  assert.deepEqual(problems, []);
  await context.close();
}]);

// An embed in a host page on another origin (tests/browser/host/index.html).
async function embed(context, query) {
  const page = await context.newPage();
  const problems = watchPage(page, 'http://127.0.0.1');
  const src = `${server.url}${demos[0].id}.html?embed=1${query}`;
  await page.goto(`${host.url}index.html?src=${encodeURIComponent(src)}`);
  await page.waitForFunction(() => window.host.events.some((e) => e && e.type === 'splinelab:ready'), null, { timeout: 30000 });
  const frame = await (await page.locator('#demo').elementHandle()).contentFrame();
  await waitFrames(frame, 3);
  return { page, frame, problems };
}

tests.push([`an embed with ?lang=${LOCALE} stays Korean after a host set-state and a fragment change; Share keeps ?lang`, async () => {
  const context = await newContext();
  const english = await (async () => {
    const { frame } = await embed(context, '');
    return mirror(frame);
  })();
  const { page, frame, problems } = await embed(context, `&lang=${LOCALE}`);
  assert.equal(await frame.evaluate(() => document.documentElement.lang), LOCALE);
  // The compact switch sits in the stage, labelled, and shows Korean.
  assert.equal(await frame.locator('#stage label.lang-switch #lang-switch').count(), 1, 'no compact switch in the embed');
  assert.equal(await frame.locator('#lang-switch').inputValue(), LOCALE);
  await assertMirrorKorean(frame, english, 'embed');
  const state = await getState(frame);
  state.points = state.points.map(([x, y]) => [x + 0.25, y]);
  const reply = await page.evaluate((s) => window.host.request({ type: 'splinelab:set-state', state: s }, 5000), state);
  assert.deepEqual(reply, { type: 'splinelab:result', id: reply.id, ok: true });
  await waitFrames(frame, 3);
  assert.equal(await frame.evaluate(() => document.documentElement.lang), LOCALE, 'set-state dropped the locale');
  await assertMirrorKorean(frame, english, 'embed after set-state');
  await frame.evaluate(() => { location.hash = 's=garbage'; });
  await waitFrames(frame, 3);
  assert.equal(await frame.evaluate(() => document.documentElement.lang), LOCALE, 'a fragment change dropped the locale');
  assert.ok(new URL(frame.url()).searchParams.get('lang') === LOCALE, 'the embed lost ?lang');
  assert.deepEqual(problems, []);
  await context.close();

  // The Share panel's link and snippet keep ?lang= from the page's address.
  const { context: ctx2, page: p2, problems: p2problems } = await openDemo(`${demos[0].id}.html?lang=${LOCALE}`);
  await p2.locator('#share-button').click();
  await p2.waitForFunction(() => document.getElementById('share-link').value !== '', null, { timeout: 10000 });
  const link = new URL(await p2.locator('#share-link').inputValue());
  assert.equal(link.searchParams.get('lang'), LOCALE, `the share link lost ?lang: ${link.href}`);
  assert.ok((await p2.locator('#share-iframe').inputValue()).includes(`lang=${LOCALE}`), 'the embed snippet lost ?lang');
  assert.deepEqual(p2problems, []);
  await ctx2.close();
}]);

tests.push(['the host\'s splinelab:set-locale switches an English embed, and a bad locale is refused', async () => {
  const context = await newContext();
  const { page, frame, problems } = await embed(context, '');
  const english = await mirror(frame);
  assert.equal(await frame.evaluate(() => document.documentElement.lang), 'en');
  for (const bad of [{ type: 'splinelab:set-locale' }, { type: 'splinelab:set-locale', locale: 'not a tag' },
    { type: 'splinelab:set-locale', locale: 'ko', extra: 1 }]) {
    const reply = await page.evaluate((m) => window.host.request(m), bad);
    assert.equal(reply.type, 'splinelab:error', `accepted ${JSON.stringify(bad)}`);
  }
  const unknown = await page.evaluate(() => window.host.request({ type: 'splinelab:set-locale', locale: 'zz' }, 5000));
  assert.equal(unknown.ok, false, 'an unknown locale was accepted');
  assert.ok(unknown.error, 'an unknown locale was refused without a reason');
  const reply = await page.evaluate((l) => window.host.request({ type: 'splinelab:set-locale', locale: l }, 10000), LOCALE);
  assert.deepEqual(reply, { type: 'splinelab:result', id: reply.id, ok: true });
  assert.equal(await frame.evaluate(() => document.documentElement.lang), LOCALE);
  await assertMirrorKorean(frame, english, 'after set-locale');
  const back = await page.evaluate(() => window.host.request({ type: 'splinelab:set-locale', locale: 'en' }, 10000));
  assert.equal(back.ok, true);
  assert.equal(await frame.evaluate(() => document.documentElement.lang), 'en');
  // English again: the mirror shows the module's English labels.
  await frame.waitForFunction((labels) => globalThis.splinelabPage.mirror().controls.every((c, i) => c.label === labels[i]),
    english.controls.map((c) => c.label), { timeout: 10000 });
  assert.deepEqual(problems, []);
  await context.close();
}]);

const ok = await runTests(tests);
console.log(`mirror control labels checked against the catalog: ${mirrorLabelsChecked}`);
await browser.close();
await server.close();
await host.close();
process.exit(ok ? 0 : 1);
