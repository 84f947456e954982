// What the browser tests share: `boidloop view` on a free port, Debian's chromium headless through
// playwright-core, pages of the viewer, and the state of the page's engine beside the native
// `boidloop run`'s. A helper, not a test file (node --test runs only *.test.js).
//
// Environment (set by ctest): BOIDLOOP_EXE (the native command), BOIDLOOP_WEB_DIR (the built
// page), BOIDLOOP_CHROMIUM (the browser; default /usr/bin/chromium), BOIDLOOP_TEST_TMP (scratch).
'use strict';

const assert = require('node:assert/strict');
const { spawn, execFileSync } = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');
const { chromium } = require('playwright-core');

const EXE = process.env.BOIDLOOP_EXE;
const WEB_DIR = process.env.BOIDLOOP_WEB_DIR;
const CHROMIUM = process.env.BOIDLOOP_CHROMIUM || '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--no-first-run'];

/// A scratch directory for one test file, removed by close().
function scratch(name) {
  return fs.mkdtempSync(path.join(process.env.BOIDLOOP_TEST_TMP || os.tmpdir(), `${name}-`));
}

/// Starts `exe view --port 0 --root root` and resolves with the process and the address it
/// prints: {server, baseUrl}.
function serve(exe, root) {
  return new Promise((resolve, reject) => {
    const server = spawn(exe, ['view', '--port', '0', '--root', root], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve({ server, baseUrl: m[0] });
    });
    server.stderr.on('data', (d) => { out += d; });
    server.on('error', reject);
    server.on('exit', (code) => reject(new Error(`${exe} view exited ${code}: ${out}`)));
  });
}

/// The server and the browser of one test file: {browser, baseUrl, close()}.
async function start() {
  assert.ok(EXE && WEB_DIR, 'BOIDLOOP_EXE and BOIDLOOP_WEB_DIR must be set');
  const { server, baseUrl } = await serve(EXE, WEB_DIR);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  return {
    browser,
    baseUrl,
    async close() {
      await browser.close();
      if (server.exitCode === null) server.kill('SIGTERM');
    },
  };
}

/// A page of the viewer at `url`, ready (engine loaded); page.errors collects every console error
/// and uncaught exception.
async function openPage(browser, url) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
  const page = await context.newPage();
  page.errors = [];
  page.on('console', (m) => { if (m.type() === 'error') page.errors.push(m.text()); });
  page.on('pageerror', (e) => page.errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.boidloop && window.boidloop.ready, null, { timeout: 30000 });
  return page;
}

/// The state of the page's run (in its worker): boid and node arrays as plain lists.
function pageState(page) {
  return page.evaluate(async () => {
    const s = await window.boidloop.engine.state();
    const a = (v) => Array.from(v);
    return { steps: s.steps, boids: s.boids.map(a), nodes: s.nodes.map(a) };
  });
}

/// The state hash after `n` more steps of the page's run.
function hashAfter(page, n) {
  return page.evaluate(async (k) => {
    await window.boidloop.engine.step(k);
    return window.boidloop.engine.stateHash();
  }, n);
}

/// Waits until every request the page has sent to its run is answered and the latest frame is
/// on the screen (drawn in one display frame, painted by the next).
function drawn(page) {
  return page.evaluate(async () => {
    await window.boidloop.engine.settled();
    await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  });
}

/// Runs the native command into a directory under `tmp` and reads its final_state.csv in the
/// layout of pageState.
function nativeState(tmp, args) {
  const out = path.join(tmp, `run-${Math.random().toString(36).slice(2)}`);
  execFileSync(EXE, ['run', ...args, '--quiet', '--threads', '1', '--out', out], { stdio: 'pipe' });
  const rows = fs.readFileSync(path.join(out, 'final_state.csv'), 'utf8').trim().split('\n').slice(1);
  const s = { boids: [[], [], [], []], nodes: [[], [], [], []] };
  for (const row of rows) {
    const [kind, ...v] = row.split(',');
    const into = kind === 'boid' ? s.boids : s.nodes;
    v.forEach((text, k) => into[k].push(Number(text)));  // 17 digits: the exact double
  }
  return s;
}

/// Every coordinate the same double (Object.is: also -0 and NaN by bits of meaning).
function assertSameBits(web, native) {
  for (const part of ['boids', 'nodes']) {
    for (let k = 0; k < 4; ++k) {
      const a = web[part][k], b = native[part][k];
      assert.equal(a.length, b.length, `${part} count`);
      const bad = a.findIndex((v, i) => !Object.is(v, b[i]));
      assert.equal(bad, -1, `${part} column ${k} differs at ${bad}: ${a[bad]} vs ${b[bad]}`);
    }
  }
}

// Runs `scan(data, width, height)` in the page over the RGBA pixels of `png` (a Buffer), which
// chromium decodes, so that node needs no PNG library. `scan` must use nothing outside itself: it
// travels to the page as its source text.
function scanPng(page, png, scan) {
  return page.evaluate(async ([b64, source]) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    return (0, eval)(`(${source})`)(d, c.width, c.height);
  }, [png.toString('base64'), scan.toString()]);
}

module.exports = {
  EXE, WEB_DIR, CHROMIUM_ARGS, scratch, serve, start, openPage, pageState, hashAfter, drawn, nativeState, assertSameBits,
  scanPng,
};
