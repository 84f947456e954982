// The parameter controls: a slider (logarithmic where the range spans decades) and a field for
// every key, labelled with its paper symbol and units, all from the engine's key table (core's
// params.cpp), whose slider ranges cover the Table II series. Every value goes to the engine,
// which checks it with core's validate and answers with the same message as the command line.
(function (root) {
  'use strict';

  // The symbols and units of the key table are plain text (d_repel, M_boids v0^2 R):
  // Greek names become letters, "_x" and the 0 of v0 subscripts, "^2" a superscript, dt Δt.
  const GREEK = { alpha: 'α', beta: 'β', gamma: 'γ', delta: 'δ', lambda: 'λ', mu: 'μ' };
  function mathHtml(text) {
    return text
      .replace(/^dt$/, 'Δt')
      .replace(/\bv0\b/g, 'v_0')
      .replace(/\b(alpha|beta|gamma|delta|lambda|mu)(?=_|\b)/g, (m) => GREEK[m])
      .replace(/_([A-Za-z0-9]+)/g, '<sub>$1</sub>')
      .replace(/\^(-?[0-9]+)/g, '<sup>$1</sup>');
  }

  const SLIDER_STEPS = 1000;

  const HIDDEN = new Set(['seed', 'start']);  // set in the Run panel

  // The groups of the panel, each a collapsible box, from what core's table says of each key (no
  // key is named here, so that a new key finds its group): its TOML table, the paper's equation
  // it enters (Sec. II: the boids' forces are Eqs. 4-7, the loop's 8-19, the node-boid force
  // Eq. 20) or the extensions of docs/model.md, and whether it has a slider. Those open at first
  // are the paper's model and the time step: the rest (extensions, recording, classifier
  // thresholds) would make the panel a long scroll.
  const GROUPS = [
    { id: 'sizes', table: 'model', title: 'Sizes and masses', open: true },
    { id: 'boids', table: 'model', title: 'Boids: alignment, propulsion, repulsion (Eqs. 4–7)', open: true },
    { id: 'loop', table: 'model', title: 'Loop: bending, springs, damping (Eqs. 8–19)', open: true },
    { id: 'interaction', table: 'model', title: 'Node–boid interaction (Eq. 20)', open: true },
    { id: 'extensions', table: 'model', title: 'Extensions beyond the paper (docs/model.md)', open: false },
    { id: 'start', table: 'run', title: 'Time step and start', open: true },
    { id: 'run', table: 'run', title: 'Run, integrator, recording', open: false },
    { id: 'analysis', table: 'analysis', title: 'Classifier and analysis', open: false },
  ];

  /// The id of the group of `key` (an entry of the engine's keys()).
  function groupOf(key) {
    if (key.table === 'model') {
      if (/Extensions/.test(key.equation)) return 'extensions';
      const eq = /Eqs?\. \((\d+)\)/.exec(key.equation);
      if (!eq) return 'sizes';
      const n = Number(eq[1]);
      return n <= 7 ? 'boids' : n <= 19 ? 'loop' : 'interaction';
    }
    if (key.table === 'run') return key.slider ? 'start' : 'run';
    return 'analysis';
  }

  /// The keys of each group: {id: [key, ...]} in table order within each group.
  function groupKeys(keys) {
    const byId = new Map(GROUPS.map((g) => [g.id, []]));
    for (const key of keys) if (!HIDDEN.has(key.name)) byId.get(groupOf(key)).push(key);
    return byId;
  }

  function toSlider(spec, v) {
    const { lo, hi, log } = spec;
    const f = log ? Math.log(v / lo) / Math.log(hi / lo) : (v - lo) / (hi - lo);
    return Math.round(Math.min(1, Math.max(0, f)) * SLIDER_STEPS);
  }

  function fromSlider(spec, s, integer) {
    const { lo, hi, log } = spec;
    const f = s / SLIDER_STEPS;
    let v = log ? lo * Math.pow(hi / lo, f) : lo + f * (hi - lo);
    if (integer) return Math.round(v);
    // Three significant digits: slider values read as round numbers.
    return Number(v.toPrecision(3));
  }

  function el(tag, attrs, html) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (html !== undefined) e.innerHTML = html;
    return e;
  }

  /// Builds the controls into `container`, one collapsible group (a details element, id
  /// group-<id>) per group, for the engine `engine` of module `mod`; onChange(name) after each
  /// accepted value. Returns {refresh()}, which shows the engine's values again (after an import
  /// or a preset).
  function build(mod, engine, container, onChange) {
    const controls = [];
    const grouped = groupKeys(mod.keys());
    for (const g of GROUPS) {
      const keys = grouped.get(g.id);
      if (keys.length === 0) continue;
      const box = el('details', { class: 'group', id: `group-${g.id}`, 'data-table': g.table });
      box.open = g.open;
      box.appendChild(el('summary', {}, `${g.title} <span class="units">[${g.table}], ${keys.length}</span>`));
      container.appendChild(box);
      for (const key of keys) controls.push(control(key, engine, box, onChange));
    }
    return {
      refresh() {
        for (const c of controls) {
          c.show();
          c.message.textContent = '';
          c.box.classList.remove('bad');
        }
      },
    };
  }

  // The control of one key (a slider where the table gives one, and a field) appended to
  // `parent`: {show, box, message}.
  function control(key, engine, parent, onChange) {
    const slider = key.slider;
    const box = el('div', { class: 'param', id: `param-${key.name}` });
    const symbol = key.symbol ? mathHtml(key.symbol) : key.name;
    const units = mathHtml(key.unit);
    const reset = key.needs_reset ? ' <span title="applies on reset">⟳</span>' : '';
    box.appendChild(el('div', { class: 'label', title: `${key.name}: ${key.meaning}` },
      `<span><span class="symbol">${symbol}</span>${reset} <span class="units">${units ? '[' + units + ']' : ''}</span></span>` +
      `<span class="units">${key.name}</span>`));
    const inputs = el('div', { class: 'inputs' });
    let range = null;
    let field;
    if (key.type === 'choice') {
      field = el('select', { 'aria-label': key.name, name: key.name });
      for (const c of key.choices.split('|')) field.appendChild(el('option', { value: c }, c));
    } else if (key.type === 'text') {
      field = el('input', { type: 'text', 'aria-label': key.name, name: key.name,
                            placeholder: 'uniform', spellcheck: 'false' });
    } else {
      field = el('input', { type: 'number', 'aria-label': key.name, name: key.name,
                            step: key.type === 'integer' ? '1' : 'any' });
      if (slider) {
        range = el('input', { type: 'range', min: '0', max: String(SLIDER_STEPS),
                              'aria-label': `${key.name} slider`, name: `${key.name}-slider` });
        inputs.appendChild(range);
      }
    }
    inputs.appendChild(field);
    box.appendChild(inputs);
    const message = el('div', { class: 'message' });
    box.appendChild(message);
    const span = slider ? `; slider ${slider.lo}–${slider.hi}${slider.log ? ', logarithmic' : ''}` : '';
    const equation = key.equation ? `, ${key.equation}` : '';
    box.appendChild(el('div', { class: 'meaning units' }, `${key.meaning}${equation}; ${key.range}${span}`));
    parent.appendChild(box);

    const show = () => {
      field.value = engine.getText(key.name);
      if (range) range.value = toSlider(slider, engine.getParam(key.name));
    };
    const apply = (value) => {
      const err = key.type === 'choice' ? engine.setChoice(key.name, value)
                : key.type === 'text'   ? engine.setText(key.name, value)
                                        : engine.setParam(key.name, value);
      message.textContent = err;
      box.classList.toggle('bad', err !== '');
      if (err === '') {
        show();
        onChange(key.name);
      }
    };
    if (range) range.addEventListener('input', () =>
      apply(fromSlider(slider, Number(range.value), key.type === 'integer')));
    field.addEventListener('change', () =>
      apply(key.type === 'choice' || key.type === 'text' ? field.value
            : (field.value === '' ? NaN : Number(field.value))));
    show();
    return { show, box, message };
  }

  root.boidloopControls = { build, mathHtml, GROUPS, groupOf };
})(this);
