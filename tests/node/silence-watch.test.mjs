// Tier 3: the page's SilenceWatch (web/audio/silence-watch.js), which tells a silent song from a
// quiet start while it plays, from the RMS of each descriptor frame.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { SILENT_RMS, SilenceWatch } from '../../web/audio/silence-watch.js';

const feed = (watch, values) => values.map((rms) => watch.push(rms));

test('a song silent for its first seconds is told once, at the last frame of them', () => {
  const watch = new SilenceWatch(25, 4);
  const told = feed(watch, new Array(150).fill(0));
  assert.deepEqual(told.flatMap((t, k) => (t ? [k] : [])), [99]);
  assert.equal(watch.silentSoFar, true);
});

test('one frame above -80 dB in the first seconds makes the song not silent, then or later', () => {
  const early = new SilenceWatch(25, 4);
  assert.ok(!feed(early, [0, 0, 2 * SILENT_RMS, ...new Array(150).fill(0)]).includes(true));
  assert.equal(early.silentSoFar, false);
  const late = new SilenceWatch(25, 4);
  assert.ok(!feed(late, [...new Array(99).fill(SILENT_RMS / 2), 0.3, ...new Array(50).fill(0)]).includes(true));
  assert.equal(late.silentSoFar, false);
});

test('a silent song that ends sooner is silent so far; a quiet intro after the watch is no matter', () => {
  const short = new SilenceWatch(25, 4);
  assert.ok(!feed(short, new Array(40).fill(0)).includes(true));
  assert.equal(short.silentSoFar, true);
  const loudThenQuiet = new SilenceWatch(60, 1);
  feed(loudThenQuiet, [0.2, ...new Array(200).fill(0)]);
  assert.equal(loudThenQuiet.silentSoFar, false);
});
