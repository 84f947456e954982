// The band-sum chart as the page draws it, in chromium: its two time labels name the first and
// the last point it holds, and the curve runs from the left axis to the right edge. (Its axis once
// spanned a fixed 50 t_R while the right label showed the current time: early in a run the curve
// filled a fraction of the width.) The axis arithmetic alone is tested in node (charts.test.js).
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const web = require('./browser.js');

const TMP = web.scratch('charts');
let session;

before(async () => { session = await web.start(); });
after(async () => {
  if (session) await session.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

// The x extent, in CSS pixels, of the curves' colours (navy and orange) in a PNG of the chart.
function curveExtent(page, png) {
  return web.scanPng(page, png, (d, width, height) => {
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      // Also where antialiasing blends a curve with the white ground or the grey axis (the
      // labels' grey and the axis' are near neutral).
      const navy = b - r > 40 && b - g > 40;
      const orange = r - b > 60;
      if (!navy && !orange) continue;
      const x = (i / 4) % width;
      lo = Math.min(lo, x); hi = Math.max(hi, x);
    }
    return { lo, hi, w: width };
  });
}

test('the band-sum chart\'s axis labels match its data, the curve edge to edge', async () => {
  const page = await web.openPage(session.browser, `${session.baseUrl}?paused=1`);
  // 4 t_R into the run, far less than the 50 t_R the chart shows at most: each S press steps
  // once and measures, which adds a point every 0.1 t_R (20 steps of dt = 0.005).
  for (let k = 0; k < 40; ++k) {
    await page.evaluate(() => window.boidloop.engine.step(19));
    await page.keyboard.press('s');
  }
  await web.drawn(page);
  const got = await page.evaluate(() => {
    const app = window.boidloop;
    const c = document.getElementById('bands');
    const p = app.bandPoints;
    return { start: c.dataset.tStart, end: c.dataset.tEnd, first: p[0].t, last: p[p.length - 1].t,
             n: p.length, t: app.engine.time() };
  });
  // A point is added once 0.1 t_R have passed since the last (a sum of doubles may miss one).
  assert.ok(got.n > 20, `points: ${got.n}`);
  assert.ok(got.t - got.last < 0.1 + 1e-9 && got.first === 0, JSON.stringify(got));
  assert.deepEqual([got.start, got.end], [got.first.toFixed(1), got.last.toFixed(1)]);

  const c = await curveExtent(page, await page.locator('#bands').screenshot());
  // The plot area of charts.js drawBands, inside the canvas's 1-pixel border.
  const left = 1 + 34, right = c.w - 1 - 2;
  assert.ok(c.lo <= left + 3, `the curve starts at x = ${c.lo}, the axis at ${left}`);
  assert.ok(c.hi >= right - 3, `the curve ends at x = ${c.hi}, the right edge at ${right}`);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
