// Tier 3: a label-mode model through the page's Performer API: it says how many patterns it has
// and their names (the model's, else "pattern 1..n"), is stepped by label, and refuses
// descriptors and unknown labels with the core's message.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { loadGrooveNet, projectRoot, using } from './wasm-module.mjs';
import { labelModelFrom } from './label-model.mjs';

const gn = await loadGrooveNet();
const shipped = new Uint8Array(readFileSync(path.join(projectRoot, 'models', 'tang-interim-small.gnm')));

function stream(performer, label, frames) {
  performer.reset();
  const out = [];
  for (let t = 0; t < frames; ++t) {
    performer.stepLabel(label);
    out.push(...performer.positionsView());
  }
  return out;
}

test('a label-mode Performer names its patterns, and each pattern dances its own way', () => {
  using(new gn.Performer(labelModelFrom(shipped, { labels: 3, names: ['cha-cha', 'rumba', 'waltz'] }), 30, 1), (performer) => {
    assert.equal(performer.labelCount, 3);
    assert.deepEqual(JSON.parse(performer.labelNamesJson()), ['cha-cha', 'rumba', 'waltz']);
    assert.equal(performer.descriptorDimension, 0);
    assert.equal(performer.fps, 25);
    assert.ok(performer.windowSeconds > 0 && performer.lowpassHz > 0);
    const a = stream(performer, 0, 20);
    const b = stream(performer, 1, 20);
    assert.ok(a.every(Number.isFinite) && b.every(Number.isFinite));
    assert.ok(Math.max(...a.map((v, i) => Math.abs(v - b[i]))) > 0.01, 'patterns 1 and 2 give the same poses');
    assert.throws(() => performer.step(), /driven by labels/);
    assert.throws(() => performer.stepLabel(3), /label 3 is not one of the model's 3/);
  });
});

test('without names in the model, the patterns are "pattern 1..n"; a music model has none', () => {
  using(new gn.Performer(labelModelFrom(shipped, { labels: 2 }), 5, 1), (performer) => {
    assert.deepEqual(JSON.parse(performer.labelNamesJson()), ['pattern 1', 'pattern 2']);
  });
  using(new gn.Performer(shipped, 5, 1), (performer) => {
    assert.equal(performer.labelCount, 0);
    assert.deepEqual(JSON.parse(performer.labelNamesJson()), []);
  });
});

test('label names that do not match the labels are refused with the core\'s message', () => {
  assert.throws(() => new gn.Performer(labelModelFrom(shipped, { labels: 3, names: ['one', 'two'] }), 5, 1),
    /label_names names 2 labels, the model has 3/);
});
