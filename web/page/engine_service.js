// What the simulation's thread does with a request of the page (sim.js): it holds the one Engine
// that steps, and answers each request with a plain, cloneable object. The same code serves a Web
// Worker (sim_worker.js) and, where a page may start no worker, a message port on the page's own
// thread; either way a request and its answer are structured clones, so the two behave alike.
// Classic script, like the rest of the page; node loads it too (web/tests/engine_service.test.js).
(function (root) {
  'use strict';

  // The Engine methods a request may call by name: those that choose or read parameters and
  // those that read the run. The arrays of the state are views into the engine's memory, which
  // a message cannot carry: 'advance' and 'state' copy them.
  const CALLS = new Set(['reset', 'resetAtFixedDensity', 'setParam', 'setChoice', 'setText',
    'setParams', 'getParam', 'getText', 'getRunning', 'time', 'steps', 'nBoids', 'nNodes',
    'stateHash', 'observables', 'modes', 'classification', 'configToml']);

  const copy = (view) => new Float64Array(view);  // out of the engine's memory
  const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

  // n steps, or as many as `budgetMs` of time allows (at least one) when it is given, one at a
  // time: {error, advanced}.
  function stepFor(engine, n, budgetMs) {
    if (n === 0) return { error: '', advanced: 0 };
    if (!(budgetMs > 0)) return { error: engine.step(n), advanced: n };
    const t0 = now();
    let advanced = 0, error = '';
    while (advanced < n && error === '') {
      error = engine.step(1);
      if (error === '') ++advanced;
      if (now() - t0 >= budgetMs) break;
    }
    return { error, advanced };
  }

  /// The picture of the run after a request: the time, the positions and velocities a drawing
  /// needs, and A_m (the band sums use it every frame); the observables and the classification,
  /// which cost O(N_boids N_nodes), only when `measure` asks for them.
  function frameOf(engine, measure) {
    const f = {
      time: engine.time(), steps: engine.steps(),
      boids: { x: copy(engine.boidX()), y: copy(engine.boidY()),
               vx: copy(engine.boidVx()), vy: copy(engine.boidVy()) },
      nodes: { x: copy(engine.nodeX()), y: copy(engine.nodeY()) },
      modes: engine.modes(),
    };
    if (measure) {
      f.observables = engine.observables();
      f.classification = engine.classification();
    }
    return f;
  }

  /// Every coordinate of the run, exact: {steps, boids: [x, y, vx, vy], nodes: [x, y, ux, uy]}.
  function stateOf(engine) {
    return { steps: engine.steps(),
             boids: [engine.boidX(), engine.boidY(), engine.boidVx(), engine.boidVy()].map(copy),
             nodes: [engine.nodeX(), engine.nodeY(), engine.nodeUx(), engine.nodeUy()].map(copy) };
  }

  // The buffers of an answer, moved to the page rather than copied again.
  function buffers(value) {
    const out = [];
    const add = (part) => { for (const a of Object.values(part)) out.push(a.buffer); };
    if (value && value.boids) { add(value.boids); add(value.nodes); }
    return out;
  }

  /// The answer to one request {op, ...} of `engine`: {value, transfer}. Ops:
  ///   call {name, args}            engine[name](...args), for a name in CALLS
  ///   advance {n, measure, budgetMs}
  ///                                n steps (none for n = 0), or with budgetMs as many of them as
  ///                                that time allows (at least one), so that a batch never holds
  ///                                the run's thread much longer; then the frame (frameOf) with
  ///                                the steps taken as `advanced` and the step's message, "" or
  ///                                why the run stopped, as `error`
  ///   state                        stateOf
  ///   ping                         nothing: answered after every earlier request
  /// Throws an Error for a request no engine takes.
  function answer(engine, request) {
    let value;
    switch (request.op) {
      case 'call':
        if (!CALLS.has(request.name)) throw new Error(`no engine call '${request.name}'`);
        value = engine[request.name](...(request.args || []));
        break;
      case 'advance': {
        const n = request.n;
        if (!Number.isInteger(n) || n < 0) throw new Error(`advance: n = ${n}: must be an integer >= 0`);
        const { error, advanced } = stepFor(engine, n, request.budgetMs);
        value = frameOf(engine, request.measure === true);
        value.error = error;
        value.advanced = advanced;
        break;
      }
      case 'state':
        value = stateOf(engine);
        break;
      case 'ping':
        value = null;
        break;
      default:
        throw new Error(`unknown request '${request.op}'`);
    }
    return { value, transfer: buffers(value) };
  }

  /// Serves requests arriving on `port` (a worker's global scope or a MessagePort) with the
  /// engine `ready` resolves to: each {id, op, ...} is answered by {id, value} or {id, error},
  /// in the order they came. Posts {ready: true} once the engine is made, or {fatal} if it fails.
  function serve(port, ready) {
    let engine = null;
    const queue = [];
    const handle = (request) => {
      try {
        const { value, transfer } = answer(engine, request);
        port.postMessage({ id: request.id, value }, transfer);
      } catch (e) {
        port.postMessage({ id: request.id, error: String(e && e.message ? e.message : e) });
      }
    };
    port.onmessage = (e) => {
      if (engine) handle(e.data);
      else queue.push(e.data);  // before the engine is made: answered in order once it is
    };
    ready.then((made) => {
      engine = made;
      port.postMessage({ ready: true });
      while (queue.length > 0) handle(queue.shift());
    }, (e) => port.postMessage({ fatal: String(e && e.message ? e.message : e) }));
  }

  const api = { answer, serve, CALLS };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  else root.boidloopService = api;
})(this);
