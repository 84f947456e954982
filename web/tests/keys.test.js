// The key table through the WebAssembly engine, in node: every key the engine lists takes a value
// inside its range and refuses values just outside it with the message the command line gives
// (tests/cli/param_surfaces_test.cpp takes the same values), and the export is the native
// config.toml.
// Environment (set by ctest): BOIDLOOP_WEB_DIR (the built page and engine), BOIDLOOP_EXE.
'use strict';

const { test, before } = require('node:test');
const assert = require('node:assert/strict');
const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');

const WEB_DIR = process.env.BOIDLOOP_WEB_DIR;
let mod;

before(async () => {
  const createBoidloop = require(path.join(WEB_DIR, 'boidloop.js'));
  mod = await createBoidloop();
});

// A number as the engine's messages spell it: the shortest round-trip text, which for the values
// below is also JavaScript's.
function shown(v) {
  return String(v);
}

// A value inside the range (not the default) and values just outside it.
function insideAndOutside(key) {
  if (key.type === 'choice') return [key.choices.split('|')[1], ['no_such_choice']];
  if (key.type === 'text') return ['2 - s', ['2 -\ts']];  // a control character
  const integer = key.type === 'integer';
  let good;
  if (integer) {
    good = key.min + 1;
    if (good === key.default) good += 1;
  } else {
    good = Number.isFinite(key.max) ? 0.5 * (key.min + key.max) : key.min + 1;
  }
  const step = integer ? 1 : 0.5;
  const bad = [key.min_inclusive ? key.min - step : key.min];
  if (Number.isFinite(key.max)) bad.push(key.max_inclusive ? key.max + step : key.max);
  return [good, bad];
}

test('every key takes its range and refuses the rest with the command line message', () => {
  const keys = mod.keys();
  assert.ok(keys.length > 20);
  for (const key of keys) {
    const [good, bad] = insideAndOutside(key);
    const engine = new mod.Engine();
    const set = (v) => key.type === 'choice' ? engine.setChoice(key.name, v)
                     : key.type === 'text'   ? engine.setText(key.name, v)
                                              : engine.setParam(key.name, v);
    assert.equal(set(good), '', key.name);
    if (key.type === 'choice' || key.type === 'text') {
      assert.equal(engine.getText(key.name), good, key.name);
    } else {
      assert.equal(engine.getParam(key.name), good, key.name);
    }
    for (const v of bad) {
      const text = key.type === 'choice' ? `"${v}"`
                 : key.type === 'text'   ? JSON.stringify(v).replace('\\t', '\\u0009')
                                          : shown(v);
      assert.equal(set(v), `${key.name} = ${text}: must be ${key.range}`, key.name);
    }
    assert.equal(mod.appliesOnReset(key.name), key.needs_reset, key.name);
    engine.delete();
  }
});

test('a profile along the loop is evaluated as the command line does', () => {
  const engine = new mod.Engine();
  assert.equal(engine.setText('alpha_bend_profile', '1 - 0.9*(s < 0.25)'), '');
  assert.equal(engine.setText('mass_profile', 's'),
    'mass_profile = "s": the factor at node 0 (s = 0) is 0: must be finite and > 0');
  assert.equal(engine.getText('mass_profile'), '');  // refused, and the run is unchanged
  assert.equal(engine.reset(1), '');
  engine.step(200);
  const soft = engine.stateHash();
  const uniform = new mod.Engine();
  uniform.step(200);
  assert.notEqual(soft, uniform.stateHash());  // the soft quarter bends differently
  uniform.delete();
  engine.delete();
});

test('the export is the config.toml the command line writes, the keys and observables are its own', () => {
  const engine = new mod.Engine();
  for (const [name, value] of [['d_align', 0.5], ['t_max', 0], ['gsd_every', 0]])
    assert.equal(engine.setParam(name, value), '');
  const native = execFileSync(process.env.BOIDLOOP_EXE,
    ['info', '--json', '--set', 'd_align=0.5'], { encoding: 'utf8' });
  const info = JSON.parse(native);
  assert.deepEqual(mod.keys().map((k) => k.name), info.keys.map((k) => k.name));
  for (const k of mod.keys()) {
    const n = info.keys.find((x) => x.name === k.name);
    assert.equal(k.range, n.range, k.name);
    assert.equal(k.unit, n.unit, k.name);
    assert.equal(k.needs_reset, n.needs_reset, k.name);
  }
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'boidloop-keys-'));
  try {
    execFileSync(process.env.BOIDLOOP_EXE, ['run', '--quiet', '--set', 'd_align=0.5', '--set',
      't_max=0', '--set', 'gsd_every=0', '--out', path.join(dir, 'run')]);
    assert.equal(engine.configToml(), fs.readFileSync(path.join(dir, 'run', 'config.toml'), 'utf8'));
    // The observables the page shows are summary.json's, by name and value, at the same state.
    assert.equal(engine.reset(1), '');
    const summary = JSON.parse(fs.readFileSync(path.join(dir, 'run', 'summary.json'), 'utf8'));
    assert.deepEqual(engine.observables(), summary.final);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
  engine.delete();
});
