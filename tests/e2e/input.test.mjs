// Tier 4: bad and heavy input. A silent file, a 1-second file and a 1-hour file (57 MB of 8 kHz
// WAV, refused by its header before decoding: decoding it would take ~10 s and 635 MB), drops in
// quick succession and a drop while a song plays: each gets a clear message, the page never
// stops drawing (the longest gap between animation frames is measured), and a song dances after.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { statSync } from 'node:fs';
import path from 'node:path';
import { startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch;
const files = {};

before(async () => {
  session = await startScratchSession('input');
  ({ page, errors, scratch } = session);
  files.silent = writeWav(path.join(scratch, 'silence.wav'), { seconds: 5 });
  files.oneSecond = writeWav(path.join(scratch, 'one-second.wav'), { seconds: 1, sample: songSample(1) });
  files.hour = writeWav(path.join(scratch, 'one-hour.wav'), { seconds: 3600, rate: 8000, sample: (t) => 0.3 * Math.sin(2 * Math.PI * 220 * t) });
  for (const seed of [2, 3, 4]) files[`song${seed}`] = writeWav(path.join(scratch, `song-${seed}.wav`), { seconds: 8, sample: songSample(seed) });
  // The longest wait between two animation frames since the last reset: a frozen page shows here.
  await page.evaluate(() => {
    window.frameGaps = { max: 0, last: performance.now() };
    const tick = () => { const now = performance.now(); window.frameGaps.max = Math.max(window.frameGaps.max, now - window.frameGaps.last); window.frameGaps.last = now; requestAnimationFrame(tick); };
    requestAnimationFrame(tick);
  });
});

after(() => session?.close());

const state = () => page.evaluate(() => window.grooveNetDebug.state());
const resetGaps = () => page.evaluate(() => { window.frameGaps.max = 0; window.frameGaps.last = performance.now(); });
const maxGap = () => page.evaluate(() => window.frameGaps.max);

async function dropExpectingError(file, pattern) {
  await resetGaps();
  await page.setInputFiles('#file-input', file);
  await page.waitForFunction(() => window.grooveNetDebug.state().error, null, { timeout: 20000 });
  const s = await state();
  assert.match(s.status, pattern);
  assert.equal(s.playback, 'stopped');
  return maxGap();
}

async function expectDancing(file) {
  await page.setInputFiles('#file-input', file);
  await waitForDance(page, path.basename(file), 10);
  const s = await state();
  assert.equal(s.error, false, `an error while ${path.basename(file)} dances: ${s.status}`);
}

test('a silent file is refused with a message', async () => {
  await dropExpectingError(files.silent, /silence\.wav is silent: there is nothing to dance to/);
  await expectDancing(files.song2);
  await page.click('#stop');
});

test('a 1-second file dances to its end, then the page says it has finished', async () => {
  await page.setInputFiles('#file-input', files.oneSecond);
  await page.waitForFunction(() => window.grooveNetDebug.state().status.startsWith('Finished one-second.wav'), null, { timeout: 10000 });
  const s = await state();
  assert.equal(s.playback, 'stopped');
  assert.equal(s.error, false);
  const frames = await page.evaluate(() => window.grooveNetDebug.danceFrames());
  assert.ok(frames >= 10 && frames <= 40, `${frames} frames danced to 1 s of music`);
});

test('a 1-hour file is refused at once, without decoding, and the page does not freeze', async () => {
  const megabytes = statSync(files.hour).size / 1e6;
  const started = Date.now();
  const gap = await dropExpectingError(files.hour, /one-hour\.wav is too long \(60 min\): the page takes songs up to 15 min/);
  const ms = Date.now() - started;
  console.log(`# 1-hour WAV (${megabytes.toFixed(1)} MB): refused in ${ms} ms, longest frame gap ${gap.toFixed(0)} ms`);
  assert.ok(ms < 5000, `${ms} ms to refuse it`);
  assert.ok(gap < 1000, `the page stopped drawing for ${gap} ms`);
  await expectDancing(files.song3);
  await page.click('#stop');
});

test('drops in quick succession: only the last one plays', async () => {
  await resetGaps();
  for (const file of [files.song2, files.silent, files.song3, files.song4]) await page.setInputFiles('#file-input', file);
  await waitForDance(page, 'song-4.wav', 10);
  const s = await state();
  assert.equal(s.playback, 'playing');
  assert.equal(s.error, false);
  assert.ok(await maxGap() < 1000, `longest frame gap ${await maxGap()} ms`);
});

test('a drop while a song plays switches to the new song and restarts the dance', async () => {
  await page.waitForFunction(() => window.grooveNetDebug.danceFrames() >= 30, null, { timeout: 10000 });
  await page.setInputFiles('#file-input', files.song2);
  await waitForDance(page, 'song-2.wav', 5);
  assert.ok(await page.evaluate(() => window.grooveNetDebug.danceFrames()) < 30, 'the dance did not restart with the new song');
  await page.setInputFiles('#file-input', files.silent);  // a bad drop while playing
  await page.waitForFunction(() => window.grooveNetDebug.state().error, null, { timeout: 10000 });
  assert.match((await state()).status, /silence\.wav is silent/);
  await expectDancing(files.song3);
  await page.click('#stop');
});

test('the page logged no errors with bad input', () => {
  assert.deepEqual(errors, []);
});
