// Speed of the viewer in headless chromium, and the README's screenshot of it.
//
//   node tools/measure.js speed WEB_DIR            frames and steps per second at 400 and 10^4 boids
//   node tools/measure.js screenshot WEB_DIR OUT.png   the page after 30 t_R of the default run
//
// The page is opened from disk (file://); CHROMIUM names the browser (default /usr/bin/chromium).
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
// to settle.
async function rate(page, nBoids, stepsPerFrame, seconds) {
  return page.evaluate(async ([n, k, s]) => {
    const app = window.boidloop;
    app.engine.setParam('n_boids', n);
    app.engine.reset(1);
    document.getElementById('steps-per-frame').value = k;
    document.getElementById('steps-per-frame').dispatchEvent(new Event('change'));
    const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
    await sleep(1000);
    const f0 = app.frames, s0 = app.engine.steps(), t0 = performance.now();
    await sleep(s * 1000);
    const dt = (performance.now() - t0) / 1000;
    return { n_boids: n, steps_per_frame: k, fps: (app.frames - f0) / dt,
             steps_per_s: (app.engine.steps() - s0) / dt };
  }, [nBoids, stepsPerFrame, seconds]);
}

async function speed(browser, webDir) {
  const page = await open(browser, webDir, '');
  const rows = [];
  for (const [n, k] of [[400, 5], [400, 20], [400, 50], [10000, 1], [10000, 5]])
    rows.push(await rate(page, n, k, 5));
  console.log(`chromium ${browser.version()}`);
  console.log('| N_boids | steps per frame | frames/s | steps/s |');
  console.log('|---:|---:|---:|---:|');
  for (const r of rows)
    console.log(`| ${r.n_boids} | ${r.steps_per_frame} | ${r.fps.toFixed(1)} | ${r.steps_per_s.toFixed(0)} |`);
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
    if (mode === 'speed') await speed(browser, webDir);
    else if (mode === 'screenshot') await screenshot(browser, webDir, out);
    else throw new Error(`unknown mode '${mode}': speed or screenshot`);
  } finally {
    await browser.close();
  }
}

main().catch((e) => { console.error(e.message); process.exit(1); });
