// Tier 4: memory stays steady over 10 songs in a row. Ten generated songs are dropped one after
// another (each while the one before plays); after each has danced a while the test collects
// garbage and reads the main thread's JS heap (CDP Performance.getMetrics JSHeapUsedSize), the
// page's WASM memory, and the resident memory of all Chromium processes (the worklet's WASM
// instances live in the renderer). It prints them and asserts no steady growth.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { browserRssMb, startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch, cdp;

before(async () => {
  session = await startScratchSession('memory');
  ({ page, errors, scratch } = session);
  cdp = await session.context.newCDPSession(page);
  await cdp.send('Performance.enable');
});

after(() => session?.close());

test('ten songs in a row: JS heap, WASM memory and browser memory stay steady', async () => {
  const rows = [];
  for (let k = 0; k < 10; ++k) {
    const file = writeWav(path.join(scratch, `song-${k + 1}.wav`), { seconds: 6, sample: songSample(k + 1) });
    await page.setInputFiles('#file-input', file);
    await waitForDance(page, path.basename(file), 30);
    await cdp.send('HeapProfiler.collectGarbage');
    const { metrics } = await cdp.send('Performance.getMetrics');
    const heap = metrics.find((m) => m.name === 'JSHeapUsedSize').value / 2 ** 20;
    const wasm = (await page.evaluate(() => window.grooveNetDebug.wasmMemoryBytes())) / 2 ** 20;
    const rss = browserRssMb();
    rows.push({ heap, wasm, rss });
    console.log(`# song ${k + 1}: JS heap ${heap.toFixed(2)} MB, page WASM memory ${wasm.toFixed(2)} MB, Chromium RSS ${rss.toFixed(0)} MB`);
  }
  await page.click('#stop');
  const [second, last] = [rows[1], rows[9]];
  assert.ok(last.heap <= 1.2 * second.heap + 2, `JS heap grew from ${second.heap.toFixed(2)} to ${last.heap.toFixed(2)} MB`);
  assert.ok(last.wasm <= 1.2 * second.wasm + 1, `WASM memory grew from ${second.wasm} to ${last.wasm} MB`);
  assert.ok(last.rss > 0, 'no Chromium process found under this test');
  assert.ok(last.rss <= 1.2 * second.rss + 50, `Chromium RSS grew from ${second.rss.toFixed(0)} to ${last.rss.toFixed(0)} MB`);
});

test('the page logged no errors over ten songs', () => {
  assert.deepEqual(errors, []);
});
