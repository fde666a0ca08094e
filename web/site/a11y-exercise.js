// The exercise part of the accessible mirror (web/site/a11y-mirror.js): the
// prompt, each goal with its result in words, the questions as native form
// controls (a number input, a radio group), the hints shown so far, and the
// buttons Check, Hint, Show solution, Reset, New variant and Start over. The
// module grades and speaks each result in the mirror's live region; this only
// shows its data (SplineLabExercises, exercise-page.js) and sends its
// commands. Text only: nothing from an exercise is inserted as HTML.
(function () {
  'use strict';
  const { t, tn, format, label, N_ } = globalThis.SplineLabI18n;

  // `tools` are the mirror's own helpers: el(tag, attrs, text), rebuild(box, shape, make).
  function create(tools) {
    const { el, rebuild } = tools;
    const exercises = () => globalThis.SplineLabExercises;
    const box = el('section', { id: 'a11y-exercise', 'aria-label': t('Exercise') });
    const head = el('div');
    const questions = el('div', { id: 'a11y-exercise-questions' });
    const buttons = label(el('div', { id: 'a11y-exercise-buttons', role: 'group' }), 'Exercise actions', 'aria-label');
    const open = label(el('button', { type: 'button', id: 'a11y-exercise-open' }), 'Open exercise…');
    open.addEventListener('click', () => exercises() && exercises().openFile());
    box.append(head, questions, buttons);
    let shown = null;

    // A command of the module, which shows and says its result or refusal itself.
    const run = (cmd) => {
      if (exercises()) exercises().command(cmd);
      update(current(), true);
    };
    const button = (id, text, cmd) => {
      const b = label(el('button', { type: 'button', id: 'a11y-exercise-' + id }), text);
      b.addEventListener('click', () => (typeof cmd === 'function' ? cmd() : run(cmd)));
      return b;
    };
    buttons.append(
      button('check', N_('Check'), { action: 'check' }),
      button('hint', N_('Hint'), { action: 'hint' }),
      button('solution', N_('Show solution'), { action: 'solution' }),
      button('reset', N_('Reset'), { action: 'reset' }),
      button('new-variant', N_('New variant'), { action: 'new-variant' }),
      button('start-over', N_('Start over'), () => exercises().startOver().then(() => update(current(), true))));

    const current = () => (exercises() ? exercises().current() : null);

    function question(q, i) {
      const id = 'a11y-exercise-q' + i;
      const wrap = el('div', { class: 'a11y-control' });
      if (q.kind === 'choice') {
        const set = el('fieldset', { id });
        set.append(el('legend', {}, q.prompt));
        (q.options || []).forEach((text, k) => {
          const radio = el('input', { type: 'radio', name: id, id: `${id}-${k}`, value: String(k) });
          radio.addEventListener('change', () => run({ action: 'answer', id: q.id, value: k }));
          set.append(radio, el('label', { for: `${id}-${k}` }, typeof text === 'string' ? text : String(text && text.text)));
        });
        wrap.append(set);
      } else {
        const input = el('input', { type: 'number', step: 'any', id, inputmode: 'decimal' });
        input.addEventListener('change', () => {
          if (input.value.trim() !== '') run({ action: 'answer', id: q.id, value: Number(input.value) });
        });
        wrap.append(el('label', { for: id }, q.prompt), input);
      }
      wrap.append(el('span', { id: id + '-result', class: 'a11y-exercise-result' }));
      return wrap;
    }

    const verdict = (pass) => (pass ? t('passed') : t('not passed'));
    const list = (v) => (Array.isArray(v) ? v : []);

    // Shows `ex` (the module's exercise panel data, or null); `force` rereads the inputs too.
    function update(ex, force) {
      if (!ex || typeof ex !== 'object') {
        box.setAttribute('aria-label', t('Exercise: none open'));
        head.replaceChildren();
        questions.replaceChildren();
        questions.dataset.shape = '';
        buttons.hidden = true;
        shown = null;
        return;
      }
      box.setAttribute('aria-label', t('Exercise'));
      buttons.hidden = false;
      const checked = Boolean(ex.checked);
      // TRANSLATORS: {seed} is the variant's number; {attempt} the checks made, {attempts} how many are allowed.
      const made = ex.attempts > 0 ? format(t('Variant {seed}. Checks made: {attempt} of {attempts}.'), ex)
        : format(t('Variant {seed}. Checks made: {attempt}.'), ex);
      const score = checked
        ? format(ex.passed ? t('Score {score} of {max}: passed.') : t('Score {score} of {max}: not passed yet.'), ex)
        : format(tn('Up to {max} point.', 'Up to {max} points.', Number(ex.max)), ex);
      const status = `${made} ${score}` + (ex.check_blocked ? ` ${ex.check_blocked}` : '');
      const goals = el('ul', { id: 'a11y-exercise-goals', 'aria-label': t('Goals') });
      for (const g of list(ex.goals)) {
        // The last check's verdict, else the live tick while editing (where the exercise has them).
        const pass = checked ? g.pass : g.live_pass;
        const known = pass === true || pass === false;
        // TRANSLATORS: a goal's line: {goal} is the goal, {verdict} "passed" or "not passed", {measured} the value found.
        const words = !known ? format(t('{goal}.'), { goal: g.label })
          : checked && g.measured_text ? format(t('{goal}: {verdict} ({measured}).'), { goal: g.label, verdict: verdict(pass), measured: g.measured_text })
            : format(t('{goal}: {verdict}.'), { goal: g.label, verdict: verdict(pass) });
        goals.append(el('li', { 'data-goal': g.id, 'data-pass': known ? String(pass) : '' },
          checked && g.feedback ? `${words} ${g.feedback}` : words));
      }
      const parts = [el('h2', { id: 'a11y-exercise-title' }, format(t('Exercise: {title}'), { title: ex.title })),
        el('p', { id: 'a11y-exercise-prompt' }, ex.prompt), el('p', { id: 'a11y-exercise-status' }, status), goals];
      const hints = list(ex.hints);
      if (hints.length) {
        const ul = el('ul', { id: 'a11y-exercise-hints', 'aria-label': t('Hints') });
        for (const h of hints) ul.append(el('li', {}, h));
        parts.push(ul);
      }
      head.replaceChildren(...parts);

      const qs = list(ex.questions);
      const fresh = rebuild(questions, JSON.stringify([ex.id, ex.seed, qs.map((q) => [q.id, q.kind, q.prompt, q.options])]),
        () => qs.map(question)) || force;
      qs.forEach((q, i) => {
        const id = 'a11y-exercise-q' + i;
        const result = document.getElementById(id + '-result');
        if (result) result.textContent = checked && q.answer !== null && q.answer !== undefined ? ` ${q.pass ? t('Right.') : t('Not right.')}` : '';
        if (q.kind === 'choice') {
          questions.querySelectorAll(`input[name="${id}"]`).forEach((r, k) => { r.checked = q.answer === k; });
        } else {
          const input = document.getElementById(id);
          if (input && (fresh || input !== document.activeElement))
            input.value = typeof q.answer === 'number' ? String(q.answer) : '';
        }
      });
      const by = (id) => document.getElementById('a11y-exercise-' + id);
      by('check').disabled = ex.can_check === false;
      by('hint').disabled = !ex.hint_available;
      by('solution').hidden = !ex.solution_available;
      by('new-variant').hidden = ex.can_vary === false;
      shown = ex;
    }

    // The module speaks every Check's summary (the score, then the feedback
    // of what failed) through the live region; the part shows the new result.
    if (exercises()) exercises().onResult(() => update(current(), false));
    SplineLabI18n.onChange((info) => { box.lang = info.locale; update(current(), true); });

    // `open` goes at the end of the mirror: a page without an exercise has
    // the points and controls first, as before.
    return { element: box, open, update, shown: () => shown };
  }

  globalThis.SplineLabMirrorExercise = { create };
})();
