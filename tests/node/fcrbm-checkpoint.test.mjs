// Checkpoint every epoch and resume after a kill, end to end through the native CLI
// (`groovenet train-synthetic`): a run killed with SIGKILL mid-training and resumed from its
// checkpoint writes the same model bytes as an uninterrupted run. Skipped when the native build
// is absent (GROOVENET_NATIVE_BUILD_DIR, set by CTest).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { nativeCli as cli } from './wasm-module.mjs';

const epochs = '120';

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
      child.stdout.on('data', (chunk) => {
        output += chunk;
        const done = (output.match(/^epoch \d+:/gm) ?? []).length;
        if (done >= 10 && child.exitCode === null && !child.killed) child.kill('SIGKILL');
      });
      child.on('error', reject);
      child.on('exit', (code, signal) => resolve({ signal, epochs: (output.match(/^epoch \d+:/gm) ?? []).length }));
    });
    assert.equal(killedAt.signal, 'SIGKILL', 'the run was killed before it finished');
    assert.ok(existsSync(checkpoint));
    assert.ok(!existsSync(resumed), 'a killed run writes no final model');
    const output = execFileSync(cli, args, { encoding: 'utf8' });
    const first = Number(output.match(/^epoch (\d+):/m)[1]);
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
