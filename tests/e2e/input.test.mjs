// Tier 4: bad and heavy input. A silent file, a file shorter than the analysis needs, a 1-second
// file, a 1-hour file (57 MB of 8 kHz WAV: it streams, and the browser never holds it whole: a
// whole decode at 48 kHz would be 690 MB), an Ogg file cut off mid-stream, drops in quick
// succession and a drop while a song plays: each gets a clear message, the page never stops
// drawing (the longest gap between animation frames is measured), and a song dances after.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { browserRssMb, startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch;
const files = {};

before(async () => {
  session = await startScratchSession('input');
  ({ page, errors, scratch } = session);
  files.silent = writeWav(path.join(scratch, 'silence.wav'), { seconds: 5 });
  files.oneSecond = writeWav(path.join(scratch, 'one-second.wav'), { seconds: 1, sample: songSample(1) });
  files.blip = writeWav(path.join(scratch, 'blip.wav'), { seconds: 0.03, sample: songSample(1) });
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

test('a file shorter than the analysis needs is refused with a message', async () => {
  await dropExpectingError(files.blip, /blip\.wav: too short to dance to \(0\.03 s; the page needs 0\.5 s or more\)/);
  await expectDancing(files.song2);
  await page.click('#stop');
});

test('a 1-hour file streams: it dances at once and the browser never holds it whole', async () => {
  const megabytes = statSync(files.hour).size / 1e6;
  const rssBefore = browserRssMb();
  await resetGaps();
  const started = Date.now();
  await page.setInputFiles('#file-input', files.hour);
  await waitForDance(page, 'one-hour.wav', 60);
  const ms = Date.now() - started;
  const rssGrowth = browserRssMb() - rssBefore;
  const song = await page.evaluate(() => window.grooveNetDebug.song());
  console.log(`# 1-hour WAV (${megabytes.toFixed(1)} MB): 60 frames danced ${ms} ms after the drop, Chromium RSS ${rssGrowth >= 0 ? '+' : ''}${rssGrowth.toFixed(0)} MB, longest frame gap ${(await maxGap()).toFixed(0)} ms`);
  assert.match((await state()).status, /Playing one-hour\.wav \(3600 s\)/);
  assert.ok(Math.abs(song.duration - 3600) < 1, `duration ${song.duration}`);
  // Reading the file whole would add its 57 MB (a whole decode, 690 MB); a stream holds a buffer.
  assert.ok(rssGrowth < megabytes / 2, `Chromium grew by ${rssGrowth.toFixed(0)} MB for a ${megabytes.toFixed(0)} MB file`);
  assert.ok(await maxGap() < 1000, `the page stopped drawing for ${await maxGap()} ms`);
  await page.click('#stop');
  await expectDancing(files.song3);
  await page.click('#stop');
});

// Free music from Debian's extremetuxracer-data (scripts/setup installs it): its first 60 kB, cut
// in the middle of an Ogg page, as a download that stopped halfway leaves a file.
const ogg = '/usr/share/games/etr/music/race1-jt.ogg';
test('a file cut off mid-stream plays what it has, then ends with a message', { skip: !existsSync(ogg) && `${ogg} is missing` }, async () => {
  const cut = path.join(scratch, 'cut-off.ogg');
  writeFileSync(cut, readFileSync(ogg).subarray(0, 60000));
  await resetGaps();
  await page.setInputFiles('#file-input', cut);
  await waitForDance(page, 'cut-off.ogg', 10);
  await page.waitForFunction(() => /cut-off\.ogg/.test(window.grooveNetDebug.state().status) && !window.grooveNetDebug.state().status.startsWith('Playing'), null, { timeout: 20000 });
  const s = await state();
  assert.match(s.status, /^(Finished cut-off\.ogg|cut-off\.ogg stopped at)/);
  assert.equal(s.playback, 'stopped');
  assert.ok(await maxGap() < 1000, `the page stopped drawing for ${await maxGap()} ms`);
  await expectDancing(files.song2);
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
