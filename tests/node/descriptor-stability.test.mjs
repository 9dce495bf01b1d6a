// `groovenet descriptor-stability` measures how much Rubber Band's tempo change moves each
// descriptor of a training song: on DANCE_R_7 at 1.0001x the level barely moves and the tonal
// descriptors move by a third of their spread; the list it prints for train is exactly the
// descriptors above its threshold, in the layout's order; with two factors each figure is the
// mean of the two; a validation take is refused, named. Those figures are the faster (R2) engine's,
// named; the finer (R3) engine, the default, moves the Bark bands and the MFCCs less at 1.1x.
// Needs the native CLI and the Tang take DANCE_R_7 under ../shared/data; skipped, saying so,
// without them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { nativeCli, sharedData } from './wasm-module.mjs';

const tang = path.join(sharedData, 'tang');
const skip = !existsSync(nativeCli) ? `no native CLI at ${nativeCli}`
  : !existsSync(path.join(tang, 'DANCE_R_7')) ? `no Tang take DANCE_R_7 under ${tang}` : false;

function stability(args) {
  return spawnSync(nativeCli, ['descriptor-stability', tang, ...args], { encoding: 'utf8', timeout: 120000 });
}

test('descriptor-stability: the level holds, the tonal descriptors move, and the list is what is above the threshold', { skip }, () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-stability-'));
  try {
    const json = path.join(dir, 'r7.json');
    const run = stability(['--only', 'DANCE_R_7', '--json', json, '--threshold', '0.3', '--stretch-engine', 'faster']);
    assert.equal(run.status, 0, run.stderr);
    const report = JSON.parse(readFileSync(json, 'utf8'));
    assert.deepEqual(report.songs, ['DANCE_R_7']);
    assert.deepEqual(report.tempo_factors, [1.0001]);
    assert.equal(report.stretch_engine, 'faster');
    assert.equal(report.by_factor.length, 1);
    const change = report.by_factor[0].change_by_song;
    const names = report.descriptors;  // the layout's order
    assert.equal(names.length, 61);
    assert.deepEqual([...names].sort(), Object.keys(change).sort());
    for (const name of names) assert.ok(Number.isFinite(change[name][0]) && change[name][0] >= 0, name);
    // Given back its level, the song's RMS and log energy barely move; the descriptors of its
    // spectral peaks move by a third of their spread.
    assert.ok(change.rms[0] < 0.1, `rms ${change.rms[0]}`);
    assert.ok(change.mfcc_00[0] < 0.1, `mfcc_00 ${change.mfcc_00[0]}`);
    for (const tonal of ['tristimulus_1', 'inharmonicity', 'dissonance']) assert.ok(change[tonal][0] > 0.3, `${tonal} ${change[tonal][0]}`);
    const above = names.filter((name) => change[name][0] > 0.3);
    assert.deepEqual(report.leave_out, above);
    for (const name of names) assert.equal(report.change[name], change[name][0]);  // one song, one factor

    // Two factors: each descriptor's figure is the mean of its two changes; at 1.1x a low Bark
    // band moves more than at 1.0001x.
    const two = path.join(dir, 'two.json');
    assert.equal(stability(['--only', 'DANCE_R_7', '--factor', '1.0001', '1.1', '--json', two, '--stretch-engine', 'faster']).status, 0);
    const both = JSON.parse(readFileSync(two, 'utf8'));
    assert.deepEqual(both.tempo_factors, [1.0001, 1.1]);
    const at = (f, name) => both.by_factor[f].change_by_song[name][0];
    for (const name of names) assert.ok(Math.abs(both.change[name] - (at(0, name) + at(1, name)) / 2) < 1e-12, name);
    assert.equal(at(0, 'bark_02'), change.bark_02[0]);
    assert.ok(at(1, 'bark_02') > at(0, 'bark_02'), `bark_02 ${at(1, 'bark_02')} at 1.1x, ${at(0, 'bark_02')} at 1.0001x`);
    assert.match(run.stdout, new RegExp(`--leave-out-descriptors ${above.join(' ')}\\n`));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('descriptor-stability: the finer engine, the default, moves the Bark bands and the MFCCs less than the faster one', { skip }, () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-stability-'));
  try {
    const figures = {};
    for (const engine of ['faster', 'finer']) {
      const json = path.join(dir, `${engine}.json`);
      const args = ['--only', 'DANCE_R_7', '--factor', '1.1', '--json', json];
      const run = stability(engine === 'finer' ? args : [...args, '--stretch-engine', engine]);
      assert.equal(run.status, 0, run.stderr);
      assert.match(run.stdout, new RegExp(`\\(${engine} engine\\)`));
      figures[engine] = JSON.parse(readFileSync(json, 'utf8'));
      assert.equal(figures[engine].stretch_engine, engine);
    }
    // On R_7: Bark bands 0.20 against 0.25, MFCCs 0.13 against 0.30 (medians of each group).
    const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
    const group = (report, prefix) => median(report.descriptors.filter((n) => n.startsWith(prefix)).map((n) => report.change[n]));
    for (const prefix of ['bark_', 'mfcc_']) {
      const faster = group(figures.faster, prefix), finer = group(figures.finer, prefix);
      assert.ok(finer < 0.9 * faster, `${prefix}: median change ${finer} (finer) against ${faster} (faster)`);
    }
    const refused = stability(['--only', 'DANCE_R_7', '--stretch-engine', 'best', '--json', path.join(dir, 'best.json')]);
    assert.notEqual(refused.status, 0);
    assert.match(refused.stderr, /--stretch-engine: best not in \{finer,faster\}/);
    assert.ok(!existsSync(path.join(dir, 'best.json')));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('descriptor-stability refuses a validation take, and writes nothing', { skip }, () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-stability-'));
  try {
    const run = stability(['--only', 'DANCE_W_28', '--json', path.join(dir, 'w28.json')]);
    assert.equal(run.status, 1);
    assert.match(run.stderr, /DANCE_W_28 is a validation take, never used here/);
    assert.deepEqual(readdirSync(dir), []);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
