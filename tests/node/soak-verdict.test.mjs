// Tier 3: the page soak's criteria (tests/e2e/soak-verdict.mjs) on made-up samples, since the
// soak itself (scripts/soak-page, half an hour in Chromium) is not part of the test run.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { memoryWindows, soakVerdict, windowMedian } from '../e2e/soak-verdict.mjs';

const FPS = 25;
// A healthy 30-minute run sampled every 10 s; `change(sample, k)` spoils it.
function run(change = () => {}) {
  const samples = [];
  for (let k = 1; k <= 180; ++k) {
    const t = 10 * k;
    const sample = {
      t, heapMb: 9 + 0.2 * Math.sin(k), wasmMb: 16, rssMb: 420 + 5 * Math.cos(k), fps: 50, stepMs: 0.7,
      totalFrames: t * FPS, playingSeconds: t, audioSeconds: 0.97 * t, nonFinite: 0, audioRate: 0.97,
      maxFrameGap: 0.08, maxDrawGap: 0.05, maxStill: 0.1, maxRoot: 1 + k / 60, minHeight: 0.9, maxHeight: 1.3, meanSpeed: 0.3,
    };
    change(sample, k);
    samples.push(sample);
  }
  return soakVerdict(samples, { durationSeconds: 1800, modelFps: FPS });
}
const failed = (verdict) => verdict.checks.filter((c) => !c.ok).map((c) => c.name);

test('a healthy run passes every check, RSS swinging a little', () => {
  const verdict = run();
  assert.deepEqual(failed(verdict), []);
  assert.equal(verdict.ok, true);
});

test('a JS heap that keeps growing fails, as does WASM memory that grows', () => {
  assert.deepEqual(failed(run((s) => { s.heapMb += s.t / 300; })), ['JS heap flat']);
  assert.deepEqual(failed(run((s) => { if (s.t > 1200) s.wasmMb = 32; })), ['WASM memory flat']);
});

test('RSS that keeps growing fails', () => {
  assert.deepEqual(failed(run((s) => { s.rssMb += s.t / 10; })), ['Chromium RSS flat']);
});

test('a NaN pose, a freeze, stillness, lost frames or a root off the floor each fail', () => {
  assert.deepEqual(failed(run((s, k) => { if (k >= 90) s.nonFinite = 1; })), ['no NaN']);
  assert.deepEqual(failed(run((s, k) => { if (k === 50) s.maxFrameGap = 2.5; })), ['no freeze: model frames']);
  assert.deepEqual(failed(run((s, k) => { if (k === 50) s.maxDrawGap = 3; })), ['no freeze: drawing']);
  assert.deepEqual(failed(run((s, k) => { if (k === 50) s.maxStill = 2.1; })), ['no freeze: motion']);
  assert.deepEqual(failed(run((s) => { s.totalFrames = Math.round(s.audioSeconds * FPS * 0.9); })), ['frames keep up with the music']);
  assert.deepEqual(failed(run((s, k) => { if (k === 170) s.maxRoot = 10.5; })), ['root within bounds']);
  assert.deepEqual(failed(run((s, k) => { if (k === 170) s.minHeight = -0.7; })), ['root within bounds']);
});

test('page errors fail, and no samples at all fail', () => {
  const samples = [{ t: 10, heapMb: 9, wasmMb: 16, rssMb: 400, fps: 50, stepMs: 1, totalFrames: 250, playingSeconds: 10, audioSeconds: 10, nonFinite: 0, maxFrameGap: 0, maxDrawGap: 0, maxStill: 0, maxRoot: 0, minHeight: 1, maxHeight: 1, meanSpeed: 0.2 }];
  assert.deepEqual(failed(soakVerdict(samples, { durationSeconds: 10, modelFps: FPS, errors: ['console: boom'] })), ['no page errors']);
  assert.equal(soakVerdict([], { durationSeconds: 10, modelFps: FPS }).ok, false);
});

test('memory windows: a third of the run in, and the last tenth; the nearest sample when none is inside', () => {
  assert.deepEqual(memoryWindows(1800), { early: [600, 780], late: [1620, 1800] });
  const samples = [{ t: 5, v: 1 }, { t: 30, v: 2 }, { t: 55, v: 3 }, { t: 60, v: 4 }];
  assert.equal(windowMedian(samples, 'v', 20, 26), 2);
  assert.equal(windowMedian(samples, 'v', 54, 60), 4);  // median of two: the upper one
});
