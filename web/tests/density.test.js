// Many boids: with "fixed density" a new N_boids scales the run as core's similar_at_fixed_density
// does (R grows as sqrt(N_boids), as in the benchmarks), and above 2000 boids the picture draws
// points, which stay apart where triangles would merge into one navy disc.
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const web = require('./browser.js');

const TMP = web.scratch('density');
let session;

before(async () => { session = await web.start(); });
after(async () => {
  if (session) await session.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

// Navy pixels of a PNG, and the number of pixels inside the loop's mean radius around the centre
// (the view's scale: half the smaller side is 1.3 R, page/draw.js).
function navyCover(page, png) {
  return web.scanPng(page, png, (d, width, height) => {
    let navy = 0;
    for (let i = 0; i < d.length; i += 4)
      if (d[i] < 60 && d[i + 1] < 60 && d[i + 2] > 90 && d[i + 2] < 170) ++navy;
    const scale = 0.5 * Math.min(width, height) / 1.3;
    return { navy, disc: Math.PI * scale * scale };
  });
}

const setBoids = async (page, n) => {
  await page.fill('input[name="n_boids"]', String(n));
  await page.press('input[name="n_boids"]', 'Enter');
};

test('fixed density scales the run as similar_at_fixed_density; 10^4 boids are drawn as points', async () => {
  const page = await web.openPage(session.browser, `${session.baseUrl}?paused=1`);
  const before = await page.evaluate(() => {
    const e = window.boidloop.engine;
    return Object.fromEntries(['n_nodes', 'mass_ratio', 'alpha_align', 'd_align', 'd_repel', 'alpha_bend',
      'gamma_damp', 'k_spring', 'f_interact', 'd_interact', 'dt', 'u_repel'].map((k) => [k, e.getRunning(k)]));
  });
  assert.equal(await page.evaluate(() => window.boidloop.boidStyle), 'triangles');

  // Off: N_boids waits for a reset and nothing else changes.
  await setBoids(page, 1000);
  assert.equal(await page.evaluate(() => window.boidloop.engine.nBoids()), 400);
  assert.equal(await page.evaluate(() => window.boidloop.engine.getParam('d_align')), before.d_align);
  await setBoids(page, 400);

  // On: the run starts again at once, each key scaled by s = sqrt(400 / 10^4) = 1/5 as core's
  // params.cpp does it, in the same operations (so the same doubles).
  await page.check('#fixed-density');
  await setBoids(page, 10000);
  await web.drawn(page);
  const after = await page.evaluate(() => {
    const e = window.boidloop.engine;
    return { n: e.nBoids(), nodes: e.nNodes(), steps: e.steps(), style: window.boidloop.boidStyle,
             keys: Object.fromEntries(['mass_ratio', 'alpha_align', 'd_align', 'd_repel', 'alpha_bend',
               'gamma_damp', 'k_spring', 'f_interact', 'd_interact', 'dt', 'u_repel'].map((k) => [k, e.getRunning(k)])) };
  });
  const s = Math.sqrt(400 / 10000);
  assert.deepEqual(after, { n: 10000, nodes: Math.round(before.n_nodes / s), steps: 0, style: 'points', keys: {
    mass_ratio: before.mass_ratio * s, alpha_align: before.alpha_align / s, d_align: before.d_align * s,
    d_repel: before.d_repel * s, alpha_bend: before.alpha_bend * s * s * s, gamma_damp: before.gamma_damp / s,
    k_spring: before.k_spring / (s * s), f_interact: before.f_interact * s, d_interact: before.d_interact * s,
    dt: before.dt * s, u_repel: before.u_repel } });
  // The link carries the scaled run and the switch.
  const link = await page.evaluate(() => window.location.search);
  assert.match(link, /fixed_density=1/);
  assert.match(link, /n_boids=10000/);

  await page.evaluate(() => window.boidloop.engine.step(20));
  await page.keyboard.press('s');  // one more step and a redraw
  await web.drawn(page);
  const points = await navyCover(page, await page.locator('#view').screenshot());
  // 10^4 points of 2 x 2 pixels cover a few percent of the loop, and nearly all are seen.
  assert.ok(points.navy < 0.3 * points.disc, `navy ${points.navy} of a disc of ${points.disc.toFixed(0)} pixels`);
  assert.ok(points.navy > 15000, `navy pixels: ${points.navy}`);
  // The same state as triangles: they merge into most of the disc.
  await page.selectOption('#boid-style', 'triangles');
  const triangles = await navyCover(page, await page.locator('#view').screenshot());
  assert.ok(triangles.navy > 2 * points.navy, `triangles ${triangles.navy}, points ${points.navy}`);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
