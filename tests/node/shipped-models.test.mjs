// Tier 3: every model in models/ is one the page can offer: a card beside it, and it dances
// through the page's Performer (the WASM core) with finite, moving poses. The timbre one (the
// default), trained without 40 descriptors, does not hear them in the page either, and its
// playback section carries the motion gains and smoothing it was measured with.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { loadGrooveNet, projectRoot, using } from './wasm-module.mjs';
import { readModelHeader } from './label-model.mjs';

const gn = await loadGrooveNet();
const models = path.join(projectRoot, 'models');
const shipped = readdirSync(models).filter((file) => file.endsWith('.gnm')).sort();

// Ten seconds of a steady beat (every descriptor swells on each 0.5-s beat, so the beat clock
// has onsets to follow), or of the first pattern for a pattern model.
function danceTenSeconds(performer) {
  const frames = 10 * performer.fps, joints = performer.positionsView().length / 3;
  const first = [], last = [];
  let finite = true, travelled = 0;
  for (let t = 0; t < frames; ++t) {
    if (performer.labelCount > 0) {
      performer.stepLabel(0);
    } else {
      const input = performer.inputView();
      const swell = Math.exp(-((t % (performer.fps / 2)) / 2));
      for (let i = 0; i < input.length; ++i) input[i] = 0.02 * swell * (1 + (i % 7));
      performer.step();
    }
    const positions = performer.positionsView();
    finite = finite && positions.every(Number.isFinite);
    if (t === 0) first.push(...positions);
    if (t === frames - 1) last.push(...positions);
  }
  for (let j = 0; j < joints; ++j) {
    travelled = Math.max(travelled, Math.hypot(last[3 * j] - first[3 * j], last[3 * j + 1] - first[3 * j + 1], last[3 * j + 2] - first[3 * j + 2]));
  }
  return { finite, travelled };
}

test('the shipped models have their cards and dance in the page\'s Performer', () => {
  assert.deepEqual(shipped, ['tang-beat-timbre.gnm', 'tang-patterns-R_7.gnm', 'tang-style.gnm']);
  for (const file of shipped) {
    const card = path.join(models, file.replace(/\.gnm$/, '.md'));
    assert.ok(existsSync(card), `${file} has no model card (${path.basename(card)})`);
    const bytes = new Uint8Array(readFileSync(path.join(models, file)));
    assert.ok(bytes.length <= 8 * 1024 * 1024, `${file} is over 8 MB`);
    using(new gn.Performer(bytes, 5, 1), (performer) => {
      const { finite, travelled } = danceTenSeconds(performer);
      assert.ok(finite, `${file}: a pose is not finite`);
      assert.ok(travelled > 0.01, `${file}: no joint moved 1 cm in 10 s (${travelled})`);
    });
  }
});

test('the default (timbre) model\'s header holds the gains and smoothing it was measured with', () => {
  const { header } = readModelHeader(new Uint8Array(readFileSync(path.join(models, 'tang-beat-timbre.gnm'))));
  const p = header.provenance, playback = header.playback;
  assert.equal(playback.version, 1);
  assert.ok(Math.abs(playback.output_smoothing.amount - 0.4) < 1e-6);
  assert.equal(playback.output_smoothing.order, 2);
  const gains = playback.motion_gain.per_dimension;
  assert.equal(gains.length, header.dims.visible);
  assert.ok(gains.every((g) => g >= 1.9 && g <= 2.5), gains.join(', '));
  assert.equal(p.motion_gain_fit.max_gain, 2.5);
  // The fit's own figures on the training songs, by which the smoothing was chosen.
  const fit = p.motion_gain_fit;
  assert.equal(fit.max_jerk_ratio, 1.25);
  assert.ok(fit.with_gain.mean_jerk_m_per_s3 / fit.real.mean_jerk_m_per_s3 <= 1.25);
  assert.deepEqual(fit.smoothing_search.map((step) => Math.round(100 * step.output_smoothing)), [30, 35, 40]);
});

test('the timbre model dances in the page as it trained: deaf to the descriptors it left out', () => {
  const bytes = new Uint8Array(readFileSync(path.join(models, 'tang-beat-timbre.gnm')));
  const leftOut = readModelHeader(bytes).header.provenance.context_left_out;
  assert.equal(leftOut.length, 40);
  const names = gn.descriptorNames();
  // The beat clock reads the Bark bands (its onset strength), so those still move the dance; every
  // other descriptor left out must not.
  const unheard = leftOut.filter((name) => !name.startsWith('bark_')).map((name) => names.indexOf(name));
  assert.equal(unheard.length, 13);
  assert.ok(unheard.every((i) => i >= 0));
  const poses = (scramble) => using(new gn.Performer(bytes, 5, 1), (performer) => {
    const out = [];
    for (let t = 0; t < 5 * performer.fps; ++t) {
      const input = performer.inputView();
      const swell = Math.exp(-((t % (performer.fps / 2)) / 2));
      for (let i = 0; i < input.length; ++i) input[i] = 0.02 * swell * (1 + (i % 7));
      if (scramble) for (const i of unheard) input[i] = 3 * Math.sin(0.7 * t + i);
      performer.step();
      out.push(...performer.positionsView());
    }
    return out;
  });
  const plain = poses(false), scrambled = poses(true);
  assert.equal(plain.length, scrambled.length);
  assert.ok(plain.every((x, i) => Math.abs(x - scrambled[i]) < 1e-5), 'a descriptor left out moved the dance');
  // And a descriptor it hears does move it.
  const heard = names.indexOf('mfcc_03');
  const moved = using(new gn.Performer(bytes, 5, 1), (performer) => {
    let last = [];
    for (let t = 0; t < 5 * performer.fps; ++t) {
      const input = performer.inputView();
      const swell = Math.exp(-((t % (performer.fps / 2)) / 2));
      for (let i = 0; i < input.length; ++i) input[i] = 0.02 * swell * (1 + (i % 7));
      input[heard] = 3 * Math.sin(0.7 * t);
      performer.step();
      last = [...performer.positionsView()];
    }
    return last;
  });
  assert.ok(moved.some((x, i) => Math.abs(x - plain[plain.length - moved.length + i]) > 1e-3), 'mfcc_03 did not move the dance');
});

test('the style model tells the page which styles it hears: uniform in silence, a verdict on a beat', () => {
  const bytes = new Uint8Array(readFileSync(path.join(models, 'tang-style.gnm')));
  using(new gn.Performer(bytes, 5, 1), (performer) => {
    assert.deepEqual(JSON.parse(performer.styleNamesJson()), ['cha-cha', 'rumba', 'tango', 'waltz']);
    for (let t = 0; t < 5 * performer.fps; ++t) { performer.inputView().fill(0); performer.step(); }
    assert.deepEqual([...performer.styleProbabilitiesView()], [0.25, 0.25, 0.25, 0.25]);
    assert.equal(performer.styleEvidence, 0);
    danceTenSeconds(performer);
    const heard = [...performer.styleProbabilitiesView()];
    assert.ok(Math.abs(heard.reduce((a, b) => a + b, 0) - 1) < 1e-5, `the probabilities sum to ${heard}`);
    assert.ok(performer.styleEvidence > 0.5, `evidence ${performer.styleEvidence} after ten seconds of a beat`);
    assert.ok(Math.max(...heard) > 0.3, `no style stands out: ${heard}`);
  });
  const plain = new Uint8Array(readFileSync(path.join(models, 'tang-beat-timbre.gnm')));
  using(new gn.Performer(plain, 5, 1), (performer) => {
    assert.deepEqual(JSON.parse(performer.styleNamesJson()), []);
    assert.equal(performer.styleProbabilitiesView().length, 0);
  });
});
