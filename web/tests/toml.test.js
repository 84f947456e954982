// The page's reader of config files (page/toml.js), in node: what it accepts, and the line or key
// each refusal names.
'use strict';

const { test } = require('node:test');
const assert = require('node:assert/strict');
const toml = require('../page/toml.js');

// The part of the engine's key table the reader looks at.
const KEYS = [
  { name: 'n_boids', table: 'model', type: 'integer', choices: '' },
  { name: 'd_align', table: 'model', type: 'real', choices: '' },
  { name: 'start', table: 'run', type: 'choice', choices: 'rotating|still' },
  { name: 'window', table: 'analysis', type: 'real', choices: '' },
];

test('reads what boidloop writes: tables, numbers, strings, comments', () => {
  const text = '# boidloop parameters\n\n[model]\nn_boids = 400  # N_boids\nd_align = 1e-05\n' +
    '\n[run]\nstart = "still"  # a # inside a comment\n[analysis]\nwindow = 10.0\n';
  assert.deepEqual(toml.configValues(text, KEYS),
    { n_boids: 400, d_align: 1e-5, start: 'still', window: 10 });
});

test('numbers keep every bit of their text', () => {
  const v = toml.parse('[model]\nd_align = 0.30000000000000004\nn_boids = 1_000\n').model;
  assert.equal(v.d_align, 0.30000000000000004);
  assert.equal(v.n_boids, 1000);
});

test('a line that is not a table or key = value is refused with its number', () => {
  assert.throws(() => toml.parse('[model]\nd_align 0.5\n'), /line 2: expected \[table\] or key = value/);
  assert.throws(() => toml.parse('d_align = 0.5\n'), /line 1: key 'd_align' before any \[table\]/);
  assert.throws(() => toml.parse('[model]\na = 1\na = 2\n'), /line 3: key 'a' appears twice/);
  assert.throws(() => toml.parse('[run]\nstart = "still\n'), /line 2: unterminated string/);
  assert.throws(() => toml.parse('[model]\nd_align = 0.5.1\n'), /line 2: cannot read the value '0\.5\.1'/);
});

test('unknown tables and keys, wrong tables and wrong types are refused by name', () => {
  assert.throws(() => toml.configValues('[modle]\n', KEYS), /unknown table \[modle\]/);
  assert.throws(() => toml.configValues('[model]\nd_algin = 1\n', KEYS), /unknown key 'd_algin' in \[model\]/);
  assert.throws(() => toml.configValues('[run]\nd_align = 1\n', KEYS), /'d_align' belongs in \[model\], not \[run\]/);
  assert.throws(() => toml.configValues('[model]\nd_align = "big"\n', KEYS), /d_align = "big": must be a number/);
  assert.throws(() => toml.configValues('[model]\nn_boids = 1.5\n', KEYS), /n_boids = 1\.5: must be an integer/);
  assert.throws(() => toml.configValues('[run]\nstart = 1\n', KEYS), /start = 1: must be one of rotating\|still/);
});
