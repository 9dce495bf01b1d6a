// Tier 3 (native side): `groovenet train` refuses options that contradict each other, and
// descriptor names it does not know, at once, before minutes of loading takes, with a message
// naming them, and writes no model.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { nativeCli } from './wasm-module.mjs';

const skip = existsSync(nativeCli) ? false : `no native CLI at ${nativeCli}: build it first (scripts/build native)`;

const contradictions = [
  [['--epochs', '8', '--average-from', '9'], /train: --average-from 9 is after the last epoch \(8\): no update would be averaged/],
  // Descriptor names are checked before loading too.
  [['--leave-out-descriptors', 'rms', 'loudness'], /context selection: no descriptor is called 'loudness'/],
  [['--leave-out-descriptors', 'dissonance', 'dissonance'], /context selection: 'dissonance' is named twice/],
  // A beat clock output may be left out only from a model with the clock.
  [['--leave-out-descriptors', 'rms', 'onset_strength'],
    /train: --leave-out-descriptors onset_strength: that is a beat clock output, and the model has no clock \(--beat-clock\)/],
  [['--beat-clock', '--leave-out-descriptors', 'onset_strength', 'onset_strength'], /context selection: 'onset_strength' is named twice/],
];

for (const [args, message] of contradictions) {
  test(`train ${args.join(' ')} is refused before loading anything`, { skip }, () => {
    const scratch = mkdtempSync(path.join(tmpdir(), 'groovenet-train-options-'));
    try {
      // The data folder is empty: a refusal that came after loading would say it holds no takes.
      const run = spawnSync(nativeCli, ['train', scratch, ...args, '-o', path.join(scratch, 'model.gnm')],
        { encoding: 'utf8', timeout: 30000 });
      assert.equal(run.status, 1, run.stderr);
      assert.match(run.stderr, message);
      assert.deepEqual(readdirSync(scratch), []);
    } finally {
      rmSync(scratch, { recursive: true, force: true });
    }
  });
}
