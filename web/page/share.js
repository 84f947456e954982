// The run as a link: the preset, the seed, the start and every key that differs from the preset
// (or from the defaults) in the page's query, so that a shared link starts the same run, bit for
// bit. Values are written as the engine spells them (core's shortest text that reads back as the
// same double), so that reading them back gives the very same doubles. Classic script, like the
// rest of the page; node loads it too (web/tests/share.test.js).
(function (root) {
  'use strict';

  // Query names of the page itself, not keys of the table.
  const PAGE_NAMES = new Set(['paused', 'steps', 'preset', 'run', 'fixed_density', 'boids', 'worker']);

  /// The key values a preset starts from ({} and the defaults when there is none):
  /// presetValues(keys, series, i) of presets.js, passed in so that this file stands alone.
  function reference(keys, preset, presetValues) {
    const out = {};
    for (const k of keys) out[k.name] = k.type === 'choice' || k.type === 'text' ? k.default_text : k.default;
    if (preset) Object.assign(out, presetValues(keys, preset.series, preset.run));
    return out;
  }

  /// The query of the chosen parameters: `engine` answers getParam (numbers) and getText (the
  /// spelling); `preset` is {series, run} or null; `page` holds page names (paused, steps, ...)
  /// to keep. Keys in the table's order, only those that differ from the reference.
  function queryOf(keys, engine, preset, presetValues, page) {
    const q = new URLSearchParams();
    for (const [name, value] of Object.entries(page || {})) q.set(name, String(value));
    if (preset) {
      q.set('preset', preset.series);
      q.set('run', String(preset.run));
    }
    const ref = reference(keys, preset, presetValues);
    for (const k of keys) {
      const numeric = k.type === 'integer' || k.type === 'real';
      const same = numeric ? Object.is(engine.getParam(k.name), ref[k.name])
                           : engine.getText(k.name) === ref[k.name];
      if (!same) q.set(k.name, engine.getText(k.name));
    }
    return q.toString();
  }

  /// What a query asks for: {preset: {series, run} or null, values: {key: number or text},
  /// page: {name: text}}; throws an Error naming the first bad name or value.
  function read(search, keys, seriesNames) {
    const q = new URLSearchParams(search);
    const byName = new Map(keys.map((k) => [k.name, k]));
    const out = { preset: null, values: {}, page: {} };
    const seen = new Set();
    for (const [name, text] of q) {
      if (seen.has(name)) throw new Error(`link: '${name}' appears twice`);
      seen.add(name);
      if (PAGE_NAMES.has(name)) { out.page[name] = text; continue; }
      const k = byName.get(name);
      if (!k) throw new Error(`link: unknown key '${name}'`);
      if (k.type === 'choice' || k.type === 'text') {
        out.values[name] = text;
      } else {
        // Number('') is 0 and Number(' 1') is 1: only a plain decimal number is taken.
        if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(text))
          throw new Error(`link: ${name} = '${text}': must be a number`);
        out.values[name] = Number(text);
      }
    }
    if ('preset' in out.page) {
      const series = out.page.preset;
      if (!seriesNames.includes(series))
        throw new Error(`link: preset = '${series}': must be one of ${seriesNames.join(', ')}`);
      const run = Number(out.page.run || '1');
      if (!Number.isInteger(run) || run < 1 || run > 11)
        throw new Error(`link: run = '${out.page.run}': must be an integer in [1, 11]`);
      out.preset = { series, run };
    } else if ('run' in out.page) {
      throw new Error('link: run is given without a preset');
    }
    return out;
  }

  const api = { queryOf, read, PAGE_NAMES };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  else root.boidloopShare = api;
})(this);
