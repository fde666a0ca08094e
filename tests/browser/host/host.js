// Test host: ?src=<demo embed URL>. window.host.request(msg) resolves with the
// embed's reply to that message id, or 'timeout'.
(function () {
  const src = new URLSearchParams(location.search).get('src');
  const frame = document.getElementById('demo');
  const pending = new Map();
  const events = [];
  let nextId = 1;
  window.addEventListener('message', (e) => {
    if (e.source !== frame.contentWindow) return;
    events.push(e.data);
    if (e.data && pending.has(e.data.id)) { pending.get(e.data.id)(e.data); pending.delete(e.data.id); }
  });
  window.host = {
    events,
    request(msg, timeoutMs = 1500) {
      const id = nextId++;
      return new Promise((resolve) => {
        pending.set(id, resolve);
        frame.contentWindow.postMessage({ ...msg, id }, '*');
        setTimeout(() => { if (pending.has(id)) { pending.delete(id); resolve('timeout'); } }, timeoutMs);
      });
    },
    raw(data) { frame.contentWindow.postMessage(data, '*'); },
  };
  frame.src = src;
})();
