// The parameter controls: a slider (logarithmic where the range spans decades) and a field for
// every key, labelled with its paper symbol and units. Ranges cover the Table II series. Every
// value goes to the engine, which checks it with core's validate and answers with the same message
// as the command line.
(function (root) {
  'use strict';

  // key: [paper symbol (HTML), units (HTML), slider low, slider high, logarithmic]
  const SLIDERS = {
    n_boids: ['N<sub>boids</sub>', '', 10, 10000, true],
    n_nodes: ['N<sub>nodes</sub>', '', 20, 1000, true],
    mass_ratio: ['M<sub>nodes</sub>/M<sub>boids</sub>', '', 0.3, 100, true],
    alpha_align: ['α<sub>align</sub>', '1/t<sub>R</sub>', 0.1, 30, true],
    d_align: ['d<sub>align</sub>', 'R', 0.003, 5, true],
    u_repel: ['U<sub>repel</sub>', 'v<sub>0</sub><sup>2</sup>', 0.003, 5, true],
    d_repel: ['d<sub>repel</sub>', 'R', 0.01, 1, true],
    alpha_bend: ['α<sub>bend</sub>', 'M<sub>boids</sub> v<sub>0</sub><sup>2</sup> R', 1e-5, 1, true],
    gamma_damp: ['γ<sub>damp</sub>', '1/t<sub>R</sub>', 1e-3, 10, true],
    k_spring: ['k<sub>s</sub>/m<sub>node</sub>', '1/t<sub>R</sub><sup>2</sup>', 100, 1e6, true],
    f_interact: ['F<sub>interact</sub>', 'M<sub>boids</sub> v<sub>0</sub><sup>2</sup>/R', 0.01, 100, true],
    d_interact: ['d<sub>interact</sub>', 'R', 0.002, 0.2, true],
    dt: ['Δt', 't<sub>R</sub>', 1e-4, 0.02, true],
    init_radius: ['r<sub>init</sub>', 'R', 0.05, 1, false],
    inner_radius: ['r<sub>inner</sub>', 'R', 0, 0.95, false],
  };
  const SLIDER_STEPS = 1000;

  // Keys without a slider: shown as fields under "Run and classifier keys".
  const HIDDEN = new Set(['seed', 'start']);  // set in the Run panel

  function toSlider(spec, v) {
    const [, , lo, hi, log] = spec;
    const f = log ? Math.log(v / lo) / Math.log(hi / lo) : (v - lo) / (hi - lo);
    return Math.round(Math.min(1, Math.max(0, f)) * SLIDER_STEPS);
  }

  function fromSlider(spec, s, integer) {
    const [, , lo, hi, log] = spec;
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

  /// Builds the controls into `main` (keys with sliders) and `more` (the rest) for the engine
  /// `engine` of module `mod`; onChange(name) after each accepted value. Returns {refresh()},
  /// which shows the engine's values again (after an import or a preset).
  function build(mod, engine, main, more, onChange) {
    const keys = mod.keys();
    const controls = [];
    for (const key of keys) {
      if (HIDDEN.has(key.name)) continue;
      const slider = SLIDERS[key.name];
      const box = el('div', { class: 'param', id: `param-${key.name}` });
      const symbol = slider ? slider[0] : key.name;
      const units = slider ? slider[1] : (key.symbol === '-' ? '' : key.symbol);
      const reset = mod.appliesOnReset(key.name) ? ' <span title="applies on reset">⟳</span>' : '';
      box.appendChild(el('div', { class: 'label', title: `${key.name}: ${key.meaning}` },
        `<span><span class="symbol">${symbol}</span>${reset} <span class="units">${units ? '[' + units + ']' : ''}</span></span>` +
        `<span class="units">${key.name}</span>`));
      const inputs = el('div', { class: 'inputs' });
      let range = null;
      let field;
      if (key.type === 'choice') {
        field = el('select', { 'aria-label': key.name, name: key.name });
        for (const c of key.choices.split('|')) field.appendChild(el('option', { value: c }, c));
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
      const span = slider ? `; slider ${slider[2]}–${slider[3]}${slider[4] ? ', logarithmic' : ''}` : '';
      box.appendChild(el('div', { class: 'meaning units' }, `${key.meaning}; ${key.range}${span}`));
      (slider ? main : more).appendChild(box);

      const show = () => {
        if (key.type === 'choice') field.value = engine.getText(key.name);
        else field.value = engine.getText(key.name);
        if (range) range.value = toSlider(slider, engine.getParam(key.name));
      };
      const apply = (value) => {
        const err = key.type === 'choice' ? engine.setChoice(key.name, value)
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
        apply(key.type === 'choice' ? field.value : (field.value === '' ? NaN : Number(field.value))));
      show();
      controls.push({ show, box, message });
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

  // Table II: value_i = first * factor^(i-1), i = 1..11, with the series' fixed differences.
  const SERIES = {
    fig1a: { varied: 'alpha_bend', first: 1e-4, factor: 1.7, fixed: {}, start: 'rotating' },
    fig1b: { varied: 'alpha_bend', first: 1e-4, factor: 1.7, fixed: { d_repel: 0.35 }, start: 'rotating' },
    fig1c: { varied: 'mass_ratio', first: 1, factor: 1.5, fixed: {}, start: 'rotating' },
    fig1d: { varied: 'd_align', first: 0.01, factor: 1.6, fixed: {}, start: 'still' },
    fig1e: { varied: 'u_repel', first: 0.03, factor: 1.5, fixed: {}, start: 'rotating' },
  };

  /// The values of run i (1..11) of a series: the model defaults, the fixed differences, the
  /// varied key and the start; "" for the default run.
  function presetValues(keys, series, i) {
    const out = {};
    for (const k of keys)
      if (k.table === 'model') out[k.name] = k.default;
    out.start = 'rotating';
    const s = SERIES[series];
    if (!s) return out;
    Object.assign(out, s.fixed);
    out[s.varied] = Number((s.first * Math.pow(s.factor, i - 1)).toPrecision(12));
    out.start = s.start;
    return out;
  }

  root.boidloopControls = { build, SERIES, presetValues, SLIDERS };
})(this);
