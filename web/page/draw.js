// The picture in the style of the paper and of `boidloop render`: white ground, navy boids as
// triangles along their velocity, red nodes, the view centred on the node centroid with half
// width 1.3 R (src/render/snapshot.cpp has the same sizes).
(function (root) {
  'use strict';

  const VIEW_HALF_WIDTH = 1.3;  // R
  const BOID_LENGTH = 0.035;    // R
  const BASE_WIDTH = 0.45;      // of the length
  const TIP_AHEAD = 2 / 3;      // centroid to tip, of the length
  const BASE_BEHIND = 1 / 3;    // centroid to base
  const NODE_RADIUS = 0.012;    // R
  const MIN_NODE_RADIUS_PX = 1.5;
  const BATCH = 64;             // boids per filled path
  const NAVY = '#000080';
  const RED = '#ff0000';

  /// Draws the engine's state onto the 2-d context `ctx` of a w x h pixel canvas.
  function draw(ctx, engine, w, h) {
    const bx = engine.boidX(), by = engine.boidY(), bvx = engine.boidVx(), bvy = engine.boidVy();
    const nx = engine.nodeX(), ny = engine.nodeY();
    // The node centroid: the frame the paper's pictures use.
    let cx = 0, cy = 0;
    for (let i = 0; i < nx.length; ++i) { cx += nx[i]; cy += ny[i]; }
    if (nx.length > 0) { cx /= nx.length; cy /= nx.length; }
    const scale = 0.5 * Math.min(w, h) / VIEW_HALF_WIDTH;
    const ox = 0.5 * w - cx * scale, oy = 0.5 * h + cy * scale;

    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, w, h);

    const len = BOID_LENGTH * scale;
    const half = 0.5 * BASE_WIDTH * len;
    ctx.fillStyle = NAVY;
    ctx.beginPath();
    for (let i = 0; i < bx.length; ++i) {
      // One path of many overlapping triangles fills in a time that grows faster than their
      // number (0.8 s for 10^4 in software): they are filled in batches.
      if (i % BATCH === 0 && i > 0) {
        ctx.fill();
        ctx.beginPath();
      }
      const speed = Math.hypot(bvx[i], bvy[i]);
      let hx = 1, hy = 0;
      if (speed > 0 && Number.isFinite(speed)) { hx = bvx[i] / speed; hy = -bvy[i] / speed; }
      const px = ox + bx[i] * scale, py = oy - by[i] * scale;
      if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
      const qx = px - BASE_BEHIND * len * hx, qy = py - BASE_BEHIND * len * hy;
      ctx.moveTo(px + TIP_AHEAD * len * hx, py + TIP_AHEAD * len * hy);
      ctx.lineTo(qx - half * hy, qy + half * hx);
      ctx.lineTo(qx + half * hy, qy - half * hx);
      ctx.closePath();
    }
    ctx.fill();

    const r = Math.max(MIN_NODE_RADIUS_PX, NODE_RADIUS * scale);
    ctx.beginPath();
    for (let i = 0; i < nx.length; ++i) {
      const px = ox + nx[i] * scale, py = oy - ny[i] * scale;
      if (!Number.isFinite(px) || !Number.isFinite(py)) continue;
      ctx.moveTo(px + r, py);
      ctx.arc(px, py, r, 0, 2 * Math.PI);
    }
    ctx.fillStyle = RED;
    ctx.fill();
  }

  root.boidloopDraw = { draw, NAVY, RED };
})(this);
