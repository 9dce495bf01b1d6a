// Checkpoint every epoch and resume after a kill, end to end through the native CLI and the
// training session every `train*` command runs (`groovenet train-synthetic`, which needs no data):
// a run killed with SIGKILL mid-training and resumed from its checkpoint writes the same model
// bytes as an uninterrupted run. Skipped when the native build is absent
// (GROOVENET_NATIVE_BUILD_DIR, set by CTest). scripts/kill-trials does the same on `train`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, spawnSync, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { nativeCli as cli } from './wasm-module.mjs';

const epochs = '120';

// The session reports each epoch on stderr: "train-synthetic: epoch 3/120 ...".
const epochLine = /^train-synthetic: epoch (\d+)\//gm;

// Runs train-synthetic straight through and again killed after 10 reported epochs and resumed;
// returns both models' bytes.
async function straightAndResumed() {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-ckpt-'));
  try {
    const straight = path.join(dir, 'straight.gnm');
    execFileSync(cli, ['train-synthetic', '--epochs', epochs, '--out', straight]);

    const checkpoint = path.join(dir, 'run.ckpt.gnm');
    const resumed = path.join(dir, 'resumed.gnm');
    const args = ['train-synthetic', '--epochs', epochs, '--checkpoint', checkpoint, '--out', resumed];
    // Kill as soon as a few epochs are reported (the checkpoint of each is on disk by then).
    const killedAt = await new Promise((resolve, reject) => {
      const child = spawn(cli, args);
      let output = '';
      child.stderr.on('data', (chunk) => {
        output += chunk;
        const done = (output.match(epochLine) ?? []).length;
        if (done >= 10 && child.exitCode === null && !child.killed) child.kill('SIGKILL');
      });
      child.on('error', reject);
      child.on('exit', (code, signal) => resolve({ signal, epochs: (output.match(epochLine) ?? []).length }));
    });
    assert.equal(killedAt.signal, 'SIGKILL', 'the run was killed before it finished');
    assert.ok(existsSync(checkpoint));
    assert.ok(!existsSync(resumed), 'a killed run writes no final model');
    const output = spawnSync(cli, args, { encoding: 'utf8' }).stderr;
    assert.match(output, /^train-synthetic: resuming .*run\.ckpt\.gnm after epoch \d+$/m);
    const first = Number([...output.matchAll(epochLine)][0][1]);
    assert.ok(first > killedAt.epochs - 1 && first < Number(epochs), `resumed at epoch ${first} after ${killedAt.epochs} reported`);
    return { straight: readFileSync(straight), resumed: readFileSync(resumed) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

test('a training run killed mid-way and resumed from its checkpoint ends with the same model', { skip: !existsSync(cli) && `no native CLI at ${cli}` }, async () => {
  const { straight, resumed } = await straightAndResumed();
  assert.deepEqual(resumed, straight);
});

test('a checkpoint of another run is refused, naming what differs', { skip: !existsSync(cli) && `no native CLI at ${cli}` }, () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-ckpt-'));
  try {
    const checkpoint = path.join(dir, 'run.ckpt.gnm');
    execFileSync(cli, ['train-synthetic', '--epochs', '2', '--checkpoint', checkpoint]);
    // Labels make another model (its size and its provenance's data differ).
    const labels = spawnSync(cli, ['train-synthetic', '--epochs', '4', '--labels', '--checkpoint', checkpoint], { encoding: 'utf8' });
    assert.equal(labels.status, 1);
    assert.match(labels.stderr, /run\.ckpt\.gnm: a checkpoint of another run \(it differs in: model size\); delete it to start again/);
    const seed = spawnSync(cli, ['train-synthetic', '--epochs', '4', '--seed', '9', '--checkpoint', checkpoint], { encoding: 'utf8' });
    assert.equal(seed.status, 1);
    assert.match(seed.stderr, /run\.ckpt\.gnm: the checkpoint was trained with other options: seed "1" \(this run: "9"\)/);
    // A finished model is not a checkpoint.
    const finished = path.join(dir, 'finished.gnm');
    execFileSync(cli, ['train-synthetic', '--epochs', '2', '--out', finished]);
    const again = spawnSync(cli, ['train-synthetic', '--epochs', '4', '--checkpoint', finished], { encoding: 'utf8' });
    assert.equal(again.status, 1);
    assert.match(again.stderr, /finished\.gnm: holds no training state \(a finished model, not a checkpoint\)/);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a damaged checkpoint stops the run with a message naming the file', { skip: !existsSync(cli) && `no native CLI at ${cli}` }, () => {
  const dir = mkdtempSync(path.join(os.tmpdir(), 'groovenet-ckpt-'));
  try {
    const checkpoint = path.join(dir, 'bad.gnm');
    execFileSync('sh', ['-c', `printf 'GRVNFCRB\\001' > '${checkpoint}'`]);
    assert.throws(() => execFileSync(cli, ['train-synthetic', '--epochs', '2', '--checkpoint', checkpoint], { stdio: 'pipe' }),
      (error) => error.status === 1 && error.stderr.toString().includes(`${checkpoint}: truncated: 9 bytes`));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
