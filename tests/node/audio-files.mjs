// Real music for the audio tests, decoded by the native CLI (`groovenet decode`) so node sees
// exactly the samples the native build sees: a Tang song from ../shared/data (never committed)
// and a free Debian track (extremetuxracer-data). Each is returned as null when absent.
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { nativeCli, sharedData } from './wasm-module.mjs';

export const tangSong = path.join(sharedData, 'tang', 'DANCE_C_7', 'audio.mp3');
export const debianTrack = '/usr/share/games/etr/music/race1-jt.ogg';

// Mono float WAV written by `groovenet decode` (or tests/support/wav.mjs) -> {sampleRate, samples}.
export function readFloatWav(file) {
  const bytes = readFileSync(file);
  const sampleRate = bytes.readUInt32LE(24);
  let offset = 12;
  while (bytes.toString('ascii', offset, offset + 4) !== 'data') offset += 8 + bytes.readUInt32LE(offset + 4);
  const count = bytes.readUInt32LE(offset + 4) / 4;
  const samples = new Float32Array(count);
  for (let i = 0; i < count; ++i) samples[i] = bytes.readFloatLE(offset + 8 + 4 * i);
  return { sampleRate, samples };
}

// Decodes [start, start + seconds) of an audio file into dir; null if the file or CLI is missing.
export function decodeExcerpt(file, dir, start, seconds) {
  if (!existsSync(file) || !existsSync(nativeCli)) return null;
  const out = path.join(dir, `${path.basename(path.dirname(file))}-${path.basename(file)}-${start}.wav`);
  execFileSync(nativeCli, ['decode', file, '-o', out, '--start', String(start), '--seconds', String(seconds)]);
  return readFloatWav(out);
}
