// Tier 3: the page's Performer tells the page how its model's songs were analysed, so that the
// worklet's extractor computes the descriptors the model was trained on: frame rate, window,
// low-pass and (new) the analysis' oversampling, which models from before it do not name.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { loadGrooveNet, projectRoot, using } from './wasm-module.mjs';
import { labelModelFrom, readModelHeader, withProvenance } from './label-model.mjs';

const gn = await loadGrooveNet();
const shipped = new Uint8Array(readFileSync(path.join(projectRoot, 'models', 'tang-beat-timbre.gnm')));

test('a model from before oversampling is analysed one window per frame, as it was trained', () => {
  assert.equal(readModelHeader(shipped).header.provenance.descriptor_oversampling, undefined);
  using(new gn.Performer(shipped, 30, 1), (performer) => {
    assert.equal(performer.oversampling, 1);
    assert.equal(performer.fps, 25);
    assert.equal(performer.lowpassHz, 5);
  });
});

test("a model trained with four windows per frame hands that to the page, label-mode models too", () => {
  const four = withProvenance(shipped, { descriptor_oversampling: 4 });
  using(new gn.Performer(four, 30, 1), (performer) => assert.equal(performer.oversampling, 4));
  using(new gn.Performer(labelModelFrom(four, { labels: 2 }), 30, 1), (performer) => assert.equal(performer.oversampling, 4));
  // What the page builds its extractor from (main.js): the defaults, then the model's analysis.
  const config = { ...gn.defaultDescriptorConfig(), fps: 25, oversampling: 4, sampleRate: 48000 };
  using(new gn.DescriptorExtractor(config, 128), (extractor) => assert.equal(extractor.hop, 1920));
});

test('an oversampling outside 1..16 in a model is refused by message', () => {
  for (const bad of [0, 17, 2.5, '4']) {
    assert.throws(() => new gn.Performer(withProvenance(shipped, { descriptor_oversampling: bad }), 30, 1), {
      message: /model: provenance\.descriptor_oversampling must be a whole number 1\.\.16/,
    }, String(bad));
  }
});
