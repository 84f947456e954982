// The link of a run (page/share.js), in node on a small key table: only keys away from the
// reference are written, as the engine spells them; reading the query back gives the same values
// and the preset; a bad name or value is refused with a message naming it.
'use strict';

const { test } = require('node:test');
const assert = require('node:assert/strict');
const share = require('../page/share.js');

const KEYS = [
  { name: 'n_boids', table: 'model', type: 'integer', default: 400, default_text: '400' },
  { name: 'd_align', table: 'model', type: 'real', default: 0.2, default_text: '0.2' },
  { name: 'pair_precision', table: 'run', type: 'choice', default: 0, default_text: 'double' },
  { name: 'mass_profile', table: 'model', type: 'text', default: NaN, default_text: '' },
  { name: 'seed', table: 'run', type: 'integer', default: 1, default_text: '1' },
];

// An engine of plain values: getParam the number, getText its spelling.
function engineOf(values) {
  return {
    getParam: (k) => (typeof values[k] === 'number' ? values[k] : NaN),
    getText: (k) => String(values[k]),
  };
}

const DEFAULTS = { n_boids: 400, d_align: 0.2, pair_precision: 'double', mass_profile: '', seed: 1 };
const presetValues = (keys, series, run) => ({ d_align: 0.01 * Math.pow(1.6, run - 1) });

test('the defaults give an empty query', () => {
  assert.equal(share.queryOf(KEYS, engineOf(DEFAULTS), null, presetValues, {}), '');
});

test('only the changed keys are written, and read back to the same values', () => {
  const chosen = { ...DEFAULTS, d_align: 0.1 + 0.2, seed: 7, pair_precision: 'mixed', mass_profile: '1 + s' };
  const q = share.queryOf(KEYS, engineOf(chosen), null, presetValues, { steps: 20 });
  assert.equal(q, 'steps=20&d_align=0.30000000000000004&pair_precision=mixed&mass_profile=1+%2B+s&seed=7');
  const back = share.read(`?${q}`, KEYS, ['fig1d']);
  assert.deepEqual(back, { preset: null, page: { steps: '20' },
                           values: { d_align: 0.1 + 0.2, pair_precision: 'mixed', mass_profile: '1 + s', seed: 7 } });
});

test('a preset is written with the keys that differ from it, a default among them', () => {
  const chosen = { ...DEFAULTS, d_align: 0.2 };  // the preset's 0.01 set back to the default
  const q = share.queryOf(KEYS, engineOf(chosen), { series: 'fig1d', run: 1 }, presetValues, {});
  assert.equal(q, 'preset=fig1d&run=1&d_align=0.2');
  assert.deepEqual(share.read(q, KEYS, ['fig1d']).preset, { series: 'fig1d', run: 1 });
});

test('a bad link is refused, naming the name and the value', () => {
  assert.throws(() => share.read('d_algin=0.3', KEYS, []), /unknown key 'd_algin'/);
  assert.throws(() => share.read('d_align=', KEYS, []), /d_align = '': must be a number/);
  assert.throws(() => share.read('d_align=0x10', KEYS, []), /must be a number/);
  assert.throws(() => share.read('seed=1&seed=2', KEYS, []), /'seed' appears twice/);
  assert.throws(() => share.read('preset=fig9', KEYS, ['fig1d']), /preset = 'fig9'/);
  assert.throws(() => share.read('preset=fig1d&run=12', KEYS, ['fig1d']), /run = '12'/);
  assert.throws(() => share.read('run=3', KEYS, ['fig1d']), /without a preset/);
});
