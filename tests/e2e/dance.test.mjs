// Tier 4: the avatar dances to real music with the shipped model: the pose changes over time,
// two songs give two dances, the downloaded BVH parses with the project's own reader, rendering
// keeps running, and nothing is logged as an error. The frame rate is a figure of the page soak
// (scripts/soak-page), not a test here: on a shared machine a timed bound fails with the load.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { startScratchSession } from './browser.mjs';

const songs = ['/usr/share/games/etr/music/race1-jt.ogg', '/usr/share/games/etr/music/freezingpoint.ogg'];
const nativeCli = path.join(process.env.GROOVENET_NATIVE_BUILD_DIR ?? 'build/native', 'bin', 'groovenet');
const missing = songs.find((song) => !existsSync(song));
const skip = missing ? `${missing} is missing: install extremetuxracer-data (scripts/setup does)` : false;

let session, page, errors, scratch;

before(async () => {
  session = await startScratchSession('dance');
  ({ page, errors, scratch } = session);
});

after(() => session?.close());

const debug = (name, ...args) => page.evaluate(([n, a]) => window.grooveNetDebug[n](...a), [name, args]);

// Plays a song until the model has stepped `frames` times; returns the BVH of that dance.
async function dance(song, frames) {
  await page.setInputFiles('#file-input', song);
  // The dance restarts when this song starts playing: wait for that before counting its frames.
  await page.waitForFunction((name) => window.grooveNetDebug.state().status.startsWith(`Playing ${name}`), path.basename(song), { timeout: 30000 });
  await page.waitForFunction((n) => window.grooveNetDebug.danceFrames() >= n, frames, { timeout: 30000 });
  const bvh = await debug('bvh');
  await page.click('#stop');
  return bvh;
}

function motionRows(bvh) {
  const lines = bvh.split('\n');
  const start = lines.findIndex((l) => l.startsWith('Frame Time')) + 1;
  return lines.slice(start).filter((l) => l.trim()).map((l) => l.trim().split(/\s+/).map(Number));
}

test('a model is loaded and its avatar moves with the music', { skip }, async () => {
  const model = await debug('model');
  assert.ok(model, 'no model loaded: models/ should ship one');
  assert.ok(model.fps > 0 && model.joints > 3);
  await page.setInputFiles('#file-input', songs[0]);
  await page.waitForFunction(() => window.grooveNetDebug.danceFrames() >= 10, null, { timeout: 30000 });
  const before = await debug('pose');
  await page.waitForTimeout(1000);
  const later = await debug('pose');
  const moved = Math.max(...before.map((v, i) => Math.abs(v - later[i])));
  assert.ok(moved > 0.01, `largest joint movement over 1 s: ${moved} m`);
  assert.ok(later.every(Number.isFinite));
  const figures = await debug('model');
  console.log(`# model step ${figures.stepMs.toFixed(3)} ms (median), sync ${figures.syncMs.toFixed(1)} ms, playback delay ${(1000 * figures.latency).toFixed(1)} ms`);
  await page.click('#stop');
});

test('two songs give two different dances, and the downloaded BVH parses with our reader', { skip }, async () => {
  const first = await dance(songs[0], 60);
  const second = await dance(songs[1], 60);
  const a = motionRows(first), b = motionRows(second);
  assert.ok(a.length >= 60 && b.length >= 60, `${a.length} and ${b.length} frames`);
  let difference = 0;
  for (let t = 0; t < 60; ++t) for (let c = 0; c < a[t].length; ++c) difference = Math.max(difference, Math.abs(a[t][c] - b[t][c]));
  assert.ok(difference > 1, `the two dances differ by at most ${difference} (degrees or cm)`);
  const file = path.join(scratch, 'dance.bvh');
  writeFileSync(file, first);
  if (existsSync(nativeCli)) {
    const info = execFileSync(nativeCli, ['bvh', 'info', file, '--json'], { encoding: 'utf8' });
    assert.ok(JSON.parse(info).frames >= 60, info);
  }
});

test('rendering keeps running while it dances: no frozen page', async () => {
  const fps = await page.evaluate(() => new Promise((resolve) => {
    let frames = 0;
    const start = performance.now();
    const tick = () => { frames += 1; if (performance.now() - start < 2000) requestAnimationFrame(tick); else resolve(frames * 1000 / (performance.now() - start)); };
    requestAnimationFrame(tick);
  }));
  console.log(`# rendering ${fps.toFixed(1)} fps headless (the frame rate is scripts/soak-page's figure)`);
  // A frozen page draws one frame or none in the 2 s; a live one, however loaded, many.
  assert.ok(fps >= 5, `${fps.toFixed(1)} animation frames per second: is the page frozen?`);
});

test('the page logged no errors while dancing', () => {
  assert.deepEqual(errors, []);
});
