// Speed of the viewer in headless chromium, and the README's screenshot of it.
//
//   node tools/measure.js speed WEB_DIR [SECONDS]   frames/s and steps per frame at 400 boids and at
//                                                   10^4 (fixed density and fixed R)
//   node tools/measure.js screenshot WEB_DIR OUT.png   the page after 30 t_R of the default run
//
// The page is opened from disk (file://); CHROMIUM names the browser (default /usr/bin/chromium).
// Each row is measured on the page as a user sets it: N_boids through its field (with the "fixed
// density" switch for the scaled rows), the steps per frame through theirs.
'use strict';

const path = require('node:path');
const { pathToFileURL } = require('node:url');
const { chromium } = require('playwright-core');

const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--no-first-run'];

async function open(browser, webDir, query) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  await page.goto(`${pathToFileURL(path.join(webDir, 'index.html')).href}?${query}`);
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
    const f0 = app.frames, s0 = app.engine.steps(), t0 = performance.now();
    await sleep(s * 1000);
    const dt = (performance.now() - t0) / 1000;
    const frames = app.frames - f0, steps = app.engine.steps() - s0;
    // Outside the frame loop, paused: one step and one drawing, each timed a few times.
    $('play').click();
    const time = (f, n) => { const a = performance.now(); for (let i = 0; i < n; ++i) f(); return (performance.now() - a) / n; };
    const canvas = $('view');
    const stepMs = time(() => app.engine.step(1), 20);
    const drawMs = time(() => boidloopDraw.draw(canvas.getContext('2d'), app.engine, canvas.width, canvas.height), 20);
    $('play').click();
    return { ...r, nNodes: app.engine.nNodes(), dAlign: app.engine.getRunning('d_align'),
             fps: frames / dt, stepsPerFrame: steps / frames, stepsPerS: steps / dt, stepMs, drawMs,
             canvas: `${canvas.width} × ${canvas.height}` };
  }, [row, seconds]);
}

const ROWS = [
  { n: 400, fixedDensity: false, steps: 10 },
  { n: 400, fixedDensity: false, steps: 20 },
  { n: 400, fixedDensity: false, steps: 50 },
  { n: 10000, fixedDensity: true, steps: 1 },
  { n: 10000, fixedDensity: true, steps: 2 },
  { n: 10000, fixedDensity: true, steps: 5 },
  { n: 10000, fixedDensity: true, steps: 10 },
  { n: 10000, fixedDensity: false, steps: 1 },
];

async function speed(browser, webDir, seconds) {
  const rows = [];
  for (const row of ROWS) {
    // A fresh page for each row: the fixed-density rows scale from the defaults at 400 boids.
    const page = await open(browser, webDir, '');
    rows.push(await rate(page, row, seconds));
    await page.close();
  }
  console.log(`chromium ${browser.version()}, ${seconds} s per row, canvas ${rows[0].canvas} pixels`);
  console.log('| N_boids | density | N_nodes | steps per frame (set) | frames/s | steps per frame (measured) | steps/s | one step | drawing a frame |');
  console.log('|---:|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const r of rows)
    console.log(`| ${r.n} | ${r.fixedDensity ? 'fixed (R ∝ √N)' : 'R fixed'} | ${r.nNodes} | ${r.steps} | ` +
                `${r.fps.toFixed(1)} | ${r.stepsPerFrame.toFixed(2)} | ${r.stepsPerS.toFixed(0)} | ` +
                `${r.stepMs.toFixed(2)} ms | ${r.drawMs.toFixed(2)} ms |`);
}

async function screenshot(browser, webDir, out) {
  const page = await open(browser, webDir, 'steps=20');
  await page.waitForFunction(() => window.boidloop.engine.time() >= 30, null, { timeout: 120000 });
  await page.keyboard.press(' ');  // pause: the last frame stays
  await page.waitForTimeout(300);
  await page.screenshot({ path: out });
}

async function main() {
  const [mode, webDir, out] = process.argv.slice(2);
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
                                          args: CHROMIUM_ARGS });
  try {
    if (mode === 'speed') await speed(browser, webDir, Number(out || 5));
    else if (mode === 'screenshot') await screenshot(browser, webDir, out);
    else throw new Error(`unknown mode '${mode}': speed or screenshot`);
  } finally {
    await browser.close();
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
