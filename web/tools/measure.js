// Speed of the viewer in headless chromium, and the README's screenshot of it.
//
//   node tools/measure.js speed WEB_DIR [SECONDS]   frames/s and steps per frame at 400 boids and at
//                                                   10^4 (fixed density and fixed R), the run in
//                                                   its worker and on the page's thread
//   node tools/measure.js screenshot WEB_DIR OUT.png   the page after 30 t_R of the default run
//
// The page is served by `boidloop view` (BOIDLOOP_EXE, default WEB_DIR/../boidloop), as a user
// opens it; CHROMIUM names the browser (default /usr/bin/chromium). Each row is measured on the
// page as a user sets it: N_boids through its field (with the "fixed density" switch for the
// scaled rows), the steps per frame through theirs.
'use strict';

const path = require('node:path');
const { chromium } = require('playwright-core');
const { CHROMIUM_ARGS, serve } = require('../tests/browser.js');

async function open(browser, baseUrl, query) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(`${baseUrl}?${query}`);
  await page.waitForFunction(() => window.boidloop && window.boidloop.ready, null, { timeout: 30000 });
  return page;
}

// Frames and steps per second over `seconds` of the page running on its own, after one second
// to settle; the mean time of one step and of drawing one frame, timed in the page.
async function rate(page, row, seconds) {
  return page.evaluate(async ([r, s]) => {
    const app = window.boidloop;
    const $ = (id) => document.getElementById(id);
    const set = (el, value) => { el.value = String(value); el.dispatchEvent(new Event('change')); };
    $('fixed-density').checked = r.fixedDensity;
    set(document.querySelector('input[name="n_boids"]'), r.n);
    if (!r.fixedDensity) $('reset').click();
    set($('steps-per-frame'), r.steps);
    const sleep = (ms) => new Promise((done) => setTimeout(done, ms));
    await sleep(1000);
    const f0 = app.frames, p0 = app.pictures, s0 = app.engine.steps(), t0 = performance.now();
    await sleep(s * 1000);
    const dt = (performance.now() - t0) / 1000;
    const frames = app.frames - f0, pictures = app.pictures - p0, steps = app.engine.steps() - s0;
    // Outside the frame loop, paused: a step (one batch of 20, in the run's thread, with the
    // frame it sends back) and one drawing, each timed a few times.
    $('play').click();
    await app.engine.settled();
    let a = performance.now();
    await app.engine.step(20);
    const stepMs = (performance.now() - a) / 20;
    const canvas = $('view');
    a = performance.now();
    for (let i = 0; i < 20; ++i) boidloopDraw.draw(canvas.getContext('2d'), app.engine.latest, canvas.width, canvas.height);
    const drawMs = (performance.now() - a) / 20;
    $('play').click();
    return { ...r, thread: app.engine.kind, nNodes: app.engine.nNodes(), dAlign: app.engine.getRunning('d_align'),
             fps: frames / dt, pps: pictures / dt, stepsPerFrame: steps / frames, stepsPerS: steps / dt, stepMs, drawMs,
             canvas: `${canvas.width} × ${canvas.height}` };
  }, [row, seconds]);
}

// Each row in the worker, and rows whose steps outlast a display frame also on the page's thread,
// where the display waits for them.
const ROWS = [
  { n: 400, fixedDensity: false, steps: 10, worker: true },
  { n: 400, fixedDensity: false, steps: 20, worker: true },
  { n: 400, fixedDensity: false, steps: 50, worker: true },
  { n: 10000, fixedDensity: true, steps: 1, worker: true },
  { n: 10000, fixedDensity: true, steps: 2, worker: true },
  { n: 10000, fixedDensity: true, steps: 5, worker: true },
  { n: 10000, fixedDensity: true, steps: 10, worker: true },
  { n: 10000, fixedDensity: true, steps: 50, worker: true },
  { n: 10000, fixedDensity: true, steps: 50, worker: false },
  { n: 10000, fixedDensity: false, steps: 1, worker: true },
  { n: 10000, fixedDensity: false, steps: 10, worker: true },
  { n: 10000, fixedDensity: false, steps: 10, worker: false },
];

async function speed(browser, baseUrl, seconds) {
  const rows = [];
  for (const row of ROWS) {
    // A fresh page for each row: the fixed-density rows scale from the defaults at 400 boids.
    const page = await open(browser, baseUrl, row.worker ? '' : 'worker=0');
    rows.push(await rate(page, row, seconds));
    await page.close();
  }
  console.log(`chromium ${browser.version()}, ${seconds} s per row, canvas ${rows[0].canvas} pixels`);
  console.log('| N_boids | density | N_nodes | run in | steps per frame (set) | frames/s | new pictures/s | steps per frame (measured) | steps/s | one step | drawing a frame |');
  console.log('|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const r of rows)
    console.log(`| ${r.n} | ${r.fixedDensity ? 'fixed (R ∝ √N)' : 'R fixed'} | ${r.nNodes} | ` +
                `${r.thread === 'worker' ? 'worker' : "page's thread"} | ${r.steps} | ` +
                `${r.fps.toFixed(1)} | ${r.pps.toFixed(1)} | ${r.stepsPerFrame.toFixed(2)} | ${r.stepsPerS.toFixed(0)} | ` +
                `${r.stepMs.toFixed(2)} ms | ${r.drawMs.toFixed(2)} ms |`);
}

async function screenshot(browser, baseUrl, out) {
  const page = await open(browser, baseUrl, 'steps=20');
  await page.waitForFunction(() => window.boidloop.engine.time() >= 30, null, { timeout: 120000 });
  await page.keyboard.press(' ');  // pause: the last frame stays
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
}

async function main() {
  const [mode, webDir, out] = process.argv.slice(2);
  if (mode !== 'speed' && mode !== 'screenshot') throw new Error(`unknown mode '${mode}': speed or screenshot`);
  const exe = process.env.BOIDLOOP_EXE || path.join(webDir, '..', 'boidloop');
  const { server, baseUrl } = await serve(exe, path.resolve(webDir));
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
                                          args: CHROMIUM_ARGS });
  try {
    if (mode === 'speed') await speed(browser, baseUrl, Number(out || 5));
    else await screenshot(browser, baseUrl, out);
  } finally {
    await browser.close();
    server.kill('SIGTERM');
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
