// A link carries the run: a page opened at a URL with a configuration away from the defaults runs
// the same bits as the same configuration set through the controls, and as `boidloop run` with
// those keys; the page's own link, opened, gives those bits again; a bad link changes nothing.
'use strict';

const { test, before, after } = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const web = require('./browser.js');

const TMP = web.scratch('link');
let session;

before(async () => { session = await web.start(); });
after(async () => {
  if (session) await session.close();
  fs.rmSync(TMP, { recursive: true, force: true });
});

const open = (query) => web.openPage(session.browser, `${session.baseUrl}?${query}`);

const { hashAfter } = web;

const LINK = 'paused=1&seed=5&start=still&n_boids=200&d_align=0.5&alpha_bend=0.0003&u_repel=0.15';

test('a link runs the same bits as its configuration set through the controls', async () => {
  const linked = await open(LINK);
  const shown = await linked.evaluate(() => {
    const e = window.boidloop.engine;
    return [e.nBoids(), e.getRunning('d_align'), e.getRunning('alpha_bend'), e.getText('start'),
            document.getElementById('seed').value, document.querySelector('input[name="d_align"]').value];
  });
  assert.deepEqual(shown, [200, 0.5, 0.0003, 'still', '5', '0.5']);
  const linkHash = await hashAfter(linked, 1000);
  const fromLink = await web.pageState(linked);
  // The same configuration as `boidloop run` runs it, double for double.
  web.assertSameBits(fromLink, web.nativeState(TMP, ['--seed', '5', '--set', 'start=still',
    '--set', 'n_boids=200', '--set', 'd_align=0.5', '--set', 'alpha_bend=0.0003',
    '--set', 'u_repel=0.15', '--set', 't_max=5']));
  assert.deepEqual(linked.errors, []);
  await linked.context().close();

  // The same values typed into the controls of a fresh page.
  const page = await open('paused=1');
  for (const [name, value] of [['n_boids', '200'], ['d_align', '0.5'], ['alpha_bend', '0.0003'], ['u_repel', '0.15']]) {
    await page.fill(`input[name="${name}"]`, value);
    await page.press(`input[name="${name}"]`, 'Enter');
  }
  await page.selectOption('#start', 'still');
  await page.fill('#seed', '5');
  await page.click('#reset');
  const link = await page.evaluate(() => document.getElementById('share-link').href);
  assert.equal(await page.evaluate(() => window.location.href), link);
  assert.equal(await hashAfter(page, 1000), linkHash);
  await page.context().close();

  // The page's own link, opened, is that run again.
  // It names exactly the changed keys, spelt as the engine spells them (0.0003 is 3e-04).
  const query = new URL(link).search.slice(1);
  const named = Object.fromEntries(new URLSearchParams(query));
  assert.deepEqual(named, { n_boids: '200', d_align: '0.5', u_repel: '0.15', alpha_bend: '3e-04',
                            start: 'still', seed: '5' });
  assert.equal(Number(named.alpha_bend), 0.0003);
  const again = await open(`paused=1&${query}`);
  assert.equal(await hashAfter(again, 1000), linkHash);
  await again.context().close();
});

test('a link with a Table II preset selects it and runs its values', async () => {
  const linked = await open('paused=1&preset=fig1d&run=3&seed=2');
  const got = await linked.evaluate(() => {
    const e = window.boidloop.engine;
    return [e.getRunning('d_align'), e.getText('start'), e.getText('seed'),
            document.getElementById('preset-series').value, document.getElementById('preset-index').value];
  });
  assert.deepEqual(got, [Number((0.01 * 1.6 * 1.6).toPrecision(12)), 'still', '2', 'fig1d', '3']);
  const linkHash = await hashAfter(linked, 500);
  await linked.context().close();

  const page = await open('paused=1');
  await page.fill('#seed', '2');
  await page.selectOption('#preset-series', 'fig1d');
  await page.selectOption('#preset-index', '3');
  assert.match(await page.evaluate(() => window.location.search), /preset=fig1d&run=3/);
  assert.equal(await hashAfter(page, 500), linkHash);
  await page.context().close();
});

test('a bad link is refused with a message naming the key, and the defaults run', async () => {
  for (const [query, pattern] of [['d_align=-1', /d_align.*-1/], ['d_algin=0.5', /unknown key 'd_algin'/],
                                  ['n_boids=abc', /n_boids = 'abc'/]]) {
    const page = await open(`paused=1&${query}&seed=4`);
    assert.match(await page.textContent('#error'), pattern);
    const got = await page.evaluate(() => [window.boidloop.engine.getRunning('d_align'),
                                           window.boidloop.engine.getText('seed'), window.boidloop.playing]);
    assert.deepEqual(got, [0.2, '1', false]);
    // The address keeps the refused link, to be corrected.
    assert.match(await page.evaluate(() => window.location.search), new RegExp(query));
    await page.context().close();
  }
});

test('a link that also sets the page\'s own names (steps per frame, drawing) keeps its keys', async () => {
  // The steps per frame were once set, and the address rewritten from the defaults, before the
  // link's keys were read: its n_boids and d_align were lost.
  const page = await open('paused=1&steps=7&boids=points&n_boids=200&d_align=0.5');
  const got = await page.evaluate(() => [window.boidloop.engine.nBoids(),
    window.boidloop.engine.getRunning('d_align'), window.boidloop.stepsPerFrame,
    document.getElementById('boid-style').value]);
  assert.deepEqual(got, [200, 0.5, 7, 'points']);
  const kept = Object.fromEntries(new URLSearchParams(await page.evaluate(() => window.location.search)));
  // (A pause is not part of the run: the page's link leaves it out.)
  assert.deepEqual(kept, { steps: '7', boids: 'points', n_boids: '200', d_align: '0.5' });
  assert.deepEqual(page.errors, []);
  await page.context().close();
});
