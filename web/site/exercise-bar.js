// The page's own parts for exercises (web/site/exercise-page.js holds the
// logic): a bar above the canvas that names the open exercise and its
// variant, with a visible "Start over", and "Open exercise…" beside "Open
// scene…" in the Share panel. An embed shows neither (style.css hides the
// bar; its mirror has both buttons).
(function () {
  'use strict';
  let exercises = null;
  let bar = null;
  const { t, format, label } = globalThis.SplineLabI18n;

  function install(api) {
    exercises = api;
    const before = document.getElementById('share-close');
    if (!before) return;
    const b = document.createElement('button');
    b.type = 'button';
    b.id = 'share-open-exercise';
    label(b, 'Open exercise…');
    b.addEventListener('click', () => exercises.openFile());
    before.before(b);
  }

  // Shows `ex` (the module's exercise data), or hides the bar for null.
  function show(ex) {
    if (!bar) {
      if (!ex) return;
      bar = document.createElement('section');
      bar.id = 'exercise-bar';
      bar.className = 'exercise-bar';
      label(bar, 'Exercise', 'aria-label');
      const title = document.createElement('span');
      title.id = 'exercise-bar-title';
      const again = document.createElement('button');
      again.type = 'button';
      again.id = 'exercise-start-over';
      label(again, 'Start over');
      label(again, 'Forget the saved attempts and scene of this exercise', 'title');
      again.addEventListener('click', () => exercises.startOver());
      bar.append(title, again);
      document.querySelector('main').before(bar);
    }
    bar.hidden = !ex;
    if (ex) {
      // TRANSLATORS: {title} is the exercise's title, {seed} the number of the student's variant.
      bar.querySelector('#exercise-bar-title').textContent = format(t('Exercise: {title} (variant {seed})'), { title: ex.title, seed: ex.seed });
    }
  }
  globalThis.SplineLabI18n.onChange(() => { if (bar && exercises) show(exercises.current()); });

  globalThis.SplineLabExerciseBar = { install, show };
})();
