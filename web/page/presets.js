// The presets of the viewer: the five series of Table II (the rows of Fig. 1), each run i = 1..11
// one set of key values for the engine. Classic script, like the rest of the page.
(function (root) {
  'use strict';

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
      if (k.table === 'model') out[k.name] = k.type === 'choice' || k.type === 'text' ? k.default_text : k.default;
    out.start = 'rotating';
    const s = SERIES[series];
    if (!s) return out;
    Object.assign(out, s.fixed);
    out[s.varied] = Number((s.first * Math.pow(s.factor, i - 1)).toPrecision(12));
    out.start = s.start;
    return out;
  }

  root.boidloopPresets = { SERIES, presetValues };
})(this);
