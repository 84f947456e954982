// The simulation's own thread: a Web Worker that loads the engine and serves the page's requests
// (engine_service.js), so that stepping never holds up the page's drawing or its controls.
'use strict';

importScripts('boidloop.js', 'engine_service.js');

boidloopService.serve(self, createBoidloop().then((mod) => new mod.Engine()));
