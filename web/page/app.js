// The viewer: starts the engine (sim.js: the run in a Web Worker, the parameters here), asks for
// steps_per_frame steps each display frame, draws the latest state, and shows the measurements.
// window.boidloop holds the module and engine (the browser tests read them).
(function (root) {
  'use strict';

  const $ = (id) => document.getElementById(id);
  const MEASURE_EVERY_MS = 200;  // the measurements cost O(N_boids N_nodes): a few per second
  const BAND_SPAN = 50;          // t_R shown by the band-sum plot
  const BAND_DT = 0.1;           // t_R between its points
  const MAX_STEPS_PER_FRAME = 1000;
  // Batches asked for and not yet answered: with two, the run starts the next batch as soon as it
  // has sent one, and never waits for the page's next display frame.
  const MAX_IN_FLIGHT = 2;
  // The longest a batch of the play loop may run (it stops after the step that passes it): a new
  // value, a reset or a pause reaches the run within about two of them, however many steps per
  // frame are asked for and however slow a step is.
  const BATCH_BUDGET_MS = 30;
  const DEFAULT_STEPS_PER_FRAME = 5;
  // The smallest WebAssembly module with a SIMD instruction: header; a type () -> v128; one
  // function of it; its body `i32.const 0; i8x16.splat; end`. A browser that validates it runs
  // the engine, which is compiled with -msimd128.
  const SIMD_PROBE = new Uint8Array([0x00, 0x61, 0x73, 0x6d, 0x01, 0x00, 0x00, 0x00,
    0x01, 0x05, 0x01, 0x60, 0x00, 0x01, 0x7b, 0x03, 0x02, 0x01, 0x00,
    0x0a, 0x08, 0x01, 0x06, 0x00, 0x41, 0x00, 0xfd, 0x0f, 0x0b]);

  const app = {
    module: null,
    engine: null,       // a PageEngine (sim.js)
    playing: true,
    stepsPerFrame: DEFAULT_STEPS_PER_FRAME,
    inFlight: 0,        // requests for steps not yet answered (at most MAX_IN_FLIGHT)
    frames: 0,          // display frames since the page loaded
    pictures: 0,        // of them, those that drew a new state of the run
    drawn: null,        // the frame last drawn
    bandPoints: [],
    rate: { steps: 0, frames: 0, since: 0, stepsPerSecond: 0, fps: 0 },
    error: '',
    preset: null,       // {series, run} of the Table II preset the parameters started from
  };
  root.boidloop = app;

  function showError(text) {
    app.error = text;
    $('error').hidden = text === '';
    $('error').textContent = text;
  }

  function fmt(v, digits = 3) {
    if (!Number.isFinite(v)) return String(v);
    return Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0) ? v.toExponential(2)
                                                                     : v.toFixed(digits);
  }

  // The state label and the numbers behind it (analysis/classify.hpp).
  function stateText(c) {
    if (c.flock === 'unclassified') return ['unclassified', c.reason];
    let boundary = c.boundary === 'sprocket' ? `sprocket (m = ${c.sprocket_m})` : c.boundary;
    if (c.boundary_rotating) boundary += ', rotating';
    const numbers = `over t = ${fmt(c.t_start, 1)}–${fmt(c.t_end, 1)} (${c.n_samples} samples): ` +
      `⟨polarization⟩ ${fmt(c.polarization)}, ⟨dispersion⟩ ${fmt(c.dispersion)}, ` +
      `⟨v·θ̂⟩ ${fmt(c.boid_tangential)}, border fraction ${fmt(c.border_fraction)}, ` +
      `m* = ${c.dominant_m} with A_m/A_0 ${fmt(c.dominant_relative)}, ` +
      `⟨u·θ̂⟩ ${fmt(c.node_tangential)}`;
    return [`${c.flock}, ${boundary}`, numbers];
  }

  /// The measurements of a frame that carries them (engine_service.js frameOf).
  function showMeasures(f) {
    const o = f.observables;
    $('m-polarization').textContent = fmt(o.polarization);
    $('m-rotation').textContent =
      `${o.rotation > 0 ? 'counter-clockwise' : o.rotation < 0 ? 'clockwise' : 'none'} ` +
      `(L = ${fmt(o.angular_momentum)})`;
    $('m-dispersion').textContent = fmt(o.dispersion);
    $('m-escaped').textContent = String(o.escaped);
    const [label, numbers] = stateText(f.classification);
    $('m-state').textContent = label;
    $('m-state-numbers').textContent = numbers;
    boidloopCharts.drawModes($('modes'), f.modes);
    boidloopCharts.drawBands($('bands'), app.bandPoints, BAND_SPAN);
  }

  /// A point of the band-sum plot when BAND_DT of model time has passed since the last one, so
  /// that the plot's resolution in t does not depend on the speed of the machine.
  function bandPoint(f) {
    const t = f.time, modes = f.modes;
    const last = app.bandPoints[app.bandPoints.length - 1];
    if (last && t < last.t + BAND_DT) return;
    app.bandPoints.push({ t, a: boidloopCharts.bandSum(modes, 3, 7),
                          b: boidloopCharts.bandSum(modes, 10, 20) });
    while (app.bandPoints.length > 2 && app.bandPoints[0].t < t - BAND_SPAN)
      app.bandPoints.shift();
  }

  /// Draws the latest frame, unless it is drawn already at this size and style (`force`: again).
  function drawView(force = false) {
    const f = app.engine.latest;
    if (!f) return;
    const canvas = $('view');
    const dpr = root.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
    const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
    const resized = canvas.width !== w || canvas.height !== h;
    if (resized) { canvas.width = w; canvas.height = h; }
    if (f === app.drawn && !resized && !force) return;
    if (f !== app.drawn) ++app.pictures;
    app.drawn = f;
    app.boidStyle = boidloopDraw.draw(canvas.getContext('2d'), f, w, h, $('boid-style').value);
    $('m-time').textContent = f.time.toFixed(2);
  }

  /// What the page does with each frame of the run, whoever asked for it: counts its steps, adds
  /// its band-sum point, shows its measurements; a step that turned non-finite stops the run
  /// with its message. The next display frame draws it.
  function onFrame(f) {
    app.rate.steps += f.advanced;
    bandPoint(f);
    if (f.observables) showMeasures(f);
    if (f.error) {
      setPlaying(false);
      showError(`The simulation stopped: ${f.error}. Change a parameter and reset.`);
    }
  }

  /// Asks the run for n more steps (0: only the frame), with the measurements when `measure`; at
  /// most as many as BATCH_BUDGET_MS allows when `budgeted`.
  function request(n, measure, budgeted = false) {
    ++app.inFlight;
    return app.engine.advance(n, measure, budgeted ? BATCH_BUDGET_MS : 0)
      .catch((e) => {
        setPlaying(false);
        showError(`The simulation failed: ${e.message || e}`);
      })
      .finally(() => { --app.inFlight; });
  }

  /// The measurements of the values just set, while paused: one request at a time, and one more
  /// after it when values changed meanwhile (a dragged slider sets dozens a second, and each
  /// frame copies the whole state).
  let remeasure = { pending: false, again: false };
  function measureWhilePaused() {
    if (remeasure.pending) { remeasure.again = true; return; }
    remeasure.pending = true;
    request(0, true).finally(() => {
      const again = remeasure.again;
      remeasure.pending = remeasure.again = false;
      if (again && !app.playing) measureWhilePaused();
    });
  }

  function setPlaying(on) {
    app.playing = on;
    $('play').textContent = on ? 'Pause' : 'Play';
  }

  // The display frame: one more batch of steps unless MAX_IN_FLIGHT are waiting (so that the run
  // keeps to steps_per_frame when it can, goes as fast as it can when it cannot, and a slow batch
  // delays only the run, never the page), and the drawing of the latest state.
  let lastMeasure = 0;
  function frame(now) {
    if (app.playing && app.inFlight < MAX_IN_FLIGHT) {
      const measure = now - lastMeasure >= MEASURE_EVERY_MS;
      if (measure) lastMeasure = now;
      request(app.stepsPerFrame, measure, true);
    }
    drawView();
    ++app.frames;
    ++app.rate.frames;
    if (now - app.rate.since >= 1000) {
      const s = (now - app.rate.since) / 1000;
      app.rate.stepsPerSecond = app.rate.steps / s;
      app.rate.fps = app.rate.frames / s;
      app.rate.steps = app.rate.frames = 0;
      app.rate.since = now;
      $('m-rate').textContent = app.rate.stepsPerSecond.toFixed(0);
      $('m-fps').textContent = app.rate.fps.toFixed(1);
    }
    root.requestAnimationFrame(frame);
  }

  function reset() {
    const seed = Number($('seed').value);
    let err = app.engine.setChoice('start', $('start').value);
    if (!err) err = app.engine.reset(seed);
    showError(err ? `Reset refused: ${err}` : '');
    app.bandPoints = [];
    app.controls.refresh();
    updateLink();
    request(0, true);
  }

  /// With "fixed density" on, a new N_boids starts again at once with the lengths, rates and
  /// masses of core's similar_at_fixed_density (R grows as sqrt(N_boids), as the benchmarks'
  /// systems), from the running run's N_boids, seed and start.
  function resetAtFixedDensity() {
    const n = app.engine.getParam('n_boids');
    let err = app.engine.setChoice('start', $('start').value);
    if (!err) err = app.engine.setParam('seed', Number($('seed').value));
    if (!err) err = app.engine.resetAtFixedDensity(n);
    showError(err ? `Reset at fixed density refused: ${err}` : '');
    app.bandPoints = [];
    app.controls.refresh();
    updateLink();
    request(0, true);
  }

  function setStepsPerFrame(n) {
    app.stepsPerFrame = Math.min(MAX_STEPS_PER_FRAME, Math.max(1, Math.round(n) || 1));
    $('steps-per-frame').value = app.stepsPerFrame;
    if (app.ready) updateLink();  // at the start, the link being read is not replaced
  }

  /// The link of the chosen parameters (share.js), in the address bar and the page's link: opened,
  /// it starts the same run, bit for bit.
  function updateLink(replace = true) {
    const page = {};
    if (app.stepsPerFrame !== DEFAULT_STEPS_PER_FRAME) page.steps = app.stepsPerFrame;
    if ($('fixed-density').checked) page.fixed_density = 1;
    if ($('boid-style').value !== 'auto') page.boids = $('boid-style').value;
    if (app.engine.kind === 'page' && /[?&]worker=0\b/.test(root.location.search)) page.worker = 0;
    const q = boidloopShare.queryOf(app.module.keys(), app.engine, app.preset,
                                    boidloopPresets.presetValues, page);
    const here = root.location.href.split(/[?#]/)[0];
    app.link = q ? `${here}?${q}` : here;
    $('share-link').href = app.link;
    if (!replace) return;
    try {
      root.history.replaceState(null, '', app.link);
    } catch (e) {
      // Some browsers refuse to change a file:// address; the page's link still holds it.
    }
  }

  /// Starts the run a link asks for (share.js): its preset, then its keys, checked together; a
  /// bad link changes nothing and its message names the key. Returns "" or the message.
  function applyLink(search) {
    let asked;
    try {
      asked = boidloopShare.read(search, app.module.keys(), Object.keys(boidloopPresets.SERIES));
    } catch (e) {
      return e.message;
    }
    const values = asked.preset
      ? boidloopPresets.presetValues(app.module.keys(), asked.preset.series, asked.preset.run) : {};
    Object.assign(values, asked.values);
    const err = app.engine.setParams(values);
    if (err) return `link: ${err}`;
    app.preset = asked.preset;
    if (asked.preset) {
      $('preset-series').value = asked.preset.series;
      showPresetRuns();
      $('preset-index').value = String(asked.preset.run);
    }
    $('seed').value = app.engine.getText('seed');
    $('start').value = app.engine.getText('start');
    reset();
    return '';
  }

  // Opens or closes every group of the parameter panel.
  function openGroups(open) {
    for (const d of document.querySelectorAll('#params details.group')) d.open = open;
  }

  function download(blob, name) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  function exportPng() {
    drawView(true);
    $('view').toBlob((blob) => download(blob, 'boidloop.png'), 'image/png');
  }

  /// Starts a movie of the picture, or stops it and saves it as boidloop.webm (record.js).
  async function toggleMovie() {
    const button = $('record');
    if (!app.recorder.recording) {
      try {
        app.recorder.start();
      } catch (e) {
        showError(`No movie: ${e.message}`);
        return;
      }
      button.textContent = 'Stop the movie';
      button.classList.add('recording');
      return;
    }
    button.textContent = 'Record movie (WebM)';
    button.classList.remove('recording');
    try {
      download(await app.recorder.stop(), 'boidloop.webm');
    } catch (e) {
      showError(`The movie failed: ${e.message || e}`);
    }
  }

  function exportToml() {
    download(new Blob([app.engine.configToml()], { type: 'text/plain' }), 'boidloop.toml');
  }

  /// Reads a config as `boidloop run` does and starts it: every key checked by name and value;
  /// nothing changes when one is bad. Returns "" or the message.
  function importToml(text) {
    let values;
    try {
      values = boidloopToml.configValues(text, app.module.keys());
    } catch (e) {
      return e.message;
    }
    const err = app.engine.setParams(values);
    if (err) return err;
    $('seed').value = app.engine.getText('seed');
    $('start').value = app.engine.getText('start');
    app.preset = null;
    $('preset-series').value = '';
    showPresetRuns();
    reset();
    return '';
  }
  app.importToml = importToml;

  function applyPreset() {
    const series = $('preset-series').value;
    const i = Number($('preset-index').value) || 1;
    const err = app.engine.setParams(boidloopPresets.presetValues(app.module.keys(), series, i));
    if (err) { showError(err); return; }
    app.preset = series in boidloopPresets.SERIES ? { series, run: i } : null;
    $('start').value = app.engine.getText('start');
    reset();
  }

  function fillPresets() {
    for (const [name, s] of Object.entries(boidloopPresets.SERIES)) {
      const o = document.createElement('option');
      o.value = name;
      o.textContent = `${name}: ${s.varied}`;
      $('preset-series').appendChild(o);
    }
    $('preset-series').addEventListener('change', () => { showPresetRuns(); applyPreset(); });
    $('preset-index').addEventListener('change', applyPreset);
    showPresetRuns();
  }

  // The runs 1..11 of the chosen series in the second select (hidden for the default).
  function showPresetRuns() {
    const s = boidloopPresets.SERIES[$('preset-series').value];
    $('preset-index').innerHTML = '';
    $('preset-index').hidden = !s;
    if (!s) return;
    for (let i = 1; i <= 11; ++i) {
      const o = document.createElement('option');
      o.value = String(i);
      o.textContent = `${i}: ${s.varied} = ${Number((s.first * Math.pow(s.factor, i - 1)).toPrecision(3))}`;
      $('preset-index').appendChild(o);
    }
  }

  function wire() {
    $('play').addEventListener('click', () => setPlaying(!app.playing));
    $('step').addEventListener('click', () => { setPlaying(false); request(1, true); });
    $('reset').addEventListener('click', reset);
    $('steps-per-frame').addEventListener('change', (e) => setStepsPerFrame(Number(e.target.value)));
    $('fixed-density').addEventListener('change', () => updateLink());
    $('boid-style').addEventListener('change', () => { updateLink(); drawView(true); });
    $('groups-open').addEventListener('click', () => openGroups(true));
    $('groups-close').addEventListener('click', () => openGroups(false));
    $('export-png').addEventListener('click', exportPng);
    $('export-toml').addEventListener('click', exportToml);
    $('record').addEventListener('click', toggleMovie);
    $('import-toml').addEventListener('change', async (e) => {
      const file = e.target.files[0];
      if (!file) return;
      const err = importToml(await file.text());
      $('import-status').textContent = err ? `${file.name}: ${err}` : `${file.name}: loaded`;
      $('import-status').classList.toggle('bad', err !== '');
      e.target.value = '';
    });
    document.addEventListener('keydown', (e) => {
      if (e.target.closest('input, select, textarea') || e.ctrlKey || e.metaKey || e.altKey) return;
      const actions = {
        ' ': () => setPlaying(!app.playing),
        s: () => $('step').click(),
        r: reset,
        '+': () => setStepsPerFrame(app.stepsPerFrame * 2),
        '=': () => setStepsPerFrame(app.stepsPerFrame * 2),
        '-': () => setStepsPerFrame(app.stepsPerFrame / 2),
        p: exportPng,
        c: exportToml,
        m: toggleMovie,
      };
      const act = actions[e.key.toLowerCase()];
      if (act) { e.preventDefault(); act(); }
    });
    fillPresets();
  }

  /// Where the run steps, in the measurements panel.
  function showThread(engine) {
    $('m-thread').textContent = engine.kind === 'worker' ? 'in a Web Worker'
                                                          : `on the page's thread: ${engine.why}`;
  }

  async function start(mod) {
    app.module = mod;
    const search = root.location.search;
    const query = new URLSearchParams(search);
    app.engine = await boidloopSim.connect(mod, { worker: query.get('worker') !== '0' });
    app.engine.onFrame = onFrame;
    // The twin took a value the run could not (a run too large for the worker's memory): the
    // controls now show values the run does not have, until a reset the run takes.
    app.engine.onRefused = (name, err) => showError(`The run refused ${name}: ${err}. ` +
      'The controls show values the run does not have: reset with values it can take.');
    showThread(app.engine);
    app.recorder = boidloopRecord.recorder($('view'));
    app.controls = boidloopControls.build(mod, app.engine, $('params'), (name) => {
      if (name === 'n_boids' && $('fixed-density').checked) resetAtFixedDensity();
      else updateLink();
      if (!app.playing) measureWhilePaused();
    });
    $('seed').value = app.engine.getText('seed');
    $('start').value = app.engine.getText('start');
    wire();
    // The page's own names first: a refused link still opens paused if it asks to.
    if (query.get('paused') === '1') setPlaying(false);
    if (query.get('steps')) setStepsPerFrame(Number(query.get('steps')));
    $('fixed-density').checked = query.get('fixed_density') === '1';
    if (['triangles', 'points'].includes(query.get('boids'))) $('boid-style').value = query.get('boids');
    const err = applyLink(search);  // a link taken starts its run (reset)
    if (err) {
      // The address keeps the refused link, so that it can be corrected.
      updateLink(false);
      showError(`The link was refused, the defaults run: ${err}`);
      request(0, true);
    }
    await app.engine.settled();  // the first frame is in
    drawView();
    app.ready = true;
    root.requestAnimationFrame(frame);
  }

  createBoidloop().then(start).catch((e) => showError(WebAssembly.validate(SIMD_PROBE)
    ? `The engine did not load: ${e.message || e}`
    : 'The engine did not load: it is compiled for WebAssembly SIMD, which this browser lacks ' +
      '(any browser since 2023 has it)'));
})(this);
