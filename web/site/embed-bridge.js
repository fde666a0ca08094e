// The host-page API of an embedded demo (docs/embedding.md), over
// window.postMessage. Every message is validated; with ?origins=a,b only
// those origins are answered and told about changes and exercise results.
(function () {
  'use strict';
  const MAX_STATE = 1 << 20;
  const MAX_SEED = 2 ** 53 - 1;
  // Each request type with the only keys it may carry.
  const TYPES = new Map([
    ['splinelab:get-state', ['type', 'id']],
    ['splinelab:set-state', ['type', 'id', 'state']],
    ['splinelab:get-result', ['type', 'id']],
    ['splinelab:set-exercise', ['type', 'id', 'exercise', 'seed']],
    ['splinelab:set-locale', ['type', 'id', 'locale']],
  ]);
  const LOCALE = /^[A-Za-z]{2,3}(-[A-Za-z0-9]{1,8}){0,3}$/;

  function parseOrigins(list) {
    if (!list) return null;
    const out = [];
    for (const item of list.split(',')) {
      try {
        const u = new URL(item.trim());
        if (u.protocol === 'http:' || u.protocol === 'https:') out.push(u.origin);
      } catch { /* not an origin: dropped */ }
    }
    return out;
  }

  // Returns an error string, or '' for a well-formed request.
  function validate(data) {
    if (data === null || typeof data !== 'object' || Array.isArray(data)) return 'a message must be an object';
    if (typeof data.type !== 'string' || !TYPES.has(data.type)) return 'unknown message type';
    for (const key of Object.keys(data)) if (!TYPES.get(data.type).includes(key)) return `unknown field "${key.slice(0, 40)}"`;
    if ('id' in data && !(typeof data.id === 'number' || (typeof data.id === 'string' && data.id.length <= 64)))
      return '"id" must be a number or a short string';
    if (data.type === 'splinelab:set-state') {
      if (typeof data.state === 'string') {
        if (data.state.length > MAX_STATE) return '"state" is too large';
      } else if (data.state === null || typeof data.state !== 'object') {
        return '"state" must be a state object or its JSON text';
      }
    }
    if (data.type === 'splinelab:set-locale' && !(typeof data.locale === 'string' && data.locale.length <= 35 && LOCALE.test(data.locale)))
      return '"locale" must be a language tag such as "ko"';
    if (data.type === 'splinelab:set-exercise') {
      const x = data.exercise;
      if (typeof x === 'string') {
        if (x.length > MAX_STATE) return '"exercise" is too large';
      } else if (x === null || typeof x !== 'object' || Array.isArray(x)) {
        return '"exercise" must be an exercise id, an exercise document or its JSON text';
      }
      if ('seed' in data && !(Number.isInteger(data.seed) && data.seed >= 0 && data.seed <= MAX_SEED) &&
          !(typeof data.seed === 'string' && data.seed.length >= 1 && data.seed.length <= 256))
        return '"seed" must be an integer from 0 to 2^53 − 1 or a text of up to 256 characters';
    }
    return '';
  }

  // A request about exercises, answered once the exercise API has it done.
  async function exerciseRequest(data, id) {
    const exercises = globalThis.SplineLabExercises;
    if (!exercises) return { type: 'splinelab:error', id, error: 'this page has no exercises' };
    if (data.type === 'splinelab:get-result') {
      const result = exercises.result();
      return result ? { type: 'splinelab:exercise', id, ...result } : { type: 'splinelab:error', id, error: 'no exercise is open' };
    }
    const error = await exercises.open(data.exercise, 'seed' in data ? data.seed : undefined);
    return error ? { type: 'splinelab:result', id, ok: false, error } : { type: 'splinelab:result', id, ok: true };
  }

  function install(page, query) {
    const allowed = parseOrigins(query.get('origins'));
    const host = window.parent !== window ? window.parent : null;
    const targets = () => (allowed ? allowed : ['*']);

    window.addEventListener('message', (event) => {
      if (!host || event.source !== host) return;              // only the page that embeds us
      if (allowed && !allowed.includes(event.origin)) return;  // not on the list: ignored
      const data = event.data;
      const reply = (msg) => event.source.postMessage(msg, event.origin);
      const error = validate(data);
      const id = data && typeof data === 'object' && (typeof data.id === 'number' || typeof data.id === 'string') ? data.id : null;
      if (error) { reply({ type: 'splinelab:error', id, error }); return; }
      if (!page.ready) { reply({ type: 'splinelab:error', id, error: 'the demo is still starting' }); return; }
      if (data.type === 'splinelab:get-result' || data.type === 'splinelab:set-exercise') {
        exerciseRequest(data, id).then(reply);
      } else if (data.type === 'splinelab:set-locale') {
        // The page's language (web/site/i18n.js), the module's with it.
        globalThis.SplineLabI18n.set(data.locale).then((err) =>
          reply(err ? { type: 'splinelab:result', id, ok: false, error: err } : { type: 'splinelab:result', id, ok: true }));
      } else if (data.type === 'splinelab:get-state') {
        reply({ type: 'splinelab:state', id, state: page.getState() });
      } else {
        let text;
        try {
          text = typeof data.state === 'string' ? data.state : JSON.stringify(data.state);
        } catch {
          reply({ type: 'splinelab:result', id, ok: false, error: '"state" could not be serialised' });
          return;
        }
        if (text.length > MAX_STATE) { reply({ type: 'splinelab:result', id, ok: false, error: '"state" is too large' }); return; }
        const err = page.setState(text);
        reply(err ? { type: 'splinelab:result', id, ok: false, error: err } : { type: 'splinelab:result', id, ok: true });
      }
    });

    // After every Check, wherever it was pressed.
    if (host && globalThis.SplineLabExercises) {
      SplineLabExercises.onResult((result) => { for (const t of targets()) host.postMessage({ type: 'splinelab:exercise', ...result }, t); });
    }

    return {
      ready(demo) { if (host) for (const t of targets()) host.postMessage({ type: 'splinelab:ready', demo }, t); },
      changed(state) { if (host) for (const t of targets()) host.postMessage({ type: 'splinelab:changed', state }, t); },
    };
  }

  globalThis.SplineLabEmbed = { install, validate };
})();
