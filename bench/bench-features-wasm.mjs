// Speed of the WASM descriptor extractor in node, as multiples of real time, pushing 128-sample
// blocks as the AudioWorklet does, in both modules (page/node and worklet), side by side with
// essentia.js computing the same 61 descriptors on the same samples (when installed).
//   node --no-experimental-fetch bench/bench-features-wasm.mjs [audio] [--seconds S] [--fps F]
// Without a file: 60 s of the synthetic signal `groovenet bench-features` uses is not shared, so
// a tone-plus-noise signal of its own is made here (48 kHz). Run from the repository root after
// building build/native and build/wasm.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadGrooveNet, using } from '../tests/node/wasm-module.mjs';
import { loadWorkletModule } from '../tests/node/descriptor-module-loader.mjs';
import { decodeExcerpt } from '../tests/node/audio-files.mjs';
import { essentiaFrames, loadEssentia } from '../tests/node/essentia-reference.mjs';
import { extractBlocks } from '../wasm/descriptor-extractor.js';

const args = process.argv.slice(2);
const secondsAt = args.indexOf('--seconds');
const seconds = secondsAt >= 0 ? Number(args[secondsAt + 1]) : 60;
// 25 fps: the shipped models' descriptor rate (as `groovenet bench-features`); --fps 60: the paper's.
const fpsAt = args.indexOf('--fps');
const fps = fpsAt >= 0 ? Number(args[fpsAt + 1]) : 25;
const file = args.find((a, i) => !a.startsWith('--') && i !== secondsAt + 1 && i !== fpsAt + 1);

let sampleRate = 48000;
let samples;
if (file) {
  const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-bench-'));
  try {
    ({ sampleRate, samples } = decodeExcerpt(path.resolve(file), dir, 0, seconds));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
} else {
  samples = new Float32Array(seconds * sampleRate);
  let state = 1, phase = 0;
  for (let i = 0; i < samples.length; ++i) {
    state = (Math.imul(state, 1103515245) + 12345) >>> 0;
    phase += (2 * Math.PI * 220 * (1 + 0.5 * Math.sin((0.5 * i) / sampleRate))) / sampleRate;
    samples[i] = 0.3 * Math.sin(phase) + 0.05 * (state / 2147483648 - 1);
  }
}
const duration = samples.length / sampleRate;
console.log(`bench-features-wasm: ${file ?? 'synthetic tone + noise'}, ${duration.toFixed(1)} s at ${sampleRate} Hz, ${fps} fps, blocks of 128`);

function time(fn, rounds) {
  const cpu = [];
  for (let r = 0; r < rounds; ++r) {
    const start = process.cpuUsage();
    fn();
    const used = process.cpuUsage(start);
    cpu.push((used.user + used.system) / 1e6);
  }
  cpu.sort((a, b) => a - b);
  return cpu[Math.floor(cpu.length / 2)];
}

const results = {};
for (const [label, module] of [['page module', await loadGrooveNet()], ['worklet module', await loadWorkletModule()]]) {
  using(new module.DescriptorExtractor({ ...module.defaultDescriptorConfig(), sampleRate, fps }, 128), (extractor) => {
    extractBlocks(extractor, samples.subarray(0, sampleRate), 128); // warm up
    const frames = Math.floor(samples.length / extractor.hop) + 1;
    const cpu = time(() => { extractor.reset(); extractBlocks(extractor, samples, 128); }, 3);
    results[label] = cpu;
    // The worklet's budget: 128 samples last 128 / sampleRate seconds.
    const perBlock = cpu / Math.ceil(samples.length / 128);
    console.log(`${label}: CPU ${cpu.toFixed(3)} s = ${(duration / cpu).toFixed(0)}x real time, ` +
      `${((cpu / frames) * 1e6).toFixed(1)} us per frame, mean ${(perBlock * 1e6).toFixed(1)} us per 128-sample block ` +
      `(${((100 * perBlock) / (128 / sampleRate)).toFixed(2)}% of its ${((128 / sampleRate) * 1e6).toFixed(0)} us budget)`);
  });
}

const essentia = loadEssentia();
if (essentia) {
  const excerpt = samples.subarray(0, Math.min(samples.length, 10 * sampleRate));
  const cpu = time(() => essentiaFrames(essentia, excerpt, sampleRate), 1);
  const perSecond = cpu / (excerpt.length / sampleRate);
  const ours = results['page module'] / duration;
  console.log(`essentia.js (same 61 descriptors, one wrapper call per algorithm, ${(excerpt.length / sampleRate).toFixed(0)} s): ` +
    `${(1 / perSecond).toFixed(1)}x real time; GrooveNet WASM is ${(perSecond / ours).toFixed(0)}x faster`);
} else {
  console.log('essentia.js not installed: no side-by-side figure');
}
