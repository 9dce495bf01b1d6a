// Tier 4: the page's budgets, measured and printed (timings are asserted only with generous
// sanity bounds: this is a shared machine with software rendering). Targets: model step <= 2 ms,
// the descriptor worklet's process() <= 10% of a 128-sample block's real-time budget, and drop
// to first danced frame <= 1 s. (The size budget of the site is a node test: site-size.test.mjs.)
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { median, startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch, fiveMinutes;

before(async () => {
  session = await startScratchSession('budgets');
  ({ page, errors, scratch } = session);
  // A 5-minute song (26 MB of WAV), made here: the drop must dance within a second at any length.
  fiveMinutes = writeWav(path.join(scratch, 'five-minutes.wav'), { seconds: 300, sample: songSample(5) });
});

after(() => session?.close());

const debug = (name, ...args) => page.evaluate(([n, a]) => window.grooveNetDebug[n](...a), [name, args]);

test('drop to first danced frame on a 5-minute song, and the model step in Chromium', async () => {
  const song = fiveMinutes;
  const runs = [];
  const steps = [];
  for (let k = 0; k < 5; ++k) {
    await page.setInputFiles('#file-input', song);
    await waitForDance(page, path.basename(song), 1);
    await page.waitForFunction(() => window.grooveNetDebug.timeline().firstDrawn !== null, null, { timeout: 10000 });
    runs.push(await debug('timeline'));
    await page.waitForFunction(() => window.grooveNetDebug.danceFrames() >= 50, null, { timeout: 20000 });
    steps.push((await debug('model')).stepMs);
    await page.click('#stop');
  }
  const m = (key) => median(runs.map((r) => r[key]));
  console.log(`# drop to first danced frame (${path.basename(song)}, streamed, median of 5): metadata read ${m('opened').toFixed(0)} ms, playing ${m('playing').toFixed(0)} ms, first model step ${m('firstStep').toFixed(0)} ms, first frame drawn ${m('firstDrawn').toFixed(0)} ms (target <= 1000)`);
  // The path the page took before it streamed: the whole file decoded before the first frame.
  await page.evaluate(() => document.body.append(Object.assign(document.createElement('input'), { type: 'file', id: 'whole-decode-probe', hidden: true })));
  await page.setInputFiles('#whole-decode-probe', song);
  const decodes = [];
  for (let k = 0; k < 3; ++k) decodes.push((await debug('wholeFileDecode', '#whole-decode-probe')).ms);
  console.log(`# for comparison, decoding ${path.basename(song)} whole (the page's former path) takes ${median(decodes).toFixed(0)} ms (median of 3) before its first frame could come`);
  console.log(`# model step in Chromium: median ${median(steps).toFixed(3)} ms (target <= 2), medians per song ${steps.map((s) => s.toFixed(3)).join(' ')}`);
  assert.ok(m('firstDrawn') < 10000, `drop to first danced frame ${m('firstDrawn')} ms`);
  assert.ok(median(steps) < 50, `model step ${median(steps)} ms`);
});

test('the descriptor worklet costs a small share of its 128-sample budget', async () => {
  const r = await debug('measureWorklet', { seconds: 20, repeats: 5 });
  console.log(`# worklet process(): ${(1000 * r.msPerBlock).toFixed(1)} us per 128-sample block at ${r.sampleRate} Hz = ${r.budgetPercent.toFixed(1)}% of its ${(128e3 / r.sampleRate).toFixed(2)} ms budget (target <= 10%; offline render of 20 s: ${r.renderMs.toFixed(0)} ms with the worklet, ${r.baselineMs.toFixed(0)} ms without, medians of 5; ${r.frames} frames)`);
  assert.ok(r.frames > 400, `${r.frames} descriptor frames for 20 s`);
  assert.ok(r.budgetPercent < 100, `${r.budgetPercent}% of the real-time budget`);
});

test('the page logged no errors while measured', () => {
  assert.deepEqual(errors, []);
});
