// Tier 3: the WASM DescriptorExtractor's JavaScript API, in both modules (page/node and
// AudioWorklet), checked against the native CLI on the same samples (the same file
// gives the same frames natively and in WASM within 1e-4 relative).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadGrooveNet, nativeCli, using } from './wasm-module.mjs';
import { loadWorkletModule, readDescriptorFile } from './descriptor-module-loader.mjs';
import { writeFloatWav } from '../support/wav.mjs';
import { DescriptorViews, extractBlocks } from '../../wasm/descriptor-extractor.js';

const grooveNet = await loadGrooveNet();
const worklet = await loadWorkletModule();

// A harmonic tone gliding 180 -> 300 Hz with a 2 Hz tremolo, over integer-LCG noise (the same
// samples in any JS engine).
function testSignal(seconds, sampleRate) {
  const x = new Float32Array(Math.round(seconds * sampleRate));
  let state = 12345;
  let phase = 0;
  for (let i = 0; i < x.length; ++i) {
    const t = i / sampleRate;
    phase += (2 * Math.PI * (180 + 40 * t)) / sampleRate;
    state = (Math.imul(state, 1103515245) + 12345) >>> 0;
    const noise = state / 4294967296 - 0.5;
    const tone = 0.3 * Math.sin(phase) + 0.15 * Math.sin(2 * phase) + 0.08 * Math.sin(3 * phase);
    x[i] = tone * (0.6 + 0.4 * Math.sin(2 * Math.PI * 2 * t)) + 0.02 * noise;
  }
  return x;
}

function config(module, overrides = {}) {
  return { ...module.defaultDescriptorConfig(), ...overrides };
}

test('descriptorNames() is the 61-name layout a model file stores', () => {
  const names = grooveNet.descriptorNames();
  assert.equal(names.length, 61);
  assert.equal(names[0], 'rms');
  assert.equal(names[1], 'bark_00');
  assert.equal(names[40], 'mfcc_00');
  assert.deepEqual(names.slice(53), ['tristimulus_1', 'tristimulus_2', 'tristimulus_3', 'pitch', 'pitch_salience', 'pitch_confidence', 'inharmonicity', 'dissonance']);
  assert.deepEqual(worklet.descriptorNames(), names);
});

test('a 440 Hz sine gives pitch 440 and RMS 0.5/sqrt(2) through the streaming API', () => {
  const sampleRate = 48000;
  const tone = new Float32Array(sampleRate);
  for (let i = 0; i < tone.length; ++i) tone[i] = 0.5 * Math.sin((2 * Math.PI * 440 * i) / sampleRate);
  using(new grooveNet.DescriptorExtractor(config(grooveNet, { sampleRate }), 128), (extractor) => {
    assert.equal(extractor.dimension, 61);
    assert.equal(extractor.delayFrames, 12);
    assert.equal(extractor.hop, 800);
    assert.equal(extractor.window, 3202);
    const frames = extractBlocks(extractor, tone, 128);
    assert.equal(frames.length, 61 * 61); // one frame per k with 800k <= 48000
    const middle = frames.subarray(30 * 61, 31 * 61);
    const at = (name) => middle[grooveNet.descriptorNames().indexOf(name)];
    assert.ok(Math.abs(at('rms') - 0.5 / Math.SQRT2) < 1e-3, `rms ${at('rms')}`);
    assert.ok(Math.abs(at('pitch') - 440) < 2, `pitch ${at('pitch')}`);
    assert.ok(at('pitch_confidence') > 0.95, `pitch confidence ${at('pitch_confidence')}`);
  });
});

test('frame k comes out d = 12 frames late: the first after 11264 samples in 128-blocks', () => {
  using(new grooveNet.DescriptorExtractor(config(grooveNet), 128), (extractor) => {
    const views = new DescriptorViews(extractor);
    const signal = testSignal(0.5, 48000);
    let pushed = 0;
    let firstAt = 0;
    for (let offset = 0; offset + 128 <= signal.length && firstAt === 0; offset += 128) {
      pushed += 128;
      if (views.push(signal, offset, 128) > 0) firstAt = pushed;
    }
    assert.equal(firstAt, 11264); // raw frame 12 completes at 12 * 800 + 1601 = 11201 samples
    assert.ok(Math.abs(extractor.latencySeconds - (1601 + 12 * 800) / 48000) < 1e-12);
  });
});

// The WASM frames of testSignal against the native CLI's `features` of the same samples, with
// the extractor settings `settings` (the CLI's flags `flags`); returns the native frames.
function checkAgainstNative(settings, flags, expectedHeader) {
  const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-descriptors-'));
  try {
    const sampleRate = 44100;
    const samples = testSignal(3, sampleRate);
    const file = path.join(dir, 'signal.wav');
    const out = path.join(dir, 'signal.f32');
    writeFloatWav(file, samples, sampleRate);
    execFileSync(nativeCli, ['features', file, '-o', out, '--quiet', ...flags]);
    const native = readDescriptorFile(readFileSync(out));
    for (const [field, value] of Object.entries(expectedHeader)) assert.equal(native.header[field], value, field);
    assert.deepEqual(native.header.names, grooveNet.descriptorNames());
    const dimension = native.header.dimension;

    // Tolerance per descriptor: 1e-4 of the value, floored at 1e-4 of the descriptor's largest
    // magnitude in the file (values that cross zero, like MFCCs, have no relative scale).
    const scale = new Float64Array(dimension);
    for (let i = 0; i < native.frames.length; ++i) scale[i % dimension] = Math.max(scale[i % dimension], Math.abs(native.frames[i]));

    for (const [label, module] of [['page module', grooveNet], ['worklet module', worklet]]) {
      const wasm = using(new module.DescriptorExtractor(config(module, { sampleRate, ...settings }), 128), (e) => extractBlocks(e, samples, 128));
      assert.equal(wasm.length, native.frames.length, label);
      let worst = 0;
      let worstAt = '';
      for (let i = 0; i < wasm.length; ++i) {
        const d = i % dimension;
        const allowed = 1e-4 * Math.max(Math.abs(native.frames[i]), scale[d], 1e-12);
        const ratio = Math.abs(wasm[i] - native.frames[i]) / allowed;
        if (ratio > worst) {
          worst = ratio;
          worstAt = `${native.header.names[d]} frame ${Math.floor(i / dimension)}: wasm ${wasm[i]} native ${native.frames[i]}`;
        }
      }
      assert.ok(worst <= 1, `${label}: worst ${worstAt}`);
    }
    return native;
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

test('WASM (both modules) and the native CLI give the same frames for the same file', () => {
  const native = checkAgainstNative({}, [], { hop_samples: 735, delay_frames: 12 });
  const dimension = native.header.dimension;
  // The signal moves: pitch follows the glide (180 -> 300 Hz over 3 s), a real comparison.
  const pitch = native.header.names.indexOf('pitch');
  const pitchAt = (k) => native.frames[k * dimension + pitch];
  assert.ok(Math.abs(pitchAt(60) - 220) < 5, `pitch at 1 s: ${pitchAt(60)}`);
  assert.ok(Math.abs(pitchAt(120) - 260) < 5, `pitch at 2 s: ${pitchAt(120)}`);
});

test('at the shipped models\' 25 fps, WASM and the native CLI give the same frames', () => {
  const native = checkAgainstNative({ fps: 25 }, ['--fps', '25'], { hop_samples: 1764, delay_frames: 5 });
  assert.equal(native.header.frames, Math.floor((3 * 44100) / 1764) + 1);
  const pitch = native.header.names.indexOf('pitch');
  assert.ok(Math.abs(native.frames[25 * native.header.dimension + pitch] - 220) < 5, 'pitch at 1 s');
});

test('golden frame from the native build (tests/node/descriptors.test.mjs, 48 kHz test signal)', () => {
  // Values printed by `groovenet features` (native, x86-64 g++ 12 -O3) for testSignal(2, 48000),
  // frame 60 (t = 1 s). The WASM build must reproduce them within 1e-4 relative.
  const golden = GOLDEN_FRAME_60;
  const frames = using(new grooveNet.DescriptorExtractor(config(grooveNet), 128), (e) => extractBlocks(e, testSignal(2, 48000), 128));
  const frame = frames.subarray(60 * 61, 61 * 61);
  for (const [name, value] of Object.entries(golden)) {
    const index = grooveNet.descriptorNames().indexOf(name);
    assert.ok(Math.abs(frame[index] - value) <= 1e-4 * Math.abs(value) + 1e-6, `${name}: wasm ${frame[index]}, native ${value}`);
  }
});

test('errors from C++ arrive as JavaScript Errors with their message', () => {
  assert.throws(() => new grooveNet.DescriptorExtractor(config(grooveNet, { sampleRate: 1000 }), 128), {
    name: 'Error',
    message: 'descriptor config: sample_rate = 1000 is outside 4000..768000 Hz',
  });
  assert.throws(() => new worklet.DescriptorExtractor(config(worklet, { lowpassHz: 40 }), 128), {
    name: 'Error',
    message: 'descriptor config: lowpass_hz = 40 is not below half the frame rate',
  });
  using(new grooveNet.DescriptorExtractor(config(grooveNet), 128), (extractor) => {
    assert.throws(() => extractor.push(129), { name: 'Error', message: 'descriptor extractor: push of 129 samples exceeds the capacity of 128' });
  });
});

const GOLDEN_FRAME_60 = {
  rms: 0.14801988,
  bark_03: 1.6890497e-05,
  energy_middle_low: 0.02291156,
  spectral_centroid: 4488.3101,
  spectral_spread: 47589648,
  spectral_kurtosis: 0.82732475,
  spectral_rolloff: 442.29623,
  spectral_flux: 0.020242361,
  spectral_complexity: 2.9999998,
  mfcc_00: -814.9173,
  mfcc_03: 23.536943,
  tristimulus_1: 0.55994475,
  pitch: 220.24522,
  pitch_salience: 0.47616324,
  pitch_confidence: 0.96719682,
  inharmonicity: 0.00079795584,
  dissonance: 0,
};
