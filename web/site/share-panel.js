// The Share panel: a link and an <iframe> snippet that carry the current
// state in the fragment (online pages only: a file:// link means nothing to
// anyone else), and the scene as a JSON file to save and open again. Text
// only: nothing from the URL or the state is ever inserted as HTML.
(function () {
  'use strict';
  const { t } = globalThis.SplineLabI18n;
  // The <iframe> of an embed (docs/embedding.md), its attributes escaped.
  function iframeSnippet(src, title) {
    const esc = (s) => s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
    return `<iframe src="${esc(src)}" width="800" height="500" style="border:0" allow="fullscreen" title="${esc(title)}"></iframe>`;
  }
  function install(page) {
    const button = document.getElementById('share-button');
    const panel = document.getElementById('share-panel');
    if (!button || !panel) return;
    const link = panel.querySelector('#share-link');
    const snippet = panel.querySelector('#share-iframe');
    const title = document.title;

    async function refresh() {
      if (!link || !snippet) return;
      // An open exercise is shared as the exercise (web/site/exercise-page.js), not as the student's scene.
      const exercise = globalThis.SplineLabExercises ? await SplineLabExercises.link() : null;
      const base = new URL(exercise || location.href);
      if (!exercise) base.hash = 's=' + (await SplineLabUrlState.encode(JSON.stringify(page.getState())));
      base.searchParams.delete('embed');
      link.value = base.href;
      const embed = new URL(base.href);
      embed.searchParams.set('embed', '1');
      snippet.value = iframeSnippet(embed.href, title);
    }
    button.addEventListener('click', async () => {
      if (!page.ready) return;
      panel.hidden = !panel.hidden;
      if (!panel.hidden) await refresh();
    });
    for (const b of panel.querySelectorAll('[data-copy]')) {
      b.addEventListener('click', async () => {
        const field = panel.querySelector(b.dataset.copy);
        field.select();
        try { await navigator.clipboard.writeText(field.value); b.textContent = t('Copied'); }
        catch { b.textContent = t('Press Ctrl+C'); }
        setTimeout(() => { b.textContent = t('Copy'); }, 1500);
      });
    }
    panel.querySelector('#share-save').addEventListener('click', () => {
      const json = JSON.stringify(page.getState(), null, 2) + '\n';
      page.download(`${document.body.dataset.demo}-scene.json`, 'application/json', new TextEncoder().encode(json));
    });
    panel.querySelector('#share-open').addEventListener('click', () => page.importState());
    panel.querySelector('#share-close').addEventListener('click', () => { panel.hidden = true; });
  }
  globalThis.SplineLabShare = { install, iframeSnippet };
})();
