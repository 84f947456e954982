// A movie of the canvas: canvas.captureStream gives a video track of what is drawn, and
// MediaRecorder encodes it to WebM (VP9 where the browser has it, else VP8) in the browser itself.
// Classic script, like the rest of the page.
(function (root) {
  'use strict';

  const FPS = 30;                  // frames per second asked of the stream
  const BITS_PER_SECOND = 8e6;     // enough for thin navy triangles on white at 900 x 800
  const TYPES = ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'];

  /// The WebM type this browser records, or '' when it records none.
  function webmType() {
    if (typeof MediaRecorder === 'undefined') return '';
    return TYPES.find((t) => MediaRecorder.isTypeSupported(t)) || '';
  }

  /// A recorder of `canvas`: start() begins a movie; stop() ends it and resolves with its Blob.
  /// start() throws an Error that says why when the browser cannot record WebM.
  function recorder(canvas) {
    let rec = null;
    let chunks = [];
    return {
      get recording() { return rec !== null; },
      start() {
        const type = webmType();
        if (!type) throw new Error('this browser cannot record a WebM movie (MediaRecorder)');
        if (!canvas.captureStream) throw new Error('this browser cannot capture a canvas (captureStream)');
        chunks = [];
        rec = new MediaRecorder(canvas.captureStream(FPS), { mimeType: type, videoBitsPerSecond: BITS_PER_SECOND });
        rec.ondataavailable = (e) => { if (e.data && e.data.size > 0) chunks.push(e.data); };
        rec.start(1000);  // a chunk each second: a long movie is not held as one buffer
      },
      stop() {
        return new Promise((resolve, reject) => {
          if (!rec) { reject(new Error('not recording')); return; }
          const r = rec;
          r.onstop = () => {
            for (const t of r.stream.getTracks()) t.stop();
            resolve(new Blob(chunks, { type: 'video/webm' }));
          };
          r.onerror = (e) => reject(e.error || new Error('the recording failed'));
          rec = null;
          r.stop();
        });
      },
    };
  }

  root.boidloopRecord = { recorder, webmType };
})(this);
