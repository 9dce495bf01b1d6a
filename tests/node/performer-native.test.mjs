// Tier 3: the page's Performer (WASM) against the native CLI, and how it refuses bad input.
// `groovenet generate` writes the dance of a song; the Performer, stepped on the native
// `features` of the same song with the same model and seed, must record the same dance. With
// the mean-field pass alone (gibbs 0) no binary sample is drawn, so the tiny float differences
// between the two builds cannot flip one and the dances stay comparable frame for frame.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadGrooveNet, nativeCli, projectRoot, using } from './wasm-module.mjs';
import { readDescriptorFile } from './descriptor-module-loader.mjs';
import { songSample, writeWav } from '../e2e/wav.mjs';

const gn = await loadGrooveNet();
const modelPath = path.join(projectRoot, 'models', 'tang-beat-timbre.gnm');
const modelBytes = new Uint8Array(readFileSync(modelPath));

// The MOTION section of a BVH text: frame time and every frame's channel values.
function motionOf(bvh) {
  const [hierarchy, motion] = bvh.split(/^MOTION$/m);
  const lines = motion.trim().split('\n');
  const frameTime = Number(lines[1].match(/Frame Time:\s*(\S+)/)[1]);
  return { hierarchy, frameTime, frames: lines.slice(2).map((line) => line.trim().split(/\s+/).map(Number)) };
}

// The Performer's dance of `descriptors` (frames of `dimension` values), as BVH.
function performerDance(gibbs, seed, descriptors, dimension) {
  return using(new gn.Performer(modelBytes, gibbs, seed), (performer) => {
    assert.equal(performer.descriptorDimension, dimension);
    for (let t = 0; t * dimension < descriptors.length; ++t) {
      performer.inputView().set(descriptors.subarray(t * dimension, (t + 1) * dimension));
      performer.step();
    }
    return performer.bvh();
  });
}

test('the Performer dances a song as `groovenet generate` does, frame for frame', { skip: !existsSync(nativeCli) && `no native CLI at ${nativeCli}` }, () => {
  const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-performer-'));
  try {
    const song = writeWav(path.join(dir, 'song.wav'), { seconds: 8, sample: songSample(2) });
    const nativeBvh = path.join(dir, 'native.bvh'), features = path.join(dir, 'song.f32');
    execFileSync(nativeCli, ['generate', song, '-m', modelPath, '-o', nativeBvh, '--gibbs', '0', '--seed', '1'], { stdio: 'pipe' });
    const analysis = using(new gn.Performer(modelBytes, 0, 1), (p) => ({ fps: p.fps, windowSeconds: p.windowSeconds, lowpassHz: p.lowpassHz }));
    execFileSync(nativeCli, ['features', song, '-o', features, '--quiet', '--fps', String(analysis.fps),
      '--window-ms', String(1000 * analysis.windowSeconds), '--lowpass-hz', String(analysis.lowpassHz)], { stdio: 'pipe' });
    const { header, frames: descriptors } = readDescriptorFile(readFileSync(features));

    const native = motionOf(readFileSync(nativeBvh, 'utf8'));
    const wasm = motionOf(performerDance(0, 1, descriptors, header.dimension));
    assert.equal(wasm.hierarchy, native.hierarchy);
    assert.equal(wasm.frameTime, native.frameTime);
    assert.equal(wasm.frames.length, native.frames.length);
    assert.ok(wasm.frames.length >= 8 * analysis.fps, `${wasm.frames.length} frames`);
    // Each channel against its own range over the dance (positions in the skeleton's units,
    // rotations in degrees).
    const channels = native.frames[0].length;
    let worst = 0, worstAt = '', moved = 0;
    for (let c = 0; c < channels; ++c) {
      const values = native.frames.map((frame) => frame[c]);
      const range = Math.max(...values) - Math.min(...values);
      moved = Math.max(moved, range);
      native.frames.forEach((frame, t) => {
        const difference = Math.abs(wasm.frames[t][c] - frame[c]) / Math.max(range, 1);
        if (difference > worst) [worst, worstAt] = [difference, `channel ${c} frame ${t}: wasm ${wasm.frames[t][c]} native ${frame[c]}`];
      });
    }
    assert.ok(moved > 1, 'the native dance does not move');
    console.log(`# native/WASM: largest difference ${worst.toExponential(2)} of a channel's range over ${wasm.frames.length} frames`);
    assert.ok(worst < 1e-3, `largest native/WASM difference ${worst} of a channel's range (${worstAt})`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('the same seed gives the same dance, another seed another one', () => {
  const dimension = gn.descriptorNames().length;
  const descriptors = new Float32Array(50 * dimension).map((_, i) => 0.3 * Math.sin(0.05 * i));
  const dance = (seed) => motionOf(performerDance(30, seed, descriptors, dimension)).frames.flat();
  assert.deepEqual(dance(7), dance(7));
  assert.notDeepEqual(dance(7), dance(8));
});

test('damaged model bytes and wrong calls throw JS Errors with the core\'s message', () => {
  assert.throws(() => new gn.Performer(modelBytes.subarray(0, 100), 30, 1),
    (error) => error instanceof Error && /^model: truncated/.test(error.message));
  const foreign = modelBytes.slice();
  foreign[0] = 0x52;
  assert.throws(() => new gn.Performer(foreign, 30, 1),
    { message: 'model: not a GrooveNet model file (the magic bytes are not "GRVNFCRB")' });
  assert.throws(() => new gn.Performer(modelBytes, -1, 1), /gibbs_iterations must be >= 0/);
  using(new gn.Performer(modelBytes, 3, 1), (performer) => {
    assert.throws(() => performer.bvh(), { message: 'no dance recorded yet: play a song first' });
    // A music model has no pattern labels to step by.
    assert.throws(() => performer.stepLabel(0), /label 0 is not one of the model's 0/);
  });
});
