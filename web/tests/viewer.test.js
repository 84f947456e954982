// Browser tests of the viewer: Debian's chromium, headless, driven by playwright-core, on the page
// as `boidloop view` serves it and as opened from disk. The engine is read back through the
// page's engine (window.boidloop.engine, page/sim.js: the parameters on the page, the run in its
// worker) and compared with the native `boidloop run` (tests/browser.js).
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const { pathToFileURL } = require('node:url');
const web = require('./browser.js');

const { WEB_DIR, pageState, hashAfter, assertSameBits } = web;
const TMP = web.scratch('viewer');

let session;
let baseUrl;

before(async () => {
  session = await web.start();
  baseUrl = session.baseUrl;
});

after(async () => {
  if (session) await session.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

const openPage = (url) => web.openPage(session.browser, url);
const nativeState = (args) => web.nativeState(TMP, args);
const paused = () => `${baseUrl}?paused=1`;

test('boidloop view serves the page, the engine as JavaScript', async () => {
  const res = await fetch(`${baseUrl}boidloop.js`);
  assert.equal(res.status, 200);
  assert.match(res.headers.get('content-type'), /javascript/);
  assert.equal((await fetch(`${baseUrl}no-such-file`)).status, 404);
});

test('the page loads without console errors and time advances', async () => {
  const page = await openPage(baseUrl);
  const t0 = await page.evaluate(() => window.boidloop.engine.time());
  await page.waitForFunction((t) => window.boidloop.engine.time() > t + 0.05, t0);
  await page.waitForFunction(() => Number(document.getElementById('m-rate').textContent) > 0);
  assert.notEqual(await page.textContent('#m-state'), '–');
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('the page works opened from disk (file://)', async () => {
  const page = await openPage(pathToFileURL(path.join(WEB_DIR, 'index.html')).href);
  const t0 = await page.evaluate(() => window.boidloop.engine.time());
  await page.waitForFunction((t) => window.boidloop.engine.time() > t + 0.05, t0);
  // Browsers start no worker for a file:// page: the run is on the page's thread, and says why.
  assert.equal(await page.evaluate(() => window.boidloop.engine.kind), 'page');
  assert.match(await page.textContent('#m-thread'), /page's thread: opened from disk/);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('a slider changes the parameter inside the running simulation', async () => {
  const page = await openPage(paused());
  const running = (k) => page.evaluate((key) => window.boidloop.engine.getRunning(key), k);
  assert.equal(await running('alpha_align'), 3);
  await page.focus('input[name="alpha_align-slider"]');
  await page.keyboard.press('End');
  assert.equal(await running('alpha_align'), 30);  // the slider's top, Table II's range
  await page.keyboard.press('Home');
  assert.equal(await running('alpha_align'), 0.1);
  assert.equal(await page.inputValue('input[name="alpha_align"]'), '0.1');
  // The slider is logarithmic: its middle is the geometric mean of its ends.
  await page.$eval('input[name="alpha_align-slider"]', (r) => {
    r.value = '500';
    r.dispatchEvent(new Event('input'));
  });
  assert.equal(await running('alpha_align'), Number(Math.sqrt(0.1 * 30).toPrecision(3)));
  await page.context().close();
});

test('a slider dragged while paused asks the run for its measurements once at a time', async () => {
  const page = await openPage(paused());
  await web.drawn(page);
  const r = await page.evaluate(async () => {
    const e = window.boidloop.engine;
    const advance = e.advance.bind(e);
    let asked = 0;
    e.advance = (...args) => { ++asked; return advance(...args); };
    const range = document.querySelector('input[name="alpha_align-slider"]');
    for (let v = 0; v <= 1000; v += 20) {  // 51 values, as a drag gives them
      range.value = String(v);
      range.dispatchEvent(new Event('input'));
    }
    await e.settled();
    await e.settled();  // the one more request, sent when the first was answered
    return { asked, running: await e.request('call', { name: 'getRunning', args: ['alpha_align'] }) };
  });
  assert.ok(r.asked >= 1 && r.asked <= 2, JSON.stringify(r));
  assert.equal(r.running, 30, JSON.stringify(r));  // the last value (the slider's top) reached the run
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('n_boids waits for a reset; a bad value gets core\'s message and changes nothing', async () => {
  const page = await openPage(paused());
  await page.fill('input[name="n_boids"]', '123');
  await page.press('input[name="n_boids"]', 'Enter');
  assert.equal(await page.evaluate(() => window.boidloop.engine.nBoids()), 400);
  assert.equal(await page.evaluate(() => window.boidloop.engine.getParam('n_boids')), 123);
  await page.click('#reset');
  assert.equal(await page.evaluate(() => window.boidloop.engine.nBoids()), 123);

  await page.fill('input[name="d_align"]', '-1');
  await page.press('input[name="d_align"]', 'Enter');
  assert.match(await page.textContent('#param-d_align .message'), /d_align.*-1/);
  assert.equal(await page.evaluate(() => window.boidloop.engine.getRunning('d_align')), 0.2);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('reset with a seed is bit-identical to boidloop run --seed after 1000 steps, with SIMD', async () => {
  const page = await openPage(paused());
  await page.fill('#seed', '7');
  await page.click('#reset');
  await page.evaluate(() => window.boidloop.engine.step(1000));
  const web = await pageState(page);
  assert.equal(web.steps, 1000);
  assertSameBits(web, nativeState(['--seed', '7', '--set', 't_max=5']));  // 5 / dt = 1000 steps
  // Seed 1 gives the golden hash of docs/determinism.md, as the native tests do.
  const hashAfterReset = async () => {
    await page.click('#reset');
    return hashAfter(page, 1000);
  };
  await page.fill('#seed', '1');
  // The engine is the WebAssembly SIMD build (-msimd128), and gives the native bits.
  assert.equal(await page.evaluate(() => window.boidloop.module.simd()), true);
  assert.equal(await hashAfterReset(), '68b36bb830aa5087');
  // So does pair_precision = "mixed", its own hash: here the vectors of its single-precision
  // kernel are lowered lane by lane, natively they are AVX2 instructions.
  await page.click('#group-run summary');  // the run keys, closed at first
  await page.selectOption('select[name="pair_precision"]', 'mixed');
  assert.equal(await hashAfterReset(), '6df75c60a504c4a2');
  // Rotational noise (docs/model.md, Extensions): the portable normal draws, keyed by step and
  // initial index, give the native golden hash (Simulation.RotationalNoiseHasItsOwnGoldenHash...).
  await page.selectOption('select[name="pair_precision"]', 'double');
  await page.click('#group-extensions summary');
  await page.fill('input[name="noise_rot"]', '0.5');
  await page.press('input[name="noise_rot"]', 'Enter');
  assert.equal(await hashAfterReset(), '51ac0ca19348eeef');
  await page.context().close();
});

test('an exported config runs in boidloop run, to the same bits as the page', async () => {
  const page = await openPage(paused());
  // Parameters away from the defaults: a slider, a field that waits for a reset, the still start.
  await page.focus('input[name="u_repel-slider"]');
  for (let i = 0; i < 40; ++i) await page.keyboard.press('ArrowRight');
  await page.fill('input[name="n_nodes"]', '120');
  await page.press('input[name="n_nodes"]', 'Enter');
  await page.selectOption('#start', 'still');
  await page.fill('#seed', '11');
  await page.click('#reset');
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-toml')]);
  const config = path.join(TMP, 'exported.toml');
  await download.saveAs(config);
  const text = fs.readFileSync(config, 'utf8');
  const u = await page.evaluate(() => window.boidloop.engine.getRunning('u_repel'));
  assert.notEqual(u, 0.1);
  assert.match(text, new RegExp(`^u_repel = ${String(u).replace('.', '\\.')}`, 'm'));
  assert.match(text, /^start = "still"/m);
  assert.match(text, /^seed = 11\b/m);

  await page.evaluate(() => window.boidloop.engine.step(1000));
  const web = await pageState(page);
  assert.equal(web.nodes[0].length, 120);
  assertSameBits(web, nativeState([config, '--set', 't_max=5']));
  await page.context().close();

  // Imported into a fresh page, the file gives back the same parameters, key for key.
  const fresh = await openPage(paused());
  await fresh.setInputFiles('#import-toml', config);
  await fresh.waitForFunction(() => /loaded/.test(document.getElementById('import-status').textContent));
  assert.equal(await fresh.evaluate(() => window.boidloop.engine.configToml()), text);
  await fresh.context().close();
});

test('an imported config sets every key it names; a bad one changes nothing', async () => {
  const page = await openPage(paused());
  const good = '[model]\nd_align = 0.5\nn_boids = 200\n\n[run]\nseed = 3\nstart = "still"\n';
  await page.setInputFiles('#import-toml', { name: 'good.toml', mimeType: 'text/plain', buffer: Buffer.from(good) });
  await page.waitForFunction(() => /loaded/.test(document.getElementById('import-status').textContent));
  const got = await page.evaluate(() => {
    const e = window.boidloop.engine;
    return [e.getRunning('d_align'), e.nBoids(), e.getText('seed'), e.getText('start')];
  });
  assert.deepEqual(got, [0.5, 200, '3', 'still']);
  assert.equal(await page.inputValue('#seed'), '3');

  const bad = '[model]\nd_align = 0.7\nd_alingn = 1\n';
  await page.setInputFiles('#import-toml', { name: 'bad.toml', mimeType: 'text/plain', buffer: Buffer.from(bad) });
  await page.waitForFunction(() => /bad\.toml/.test(document.getElementById('import-status').textContent));
  assert.match(await page.textContent('#import-status'), /d_alingn/);
  assert.equal(await page.evaluate(() => window.boidloop.engine.getRunning('d_align')), 0.5);
  await page.context().close();
});

test('a Table II preset sets its series value and start', async () => {
  const page = await openPage(paused());
  await page.selectOption('#preset-series', 'fig1d');
  await page.selectOption('#preset-index', '3');
  const got = await page.evaluate(() => {
    const e = window.boidloop.engine;
    return [e.getRunning('d_align'), e.getText('start')];
  });
  assert.deepEqual(got, [Number((0.01 * 1.6 * 1.6).toPrecision(12)), 'still']);
  await page.context().close();
});

test('keyboard shortcuts: space pauses, S steps once', async () => {
  const page = await openPage(baseUrl);
  await page.keyboard.press(' ');
  assert.equal(await page.evaluate(() => window.boidloop.playing), false);
  await web.drawn(page);  // the batch asked for before the pause is in
  const n = await page.evaluate(() => window.boidloop.engine.steps());
  await page.keyboard.press('s');
  await web.drawn(page);
  assert.equal(await page.evaluate(() => window.boidloop.engine.steps()), n + 1);
  assert.match(await page.textContent('#keys-panel'), /Space/);
  await page.context().close();
});

// Counts navy and red pixels of a PNG inside the page, and where the red ones are centred.
function pixelCensus(page, png) {
  return web.scanPng(page, png, (d, width, height) => {
    let navy = 0, red = 0, rx = 0, ry = 0;
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      if (r < 60 && g < 60 && b > 90 && b < 170) ++navy;
      if (r > 200 && g < 70 && b < 70) {
        ++red;
        const p = i / 4;
        rx += p % width; ry += Math.floor(p / width);
      }
    }
    return { w: width, h: height, navy, red, rx: rx / red, ry: ry / red };
  });
}

test('a screenshot shows boids and nodes, the loop centred', async () => {
  const page = await openPage(paused());
  await page.evaluate(() => window.boidloop.engine.step(200));
  await page.keyboard.press('s');  // one more step, and a redraw
  await web.drawn(page);
  const shot = await page.locator('#view').screenshot();
  const c = await pixelCensus(page, shot);
  assert.ok(c.navy > 400, `navy pixels (boids): ${c.navy}`);
  assert.ok(c.red > 400, `red pixels (nodes): ${c.red}`);
  // The view is centred on the node centroid: the red ring's centre is the picture's.
  assert.ok(Math.abs(c.rx - c.w / 2) < 0.05 * c.w, `red centre x ${c.rx} of ${c.w}`);
  assert.ok(Math.abs(c.ry - c.h / 2) < 0.05 * c.h, `red centre y ${c.ry} of ${c.h}`);

  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  const file = path.join(TMP, 'view.png');
  await download.saveAs(file);
  const png = fs.readFileSync(file);
  assert.deepEqual([...png.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const e = await pixelCensus(page, png);
  assert.ok(e.navy > 400 && e.red > 400, `exported picture: ${JSON.stringify(e)}`);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});

test('the parameters are grouped by table and part of the model, each group collapsible', async () => {
  const page = await openPage(paused());
  const got = await page.evaluate(() => {
    const keys = window.boidloop.module.keys();
    const groups = [...document.querySelectorAll('#params details.group')].map((d) => ({
      id: d.id, table: d.dataset.table, open: d.open,
      keys: [...d.querySelectorAll('.param')].map((p) => p.id.replace(/^param-/, '')),
    }));
    return { keys: keys.map((k) => ({ name: k.name, table: k.table })), groups };
  });
  // Every key of core's table but the seed and the start (the Run panel's) in exactly one group,
  // of its own TOML table; the groups in the tables' order.
  const placed = got.groups.flatMap((g) => g.keys);
  const expected = got.keys.map((k) => k.name).filter((n) => n !== 'seed' && n !== 'start');
  assert.deepEqual([...placed].sort(), [...expected].sort());
  assert.equal(new Set(placed).size, placed.length);
  const tableOf = new Map(got.keys.map((k) => [k.name, k.table]));
  for (const g of got.groups)
    for (const k of g.keys) assert.equal(tableOf.get(k), g.table, `${k} in ${g.id}`);
  const order = ['model', 'run', 'analysis'];
  const tables = got.groups.map((g) => order.indexOf(g.table));
  assert.deepEqual(tables, [...tables].sort((a, b) => a - b));
  assert.deepEqual(got.groups.find((g) => g.id === 'group-boids').keys,
                   ['alpha_align', 'd_align', 'u_repel', 'd_repel']);
  // The paper's model open at first, the rest closed: the panel needs no long scroll.
  assert.deepEqual(got.groups.filter((g) => g.open).map((g) => g.id),
                   ['group-sizes', 'group-boids', 'group-loop', 'group-interaction', 'group-start']);
  const visible = (sel) => page.isVisible(sel);
  assert.equal(await visible('input[name="d_align"]'), true);
  assert.equal(await visible('input[name="window"]'), false);
  await page.click('#group-boids summary');
  assert.equal(await visible('input[name="d_align"]'), false);
  await page.click('#group-analysis summary');
  assert.equal(await visible('input[name="window"]'), true);
  const height = () => page.evaluate(() => document.getElementById('param-panel').offsetHeight);
  await page.click('#groups-open');
  const opened = await height();
  assert.equal(await visible('input[name="d_align"]'), true);
  await page.click('#groups-close');
  const closed = await height();
  assert.ok(closed < opened / 4, `panel height ${closed} px closed, ${opened} px open`);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
