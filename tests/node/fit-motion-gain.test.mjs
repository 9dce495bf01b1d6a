// `groovenet fit-motion-gain` writes the model it was given with one motion gain per dimension
// and the smoothing it fitted at in its playback section, and its weights untouched; a pattern model gets
// one gain per pattern, fitted on its own take's parts; --max-jerk finds the lightest smoothing
// whose gained dance keeps the jerk bound on the training songs; a missing file is refused, named. Needs
// the native CLI, the shipped models and the Tang take DANCE_R_7 under ../shared/data; skipped,
// saying so, without them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { nativeCli, sharedData } from './wasm-module.mjs';

const tang = path.join(sharedData, 'tang');
const models = path.join(path.dirname(fileURLToPath(import.meta.url)), '..', '..', 'models');
const shipped = path.join(models, 'tang-beat-timbre.gnm');
const skip = !existsSync(nativeCli) ? `no native CLI at ${nativeCli}`
  : !existsSync(path.join(tang, 'DANCE_R_7')) ? `no Tang take DANCE_R_7 under ${tang}` : false;

// Runs body(dir) in a fresh scratch folder, removed afterwards whatever happens.
function inScratch(body) {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-fit-gain-'));
  try {
    body(dir);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

function fit(args) {
  const run = spawnSync(nativeCli, ['fit-motion-gain', tang, '--only', 'DANCE_R_7', '--seconds', '10', ...args], { encoding: 'utf8' });
  return { status: run.status, stderr: run.stderr };
}

// model_file.cpp's layout: 16-byte preamble with the header's length at byte 12, the header, then
// the tensors 64-byte aligned.
function header(file) {
  const bytes = readFileSync(file);
  return JSON.parse(bytes.subarray(16, 16 + bytes.readUInt32LE(12)).toString('utf8'));
}
function tensorBytes(file) {
  const bytes = readFileSync(file);
  return bytes.subarray(Math.ceil((16 + bytes.readUInt32LE(12)) / 64) * 64);
}

test('fit-motion-gain stores a gain per dimension and the smoothing it fitted at, and keeps the weights', { skip }, () => inScratch((dir) => {
  const out = path.join(dir, 'gained.gnm');
  const run = fit(['-m', shipped, '-o', out, '--max-gain', '2.5', '--output-smoothing', '0.4', '--output-smoothing-order', '3']);
  assert.equal(run.status, 0, run.stderr);
  assert.match(run.stderr, /frames of 1 training takes; gains/);
  const h = header(out);
  const gains = h.playback.motion_gain.per_dimension;
  assert.equal(gains.length, h.dims.visible);
  for (const g of gains) assert.ok(g >= 0.25 && g <= 2.5, `gain ${g} outside [0.25, 2.5]`);
  assert.ok(gains.some((g) => g > 1), 'the model moves less than the dancer somewhere');
  assert.equal(h.playback.motion_gain.gain, 1);
  assert.equal(h.playback.motion_gain.mean_seconds, 2);
  assert.ok(Math.abs(h.playback.output_smoothing.amount - 0.4) < 1e-6);
  assert.equal(h.playback.output_smoothing.order, 3);
  assert.equal(h.provenance.motion_gain_fit.takes, 1);
  // What the gains cost on the same song: the dance danced again with them moves faster and is
  // jerkier than without, and both are set against the real dancer's figures.
  const { real, without_gain: before, with_gain: after } = h.provenance.motion_gain_fit;
  assert.ok(real.median_speed_m_per_s > 0.1 && real.mean_jerk_m_per_s3 > 10, JSON.stringify(real));
  assert.ok(after.median_speed_m_per_s > 1.3 * before.median_speed_m_per_s, JSON.stringify(h.provenance.motion_gain_fit));
  assert.ok(after.mean_jerk_m_per_s3 > 1.3 * before.mean_jerk_m_per_s3, JSON.stringify(h.provenance.motion_gain_fit));
  const printed = run.stderr.match(/jerk ([\d.]+)x the real dancers' without the gains, ([\d.]+)x with them/);
  assert.ok(printed, run.stderr);
  assert.ok(Math.abs(Number(printed[2]) - after.mean_jerk_m_per_s3 / real.mean_jerk_m_per_s3) < 0.006, printed[0]);
  assert.deepEqual(tensorBytes(out), tensorBytes(shipped));
  assert.equal(spawnSync(nativeCli, ['model-info', out], { encoding: 'utf8' }).status, 0);
}));

test('fit-motion-gain --max-jerk raises the smoothing step by step to the lightest within the bound, or refuses', { skip }, () => inScratch((dir) => {
  const out = path.join(dir, 'bounded.gnm');
  // On this one take the shipped model's gained dance is over 2x the dancer's jerk at light
  // smoothing, so a bound of 1.2 needs several steps.
  const run = fit(['-m', shipped, '-o', out, '--max-gain', '2.5', '--output-smoothing', '0.3', '--output-smoothing-order', '2', '--max-jerk', '1.2']);
  assert.equal(run.status, 0, run.stderr);
  const h = header(out);
  const steps = h.provenance.motion_gain_fit.smoothing_search;
  assert.ok(steps.length >= 2, JSON.stringify(steps));
  steps.forEach((step, k) => {
    assert.ok(Math.abs(step.output_smoothing - (0.3 + 0.05 * k)) < 1e-5, JSON.stringify(steps));
    if (k < steps.length - 1) assert.ok(step.jerk_ratio > 1.2, JSON.stringify(steps));
  });
  const last = steps[steps.length - 1];
  assert.ok(last.jerk_ratio <= 1.2, JSON.stringify(steps));
  assert.ok(steps.every((step, k) => k === 0 || step.jerk_ratio < steps[k - 1].jerk_ratio), 'more smoothing, less jerk');
  assert.ok(Math.abs(h.playback.output_smoothing.amount - last.output_smoothing) < 1e-6);
  assert.equal(h.playback.output_smoothing.order, 2);
  assert.equal(h.provenance.motion_gain_fit.max_jerk_ratio, 1.2);
  const fit_ = h.provenance.motion_gain_fit;
  assert.ok(Math.abs(fit_.with_gain.mean_jerk_m_per_s3 / fit_.real.mean_jerk_m_per_s3 - last.jerk_ratio) < 1e-9);
  // A bound that no smoothing up to 0.9 meets is refused, and nothing is written.
  const never = path.join(dir, 'never.gnm');
  const refused = fit(['-m', shipped, '-o', never, '--max-gain', '2.5', '--output-smoothing', '0.8', '--output-smoothing-order', '1', '--max-jerk', '0.1']);
  assert.notEqual(refused.status, 0);
  assert.match(refused.stderr, /tang-beat-timbre\.gnm: no smoothing from 0\.80 to 0\.90 in 1 sections keeps the gained dance's jerk on the training songs within 0\.10x/);
  assert.ok(!existsSync(never), 'no output after a refusal');
}));

test('fit-motion-gain fits a pattern model one gain per pattern on its parts, and refuses --only and --max-jerk for it', { skip }, () => inScratch((dir) => {
  const patterns = path.join(models, 'tang-patterns-R_7.gnm');
  const plain = path.join(dir, 'plain.gnm');
  // The fit dances without the model's own gains, so the shipped model, which has them, is fitted afresh.
  const out = path.join(dir, 'gained.gnm');
  const run = spawnSync(nativeCli, ['fit-motion-gain', tang, '-m', patterns, '-o', out, '--seconds', '10'], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  const h = header(out);
  const parts = h.label_names.length;
  assert.match(run.stderr, new RegExp(`${parts} patterns of DANCE_R_7, matched by speed`));
  const perPattern = h.playback.motion_gain.per_pattern;
  assert.equal(perPattern.length, parts);
  for (const gains of perPattern) {
    assert.equal(gains.length, h.dims.visible);
    assert.ok(gains.every((g) => g === gains[0]), 'one gain for every dimension of a pattern');
    assert.ok(gains[0] >= 0.25 && gains[0] <= 3, `gain ${gains[0]} outside [0.25, 3]`);
  }
  const fit = h.provenance.motion_gain_fit;
  assert.equal(fit.take, 'DANCE_R_7');
  assert.equal(fit.real_speed_m_per_s.length, parts);
  // Each pattern is danced nearer its real part's speed than without the gain, or held at the cap.
  for (let k = 0; k < parts; k++) {
    const real = fit.real_speed_m_per_s[k];
    const before = Math.abs(Math.log(fit.speed_without_gain_m_per_s[k] / real));
    const after = Math.abs(Math.log(fit.speed_with_gain_m_per_s[k] / real));
    assert.ok(after <= before + 1e-9 || fit.gain_per_pattern[k] === 3, `pattern ${k + 1}: ${before} -> ${after}`);
  }
  assert.deepEqual(tensorBytes(out), tensorBytes(patterns));
  const only = spawnSync(nativeCli, ['fit-motion-gain', tang, '-m', patterns, '-o', plain, '--only', 'DANCE_R_7'], { encoding: 'utf8' });
  assert.notEqual(only.status, 0);
  assert.match(only.stderr, /--only names training takes; a pattern model is fitted on its own take's parts/);
  assert.ok(!existsSync(plain), 'no output after a refusal');
  const bounded = spawnSync(nativeCli, ['fit-motion-gain', tang, '-m', patterns, '-o', plain, '--max-jerk', '1.5'], { encoding: 'utf8' });
  assert.notEqual(bounded.status, 0);
  assert.match(bounded.stderr, /--max-jerk bounds the jerk on the training songs; a pattern model is fitted on its take's parts/);
  assert.ok(!existsSync(plain), 'no output after a refusal');
}));

test('fit-motion-gain refuses a missing model, naming the file, and writes nothing', { skip }, () => inScratch((dir) => {
  const out = path.join(dir, 'never.gnm');
  const missing = fit(['-m', path.join(dir, 'absent.gnm'), '-o', out]);
  assert.notEqual(missing.status, 0);
  assert.match(missing.stderr, /absent\.gnm/);
  assert.ok(!existsSync(out), 'no output after a refusal');
}));
