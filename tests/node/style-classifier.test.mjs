// Tier 3: the standalone StyleClassifier binding refuses what is not a style classifier with the
// core's message (the classifier itself is tested by the doctest suite, in WASM too).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { loadGrooveNet } from './wasm-module.mjs';

const gn = await loadGrooveNet();

test('StyleClassifier refuses text that is not JSON, and JSON that is not a style classifier', () => {
  assert.throws(() => new gn.StyleClassifier('{', 25), /style classifier: not JSON/);
  assert.throws(() => new gn.StyleClassifier('{}', 25), /style classifier: style\.version is missing/);
  assert.throws(() => new gn.StyleClassifier('{"version": 2}', 25), /style\.version is 2; this build reads version 1/);
});
