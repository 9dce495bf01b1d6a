// Report for issue 4: every descriptor against essentia.js on real music (Pearson r and median
// relative error per descriptor, raw frames), and the same music at 44.1 kHz and 48 kHz
// (resampled with sox) through the native CLI, low-passed frames, median relative difference.
//   node --no-experimental-fetch bench/compare-essentia.mjs [--seconds S]
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadGrooveNet, nativeCli, using } from '../tests/node/wasm-module.mjs';
import { compareFrames, essentiaFrames, loadEssentia } from '../tests/node/essentia-reference.mjs';
import { debianTrack, decodeExcerpt, tangSong } from '../tests/node/audio-files.mjs';
import { readDescriptorFile } from '../tests/node/descriptor-module-loader.mjs';
import { extractBlocks } from '../wasm/descriptor-extractor.js';

const args = process.argv.slice(2);
const seconds = args.includes('--seconds') ? Number(args[args.indexOf('--seconds') + 1]) : 30;
const grooveNet = await loadGrooveNet();
const essentia = loadEssentia();
if (!essentia) throw new Error('essentia.js is not installed: npm install');
const names = grooveNet.descriptorNames();
const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-compare-'));
try {
  const tables = [];
  for (const [label, file, start] of [['Tang C_7', tangSong, 30], ['ETR race1-jt', debianTrack, 0]]) {
    const audio = decodeExcerpt(file, dir, start, seconds);
    if (!audio) { console.log(`${label}: ${file} absent, skipped`); continue; }
    const config = { ...grooveNet.defaultDescriptorConfig(), sampleRate: audio.sampleRate, lowpassHz: 0 };
    const ours = using(new grooveNet.DescriptorExtractor(config, 128), (e) => extractBlocks(e, audio.samples, 128));
    tables.push({ label, rows: compareFrames(ours, essentiaFrames(essentia, audio.samples, audio.sampleRate), names) });

    // 44.1 vs 48 kHz: the excerpt resampled by sox, both through the native CLI (low-passed).
    const wav = path.join(dir, `${label}.wav`.replace(/ /g, '_'));
    execFileSync(nativeCli, ['decode', file, '-o', wav, '--start', String(start), '--seconds', String(seconds)]);
    const wav48 = wav.replace('.wav', '-48k.wav');
    execFileSync('sox', [wav, '-e', 'floating-point', '-b', '32', wav48, 'rate', '-v', '48000']);
    const frames = {};
    for (const [key, input] of [['44', wav], ['48', wav48]]) {
      const out = input.replace('.wav', '.f32');
      execFileSync(nativeCli, ['features', input, '-o', out, '--quiet']);
      frames[key] = readDescriptorFile(readFileSync(out)).frames;
    }
    const n = Math.min(frames['44'].length, frames['48'].length) / 61;
    console.log(`\n${label}: 44.1 vs 48 kHz, median relative difference per descriptor (${n} frames)`);
    const line = [];
    for (let d = 0; d < 61; ++d) {
      const rel = [];
      for (let k = 0; k < n; ++k) {
        const a = frames['44'][k * 61 + d], b = frames['48'][k * 61 + d];
        if (a !== 0 || b !== 0) rel.push(Math.abs(a - b) / Math.max(Math.abs(a), Math.abs(b)));
      }
      rel.sort((p, q) => p - q);
      line.push(`${names[d]} ${(100 * (rel[Math.floor(rel.length / 2)] ?? 0)).toFixed(2)}%`);
    }
    console.log(line.join(', '));
  }
  console.log(`\nagainst essentia.js 0.1.3 (${seconds} s excerpts, raw frames): Pearson r / median relative error`);
  console.log(['descriptor', ...tables.map((t) => t.label)].join(' | '));
  for (let d = 0; d < 61; ++d) {
    console.log([names[d], ...tables.map((t) => `${t.rows[d].r.toFixed(5)} / ${t.rows[d].medianRelativeError.toExponential(1)}`)].join(' | '));
  }
} finally {
  rmSync(dir, { recursive: true, force: true });
}
