// Tier 4: the video recording. While a song plays, the Record button captures the stage and the
// song into a WebM; the test hooks take the file instead of a download. The file must parse as
// WebM (EBML header, Segment, Tracks) with one video and one audio track, last as long as the
// recording did, and carry the song; a recording stops with the song, and the button is off when
// nothing plays.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';
import { readWebm } from './webm.mjs';

let session, page, errors, scratch;
const files = {};

before(async () => {
  session = await startScratchSession('record');
  ({ page, errors, scratch } = session);
  files.long = writeWav(path.join(scratch, 'song-20s.wav'), { seconds: 20, sample: songSample(3) });
  files.short = writeWav(path.join(scratch, 'song-4s.wav'), { seconds: 4, sample: songSample(4) });
  await page.evaluate(() => window.grooveNetDebug.captureRecordings());
});

after(() => session?.close());

const debug = (name, ...args) => page.evaluate(([n, a]) => window.grooveNetDebug[n](...a), [name, args]);
const recordings = async (count) => {
  await page.waitForFunction((n) => window.grooveNetDebug.recordings().length >= n, count, { timeout: 20000 });
  return (await debug('recordings')).map((r) => ({ ...r, bytes: Buffer.from(r.bytes, 'base64') }));
};

// The time the file spans, per track: from its first block to its last. A block's time is its
// start: the span is short of the recording by up to one block (an Opus packet of 20-60 ms, a
// video frame at the canvas's rate).
function spans(webm) {
  return Object.fromEntries(webm.tracks.map((track) => {
    const times = webm.blocks.filter((b) => b.track === track.number).map((b) => b.time);
    return [track.type, { blocks: times.length, first: Math.min(...times), last: Math.max(...times) }];
  }));
}

test('the Record button is off while nothing plays', async () => {
  assert.ok(await page.isDisabled('#record'));
});

test('a recording of a few seconds is a WebM with one video and one audio track, as long as the recording', async () => {
  await page.setInputFiles('#file-input', files.long);
  await waitForDance(page, 'song-20s.wav', 10);
  assert.equal(await page.isDisabled('#record'), false);
  await page.click('#record');
  assert.equal(await debug('recording'), true);
  assert.equal(await page.textContent('#record'), 'Stop recording');
  await page.waitForTimeout(3000);
  await page.click('#record');
  const [recording] = await recordings(1);
  assert.equal(await debug('recording'), false);
  assert.equal(await page.textContent('#record'), 'Record a video');
  assert.match(recording.type, /^video\/webm/);
  const webm = readWebm(recording.bytes);
  assert.equal(webm.docType, 'webm');
  assert.ok(webm.sawSegment && webm.sawTracks && webm.clusters > 0, 'no Segment, Tracks or Cluster');
  assert.deepEqual(webm.tracks.map((t) => t.type).sort(), ['audio', 'video'], JSON.stringify(webm.tracks));
  const span = spans(webm);
  const length = webm.duration ?? Math.max(span.audio.last, span.video.last) - Math.min(span.audio.first, span.video.first);
  console.log(`# recorded ${recording.seconds.toFixed(2)} s: ${(recording.bytes.length / 1e3).toFixed(0)} kB WebM (${webm.tracks.map((t) => t.codec).join(', ')}), ` +
    `${span.video.blocks} video frames over ${(span.video.last - span.video.first).toFixed(2)} s, ${span.audio.blocks} audio blocks over ${(span.audio.last - span.audio.first).toFixed(2)} s, ` +
    `length ${length.toFixed(2)} s (${webm.duration === null ? 'from the block times' : 'Matroska Duration'})`);
  // The tolerance: one block of either track (under 0.1 s: Opus packets of 20-60 ms, frames at the
  // canvas's rate) plus the lag of the capture behind the recorder's start() and stop() calls the
  // page times, which grows with the machine's load (0.01 s idle, 0.3 s of 6 s with this 2-core
  // machine at a load of 15): 0.1 s and a tenth of the recording.
  const tolerance = 0.1 + 0.1 * recording.seconds;
  assert.ok(Math.abs(length - recording.seconds) < tolerance, `the file lasts ${length} s, the recording ${recording.seconds} s`);
  assert.ok(span.audio.last - span.audio.first > recording.seconds - tolerance, 'the audio track does not span the recording');
  assert.ok(span.video.blocks >= 3, `${span.video.blocks} video frames`);
  // The audio track is the song that played: the browser decodes it back, and it is not silent.
  const rms = await page.evaluate(async (base64) => {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const buffer = await new OfflineAudioContext(1, 1, 48000).decodeAudioData(bytes.buffer);
    const samples = buffer.getChannelData(0);
    let sum = 0;
    for (const x of samples) sum += x * x;
    return Math.sqrt(sum / samples.length);
  }, recording.bytes.toString('base64'));
  assert.ok(rms > 0.01, `the recorded audio has an RMS of ${rms}`);
  await page.click('#stop');
});

test('a recording ends with the song, and with the Stop button', async () => {
  await page.setInputFiles('#file-input', files.short);
  await waitForDance(page, 'song-4s.wav', 5);
  await page.click('#record');
  const [, ended] = await recordings(2);
  assert.ok(ended.seconds > 1 && ended.seconds < 4.5, `${ended.seconds} s recorded of a 4-s song`);
  assert.ok(await page.isDisabled('#record'));
  assert.match((await debug('state')).status, /^Finished song-4s\.wav/);
  await page.setInputFiles('#file-input', files.long);
  await waitForDance(page, 'song-20s.wav', 5);
  // A loaded machine makes each click slow: the recording lies within the clicks' span.
  const started = Date.now();
  await page.click('#record');
  await page.waitForTimeout(1000);
  await page.click('#stop');
  const clicks = (Date.now() - started) / 1000;
  const [, , stopped] = await recordings(3);
  assert.ok(stopped.seconds > 0.5 && stopped.seconds < clicks, `${stopped.seconds} s recorded between clicks ${clicks} s apart`);
  const webm = readWebm(stopped.bytes);
  assert.deepEqual(webm.tracks.map((t) => t.type).sort(), ['audio', 'video']);
  assert.equal(await debug('recording'), false);
});

test('the page logged no errors while recording', () => {
  assert.deepEqual(errors, []);
});
