// The page's engine (page/sim.js), in node on the WebAssembly engine, its run served on a message
// port: the twin checks each value and the run takes the accepted ones, so that the two agree and
// the run's bits are those of one Engine making the same calls; a reset makes the frames of the
// run it replaced stale; a worker that does not start leaves the run on the page's thread, saying
// why; a value the run refuses after the twin took it is reported.
// Environment (set by ctest): BOIDLOOP_WEB_DIR (the built page and engine).
'use strict';

const { test, before, afterEach } = require('node:test');
const assert = require('node:assert/strict');
const path = require('node:path');
const service = require('../page/engine_service.js');
const sim = require('../page/sim.js');

let mod;
const opened = [];

before(async () => {
  mod = await require(path.join(process.env.BOIDLOOP_WEB_DIR, 'boidloop.js'))();
});

afterEach(() => {
  while (opened.length > 0) opened.pop().close();
  delete global.Worker;
});

async function connect(options) {
  const e = await sim.connect(mod, options);
  opened.push(e);
  return e;
}

// The run's own answer to a call, through the port.
const onRun = (e, name, ...args) => e.request('call', { name, args });

test('without workers the run is served on this thread, and says why', async () => {
  const e = await connect();
  assert.equal(e.kind, 'page');
  assert.equal(e.why, 'this browser has no Web Workers');
  const asked = await connect({ worker: false });
  assert.equal(asked.why, 'the page asked for no worker');
});

test('a worker that fails to start leaves the run on this thread, with the reason', async () => {
  global.Worker = class {
    constructor(url) {
      this.url = url;
      setTimeout(() => this.onerror({ message: `${url}: not found`, preventDefault() {} }), 0);
    }
    terminate() { this.terminated = true; }
  };
  const e = await connect();
  assert.equal(e.kind, 'page');
  assert.equal(e.why, 'the worker did not start: sim_worker.js: not found');
  assert.equal(await e.step(3), '');  // and the run steps
  assert.equal(e.steps(), 3);
});

test('a value the twin takes reaches the run; a refused one reaches nothing', async () => {
  const e = await connect();
  assert.equal(e.setParam('d_align', 0.5), '');
  assert.equal(e.setChoice('pair_precision', 'mixed'), '');
  assert.equal(e.setText('alpha_bend_profile', '1 - 0.5*(s < 0.25)'), '');
  assert.match(e.setParam('d_align', -1), /d_align.*-1/);
  assert.match(e.setParams({ u_repel: 0.2, d_algin: 1 }), /unknown key 'd_algin'/);
  assert.equal(e.getRunning('d_align'), 0.5);
  assert.equal(await onRun(e, 'getRunning', 'd_align'), 0.5);
  assert.equal(await onRun(e, 'getRunning', 'u_repel'), e.getRunning('u_repel'));
  assert.equal(await onRun(e, 'configToml'), e.configToml());
  // n_boids waits for a reset in both.
  assert.equal(e.setParam('n_boids', 123), '');
  assert.deepEqual([e.nBoids(), await onRun(e, 'nBoids')], [400, 400]);
  assert.equal(e.reset(4), '');
  assert.deepEqual([e.nBoids(), await onRun(e, 'nBoids')], [123, 123]);
  assert.equal(e.resetAtFixedDensity(300), '');
  assert.deepEqual([e.getRunning('d_align'), e.nNodes()],
                   [await onRun(e, 'getRunning', 'd_align'), await onRun(e, 'nNodes')]);
  assert.equal(await onRun(e, 'configToml'), e.configToml());
});

test('the run gives the bits of one Engine making the same calls', async () => {
  const e = await connect();
  const one = new mod.Engine();
  for (const target of [e, one]) {
    assert.equal(target.setParams({ d_align: 0.4, n_boids: 150, start: 'still' }), '');
    assert.equal(target.setParam('u_repel', 0.15), '');
    assert.equal(target.reset(9), '');
  }
  await e.step(300);
  one.step(300);
  e.setParam('alpha_align', 5);  // live, between two batches
  one.setParam('alpha_align', 5);
  await e.step(200);
  one.step(200);
  assert.equal(await e.stateHash(), one.stateHash());
  const s = await e.state();
  assert.equal(s.steps, 500);
  assert.deepEqual(Array.from(s.boids[3]), Array.from(one.boidVy()));
  assert.equal(e.time(), one.time());
  one.delete();
});

test('a reset makes the frames of the run it replaced stale', async () => {
  const e = await connect();
  const seen = [];
  e.onFrame = (f) => seen.push(f.steps);
  const old = e.advance(100);        // answered after the reset is sent
  assert.equal(e.reset(2), '');
  const fresh = e.advance(0, true);
  const [a, b] = await Promise.all([old, fresh]);
  assert.deepEqual([a.stale, a.steps], [true, 100]);
  assert.deepEqual([b.stale, b.steps], [false, 0]);
  assert.ok(b.observables && b.classification);
  assert.deepEqual(seen, [0]);       // the page never saw the stale one
  assert.equal(e.latest, b);
  await e.settled();
  assert.equal(e.steps(), 0);
});

test('a value the run refuses after the twin took it is reported', async () => {
  // A run whose every setParam is refused (as a run too large for the worker's memory would be).
  const channel = new MessageChannel();
  service.serve(channel.port2, Promise.resolve({ setParam: () => 'no memory for this run' }));
  await new Promise((resolve) => { channel.port1.onmessage = resolve; });  // {ready}
  const e = new sim.PageEngine(new mod.Choice(), channel.port1, 'page', 'test');
  const refused = new Promise((resolve) => { e.onRefused = (name, err) => resolve([name, err]); });
  assert.equal(e.setParam('d_align', 0.3), '');
  assert.deepEqual(await refused, ['setParam', 'no memory for this run']);
  channel.port1.close();
});

test('the twin is a Choice: it answers every call as an Engine does, and runs nothing', () => {
  const choice = new mod.Choice();
  const engine = new mod.Engine();
  const calls = [
    ['setParam', 'd_align', 0.35], ['setParam', 'd_align', 0], ['setParam', 'n_boids', 50],
    ['setChoice', 'start', 'still'], ['setChoice', 'start', 'sideways'],
    ['setText', 'mass_profile', '1 + s'], ['setText', 'mass_profile', 's - 1'],
    ['setParams', { u_repel: 0.12, k_spring: -1 }], ['setParams', { u_repel: 0.12, k_spring: 50 }],
    ['reset', 6], ['setParam', 'n_nodes', 2], ['resetAtFixedDensity', 1600], ['reset', -1],
    ['setParam', 'dt', 0.002],
  ];
  for (const [name, ...args] of calls)
    assert.equal(choice[name](...args), engine[name](...args), `${name}(${args.join(', ')})`);
  for (const k of mod.keys()) {
    assert.equal(choice.getText(k.name), engine.getText(k.name), k.name);
    assert.ok(Object.is(choice.getRunning(k.name), engine.getRunning(k.name)), k.name);
  }
  assert.deepEqual([choice.nBoids(), choice.nNodes()], [engine.nBoids(), engine.nNodes()]);
  assert.equal(choice.nBoids(), 1600);
  assert.equal(choice.configToml(), engine.configToml());
  for (const name of ['step', 'boidX', 'stateHash', 'observables']) assert.equal(choice[name], undefined, name);
  choice.delete();
  engine.delete();
});

test('a run whose thread is gone fails every request, waiting or new, with the reason', async () => {
  const e = await connect();
  const refused = [];
  e.onRefused = (name, err) => refused.push([name, err]);
  const waiting = e.step(10);
  // What sim.js does when the worker reports an error its service did not catch.
  e.request.fail(new Error('the worker failed: out of memory'));
  await assert.rejects(waiting, /out of memory/);
  await assert.rejects(e.stateHash(), /out of memory/);
  assert.equal(e.setParam('d_align', 0.3), '');  // the twin still takes it
  await new Promise((resolve) => setTimeout(resolve, 10));
  assert.deepEqual(refused, [['setParam', 'the worker failed: out of memory']]);
});
