// The run in a Web Worker (page/sim.js): while a batch of steps that takes over a second runs, the
// page goes on drawing display frames and answering its controls; with the run on the page's
// thread (?worker=0) the same batch stops the display for its whole length, which is what the
// worker is for. The play loop's batches keep to a time budget, so a reset reaches a slow run at
// once. Both threads give the native golden hash.
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const web = require('./browser.js');

const TMP = web.scratch('worker');
let session;

before(async () => { session = await web.start(); });
after(async () => {
  if (session) await session.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

const BATCH_MS = 1500;  // the batch's length, set from the time of a few steps

// Display frames drawn and the page's own timers while one batch of steps runs: a batch of
// about BATCH_MS, then, as it runs, a value set through a control and a zero-delay timer.
function duringABatch(page) {
  return page.evaluate(async (batchMs) => {
    const app = window.boidloop;
    await app.engine.step(200);  // the engine's code compiled in full (WebAssembly tiers up)
    let t = performance.now();
    await app.engine.step(100);
    const k = Math.ceil(batchMs / ((performance.now() - t) / 100));
    const f0 = app.frames;
    t = performance.now();
    const batch = app.engine.step(k);
    const timer = new Promise((done) => {
      const a = performance.now();
      setTimeout(() => done(performance.now() - a), 0);
    });
    const field = document.querySelector('input[name="d_align"]');
    field.value = '0.3';
    field.dispatchEvent(new Event('change'));
    const taken = app.engine.getParam('d_align');
    const timerMs = await timer;
    await batch;
    return { steps: k, ms: performance.now() - t, frames: app.frames - f0, timerMs, taken };
  }, BATCH_MS);
}

test('a long batch of steps runs in the worker while the page draws and answers', async () => {
  const page = await web.openPage(session.browser, `${session.baseUrl}?paused=1&n_boids=3000`);
  assert.equal(await page.evaluate(() => window.boidloop.engine.kind), 'worker');
  assert.equal(await page.textContent('#m-thread'), 'in a Web Worker');
  const r = await duringABatch(page);
  assert.ok(r.ms > 0.5 * BATCH_MS, JSON.stringify(r));
  // About 60 display frames a second in headless chromium; a tenth of that is plenty.
  assert.ok(r.frames >= 6 * r.ms / 1000, `${r.frames} frames in ${r.ms.toFixed(0)} ms: ${JSON.stringify(r)}`);
  assert.ok(r.timerMs < 0.25 * r.ms, JSON.stringify(r));
  assert.equal(r.taken, 0.3);
  assert.equal(await page.evaluate(() => window.boidloop.engine.getRunning('d_align')), 0.3);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('with the run on the page\'s thread the same batch stops the display', async () => {
  const page = await web.openPage(session.browser, `${session.baseUrl}?paused=1&n_boids=3000&worker=0`);
  assert.equal(await page.evaluate(() => window.boidloop.engine.kind), 'page');
  assert.match(await page.textContent('#m-thread'), /page's thread: the page asked for no worker/);
  const r = await duringABatch(page);
  assert.ok(r.ms > 0.5 * BATCH_MS, JSON.stringify(r));
  assert.ok(r.frames <= 2, `${r.frames} frames in ${r.ms.toFixed(0)} ms`);
  assert.ok(r.timerMs > 0.5 * r.ms, JSON.stringify(r));
  // The link keeps the choice.
  assert.match(await page.evaluate(() => window.location.search), /worker=0/);
  await page.context().close();
});

test('a reset reaches the run at once, however many steps per frame are asked for', async () => {
  // 3000 boids in R = 1 take milliseconds a step: 1000 steps per frame would be batches of
  // seconds, each holding the run's thread, without the play loop's time budget.
  const page = await web.openPage(session.browser, `${session.baseUrl}?paused=1&n_boids=3000&steps=1000`);
  const r = await page.evaluate(async () => {
    const app = window.boidloop, e = app.engine;
    await e.step(100);  // compiled in full
    let t = performance.now();
    await e.step(50);
    const oneStep = (performance.now() - t) / 50;
    document.getElementById('play').click();
    await new Promise((done) => setTimeout(done, 500));  // batches in flight
    const playing = e.steps() > 150;
    t = performance.now();
    document.getElementById('seed').value = '2';
    document.getElementById('reset').click();
    await new Promise((done) => {
      const before = e.onFrame;
      e.onFrame = (f) => { before(f); if (f.steps === 0) { e.onFrame = before; done(); } };
    });
    return { oneStep, playing, resetMs: performance.now() - t, spf: app.stepsPerFrame };
  });
  assert.deepEqual([r.spf, r.playing], [1000, true]);
  // Two batches of at most 30 ms and one step each, where a batch of 1000 steps would hold the
  // reset for up to two of them.
  assert.ok(r.resetMs < 250 * r.oneStep, JSON.stringify(r));
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('the run on either thread gives the golden hash', async () => {
  for (const q of ['', '&worker=0']) {
    const page = await web.openPage(session.browser, `${session.baseUrl}?paused=1${q}`);
    assert.equal(await web.hashAfter(page, 1000), '68b36bb830aa5087', q);
    assert.deepEqual(page.errors, []);
    await page.context().close();
  }
});
