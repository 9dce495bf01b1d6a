#!/usr/bin/env node
// The page soak: the served site in headless Chromium dances to real music for N minutes
// while this samples, every few seconds, the JS heap (after a forced GC), the page's WASM memory,
// the resident memory of all Chromium processes, the frame rate, the model step time, the frames
// danced, non-finite poses, the root's position and the longest waits (soak-watch.mjs looks at
// every drawn frame in the page). It prints a table, then a verdict (soak-verdict.mjs) and exits
// 1 on FAIL. Not a CTest test (the name has no .test.mjs): a full run takes half an hour.
//   node tests/e2e/soak-page.mjs [--minutes 30] [--model models/X.gnm] [--song FILE]...
//        [--song-seconds S] [--sample-seconds 10] [--json out.json] [--smoke]
// Songs play in turn, each to its end (or for --song-seconds), then the next is dropped; the list
// loops. Default: the Tang songs in ../shared/data/tang, else the extremetuxracer-data tracks,
// else generated songs. --smoke: one minute, a sample every 5 s, 20 s of each song.
// Columns: minutes since the first song; JS heap, page WASM memory and Chromium RSS (MB); frame rate; median model step (ms, over its last 120 steps; Chromium's clock has
// 0.1 ms steps); frames danced; non-finite poses; the root's distance from the origin now and its
// furthest, its lowest and highest height (m), the longest wait for a model frame, between drawn
// frames and under the stillness speed (s), and the mean joint speed of the drawn poses (m/s), all
// since the previous sample; the audio clock's rate against the wall clock's (%); the song.
import { existsSync, mkdtempSync, readdirSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { browserRssMb, startSession } from './browser.mjs';
import { installSoakWatch, takeSoakWindow } from './soak-watch.mjs';
import { soakVerdict } from './soak-verdict.mjs';
import { songSample, writeWav } from './wav.mjs';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const { values: args } = parseArgs({
  options: {
    minutes: { type: 'string' },
    model: { type: 'string' },
    song: { type: 'string', multiple: true, default: [] },
    'song-seconds': { type: 'string' },
    'sample-seconds': { type: 'string' },
    json: { type: 'string' },
    smoke: { type: 'boolean', default: false },
  },
});
const number = (value, fallback) => (value === undefined ? fallback : Number(value));
const minutes = number(args.minutes, args.smoke ? 1 : 30);
const sampleSeconds = number(args['sample-seconds'], args.smoke ? 5 : 10);
const songSeconds = number(args['song-seconds'], args.smoke ? 20 : 0);  // 0: each song to its end
for (const [name, v] of [['--minutes', minutes], ['--sample-seconds', sampleSeconds], ['--song-seconds', songSeconds]]) {
  if (!(v >= 0) || (name !== '--song-seconds' && v === 0)) { console.error(`soak-page: ${name} must be a positive number`); process.exit(2); }
}
const durationSeconds = minutes * 60;
// A frozen page never answers page.evaluate: give up on it after this long.
const ANSWER_TIMEOUT_MS = 30000;

// The playlist: [{ file, name }], names unique (the page's status line shows the file's name, and
// every Tang song is called audio.mp3, so those are named by their take).
function playlist(scratch) {
  if (args.song.length > 0) return args.song.map((file, k) => ({ file: path.resolve(file), name: `${k + 1}-${path.basename(file)}` }));
  const tang = path.join(root, '..', 'shared', 'data', 'tang');
  if (existsSync(tang)) {
    const songs = readdirSync(tang).sort().map((take) => ({ file: path.join(tang, take, 'audio.mp3'), name: `${take}.mp3` })).filter((s) => existsSync(s.file));
    if (songs.length > 0) return songs;
  }
  const etr = '/usr/share/games/etr/music';
  if (existsSync(etr)) {
    const songs = readdirSync(etr).filter((f) => f.endsWith('.ogg')).sort().map((f) => ({ file: path.join(etr, f), name: f }));
    if (songs.length > 0) return songs;
  }
  return [1, 2, 3].map((seed) => ({ file: writeWav(path.join(scratch, `generated-${seed}.wav`), { seconds: 60, sample: songSample(seed) }), name: `generated-${seed}.wav` }));
}

const withTimeout = (promise, what) => Promise.race([promise, new Promise((_, reject) => {
  setTimeout(() => reject(new Error(`${what}: no answer from the page in ${ANSWER_TIMEOUT_MS / 1000} s (frozen?)`)), ANSWER_TIMEOUT_MS).unref();
})]);
const sleep = (ms) => new Promise((resolve) => { setTimeout(resolve, ms); });
const debug = (page, name, ...a) => withTimeout(page.evaluate(([n, v]) => window.grooveNetDebug[n](...v), [name, a]), name);

// The page shows a dropped file's name, and every Tang song is called audio.mp3: each file goes to
// the page through a link named as the soak names it. (By path, not as bytes: Playwright would
// pass bytes through the page's main thread, a hitch that is the harness's, not the page's.)
function linkNamed(scratch, { file, name }) {
  const link = path.join(scratch, name);
  if (!existsSync(link)) symlinkSync(file, link);
  return link;
}

// Drops a song and waits until it plays; an error message if it does not.
async function dropSong(page, scratch, song) {
  await page.setInputFiles('#file-input', linkNamed(scratch, song));
  try {
    await page.waitForFunction((n) => {
      const { name, playing } = window.grooveNetDebug.timeline();
      return (name === n && playing !== null) || window.grooveNetDebug.state().error;
    }, song.name, { timeout: 60000, polling: 100 });
  } catch {
    return `${song.file}: did not start playing within 60 s`;
  }
  const state = await debug(page, 'state');
  return state.error ? `${song.file}: ${state.status}` : null;
}

async function chooseModel(page) {
  if (!args.model) return page.$eval('#model-select', (select) => select.value);
  await page.setInputFiles('#file-input', path.resolve(args.model));
  await page.waitForFunction(() => /^Dancing with your model|not a model/.test(window.grooveNetDebug.state().status), null, { timeout: 30000 });
  const state = await debug(page, 'state');
  if (state.error) throw new Error(`${args.model}: ${state.status}`);
  return `${path.basename(args.model)} (dropped on the page)`;
}

const columns = [
  ['t_min', 6, (s) => (s.t / 60).toFixed(2)], ['heap_MB', 8, (s) => s.heapMb.toFixed(2)], ['wasm_MB', 8, (s) => s.wasmMb.toFixed(1)],
  ['rss_MB', 7, (s) => s.rssMb.toFixed(0)], ['fps', 5, (s) => s.fps.toFixed(1)],
  ['step_ms', 8, (s) => (s.stepMs ?? NaN).toFixed(3)], ['frames', 7, (s) => String(s.totalFrames)], ['nonfin', 6, (s) => String(s.nonFinite)],
  ['root_m', 7, (s) => (s.root?.distance ?? NaN).toFixed(2)], ['rmax_m', 7, (s) => s.maxRoot.toFixed(2)],
  ['h_min', 6, (s) => (s.minHeight ?? NaN).toFixed(2)], ['h_max', 6, (s) => (s.maxHeight ?? NaN).toFixed(2)],
  ['gap_s', 6, (s) => s.maxFrameGap.toFixed(2)], ['draw_s', 6, (s) => s.maxDrawGap.toFixed(2)], ['still_s', 7, (s) => s.maxStill.toFixed(2)],
  ['speed', 6, (s) => (s.meanSpeed ?? NaN).toFixed(3)], ['audio%', 6, (s) => (100 * (s.audioRate ?? NaN)).toFixed(1)], ['song', 0, (s) => s.song],
];
const row = (cells) => cells.map((c, k) => c.padStart(columns[k][1])).join(' ');

async function main() {
  const scratch = mkdtempSync(path.join(tmpdir(), 'groovenet-soak-page-'));
  const songs = playlist(scratch);
  const session = await startSession();
  const { page } = session;
  const harnessErrors = [];
  page.on('crash', () => harnessErrors.push('the page crashed'));
  const samples = [];
  let model, modelFps, songsPlayed = 0;
  try {
    const cdp = await session.context.newCDPSession(page);
    await cdp.send('Performance.enable');
    model = await chooseModel(page);
    modelFps = (await debug(page, 'model')).fps;
    await withTimeout(page.evaluate(installSoakWatch, { stillSpeed: 0.02 }), 'installSoakWatch');
    console.log(`soak-page: ${minutes} min in Chromium, model ${model}, ${modelFps} fps, ${songs.length} songs in turn (${songSeconds > 0 ? `${songSeconds} s of each` : 'each to its end'}, looped), a sample every ${sampleSeconds} s`);
    console.log(row(columns.map(([name]) => name)));

    let next = 0, current = null, songStarted = 0, failedInARow = 0;
    const playNext = async () => {
      for (;;) {
        const song = songs[next % songs.length];
        next += 1;
        const error = await dropSong(page, scratch, song);
        if (!error) { current = song; songStarted = Date.now(); failedInARow = 0; songsPlayed += 1; return; }
        harnessErrors.push(error);
        if (++failedInARow >= Math.min(songs.length, 3)) throw new Error(`${failedInARow} songs in a row did not play; last: ${error}`);
      }
    };
    await playNext();
    const start = Date.now();
    let nextSample = sampleSeconds;
    for (;;) {
      const t = (Date.now() - start) / 1000;
      if (t >= nextSample || t >= durationSeconds) {
        await withTimeout(cdp.send('HeapProfiler.collectGarbage'), 'collectGarbage');
        const { metrics } = await withTimeout(cdp.send('Performance.getMetrics'), 'getMetrics');
        const [wasm, fps, figures, watch] = [await debug(page, 'wasmMemoryBytes'), await debug(page, 'fps'),
          await debug(page, 'model'), await withTimeout(page.evaluate(takeSoakWindow), 'takeSoakWindow')];
        const sample = {
          t: Math.min(t, durationSeconds), heapMb: metrics.find((m) => m.name === 'JSHeapUsedSize').value / 2 ** 20, wasmMb: wasm / 2 ** 20,
          rssMb: browserRssMb(), fps, stepMs: figures?.stepMs ?? null, ...watch, song: current?.name ?? '',
        };
        samples.push(sample);
        console.log(row(columns.map(([, , cell]) => cell(sample))));
        nextSample += sampleSeconds;
        if (t >= durationSeconds) break;
      }
      const { playback } = await debug(page, 'state');
      if (playback === 'stopped' || (songSeconds > 0 && Date.now() - songStarted >= 1000 * songSeconds)) await playNext();
      await sleep(250);
    }
    await page.click('#stop');
  } catch (error) {
    harnessErrors.push(`harness: ${error.message}`);
  } finally {
    await session.close().catch(() => {});
    rmSync(scratch, { recursive: true, force: true });
  }

  const measured = samples.length > 0 ? samples[samples.length - 1].t : 0;
  const verdict = soakVerdict(samples, { durationSeconds: measured || durationSeconds, modelFps: modelFps ?? 0, errors: [...session.errors, ...harnessErrors] });
  const f = verdict.figures;
  if (samples.length > 0) {
    console.log(`soak-page: ${(measured / 60).toFixed(1)} min, ${f.frames} frames danced, ${songsPlayed} song${songsPlayed === 1 ? '' : 's'} started; model ${model}`);
    console.log(`  JS heap ${f.heap.first.toFixed(2)} MB first sample, ${f.heap.last.toFixed(2)} MB last; WASM ${f.wasm.first.toFixed(1)} → ${f.wasm.last.toFixed(1)} MB; Chromium RSS ${f.rss.first.toFixed(0)} → ${f.rss.last.toFixed(0)} MB (max ${f.rss.max.toFixed(0)})`);
    console.log(`  fps median ${f.fps.median.toFixed(1)} (min ${f.fps.min.toFixed(1)}; ${f.fps.early?.toFixed(1)} early, ${f.fps.late?.toFixed(1)} late); model step median ${f.stepMs.median?.toFixed(3)} ms (max ${f.stepMs.max.toFixed(3)}; ${f.stepMs.early?.toFixed(3)} early, ${f.stepMs.late?.toFixed(3)} late)`);
  }
  for (const check of verdict.checks) console.log(`  ${check.ok ? 'ok  ' : 'FAIL'} ${check.name}: ${check.detail}`);
  console.log(`soak-page: ${verdict.ok ? 'PASS' : 'FAIL'}`);
  if (args.json) writeFileSync(args.json, `${JSON.stringify({ model, modelFps, minutes, songSeconds, songs: songs.map((s) => s.file), samples, verdict }, null, 1)}\n`);
  process.exitCode = verdict.ok ? 0 : 1;
}

main().catch((error) => { console.error(`soak-page: ${error.stack ?? error.message}`); process.exitCode = 1; });
