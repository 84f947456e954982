// The band-sum chart's time axis (page/charts.js), in node: its two labels name the ends of the
// curve, and the curve spans the width. The right label once showed the current time while the
// axis spanned a fixed 50 t_R, so that early in a run the curve filled a quarter of the width.
'use strict';

const { test } = require('node:test');
const assert = require('node:assert/strict');
const charts = require('../page/charts.js');

const points = (t0, t1, dt) => {
  const out = [];
  for (let t = t0; t <= t1 + 1e-9; t += dt) out.push({ t, a: 0.01, b: 0.002 });
  return out;
};

// The labels and where the first and last points of the curve are drawn.
function axisOf(p, span) {
  const a = charts.bandAxis(p, span);
  const shown = p.filter((q) => q.t >= a.tStart);
  return { tStart: a.tStart, tEnd: a.tEnd, first: a.at(shown[0].t),
           last: a.at(shown[shown.length - 1].t) };
}

test('early in a run the axis is the run so far, edge to edge', () => {
  assert.deepEqual(axisOf(points(0, 12.5, 0.25), 50), { tStart: 0, tEnd: 12.5, first: 0, last: 1 });
});

test('later the axis is the last span, ending at the last point', () => {
  assert.deepEqual(axisOf(points(0, 80, 0.5), 50), { tStart: 30, tEnd: 80, first: 0, last: 1 });
});

test('after a reset at t = 20 the axis starts there', () => {
  assert.deepEqual(axisOf(points(20, 30, 0.5), 50), { tStart: 20, tEnd: 30, first: 0, last: 1 });
});

test('no points: an empty axis at 0', () => {
  const a = charts.bandAxis([], 50);
  assert.deepEqual([a.tStart, a.tEnd, a.at(0)], [0, 0, 0]);
});
