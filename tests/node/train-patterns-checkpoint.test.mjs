// `groovenet train-patterns` checkpoints every epoch and resumes: a run stopped after 2 epochs and
// resumed to 4 ends with the same weights as a straight 4-epoch run, and a checkpoint refuses a
// run with other options or another segmentation, saying which. Needs the native CLI and the
// Tang take DANCE_R_7 under ../shared/data; skipped, saying so, without them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { nativeCli, sharedData } from './wasm-module.mjs';

const tang = path.join(sharedData, 'tang');
const skip = !existsSync(nativeCli) ? `no native CLI at ${nativeCli}`
  : !existsSync(path.join(tang, 'DANCE_R_7')) ? `no Tang take DANCE_R_7 under ${tang}` : false;

// A small model, so each run takes seconds; the beat and auto-conditioning on, as the shipped recipe has them.
const small = ['--take', 'DANCE_R_7', '--hidden', '10', '--factors', '10', '--factors-a', '10', '--factors-b', '10',
  '--label-features', '4', '--phase-bins', '2', '--self-fed', '3', '--true-fed', '3'];

function trainPatterns(args) {
  const run = spawnSync(nativeCli, ['train-patterns', tang, ...small, ...args], { encoding: 'utf8' });
  return { status: run.status, stderr: run.stderr };
}

// The tensor bytes of a model file: everything after its header (model_file.cpp's layout: 16-byte
// preamble with the header's length at byte 12, then the header, then 64-byte aligned tensors).
function tensorBytes(file) {
  const bytes = readFileSync(file);
  const headerLength = bytes.readUInt32LE(12);
  const dataStart = Math.ceil((16 + headerLength) / 64) * 64;
  return bytes.subarray(dataStart);
}

function header(file) {
  const bytes = readFileSync(file);
  return JSON.parse(bytes.subarray(16, 16 + bytes.readUInt32LE(12)).toString('utf8'));
}

test('train-patterns resumed from its checkpoint ends with the weights of a straight run', { skip }, () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-patterns-ckpt-'));
  try {
    const straight = path.join(dir, 'straight.gnm');
    assert.equal(trainPatterns(['--segments', '2', '--epochs', '4', '-o', straight]).status, 0);
    assert.ok(existsSync(`${straight}.checkpoint`), 'the default checkpoint sits beside the output');

    const checkpoint = path.join(dir, 'run.checkpoint');
    const half = trainPatterns(['--segments', '2', '--epochs', '2', '--checkpoint', checkpoint, '-o', path.join(dir, 'half.gnm')]);
    assert.equal(half.status, 0, half.stderr);
    const resumedFile = path.join(dir, 'resumed.gnm');
    const resumed = trainPatterns(['--segments', '2', '--epochs', '4', '--checkpoint', checkpoint, '-o', resumedFile]);
    assert.equal(resumed.status, 0, resumed.stderr);
    assert.match(resumed.stderr, /resuming .*run\.checkpoint after epoch 2/);
    assert.ok(tensorBytes(resumedFile).length > 0);
    assert.deepEqual(tensorBytes(resumedFile), tensorBytes(straight));
    assert.equal(header(resumedFile).provenance.epochs, 4);
    assert.equal(header(resumedFile).training, undefined, 'the finished model carries no training state');

    const otherSeed = trainPatterns(['--segments', '2', '--epochs', '6', '--seed', '4', '--checkpoint', checkpoint, '-o', path.join(dir, 'x.gnm')]);
    assert.notEqual(otherSeed.status, 0);
    assert.match(otherSeed.stderr, /run\.checkpoint: the checkpoint was trained with other options: seed "1" \(this run: "4"\)/);
    const otherParts = trainPatterns(['--segments', '3', '--epochs', '6', '--checkpoint', checkpoint, '-o', path.join(dir, 'x.gnm')]);
    assert.notEqual(otherParts.status, 0);
    assert.match(otherParts.stderr, /run\.checkpoint: a checkpoint of another run \(it differs in: patterns, model size\); delete it to start again/);
    assert.ok(!existsSync(path.join(dir, 'x.gnm')), 'a refused run writes no model');
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
