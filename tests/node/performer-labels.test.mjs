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
const shipped = new Uint8Array(readFileSync(path.join(projectRoot, 'models', 'tang-beat-timbre.gnm')));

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

// model_file.cpp's layout: 16-byte preamble with the header's length at byte 12, then the header.
function headerOf(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(16, 16 + view.getUint32(12, true))));
}

// Median over frames of the mean joint speed (m/s), as metrics::motion_energy and the fit measure it.
function medianJointSpeed(positions, joints, fps) {
  const frames = positions.length / (3 * joints);
  const speeds = [];
  for (let t = 0; t + 1 < frames; ++t) {
    let sum = 0;
    for (let j = 0; j < joints; ++j) {
      const a = 3 * (t * joints + j), b = a + 3 * joints;
      sum += Math.hypot(positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]);
    }
    speeds.push((sum * fps) / joints);
  }
  speeds.sort((x, y) => x - y);
  const mid = speeds.length >> 1;
  return speeds.length % 2 ? speeds[mid] : 0.5 * (speeds[mid - 1] + speeds[mid]);
}

test('the shipped pattern model dances each part at the speed its gains were fitted for, as the native fit measured', () => {
  const bytes = new Uint8Array(readFileSync(path.join(projectRoot, 'models', 'tang-patterns-R_7.gnm')));
  const fit = headerOf(bytes).provenance.motion_gain_fit;
  using(new gn.Performer(bytes, 30, 1), (performer) => {
    assert.equal(performer.labelCount, fit.patterns);
    const joints = performer.positionsView().length / 3;
    // The fit holds each label from a fresh start for seconds_per_pattern and leaves out the
    // running mean's first 2 s.
    const hold = Math.round(fit.seconds_per_pattern * performer.fps), settle = Math.round(2 * performer.fps);
    const speeds = [];
    for (let label = 0; label < fit.patterns; ++label) {
      const positions = stream(performer, label, hold).slice(3 * joints * settle);
      assert.ok(positions.every(Number.isFinite));
      speeds.push(medianJointSpeed(positions, joints, performer.fps));
    }
    for (let k = 0; k < fit.patterns; ++k) {
      // Without the gains the parts move at speed_without_gain (0.19 / 0.50 / 0.40 m/s), far outside this.
      assert.ok(Math.abs(speeds[k] / fit.speed_with_gain_m_per_s[k] - 1) < 0.05,
        `part ${k + 1}: ${speeds[k].toFixed(3)} m/s here, ${fit.speed_with_gain_m_per_s[k].toFixed(3)} in the native fit`);
      assert.ok(Math.abs(fit.speed_without_gain_m_per_s[k] / fit.speed_with_gain_m_per_s[k] - 1) > 0.1);
    }
    assert.ok(speeds[1] > 1.5 * speeds[0], 'the energetic part moves faster than the calm one');
  });
});
