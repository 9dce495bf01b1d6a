// Tier 4: playing real files in the page. A song streams from a media element through the
// descriptor worklet; pause, play and stop hold the song and the frames together; the sample
// button dances; a file the browser cannot play gets a clear message, and the page goes on working.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { startScratchSession, waitForDance } from './browser.mjs';

// Free music from Debian's extremetuxracer-data (scripts/setup installs it), read in place.
const song = '/usr/share/games/etr/music/race1-jt.ogg';
const skip = existsSync(song) ? false : `${song} is missing: install extremetuxracer-data (scripts/setup does)`;

let session, page, errors, scratch;

before(async () => {
  session = await startScratchSession('playback');
  ({ page, errors, scratch } = session);
});

after(() => session?.close());

const state = () => page.evaluate(() => window.grooveNetDebug.state());
// Pause and play resolve when the AudioContext has suspended or resumed, after the click returns.
const playbackBecomes = (wanted) =>
  page.waitForFunction((w) => window.grooveNetDebug.state().playback === w, wanted, { timeout: 5000 });

async function rmsOverTime(seconds) {
  const values = [];
  for (let i = 0; i < seconds * 10; ++i) {
    values.push((await state()).rms);
    await page.waitForTimeout(100);
  }
  return values;
}

test('a dropped song plays through the descriptor worklet, and its loudness moves', { skip }, async () => {
  await page.setInputFiles('#file-input', song);
  await page.waitForFunction(() => window.grooveNetDebug.state().framesReceived > 30, null, { timeout: 15000 });
  const s = await state();
  assert.equal(s.playback, 'playing');
  assert.equal(s.source, 'file');
  assert.match(s.status, /Playing race1-jt\.ogg/);
  const playing = await page.evaluate(() => window.grooveNetDebug.song());
  assert.equal(playing.name, 'race1-jt.ogg');
  assert.ok(playing.duration > 30 && playing.currentTime > 0, JSON.stringify(playing));
  const values = await rmsOverTime(2);
  assert.ok(Math.max(...values) > 0.01, `rms ${values}`);
  assert.ok(Math.max(...values) - Math.min(...values) > 0.002, `rms does not move: ${values}`);
});

const songState = () => page.evaluate(() => window.grooveNetDebug.song());

test('pause, play and stop: the song and the frames stop and go together', { skip }, async () => {
  await page.click('#play-pause');
  await playbackBecomes('paused');
  const frames = (await state()).framesReceived;
  const at = (await songState()).currentTime;
  await page.waitForTimeout(400);
  assert.ok((await state()).framesReceived - frames <= 2, 'frames kept coming while paused');
  // The media element is clocked by the paused audio graph: it holds still too (within a frame).
  assert.ok(Math.abs((await songState()).currentTime - at) < 0.05, `the song moved on while paused: ${at} then ${(await songState()).currentTime}`);
  await page.click('#play-pause');
  await playbackBecomes('playing');
  await page.waitForFunction((n) => window.grooveNetDebug.state().framesReceived > n + 20, frames, { timeout: 5000 });
  assert.ok((await songState()).currentTime > at + 0.2, 'the song did not go on after the resume');
  // The sync figure stays that of a frame's delivery, not of the time spent paused.
  const { syncMs } = await page.evaluate(() => window.grooveNetDebug.model());
  assert.ok(Math.abs(syncMs) < 400, `sync ${syncMs} ms after a pause`);
  await page.click('#stop');
  assert.equal((await state()).playback, 'stopped');
  assert.ok(await page.isDisabled('#stop'));
  assert.equal(await songState(), null);
});

test('the sample button dances to the site\'s sample song', async () => {
  assert.match(await page.textContent('#sample-credit'), /Joseph Toscano.*GPL-2\+/);
  await page.click('#sample');
  await waitForDance(page, 'race1-jt.ogg', 10);
  assert.equal((await state()).error, false);
  await page.click('#stop');
});

test('a file that is not audio gets a message naming it, and the page goes on working', { skip }, async () => {
  const bogus = path.join(scratch, 'not-a-song.mp3');
  writeFileSync(bogus, 'this is text, not an MP3 stream\n'.repeat(100));
  await page.setInputFiles('#file-input', bogus);
  await page.waitForFunction(() => window.grooveNetDebug.state().error, null, { timeout: 10000 });
  assert.match((await state()).status, /not-a-song\.mp3: this browser cannot play it as audio \(not a format it can play\)/);
  await page.setInputFiles('#file-input', song);
  await page.waitForFunction(() => window.grooveNetDebug.state().playback === 'playing', null, { timeout: 15000 });
  assert.equal((await state()).error, false);
  await page.click('#stop');
});

test('the page logged no errors while playing', () => {
  assert.deepEqual(errors, []);
});
