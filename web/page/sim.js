// The page's engine: the parameters on the page's thread, the run on the simulation's own thread.
//
// The run steps in a Web Worker (sim_worker.js), so that a long batch of steps never stalls the
// drawing, the sliders or the keyboard. The page keeps a twin of the engine's parameters, a Choice
// (web/src/bindings.cpp: the parameters and their checks, with no run): every value is checked
// there first, synchronously, with core's messages (a control shows its message at once), and an
// accepted value is then sent to the worker, whose Engine makes the same call on the same
// parameters and so the same choice. Requests are answered in the order they are
// sent, so a value set between two batches of steps reaches the run between them.
//
// Where the page may start no worker (opened from disk, a file:// address, browsers refuse one),
// or asks for none (?worker=0), the same service (engine_service.js) answers on a message port of
// the page's own thread: the same requests and structured clones, without the second thread.
// Classic script, like the rest of the page; node loads it too (web/tests/sim.test.js).
(function (root) {
  'use strict';

  const service = root.boidloopService || (typeof require === 'function' ? require('./engine_service.js') : null);
  const WORKER_SCRIPT = 'sim_worker.js';
  const WORKER_START_MS = 20000;  // a worker that has not made its engine by then is given up

  // A client of a port served by engine_service.js: request(op, fields) -> Promise of the
  // answer's value, rejected with the service's message; request.fail(why) rejects every request
  // still waiting, and those sent after it (the port's thread is gone).
  function client(port) {
    let lost = null;
    let next = 1;
    const waiting = new Map();
    port.onmessage = (e) => {
      const m = e.data;
      const w = waiting.get(m.id);
      if (!w) return;
      waiting.delete(m.id);
      if ('error' in m) w.reject(new Error(m.error));
      else w.resolve(m.value);
    };
    const request = (op, fields) => new Promise((resolve, reject) => {
      if (lost) { reject(lost); return; }
      const id = next++;
      waiting.set(id, { resolve, reject });
      port.postMessage({ id, op, ...fields });
    });
    request.fail = (why) => {
      lost = why;
      for (const w of waiting.values()) w.reject(why);
      waiting.clear();
    };
    return request;
  }

  // Resolves with `port` once its service has made the engine (its first message {ready});
  // rejects with the reason when it reports {fatal}, fails to load, or takes too long.
  function whenReady(port, onError) {
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => reject(new Error(`no answer in ${WORKER_START_MS / 1000} s`)), WORKER_START_MS);
      const done = (f, v) => { clearTimeout(timer); port.onmessage = null; f(v); };
      port.onmessage = (e) => {
        if (e.data && e.data.ready) done(resolve, port);
        else if (e.data && 'fatal' in e.data) done(reject, new Error(e.data.fatal));
      };
      if (onError) onError((why) => done(reject, why));
    });
  }

  // The port of a Web Worker running sim_worker.js beside this page.
  function workerPort(url) {
    const worker = new Worker(url);  // throws where the page may start none
    return whenReady(worker, (fail) => {
      worker.onerror = (e) => {
        e.preventDefault();
        fail(new Error(e.message || 'the worker did not load'));
      };
    }).then(() => ({ port: worker, close: () => worker.terminate() }),
            (why) => { worker.terminate(); throw why; });
  }

  // A port on this thread served by engine_service.js with an engine of `mod`.
  function pagePort(mod) {
    const channel = new MessageChannel();
    service.serve(channel.port2, Promise.resolve(new mod.Engine()));
    return whenReady(channel.port1).then(() => ({
      port: channel.port1,
      close: () => { channel.port1.close(); channel.port2.close(); },
    }));
  }

  /// The engine of the page: the parameters of `params` (a Choice of the module, on this thread)
  /// and the run of a service on `port`. Parameters are read and set synchronously, as on an
  /// Engine; the run is asynchronous:
  ///   advance(n, measure, budgetMs) -> Promise of a frame (engine_service.js frameOf) after n
  ///     more steps, or as many as budgetMs allows
  ///   step(n) -> Promise of "" or why the run stopped;  stateHash(), state() -> Promises
  ///   settled() -> Promise resolved once every earlier request is answered
  ///   time(), steps() -> those of the latest frame
  /// onFrame(frame), when set, sees every frame of the current run (not those of a run that a
  /// reset has since replaced); onRefused(call, message) hears of a value the run refused after
  /// the twin took it (a run too large for the worker's memory), or could not be asked.
  class PageEngine {
    constructor(params, port, kind, why) {
      this.params = params;
      this.request = client(port);
      this.kind = kind;           // 'worker' or 'page'
      this.why = why;             // why the run is on the page's thread, '' in a worker
      this.epoch = 0;             // runs started: a frame of an earlier one is stale
      this.latest = null;         // the latest frame of this run
      this.onFrame = null;
      this.onRefused = null;
      for (const name of ['getParam', 'getText', 'getRunning', 'configToml', 'nBoids', 'nNodes'])
        this[name] = (...args) => this.params[name](...args);
      for (const name of ['setParam', 'setChoice', 'setText', 'setParams'])
        this[name] = (...args) => this.forward(name, args, false);
      for (const name of ['reset', 'resetAtFixedDensity'])
        this[name] = (...args) => this.forward(name, args, true);
    }

    // Makes the call on the twin and, when it takes it, on the run; the twin's message or "".
    // A call that starts a new run makes earlier frames stale.
    forward(name, args, restarts) {
      const err = this.params[name](...args);
      if (err !== '') return err;
      if (restarts) {
        ++this.epoch;
        this.latest = null;
      }
      this.request('call', { name, args }).then((runErr) => {
        if (runErr !== '' && this.onRefused) this.onRefused(name, runErr);
      }, (e) => { if (this.onRefused) this.onRefused(name, e.message); });
      return '';
    }

    advance(n, measure = false, budgetMs = 0) {
      const epoch = this.epoch;
      return this.request('advance', { n, measure, budgetMs }).then((f) => {
        f.stale = epoch !== this.epoch;
        if (!f.stale) {
          this.latest = f;
          if (this.onFrame) this.onFrame(f);
        }
        return f;
      });
    }

    step(n) { return this.advance(n).then((f) => f.error); }
    stateHash() { return this.request('call', { name: 'stateHash' }); }
    state() { return this.request('state'); }
    settled() { return this.request('ping'); }
    time() { return this.latest ? this.latest.time : 0; }
    steps() { return this.latest ? this.latest.steps : 0; }
  }

  /// Starts the page's engine for module `mod` (loaded on this thread): the run in a worker
  /// unless `options.worker` is false or the page may start none, then on this thread. Resolves
  /// with a PageEngine whose kind says which, and whose why says why not a worker.
  async function connect(mod, options = {}) {
    const params = new mod.Choice();
    let why = '';
    if (options.worker === false) {
      why = 'the page asked for no worker';
    } else if (typeof Worker === 'undefined') {
      why = 'this browser has no Web Workers';
    } else if (root.location && root.location.protocol === 'file:') {
      why = 'opened from disk, where browsers start no worker';
    } else {
      try {
        const w = await workerPort(options.workerUrl || WORKER_SCRIPT);
        const e = new PageEngine(params, w.port, 'worker', '');
        e.close = w.close;
        // An error the service did not catch ends the worker's run: every request then fails
        // with it, rather than wait for ever.
        w.port.onerror = (ev) => {
          ev.preventDefault();
          e.request.fail(new Error(`the simulation's worker failed: ${ev.message || 'no reason given'}`));
        };
        return e;
      } catch (err) {
        why = `the worker did not start: ${err.message || err}`;
      }
    }
    const p = await pagePort(mod);
    const e = new PageEngine(params, p.port, 'page', why);
    e.close = p.close;
    return e;
  }

  const api = { connect, PageEngine };
  if (typeof module !== 'undefined' && module.exports) module.exports = api;
  else root.boidloopSim = api;
})(this);
