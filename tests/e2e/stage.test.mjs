// Tier 4: the stage as a visitor sees it. Before a song the dancer idles, standing on the floor;
// while it dances, at a desktop and at a phone's viewport, every joint stays on the canvas and out
// from under the panels; the panels fold and stay folded; the keyboard reaches the controls and
// the file chooser; a song dropped anywhere on the page plays; the dancer's feet meet the floor.
// Prints the frame rate while dancing at 1280x720 (a figure, not asserted: a shared machine).
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { median, startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

// Real music for the dance (the dance's height depends on the song; the floor is set for real
// songs), a generated song for the drop.
const realSong = '/usr/share/games/etr/music/race1-jt.ogg';
const skip = !existsSync(realSong) && `${realSong} is missing: install extremetuxracer-data (scripts/setup does)`;
let session, page, errors, song;

before(async () => {
  session = await startScratchSession('stage');
  ({ page, errors } = session);
  song = writeWav(path.join(session.scratch, 'stage-song.wav'), { seconds: 40, sample: songSample(3) });
});

after(() => session?.close());

const debug = (name, ...args) => page.evaluate(([n, a]) => window.grooveNetDebug[n](...a), [name, args]);

// The rects of the panels a visitor sees (CSS pixels, the canvas fills the viewport).
const panelRects = () => page.evaluate(() => [...document.querySelectorAll('.panel')]
  .filter((p) => p.offsetParent !== null)
  .map((p) => { const r = p.getBoundingClientRect(); return { id: p.id, left: r.left, right: r.right, top: r.top, bottom: r.bottom }; }));

test('before any song the dancer idles on the floor: it moves, and its soles touch the floor', async () => {
  assert.equal((await debug('state')).playback, 'stopped');
  const first = await debug('pose');
  const lowest = [];
  for (let k = 0; k < 6; ++k) {
    await page.waitForTimeout(300);
    lowest.push(await debug('bodyLowest'));
  }
  const later = await debug('pose');
  const moved = Math.max(...first.map((v, i) => Math.abs(v - later[i])));
  assert.ok(moved > 0.003 && moved < 0.2, `largest joint movement in the idle over 1.8 s: ${moved} m`);
  for (const y of lowest) assert.ok(Math.abs(y) < 0.006, `lowest point of the idle body ${y.toFixed(4)} m from the floor`);
});

for (const [width, height] of [[1280, 720], [375, 667]]) {
  test(`at ${width}x${height} the dancing dancer stays on the canvas and clear of the panels`, { skip }, async () => {
    await page.setViewportSize({ width, height });
    await page.setInputFiles('#file-input', realSong);
    await waitForDance(page, path.basename(realSong), 25);
    const rects = await panelRects();
    assert.ok(rects.length >= 2, `visible panels: ${JSON.stringify(rects)}`);
    const lowest = [];
    let samples = 0;
    for (const started = Date.now(); Date.now() - started < 6000; samples += 1) {
      const { joints, width: w, height: h } = await debug('screenJoints');
      assert.equal(w, width);
      joints.forEach(({ x, y, behind }, j) => {
        assert.ok(!behind && x >= 0 && x <= w && y >= 0 && y <= h, `joint ${j} at (${x.toFixed(0)}, ${y.toFixed(0)}) is off the ${w}x${h} canvas`);
        for (const r of rects) assert.ok(!(x > r.left && x < r.right && y > r.top && y < r.bottom), `joint ${j} at (${x.toFixed(0)}, ${y.toFixed(0)}) is under #${r.id}`);
      });
      lowest.push(await debug('bodyLowest'));
      await page.waitForTimeout(150);
    }
    const sorted = [...lowest].sort((a, b) => a - b);
    const at = (q) => sorted[Math.floor(q * (sorted.length - 1))].toFixed(3);
    console.log(`# ${width}x${height}: ${samples} samples of ${(await debug('screenJoints')).joints.length} joints clear of ${rects.map((r) => `#${r.id}`).join(', ')}; lowest body point above the floor: p5 ${at(0.05)}, median ${at(0.5)}, p95 ${at(0.95)} m`);
    // The floor is set where the feet touch down: a dance standing on it, not floating or sunk.
    assert.ok(Math.abs(median(lowest)) < 0.08, `median lowest body point ${median(lowest)} m from the floor`);
    await page.click('#stop');
  });
}

test('frame rate while dancing at 1280x720 (software WebGL headless: a figure, not a bound)', async () => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.setInputFiles('#file-input', song);
  await waitForDance(page, path.basename(song), 25);
  const perSecond = await page.evaluate(() => new Promise((resolve) => {
    const counts = [];
    let frames = 0, start = performance.now();
    const tick = (now) => {
      frames += 1;
      if (now - start >= 1000) { counts.push((frames * 1000) / (now - start)); frames = 0; start = now; }
      if (counts.length < 8) requestAnimationFrame(tick); else resolve(counts);
    };
    requestAnimationFrame(tick);
  }));
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : 'unknown';
  });
  console.log(`# dancer at 1280x720: median ${median(perSecond).toFixed(1)} fps over ${perSecond.length} s while dancing (per second: ${perSecond.map((f) => f.toFixed(0)).join(' ')}; ${renderer})`);
  assert.ok(median(perSecond) > 0.5, 'the page stopped drawing');
  await page.click('#stop');
});

test('each panel folds to its first line and back, and stays folded on the next visit', async () => {
  await page.setViewportSize({ width: 1280, height: 720 });
  const fold = '#drop-zone .panel-fold';
  assert.equal(await page.getAttribute(fold, 'aria-expanded'), 'true');
  assert.ok(await page.isVisible('#microphone'));
  await page.click(fold);
  assert.equal(await page.getAttribute(fold, 'aria-expanded'), 'false');
  assert.ok(!(await page.isVisible('#microphone')), 'the folded panel still shows its controls');
  assert.ok(await page.isVisible('#status'), 'the folded panel hides its status line');
  await page.reload();
  await page.evaluate(() => window.grooveNetDebug.ready);
  assert.equal(await page.getAttribute(fold, 'aria-expanded'), 'false', 'the fold was not kept');
  assert.ok(!(await page.isVisible('#microphone')));
  await page.click(fold);
  assert.ok(await page.isVisible('#microphone'));
  await page.click('#hud .panel-fold');
  assert.ok(!(await page.isVisible('#hud-plot')));
  await page.click('#hud .panel-fold');
  assert.ok(await page.isVisible('#hud-plot'));
});

test('the keyboard alone reaches the controls, and Enter on the drop zone opens the file chooser', async () => {
  await page.evaluate(() => document.activeElement?.blur());
  const reached = new Set();
  for (let k = 0; k < 16; ++k) {
    await page.keyboard.press('Tab');
    reached.add(await page.evaluate(() => document.activeElement.id || document.activeElement.className));
  }
  for (const id of ['drop-zone', 'microphone', 'model-select', 'gibbs', 'panel-fold']) assert.ok(reached.has(id), `Tab never reached ${id}: ${[...reached].join(', ')}`);
  await page.focus('#drop-zone');
  const chooser = page.waitForEvent('filechooser', { timeout: 5000 });
  // Playwright intercepts file choosers only once its listener is set up in the browser.
  await page.waitForTimeout(300);
  await page.keyboard.press('Enter');
  assert.ok(await chooser, 'no file chooser');
});

test('a song dropped anywhere on the page plays: here on the stage, away from the drop zone', async () => {
  const bytes = readFileSync(song).toString('base64');
  const transfer = await page.evaluateHandle((data) => {
    const dt = new DataTransfer();
    dt.items.add(new File([Uint8Array.from(atob(data), (c) => c.charCodeAt(0))], 'dropped-on-stage.wav', { type: 'audio/wav' }));
    return dt;
  }, bytes);
  await page.dispatchEvent('#stage', 'dragover', { dataTransfer: transfer });
  await page.dispatchEvent('#stage', 'drop', { dataTransfer: transfer });
  await waitForDance(page, 'dropped-on-stage.wav', 5);
  await page.click('#stop');
});

test('the page logged no errors', () => {
  assert.deepEqual(errors, []);
});
