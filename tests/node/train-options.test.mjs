// Tier 3 (native side): `groovenet train` refuses descriptor names it does not know, and a recipe
// it cannot read, at once, before minutes of loading takes, with a message naming them, and
// writes no model.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { nativeCli } from './wasm-module.mjs';

const skip = existsSync(nativeCli) ? false : `no native CLI at ${nativeCli}: build it first (scripts/build native)`;

const refusals = [
  [['--leave-out-descriptors', 'rms', 'loudness'], /context selection: no descriptor is called 'loudness'/],
  [['--leave-out-descriptors', 'dissonance', 'dissonance'], /context selection: 'dissonance' is named twice/],
  // A beat clock output may be left out only from a model with the clock.
  [['--leave-out-descriptors', 'rms', 'onset_strength'],
    /train: --leave-out-descriptors onset_strength: that is a beat clock output, and the model has no clock \(--beat-clock\)/],
  [['--beat-clock', '--leave-out-descriptors', 'onset_strength', 'onset_strength'], /context selection: 'onset_strength' is named twice/],
];

for (const [args, message] of refusals) {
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

test('a recipe naming an option train does not have is refused before loading anything', { skip }, () => {
  const scratch = mkdtempSync(path.join(tmpdir(), 'groovenet-train-options-'));
  const recipes = mkdtempSync(path.join(tmpdir(), 'groovenet-train-recipe-'));
  try {
    const recipe = path.join(recipes, 'old.recipe');
    writeFileSync(recipe, 'epochs = 8\ntempo-warp = 0.55\n');
    const run = spawnSync(nativeCli, ['train', scratch, '--recipe', recipe, '-o', path.join(scratch, 'model.gnm')],
      { encoding: 'utf8', timeout: 30000 });
    assert.equal(run.status, 1, run.stderr);
    assert.match(run.stderr, /old\.recipe: `train` has no option --tempo-warp/);
    assert.deepEqual(readdirSync(scratch), []);
  } finally {
    rmSync(scratch, { recursive: true, force: true });
    rmSync(recipes, { recursive: true, force: true });
  }
});
