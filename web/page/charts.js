// The two small charts: a bar chart of the boundary modes A_m / R, and a scrolling plot of the
// band sums of Fig. 4 (sum of A_m over m = 3..7 and over m = 10..20) against t.
(function (root) {
  'use strict';

  const NAVY = '#000080';
  const ORANGE = '#d0700a';
  const GRID = '#d8dde3';
  const TEXT = '#5b6470';

  // The canvas at its displayed size in device pixels; the context scaled to CSS pixels.
  function fit(canvas) {
    const dpr = root.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return { ctx, w: w / dpr, h: h / dpr };
  }

  // A top value for an axis: 1, 2 or 5 times a power of ten, at least v.
  function niceTop(v) {
    if (!(v > 0)) return 1;
    const p = Math.pow(10, Math.floor(Math.log10(v)));
    for (const f of [1, 2, 5, 10]) if (f * p >= v) return f * p;
    return 10 * p;
  }

  /// Bars of A_m / R for m = 1..m_max (A_0, the mean radius, is given as text).
  function drawModes(canvas, amplitude) {
    const { ctx, w, h } = fit(canvas);
    ctx.clearRect(0, 0, w, h);
    const left = 34, bottom = 16, top = 6;
    const m = amplitude.length - 1;
    let max = 0;
    for (let i = 1; i <= m; ++i) max = Math.max(max, amplitude[i]);
    const yTop = niceTop(max);
    ctx.strokeStyle = GRID;
    ctx.fillStyle = TEXT;
    ctx.font = '10px sans-serif';
    ctx.beginPath();
    ctx.moveTo(left, top); ctx.lineTo(left, h - bottom); ctx.lineTo(w, h - bottom);
    ctx.stroke();
    ctx.fillText(yTop.toPrecision(1), 2, top + 8);
    ctx.fillText('0', 2, h - bottom);
    const bw = (w - left - 2) / m;
    ctx.fillStyle = NAVY;
    for (let i = 1; i <= m; ++i) {
      const bh = (h - bottom - top) * Math.min(1, amplitude[i] / yTop);
      ctx.fillRect(left + (i - 1) * bw + 0.5, h - bottom - bh, Math.max(1, bw - 1), bh);
    }
    ctx.fillStyle = TEXT;
    for (const i of [1, 5, 10, 20, 30, 40]) {
      if (i > m) continue;
      // Centred under its bar, but never past the right edge.
      const label = String(i);
      const x = Math.min(left + (i - 0.5) * bw - 3, w - ctx.measureText(label).width - 1);
      ctx.fillText(label, x, h - 4);
    }
    ctx.fillText(`A₀ = ${amplitude[0].toFixed(3)}`, w - 80, top + 8);
  }

  /// The time axis of the band-sum plot: the points' own extent, at most the last `span` t_R, so
  /// that the curve spans the width and the two labels name its ends; `at(t)` is the fraction of
  /// the width at which time t is drawn.
  function bandAxis(points, span) {
    const tEnd = points.length ? points[points.length - 1].t : 0;
    const tFirst = points.length ? points[0].t : 0;
    const tStart = Math.max(tFirst, tEnd - span);
    const extent = tEnd - tStart;
    return { tStart, tEnd, at: (t) => (extent > 0 ? (t - tStart) / extent : 0) };
  }

  /// A scrolling plot of {t, a, b} points over the last `span` t_R. Returns the two time labels
  /// it drew, also kept on the canvas (data-t-start, data-t-end), where the tests read them.
  function drawBands(canvas, points, span) {
    const { ctx, w, h } = fit(canvas);
    ctx.clearRect(0, 0, w, h);
    const left = 34, bottom = 16, top = 6;
    const axis = bandAxis(points, span);
    const { tStart, tEnd } = axis;
    let max = 0;
    for (const p of points) if (p.t >= tStart) max = Math.max(max, p.a, p.b);
    const yTop = niceTop(max);
    const X = (t) => left + (w - left - 2) * axis.at(t);
    const Y = (v) => h - bottom - (h - bottom - top) * Math.min(1, v / yTop);
    ctx.strokeStyle = GRID;
    ctx.beginPath();
    ctx.moveTo(left, top); ctx.lineTo(left, h - bottom); ctx.lineTo(w, h - bottom);
    ctx.stroke();
    ctx.fillStyle = TEXT;
    ctx.font = '10px sans-serif';
    ctx.fillText(yTop.toPrecision(1), 2, top + 8);
    ctx.fillText('0', 2, h - bottom);
    const labels = { start: tStart.toFixed(1), end: tEnd.toFixed(1) };
    ctx.fillText(`t = ${labels.start}`, left, h - 4);
    ctx.fillText(`${labels.end} t_R`, w - 48, h - 4);
    if (canvas.dataset) {
      canvas.dataset.tStart = labels.start;
      canvas.dataset.tEnd = labels.end;
    }
    for (const [key, colour] of [['a', NAVY], ['b', ORANGE]]) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1.5;
      ctx.beginPath();
      let first = true;
      for (const p of points) {
        if (p.t < tStart) continue;
        if (first) ctx.moveTo(X(p.t), Y(p[key])); else ctx.lineTo(X(p.t), Y(p[key]));
        first = false;
      }
      ctx.stroke();
    }
    ctx.lineWidth = 1;
    return labels;
  }

  /// sum_{m = lo..hi} A_m, the band sums of Fig. 4.
  function bandSum(amplitude, lo, hi) {
    let s = 0;
    for (let m = lo; m <= hi && m < amplitude.length; ++m) s += amplitude[m];
    return s;
  }

  const api = { drawModes, drawBands, bandSum, bandAxis };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  else root.boidloopCharts = api;
})(this);
