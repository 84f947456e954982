// The simulation thread's service (page/engine_service.js), in node on the WebAssembly engine:
// each request's answer is what the engine itself gives; the frames and states are copies that a
// later step does not change, and exact; requests on a port are answered in the order sent, also
// those sent before the engine was made; a bad request, a run that turned non-finite and a step
// too large for the page's memory get a message, not a crash.
// Environment (set by ctest): BOIDLOOP_WEB_DIR (the built page and engine).
'use strict';

const { test, before } = require('node:test');
const assert = require('node:assert/strict');
const path = require('node:path');
const service = require('../page/engine_service.js');

let mod;

before(async () => {
  mod = await require(path.join(process.env.BOIDLOOP_WEB_DIR, 'boidloop.js'))();
});

test('a call answers as the engine does, and only the calls of the list are taken', () => {
  const engine = new mod.Engine();
  const twin = new mod.Engine();
  const call = (name, ...args) => service.answer(engine, { op: 'call', name, args }).value;
  assert.equal(call('setParam', 'd_align', 0.5), twin.setParam('d_align', 0.5));
  assert.equal(call('setParam', 'd_align', -1), twin.setParam('d_align', -1));  // core's message
  assert.match(call('setParam', 'd_align', -1), /d_align.*-1/);
  assert.equal(call('getRunning', 'd_align'), 0.5);
  assert.equal(call('configToml'), twin.configToml());
  assert.throws(() => service.answer(engine, { op: 'call', name: 'boidX' }), /no engine call 'boidX'/);
  assert.throws(() => service.answer(engine, { op: 'call', name: 'delete' }), /no engine call/);
  assert.throws(() => service.answer(engine, { op: 'launch' }), /unknown request 'launch'/);
  assert.throws(() => service.answer(engine, { op: 'advance', n: -1 }), /n = -1/);
  assert.throws(() => service.answer(engine, { op: 'advance', n: 1.5 }), /n = 1.5/);
  engine.delete();
  twin.delete();
});

test('advance steps n times and its frame holds copies of the state, exact', () => {
  const engine = new mod.Engine();
  const twin = new mod.Engine();
  const { value: f, transfer } = service.answer(engine, { op: 'advance', n: 30, measure: false });
  twin.step(30);
  assert.equal(f.error, '');
  assert.equal(f.advanced, 30);
  assert.equal(f.steps, 30);
  assert.equal(f.time, twin.time());
  assert.deepEqual(Array.from(f.boids.x), Array.from(twin.boidX()));
  assert.deepEqual(Array.from(f.nodes.y), Array.from(twin.nodeY()));
  assert.deepEqual(f.modes, twin.modes());
  assert.equal(f.observables, undefined);  // asked only with measure
  assert.equal(transfer.length, 6);         // the frame's six arrays move, no copy again
  // A copy: the next step leaves this frame as it was.
  const x0 = Float64Array.from(f.boids.x);
  service.answer(engine, { op: 'advance', n: 5 });
  assert.deepEqual(f.boids.x, x0);

  const measured = service.answer(engine, { op: 'advance', n: 0, measure: true }).value;
  twin.step(5);
  assert.equal(measured.steps, 35);
  assert.deepEqual(measured.observables, twin.observables());
  assert.deepEqual(measured.classification, twin.classification());
  // state: all eight arrays, the hash's bits.
  const s = service.answer(engine, { op: 'state' }).value;
  assert.equal(s.steps, 35);
  assert.deepEqual(s.nodes.map((a) => Array.from(a)),
                   [twin.nodeX(), twin.nodeY(), twin.nodeUx(), twin.nodeUy()].map((a) => Array.from(a)));
  assert.equal(service.answer(engine, { op: 'call', name: 'stateHash' }).value, twin.stateHash());
  engine.delete();
  twin.delete();
});

test('with a time budget a batch stops after the step that passes it, and keeps the bits', () => {
  const engine = new mod.Engine();
  const twin = new mod.Engine();
  const t0 = performance.now();
  const f = service.answer(engine, { op: 'advance', n: 1000000, budgetMs: 25 }).value;
  const ms = performance.now() - t0;
  assert.ok(f.advanced >= 1 && f.advanced < 1000000, `advanced ${f.advanced}`);
  assert.ok(ms < 1000, `${ms} ms`);  // 10^6 steps would take minutes
  assert.deepEqual([f.error, f.steps], ['', f.advanced]);
  twin.step(f.advanced);
  assert.equal(engine.stateHash(), twin.stateHash());
  // Within the budget, every step asked for; at least one step however small the budget.
  assert.equal(service.answer(engine, { op: 'advance', n: 3, budgetMs: 10000 }).value.advanced, 3);
  assert.equal(service.answer(engine, { op: 'advance', n: 3, budgetMs: 1e-9 }).value.advanced, 1);
  engine.delete();
  twin.delete();
});

test('a run that turned non-finite says why in every later frame', () => {
  const engine = new mod.Engine();
  assert.equal(engine.setParam('dt', 0.5), '');  // far past the stable step of the springs
  const f = service.answer(engine, { op: 'advance', n: 4000 }).value;
  assert.match(f.error, /^node \d+: x = -?nan at step (\d+)/);  // where and when
  const stopped = Number(/at step (\d+)/.exec(f.error)[1]);
  assert.ok(f.steps === stopped && stopped < 4000, `stopped at ${stopped}, steps ${f.steps}`);
  const later = service.answer(engine, { op: 'advance', n: 1 }).value;
  assert.deepEqual([later.error, later.steps], [f.error, f.steps]);
  engine.delete();
});

test('a step the page\'s memory cannot hold says so in its frame, and a reset recovers', () => {
  // 10^6 boids in R = 1: some 4·10^4 neighbours within d_align each, pairs for far more than the
  // 2 GiB of a page.
  const engine = new mod.Engine();
  assert.equal(engine.setParam('n_boids', 1000000), '');
  assert.equal(engine.reset(1), '');
  const f = service.answer(engine, { op: 'advance', n: 1 }).value;
  assert.match(f.error, /^not enough memory in this page \(at most 2 GiB\) for a step of n_boids = 1000000 with d_align = 0.2/);
  assert.equal(f.steps, 0);
  assert.equal(engine.setParam('n_boids', 400), '');
  assert.equal(engine.reset(1), '');
  const after = service.answer(engine, { op: 'advance', n: 1000 }).value;
  assert.deepEqual([after.error, after.steps], ['', 1000]);
  assert.equal(engine.stateHash(), '68b36bb830aa5087');  // the golden run, in the same memory
  engine.delete();
});

test('a port is answered in the order of the requests, those before the engine was made too', async () => {
  const channel = new MessageChannel();
  let make;
  service.serve(channel.port2, new Promise((resolve) => { make = resolve; }));
  const answers = [];
  const ready = new Promise((resolve) => {
    channel.port1.onmessage = (e) => {
      if (e.data.ready) return;
      answers.push(e.data);
      if (answers.length === 4) resolve();
    };
  });
  channel.port1.postMessage({ id: 1, op: 'call', name: 'setParam', args: ['d_align', 0.4] });
  channel.port1.postMessage({ id: 2, op: 'advance', n: 3 });
  channel.port1.postMessage({ id: 3, op: 'call', name: 'getRunning', args: ['d_align'] });
  channel.port1.postMessage({ id: 4, op: 'call', name: 'no_such' });
  await new Promise((resolve) => setTimeout(resolve, 50));
  assert.equal(answers.length, 0);  // no engine yet: nothing is answered, nothing is lost
  const engine = new mod.Engine();
  make(engine);
  await ready;
  assert.deepEqual(answers.map((a) => a.id), [1, 2, 3, 4]);
  assert.equal(answers[0].value, '');
  assert.equal(answers[1].value.steps, 3);
  assert.ok(answers[1].value.boids.x instanceof Float64Array);
  assert.equal(answers[2].value, 0.4);
  assert.match(answers[3].error, /no engine call 'no_such'/);
  channel.port1.close();
  engine.delete();
});

test('an engine that could not be made is reported, once', async () => {
  const channel = new MessageChannel();
  const got = new Promise((resolve) => { channel.port1.onmessage = (e) => resolve(e.data); });
  service.serve(channel.port2, Promise.reject(new Error('no memory')));
  assert.deepEqual(await got, { fatal: 'no memory' });
  channel.port1.close();
});
