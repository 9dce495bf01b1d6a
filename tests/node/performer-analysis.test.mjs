// Tier 3: the page's Performer tells the page how its model's songs were analysed, so that the
// worklet's extractor computes the descriptors the model was trained on: frame rate, window and
// low-pass, from the model's playback section; a bad or missing section is refused by name.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { loadGrooveNet, projectRoot, using } from './wasm-module.mjs';
import { labelModelFrom, readModelHeader, withPlayback } from './label-model.mjs';

const gn = await loadGrooveNet();
const shipped = new Uint8Array(readFileSync(path.join(projectRoot, 'models', 'tang-beat-timbre.gnm')));

test('the page is told the analysis of the model\'s playback section', () => {
  assert.deepEqual(readModelHeader(shipped).header.playback.analysis, { window_seconds: 0.0667, lowpass_hz: 5 });
  using(new gn.Performer(shipped, 30, 1), (performer) => {
    assert.equal(performer.fps, 25);
    assert.equal(performer.windowSeconds, 0.0667);
    assert.equal(performer.lowpassHz, 5);
  });
  const other = withPlayback(shipped, { analysis: { window_seconds: 0.05, lowpass_hz: 4 } });
  using(new gn.Performer(other, 30, 1), (performer) => assert.equal(performer.lowpassHz, 4));
  using(new gn.Performer(labelModelFrom(other, { labels: 2 }), 30, 1), (performer) => {
    assert.equal(performer.windowSeconds, 0.05);
    assert.equal(performer.lowpassHz, 4);
  });
});

test('a bad playback field, or none at all, is refused by message', () => {
  assert.throws(() => new gn.Performer(withPlayback(shipped, { output_smoothing: { amount: 0.4, order: 5 } }), 30, 1), {
    message: 'model: playback.output_smoothing.order must be 1..4',
  });
  assert.throws(() => new gn.Performer(withPlayback(shipped, { analysis: { window_seconds: 0.0667 } }), 30, 1), {
    message: 'model: playback.analysis.lowpass_hz is missing',
  });
  assert.throws(() => new gn.Performer(withPlayback(shipped, { version: undefined }), 30, 1), {
    message: 'model: playback.version is missing',
  });
});
