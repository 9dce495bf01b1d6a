// Tier 3: the RmsMeter's JavaScript API, checked against the native CLI on the same samples.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadGrooveNet, nativeCli, using } from './wasm-module.mjs';
import { envelopedTone, writeFloatWav } from '../support/wav.mjs';
import { meterBlocks } from '../../wasm/groovenet.js';

const grooveNet = await loadGrooveNet();

test('version() reports the project version', () => {
  assert.match(grooveNet.version(), /^\d+\.\d+\.\d+$/);
});

test('a sine of amplitude 0.6 has RMS 0.6/sqrt(2) in every frame', () => {
  using(new grooveNet.RmsMeter(3200, 800, 128), (meter) => {
    assert.equal(meter.window, 3200);
    assert.equal(meter.hop, 800);
    const tone = new Float32Array(48000);
    for (let i = 0; i < tone.length; ++i) tone[i] = 0.6 * Math.sin((2 * Math.PI * 440 * i) / 48000);
    const frames = meterBlocks(meter, tone, 128);
    assert.equal(frames.length, 57); // k*800 + 3200 <= 48000
    for (const value of frames) assert.ok(Math.abs(value - 0.6 / Math.SQRT2) < 0.003, `rms ${value}`);
  });
});

test('WASM and the native CLI give the same frames for the same file', () => {
  const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-rms-'));
  try {
    const sampleRate = 44100;
    const samples = envelopedTone(3, sampleRate);
    const file = path.join(dir, 'tone.wav');
    writeFloatWav(file, samples, sampleRate);
    const native = JSON.parse(execFileSync(nativeCli, ['rms', file, '--json'], { encoding: 'utf8' }));
    assert.equal(native.window, Math.round(0.0667 * sampleRate));
    assert.equal(native.hop, Math.round(sampleRate / 60));
    const wasm = using(new grooveNet.RmsMeter(native.window, native.hop, 128), (meter) => meterBlocks(meter, samples, 128));
    assert.equal(wasm.length, native.rms.length);
    assert.ok(wasm.length > 150);
    // The envelope makes the values move between ~0.07 and ~0.35: a real comparison.
    assert.ok(Math.max(...wasm) - Math.min(...wasm) > 0.2);
    for (let k = 0; k < wasm.length; ++k) {
      assert.ok(Math.abs(wasm[k] - native.rms[k]) <= 1e-5 * Math.abs(native.rms[k]) + 1e-7, `frame ${k}: wasm ${wasm[k]} native ${native.rms[k]}`);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('errors from C++ arrive as JavaScript Errors with their message', () => {
  assert.throws(() => new grooveNet.RmsMeter(0, 10, 128), { name: 'Error', message: 'framer: window and hop must be positive (window 0, hop 10)' });
  using(new grooveNet.RmsMeter(256, 128, 128), (meter) => {
    assert.throws(() => meter.push(129), { name: 'Error', message: 'rms meter: pushed 129 samples, capacity is 128' });
  });
});
