// exercises.html: each embed snippet carries a relative address when the
// page is generated; here it becomes this site's absolute one, as the Share
// panel writes it (web/site/share-panel.js), so it works in any course page.
(function () {
  'use strict';
  for (const box of document.querySelectorAll('textarea[data-embed]')) {
    box.value = SplineLabShare.iframeSnippet(new URL(box.dataset.embed, location.href).href, box.dataset.title);
  }
})();
