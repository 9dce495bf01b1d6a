// Tier 4: a label-mode model ("patterns"). The test makes one from the default model
// (tests/node/label-model.mjs: same weights, a label matrix added), drops it on the page, and
// checks that one button per pattern appears with the model's names, that the default names
// are "pattern 1..n", and that choosing a pattern changes what the Performer is fed and so the
// pose stream; then drops the shipped pattern model, which the site does not carry.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startScratchSession, waitForDance } from './browser.mjs';
import { labelModelFrom } from '../node/label-model.mjs';
import { songSample, writeWav } from './wav.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const shipped = path.join(root, 'models', 'tang-beat-timbre.gnm');

let session, page, errors, scratch, named, unnamed, song;

before(async () => {
  session = await startScratchSession('patterns');
  ({ page, errors, scratch } = session);
  const bytes = new Uint8Array(readFileSync(shipped));
  named = path.join(scratch, 'ballroom-patterns.gnm');
  writeFileSync(named, labelModelFrom(bytes, { labels: 3, names: ['cha-cha', 'rumba', 'waltz'] }));
  unnamed = path.join(scratch, 'four-patterns.gnm');
  writeFileSync(unnamed, labelModelFrom(bytes, { labels: 4, seed: 11 }));
  song = writeWav(path.join(scratch, 'generated-song.wav'), { seconds: 12, sample: songSample(3) });
});

after(() => session?.close());

const debug = (name, ...args) => page.evaluate(([n, a]) => window.grooveNetDebug[n](...a), [name, args]);
const buttons = () => page.$$eval('#patterns button', (list) => list.map((b) => ({ text: b.textContent, pressed: b.getAttribute('aria-pressed') })));

test('a music-driven model shows no pattern buttons', async () => {
  assert.equal(await page.isHidden('#patterns'), true);
  assert.deepEqual(await buttons(), []);
});

test('a dropped label-mode model shows one button per pattern, named by the model', async () => {
  await page.setInputFiles('#file-input', named);
  await page.waitForFunction(() => window.grooveNetDebug.patterns().names.length > 0, null, { timeout: 10000 });
  assert.match((await debug('state')).status, /Dancing with your model ballroom-patterns\.gnm: 3 patterns/);
  assert.equal(await page.isVisible('#patterns'), true);
  assert.deepEqual(await buttons(), [{ text: 'cha-cha', pressed: 'true' }, { text: 'rumba', pressed: 'false' }, { text: 'waltz', pressed: 'false' }]);
  assert.match(await page.$eval('#model-select', (s) => s.selectedOptions[0].textContent), /ballroom-patterns\.gnm/);
});

test('the same pattern gives the same pose stream, another pattern another one', async () => {
  const a = await debug('poseStream', 0, 25);
  const again = await debug('poseStream', 0, 25);
  const c = await debug('poseStream', 2, 25);
  assert.deepEqual(a, again);
  const difference = Math.max(...a.map((v, i) => Math.abs(v - c[i])));
  assert.ok(difference > 0.02, `largest joint difference between patterns 1 and 3 over 25 frames: ${difference} m`);
  console.log(`# patterns: largest joint difference between pattern 1 and 3 over 25 frames ${difference.toFixed(3)} m`);
});

test('while a song plays, a pattern button switches what the Performer is fed', async () => {
  await page.setInputFiles('#file-input', song);
  await waitForDance(page, 'generated-song.wav', 20);
  const before = (await debug('patterns')).fed;
  assert.ok(before[0] >= 20 && before[1] === 0 && before[2] === 0, `frames per pattern: ${before}`);
  await page.click('#patterns button:has-text("waltz")');
  assert.deepEqual((await buttons()).map((b) => b.pressed), ['false', 'false', 'true']);
  const at = (await debug('patterns')).fed;
  await page.waitForFunction((n) => window.grooveNetDebug.patterns().fed[2] >= n, 20, { timeout: 10000 });
  const later = (await debug('patterns')).fed;
  assert.ok(later[0] - at[0] <= 1, `pattern 1 still fed after the switch: ${at} then ${later}`);
  assert.equal(later[1], 0);
  const pose = await debug('pose');
  assert.ok(pose.every(Number.isFinite));
  await page.click('#stop');
});

test('a label-mode model without names gets "pattern 1..n"; the shipped model hides them again', async () => {
  await page.setInputFiles('#file-input', unnamed);
  await page.waitForFunction(() => window.grooveNetDebug.patterns().names.length === 4, null, { timeout: 10000 });
  assert.deepEqual((await buttons()).map((b) => b.text), ['pattern 1', 'pattern 2', 'pattern 3', 'pattern 4']);
  await page.selectOption('#model-select', 'tang-beat-timbre.gnm');
  await page.waitForFunction(() => window.grooveNetDebug.patterns().names.length === 0, null, { timeout: 10000 });
  assert.equal(await page.isHidden('#patterns'), true);
});

// The site does not ship the pattern model: it reaches the page the way any other
// .gnm does, dropped by the visitor.
test('the shipped pattern model, dropped on the page, offers its parts as patterns', async () => {
  await page.setInputFiles('#file-input', path.join(root, 'models', 'tang-patterns-R_7.gnm'));
  await page.waitForFunction(() => window.grooveNetDebug.patterns().names.length === 3, null, { timeout: 20000 });
  assert.match((await debug('state')).status, /Dancing with your model tang-patterns-R_7\.gnm: 3 patterns/);
  assert.deepEqual((await buttons()).map((b) => b.text), ['part 1 (0:00-0:34)', 'part 2 (0:34-1:35)', 'part 3 (1:35-1:50)']);
  assert.deepEqual(await page.$$eval('#model-select option', (list) => list.map((o) => o.value)),
    ['tang-beat-timbre.gnm', 'tang-style.gnm', 'dropped:ballroom-patterns.gnm', 'dropped:four-patterns.gnm', 'dropped:tang-patterns-R_7.gnm']);
});

test('a damaged model file gets a message naming it, and the page goes on working', async () => {
  const bytes = readFileSync(named);
  const broken = path.join(scratch, 'broken.gnm');
  writeFileSync(broken, bytes.subarray(0, bytes.length - 1000));
  await page.setInputFiles('#file-input', broken);
  await page.waitForFunction(() => window.grooveNetDebug.state().error, null, { timeout: 10000 });
  assert.match((await debug('state')).status, /broken\.gnm: not a model this page can dance with: .*truncated/);
  assert.equal((await debug('model')).joints > 3, true);
});

test('the page logged no errors with pattern models', () => {
  assert.deepEqual(errors, []);
});
