// Tier 4: the served page in headless Chromium: WebGL draws the avatar, an AudioWorklet running
// the WASM module delivers descriptor frames, and nothing is logged as an error.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { countAvatarPixels, startSession } from './browser.mjs';

let session;
let page;
let errors;

before(async () => {
  session = await startSession();
  ({ page, errors } = session);
});

after(async () => {
  await session?.close();
});

test('the page loads the WASM core and reports its version', async () => {
  const { version } = await page.evaluate(() => window.grooveNetDebug.ready);
  assert.match(version, /^\d+\.\d+\.\d+$/);
  assert.equal(await page.textContent('#hud-wasm'), version);
  assert.match(await page.textContent('#status'), /Ready/);
});

test('WebGL draws the avatar: its shirt appears on a screenshot, and goes when it is hidden', async () => {
  await page.waitForFunction(() => window.grooveNetDebug.fps() > 5);
  const visible = await countAvatarPixels(page);
  await page.evaluate(() => window.grooveNetDebug.setAvatarVisible(false));
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const hidden = await countAvatarPixels(page);
  await page.evaluate(() => window.grooveNetDebug.setAvatarVisible(true));
  assert.ok(visible - hidden > 400, `avatar shirt pixels: ${visible} shown, ${hidden} hidden`);
});

test('an AudioWorklet running the WASM module posts descriptor frames: the RMS of a tone', async () => {
  const amplitude = 0.5;
  const { frames, sampleRate } = await page.evaluate((a) => window.grooveNetDebug.probeWorklet({ amplitude: a, seconds: 2 }), amplitude);
  assert.ok(sampleRate >= 8000);
  // 2 s at the model's 25 frames per second, less the filter's delay and the graph's start-up.
  assert.ok(frames.length >= 30, `${frames.length} frames`);
  const expected = amplitude / Math.SQRT2;
  const steady = frames.filter((rms) => Math.abs(rms - expected) < 0.01 * expected);
  assert.ok(steady.length >= 15, `frames within 1% of ${expected.toFixed(4)}: ${steady.length} of ${frames.length}: ${frames.map((v) => v.toFixed(3)).join(' ')}`);
});

test('a stopped worklet that is still fed frees its extractor once and fails nothing', async () => {
  // Chrome keeps calling process() after it returned false while an input is connected, and the
  // stop message can reach the audio thread before the song's disconnect does.
  const { frames, stopped, errors } = await page.evaluate(() => window.grooveNetDebug.probeWorklet({ seconds: 0.5, fedAfterStop: 0.3 }));
  assert.ok(frames.length >= 5, `${frames.length} frames before the stop`);
  assert.deepEqual(errors, []);
  assert.equal(stopped, 1);
});

test('the page logged no errors', () => {
  assert.deepEqual(errors, []);
});
