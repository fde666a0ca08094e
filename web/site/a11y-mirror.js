// The accessible mirror of the demo (PhET's parallel DOM idea, our own code):
// a layer beside the canvas, visually hidden until it has the keyboard focus,
// made from the module's declarations (web/main.cpp: splinelab_a11y). Each
// point is a slider whose arrow keys move it, each declared control a native
// HTML control, the points table is a grid of numeric cells, the result
// tables are HTML tables, an open exercise has its own part (a11y-exercise.js),
// and a live region speaks the module's announcements. Text only: nothing
// from the module is inserted as HTML.
// The points and the points table are composite widgets (ARIA Authoring
// Practices, roving tabindex): one Tab stop each, whatever the point count,
// with the keys inside them; the result tables are one focusable region.
// Escape anywhere in the stage moves on to the page after the demo (WCAG
// 2.4.1: the walk past a 200-point scene is as short as past a 4-point one).
(function () {
  'use strict';
  const POLL_MS = 250;
  const { t, format, label } = globalThis.SplineLabI18n;

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // Rebuilds `box`'s children only when their shape changed, keeping the focus.
  function rebuild(box, shape, make) {
    if (box.dataset.shape === shape) return false;
    const focused = box.contains(document.activeElement) ? document.activeElement.id : '';
    box.replaceChildren(...make());
    box.dataset.shape = shape;
    if (focused && document.getElementById(focused)) document.getElementById(focused).focus({ preventScroll: true });
    return true;
  }

  // A number as the page shows it: two decimals, U+2212 for a minus, no "−0.00".
  const num = (v) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2).replace('-', '\u2212');
  // Roving tabindex: of `items`, only the one at `current` is a Tab stop.
  const rove = (items, current) => items.forEach((e, i) => { e.tabIndex = i === current ? 0 : -1; });

  function install(page) {
    const stage = document.getElementById('stage');
    const canvas = document.getElementById('canvas');
    const layer = label(el('section', { id: 'a11y', class: 'a11y', lang: SplineLabI18n.locale() }), 'Accessible view of the demo', 'aria-label');
    const live = el('div', { id: 'a11y-live', class: 'a11y-live', role: 'status', 'aria-live': 'polite' });
    const description = el('p', { id: 'a11y-description' });
    const points = el('div', { id: 'a11y-points', role: 'group', 'aria-describedby': 'a11y-points-help' });
    const pointsHelp = el('span', { id: 'a11y-points-help', class: 'a11y-help' });
    const pointsLabel = () => points.setAttribute('aria-label', t('Points'));
    pointsLabel();
    const controls = label(el('div', { id: 'a11y-controls', role: 'group' }), 'Controls', 'aria-label');
    const pointsTable = el('div', { id: 'a11y-points-table' });
    const tables = label(el('section', { id: 'a11y-tables', tabindex: '0' }), 'Result tables', 'aria-label');
    const ring = el('div', { id: 'a11y-ring', class: 'a11y-ring', hidden: '' });
    // After the points (Tab goes from the canvas to them first), before the controls.
    const exercise = globalThis.SplineLabMirrorExercise ? SplineLabMirrorExercise.create({ el, rebuild }) : null;
    layer.append(description, pointsHelp, points, ...(exercise ? [exercise.element] : []), controls, pointsTable, tables,
                 ...(exercise ? [exercise.open] : []));
    canvas.after(layer);
    stage.append(ring, live);
    canvas.setAttribute('aria-describedby', 'a11y-description');
    // Escape with nothing of the mirror's to cancel: on to the page after the
    // demo (the canvas's own Escape is the module's: it may cancel a drag first).
    stage.addEventListener('keydown', (ev) => {
      if (ev.key !== 'Escape' || ev.target === canvas || ev.defaultPrevented) return;
      ev.preventDefault();
      page.releaseFocus();
    });

    const call = (name, ...args) => page.module.ccall(name, 'string', args.map(() => 'string'), args);
    let model = null;
    // An edit and the notice it causes are said in consecutive frames, and a
    // poll may fall between them: the notice then joins the edit's words
    // instead of replacing them (once: a drag's words still replace).
    let said = { at: -Infinity, joined: false };
    const say = (text) => {
      if (!text) return;
      const now = performance.now();
      const join = now - said.at < 400 && !said.joined && live.textContent;
      live.textContent = join ? live.textContent + ' ' + text : text;
      said = { at: now, joined: Boolean(join) };
    };
    // Runs a command; a refusal is spoken (the canvas shows the same notice).
    const command = (cmd) => {
      const error = call('splinelab_a11y_command', JSON.stringify(cmd));
      // TRANSLATORS: {reason} is the module's refusal, e.g. "x must be a number".
      say(error ? format(t('Not changed: {reason}.'), { reason: error }) : '');
      refresh(true);
      return error;
    };

    // The point that is the group's Tab stop: the one last focused.
    let currentPoint = 0;
    function showPoints(list, count) {
      const had = points.contains(document.activeElement);
      rebuild(points, String(list.length), () => list.map((p) => {
        const e = el('div', { id: 'a11y-point-' + p.index, role: 'slider', 'data-index': p.index });
        e.addEventListener('keydown', (ev) => pointKey(ev, p.index));
        e.addEventListener('focus', () => {
          currentPoint = p.index;
          rove([...points.children], currentPoint);
          command({ cmd: 'select', index: p.index });
          placeRing();
        });
        e.addEventListener('blur', () => { ring.hidden = true; });
        return e;
      }));
      for (const p of list) {
        const e = points.children[p.index];
        // TRANSLATORS: a point's slider: {name} is "P2", {role} what it does ("control point"), {value} where it is.
        e.setAttribute('aria-label', format(t('{name}, {role}'), { name: p.name, role: p.role }));
        e.setAttribute('aria-valuetext', p.value);
        e.setAttribute('aria-valuenow', String(Math.round(p.x * 100) / 100));
        e.textContent = format(t('{name}, {role}: {value}'), { name: p.name, role: p.role, value: p.value });
      }
      currentPoint = Math.min(currentPoint, list.length - 1);
      rove([...points.children], currentPoint);
      // The last point deleted: the focus goes to the one before it, not to the page.
      if (had && !points.contains(document.activeElement) && list.length) points.children[currentPoint].focus();
      // TRANSLATORS: how the points group is used; said after its name. [ ] Home End Page Up/Down are key names.
      pointsHelp.textContent = t('Arrow keys move the point, Shift for fine steps; [ and ] go to the previous and next point, Home and End to the first and last; Delete deletes it.') +
        (model.dimensions === 3 ? ' ' + t('Page Up and Page Down move it along z.') : '');
      if (count > list.length) points.setAttribute('aria-label', format(t('Points (the first {shown} of {count})'), { shown: list.length, count }));
      else pointsLabel();
    }

    function pointKey(ev, index) {
      const arrows = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
      const depth = { PageUp: 1, PageDown: -1 };
      const n = points.children.length;
      const go = { '[': index - 1, ']': index + 1, Home: 0, End: n - 1 }[ev.key];
      if (arrows[ev.key]) {
        const [dx, dy] = arrows[ev.key];
        command({ cmd: 'nudge', index, dx, dy, fine: ev.shiftKey });
      } else if (depth[ev.key] && model.dimensions === 3) {
        command({ cmd: 'nudge', index, dx: 0, dy: 0, dz: depth[ev.key], fine: ev.shiftKey });
      } else if (go !== undefined) {
        points.children[(go + n) % n].focus();
      } else if (ev.key === 'Delete' || ev.key === 'Backspace') {
        command({ cmd: 'delete', index });
      } else {
        return;
      }
      ev.preventDefault();
    }

    function placeRing() {
      const focused = document.activeElement;
      if (!focused || focused.parentElement !== points) { ring.hidden = true; return; }
      const at = page.handles()[Number(focused.dataset.index)];
      if (!at) { ring.hidden = true; return; }
      ring.style.left = at[0] + 'px';
      ring.style.top = at[1] + 'px';
      ring.hidden = false;
    }

    // One native control per declaration: range, number, checkbox, radio group, select, button.
    function makeControl(c) {
      const id = 'a11y-control-' + c.name;
      const wrap = el('div', { class: 'a11y-control' });
      const set = (value) => {
        const error = command({ cmd: 'control', name: c.name, value });
        // A refused value leaves the module as it was, and so the input (even with the focus).
        const now = error && model.controls.find((k) => k.name === c.name);
        if (now && input.tagName === 'INPUT' && input.type !== 'checkbox') input.value = String(now.value);
        return error;
      };
      const help = c.help ? el('span', { id: id + '-help', class: 'a11y-help' }, c.help) : null;
      let input;
      if (c.kind === 'choice' || c.kind === 'menu') {
        if (c.kind === 'choice') {
          input = el('fieldset', { id });
          input.append(el('legend', {}, c.label));
          c.choices.forEach((label, i) => {
            const radio = el('input', { type: 'radio', name: id, id: `${id}-${i}`, value: String(i) });
            radio.addEventListener('change', () => set(i));
            const l = el('label', { for: `${id}-${i}` }, label);
            input.append(radio, l);
          });
          wrap.append(input);
        } else {
          input = el('select', { id });
          c.choices.forEach((label, i) => input.append(el('option', { value: String(i) }, label)));
          input.addEventListener('change', () => set(Number(input.value)));
          wrap.append(el('label', { for: id }, c.label), input);
        }
      } else if (c.kind === 'button') {
        input = el('button', { type: 'button', id }, c.label);
        input.addEventListener('click', () => set(1));
        wrap.append(input);
      } else {
        const checkbox = c.kind === 'checkbox';
        input = el('input', { id, type: checkbox ? 'checkbox' : c.kind === 'slider' ? 'range' : 'number' });
        if (!checkbox) for (const k of ['min', 'max', 'step']) input.setAttribute(k, String(c[k]));
        input.addEventListener('change', () => set(checkbox ? (input.checked ? 1 : 0) : Number(input.value)));
        wrap.append(el('label', { for: id }, c.label), input);
      }
      if (help) { wrap.append(help); input.setAttribute('aria-describedby', help.id); }
      return wrap;
    }

    function showControls(list) {
      const shape = JSON.stringify(list.map((c) => [c.name, c.kind, c.label, c.choices, c.min, c.max, c.step]));
      // A rebuilt input is new, even where it took the focus back: it shows the module's value.
      const fresh = rebuild(controls, shape, () => list.map(makeControl));
      for (const c of list) {
        const input = document.getElementById('a11y-control-' + c.name);
        if (!input) continue;
        if (input.tagName === 'FIELDSET') {
          input.querySelectorAll('input').forEach((r, i) => { r.checked = i === c.value; r.disabled = !c.enabled; });
          continue;
        }
        input.disabled = !c.enabled;
        if (c.value === undefined) continue;
        if (input.type === 'checkbox') input.checked = c.value !== 0;
        else if (fresh || input !== document.activeElement || input.type === 'range') input.value = String(c.value);
      }
    }

    // The non-visual way to edit: one row per point, x, y (and z in 3D) as
    // text cells in a grid (ARIA Authoring Practices' data grid): the arrow
    // keys go from cell to cell; typing, Enter or F2 edits a cell, Enter sets
    // it and Escape gives it back. A bad value reaches the module, which
    // refuses it with its own message. "-" and "−" both mean minus.
    let currentCell = 0;
    let editing = false;
    function cellKey(ev, cell) {
      const cells = [...pointsTable.querySelectorAll('input')];
      const axes = pointsTable.querySelectorAll('thead th').length - 1;
      const at = cells.indexOf(cell);
      if (editing) {
        if (ev.key === 'Escape') {
          cell.value = cell.dataset.shown;
          ev.preventDefault();  // cancelled here: the stage's Escape waits for the next press
        }
        if (ev.key === 'Enter' || ev.key === 'Escape') editing = false;
        return;
      }
      const row = at - (at % axes);
      const to = {
        ArrowLeft: at % axes ? at - 1 : at, ArrowRight: (at % axes) < axes - 1 ? at + 1 : at,
        ArrowUp: at >= axes ? at - axes : at, ArrowDown: at + axes < cells.length ? at + axes : at,
        Home: ev.ctrlKey ? 0 : row, End: ev.ctrlKey ? cells.length - 1 : row + axes - 1,
      }[ev.key];
      if (to !== undefined) {
        cells[to].focus();
      } else if (ev.key === 'Enter' || ev.key === 'F2') {
        if (cell.value !== cell.dataset.shown) return;  // typed by other means: Enter sets it (the change event)
        editing = true;
        cell.select();  // typing replaces the value; an arrow key keeps it to edit
      } else {
        return;
      }
      ev.preventDefault();
    }
    function showPointsTable(list) {
      const axes = model.dimensions === 3 ? ['x', 'y', 'z'] : ['x', 'y'];
      const fresh = rebuild(pointsTable, list.length + axes.join(''), () => {
        const table = el('table', { role: 'grid' });
        table.append(label(el('caption'), 'Points: arrow keys go from cell to cell; type a number, or press Enter to edit, then Enter to set it'));
        const head = el('tr');
        // TRANSLATORS: the points table's first column header (x, y and z stay as they are).
        head.append(label(el('th', { scope: 'col' }), 'point'));
        for (const h of axes) head.append(el('th', { scope: 'col' }, h));
        table.append(el('thead'));
        table.tHead.append(head);
        const body = el('tbody');
        for (const p of list) {
          const row = el('tr');
          row.append(el('th', { scope: 'row' }));
          for (const axis of axes) {
            const cell = el('input', { type: 'text', inputmode: 'decimal', id: `a11y-cell-${p.index}-${axis}`, size: '7' });
            cell.addEventListener('keydown', (ev) => cellKey(ev, cell));
            cell.addEventListener('focus', () => {
              currentCell = [...pointsTable.querySelectorAll('input')].indexOf(cell);
              rove([...pointsTable.querySelectorAll('input')], currentCell);
            });
            cell.addEventListener('blur', () => { editing = false; });
            // Typing on a cell (a key, a paste, an input method) edits it and
            // replaces its value, as in a spreadsheet.
            cell.addEventListener('beforeinput', (ev) => {
              if (ev.inputType === 'insertLineBreak') return;  // Enter, which sets the cell
              if (!editing) cell.select();
              editing = true;
            });
            cell.addEventListener('change', () => {
              const at = { ...model.points[p.index] };
              const xyz = Object.fromEntries(axes.map((a) => [a, at[a]]));
              xyz[axis] = cell.value.trim().replace(/\u2212/g, '-');
              // Refused: the point's value again; taken: the cell follows the point from the next poll.
              if (command({ cmd: 'move', index: p.index, ...xyz })) cell.value = num(model.points[p.index][axis]);
              else cell.dataset.shown = cell.value;
            });
            const td = el('td');
            td.append(cell);
            row.append(td);
          }
          body.append(row);
        }
        table.append(body);
        return [table];
      });
      const rows = pointsTable.querySelectorAll('tbody tr');
      const cells = [...pointsTable.querySelectorAll('input')];
      currentCell = Math.min(currentCell, cells.length - 1);
      rove(cells, currentCell);
      list.forEach((p, i) => {
        rows[i].firstChild.textContent = p.name;
        for (const axis of axes) {
          const cell = document.getElementById(`a11y-cell-${p.index}-${axis}`);
          cell.setAttribute('aria-label', `${p.name} ${axis}`);
          // A focused cell keeps what is typed in it, and follows the point while nothing is.
          const shown = num(p[axis] || 0);
          if (fresh || cell !== document.activeElement || (!editing && cell.value === cell.dataset.shown)) cell.value = shown;
          cell.dataset.shown = shown;
        }
      });
    }

    function showTables(list) {
      tables.hidden = !list.length;
      tables.replaceChildren(...list.map((t) => {
        const table = el('table', { 'data-id': t.id });
        table.append(el('caption', {}, t.caption));
        if (t.columns.length) {
          const head = el('tr');
          for (const c of t.columns) head.append(el('th', { scope: 'col' }, c));
          table.append(el('thead'));
          table.tHead.append(head);
        }
        const body = el('tbody');
        for (const r of t.rows) {
          const row = el('tr');
          r.forEach((cell, i) => row.append(el(i === 0 ? 'th' : 'td', i === 0 ? { scope: 'row' } : {}, cell)));
          body.append(row);
        }
        table.append(body);
        return table;
      }));
    }

    // The module's mirror revision counts every change of what the mirror
    // shows (a selection by a canvas key too) but a drag's positions: while
    // the pointer is down the mirror reads on every poll.
    let seen = -1;
    let seenExercise = -1;
    const exerciseRevision = () => page.module.ccall('splinelab_exercise_revision', 'number', [], []);
    let dragging = false;
    canvas.addEventListener('pointerdown', () => { dragging = true; });
    window.addEventListener('pointerup', () => { dragging = false; seen = -1; });
    function refresh(force) {
      const revision = page.mirrorRevision();
      const exerciseNow = exercise ? exerciseRevision() : -1;
      if (force || revision !== seen || exerciseNow !== seenExercise || dragging) {
        seen = revision;
        seenExercise = exerciseNow;
        model = JSON.parse(call('splinelab_a11y'));
        description.textContent = model.description;
        showPoints(model.points, model.point_count);
        showControls(model.controls);
        showPointsTable(model.points);
        showTables(model.tables);
        // The module's accessibility data carries the exercise; the panel's own data stands in for it.
        if (exercise) exercise.update('exercise' in model ? model.exercise : globalThis.SplineLabExercises && SplineLabExercises.current(), false);
      }
      if (!ring.hidden || points.contains(document.activeElement)) placeRing();
    }
    refresh(true);
    // Another language: the module's texts are new (web/site/splinelab-page.js
    // gave it the catalog first), the page's own ones follow their data-i18n.
    SplineLabI18n.onChange((info) => {
      layer.lang = info.locale;
      for (const box of [points, controls, pointsTable]) delete box.dataset.shape;
      refresh(true);
    });
    setInterval(() => {
      refresh(false);
      say(page.takeAnnouncement ? page.takeAnnouncement() : '');
    }, POLL_MS);
    page.mirror = () => model;
    page.say = say;
  }

  globalThis.SplineLabMirror = { install };
})();
