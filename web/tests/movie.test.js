// A movie of the canvas: the button records about a second of the running page with MediaRecorder
// and saves it; ffprobe reads the file as WebM with one video stream of more than one frame.
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const path = require('node:path');
const web = require('./browser.js');

const TMP = web.scratch('movie');
let session;

before(async () => { session = await web.start(); });
after(async () => {
  if (session) await session.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

test('a recorded movie is a WebM that ffprobe reads, with a video stream of several frames', async () => {
  const page = await web.openPage(session.browser, session.baseUrl);
  await page.click('#record');
  assert.equal(await page.textContent('#record'), 'Stop the movie');
  await page.waitForTimeout(1200);
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#record')]);
  assert.equal(download.suggestedFilename(), 'boidloop.webm');
  const file = path.join(TMP, 'movie.webm');
  await download.saveAs(file);
  assert.equal(await page.textContent('#record'), 'Record movie (WebM)');

  const probe = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-show_entries',
    'format=format_name:stream=codec_type,codec_name,width,height,nb_read_frames', '-of', 'json', file]));
  assert.match(probe.format.format_name, /webm/);
  const video = probe.streams.filter((s) => s.codec_type === 'video');
  assert.equal(video.length, 1, JSON.stringify(probe));
  assert.match(video[0].codec_name, /^vp[89]$/);
  assert.ok(Number(video[0].nb_read_frames) > 1, `frames: ${video[0].nb_read_frames}`);
  // The picture's size, in device pixels.
  const size = await page.evaluate(() => [document.getElementById('view').width, document.getElementById('view').height]);
  assert.deepEqual([video[0].width, video[0].height], size);
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
