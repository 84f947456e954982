// The picture in the style of the paper and of `boidloop render`: white ground, navy boids as
// triangles along their velocity, red nodes, the view centred on the node centroid with half
// width 1.3 R (src/render/snapshot.cpp has the same sizes). Many boids are drawn as points: their
// triangles would overlap into one navy disc.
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
  const NAVY_RGBA = [0, 0, 128, 255];
  // Triangles up to this many boids, points beyond. 2000 boids in the unit loop are 0.04 R apart
  // on average, about one triangle's length: any more and a flock's triangles merge.
  const POINTS_ABOVE = 2000;
  const POINT_PX = 2;            // a point's side, in device pixels

  /// How `n` boids are drawn in `mode` ('auto', 'triangles' or 'points').
  function boidStyle(n, mode) {
    if (mode === 'triangles' || mode === 'points') return mode;
    return n > POINTS_ABOVE ? 'points' : 'triangles';
  }

  /// Draws a frame of the run (engine_service.js frameOf: boids {x, y, vx, vy}, nodes {x, y})
  /// onto the 2-d context `ctx` of a w x h pixel canvas; boids as boidStyle(N_boids, mode) says.
  /// Returns that style.
  function draw(ctx, frame, w, h, mode = 'auto') {
    const { x: bx, y: by, vx: bvx, vy: bvy } = frame.boids;
    const { x: nx, y: ny } = frame.nodes;
    // The node centroid: the frame the paper's pictures use.
    let cx = 0, cy = 0;
    for (let i = 0; i < nx.length; ++i) { cx += nx[i]; cy += ny[i]; }
    if (nx.length > 0) { cx /= nx.length; cy /= nx.length; }
    const scale = 0.5 * Math.min(w, h) / VIEW_HALF_WIDTH;
    const ox = 0.5 * w - cx * scale, oy = 0.5 * h + cy * scale;

    const style = boidStyle(bx.length, mode);
    if (style === 'points') {
      drawPoints(ctx, w, h, bx, by, ox, oy, scale);
    } else {
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(0, 0, w, h);
      drawTriangles(ctx, bx, by, bvx, bvy, ox, oy, scale);
    }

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
    return style;
  }

  // The white ground and one navy square of POINT_PX per boid, written as pixels: 10^4 of them
  // take well under a millisecond, where canvas paths take several.
  let image = null;  // kept between frames: a new one each frame would be 3 MB of garbage
  function drawPoints(ctx, w, h, bx, by, ox, oy, scale) {
    if (!image || image.width !== w || image.height !== h) image = ctx.createImageData(w, h);
    const d = image.data;
    d.fill(255);
    for (let i = 0; i < bx.length; ++i) {
      const px = Math.round(ox + bx[i] * scale - 0.5 * POINT_PX);
      const py = Math.round(oy - by[i] * scale - 0.5 * POINT_PX);
      if (!(px >= 0 && py >= 0 && px + POINT_PX <= w && py + POINT_PX <= h)) continue;  // NaN too
      for (let y = py; y < py + POINT_PX; ++y) {
        for (let x = px; x < px + POINT_PX; ++x) {
          const k = 4 * (y * w + x);
          d[k] = NAVY_RGBA[0]; d[k + 1] = NAVY_RGBA[1]; d[k + 2] = NAVY_RGBA[2]; d[k + 3] = NAVY_RGBA[3];
        }
      }
    }
    ctx.putImageData(image, 0, 0);
  }

  // Navy triangles along the velocity, as `boidloop render` draws them.
  function drawTriangles(ctx, bx, by, bvx, bvy, ox, oy, scale) {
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
  }

  root.boidloopDraw = { draw, boidStyle, NAVY, RED, POINTS_ABOVE };
})(this);
