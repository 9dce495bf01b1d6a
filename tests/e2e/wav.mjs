// 16-bit PCM WAV files the e2e tests make on the fly: silence, short clips, generated "songs"
// (a beat, a bass line and a melody, different per seed) and very long files, written in chunks
// so that an hour of audio never sits in memory as one string of samples.
import { closeSync, openSync, writeSync } from 'node:fs';

function header(frames, rate, channels) {
  const bytes = frames * channels * 2;
  const h = Buffer.alloc(44);
  h.write('RIFF', 0); h.writeUInt32LE(36 + bytes, 4); h.write('WAVE', 8);
  h.write('fmt ', 12); h.writeUInt32LE(16, 16); h.writeUInt16LE(1, 20); h.writeUInt16LE(channels, 22);
  h.writeUInt32LE(rate, 24); h.writeUInt32LE(rate * channels * 2, 28); h.writeUInt16LE(channels * 2, 32); h.writeUInt16LE(16, 34);
  h.write('data', 36); h.writeUInt32LE(bytes, 40);
  return h;
}

// sample(t) in [-1, 1] for time t in seconds; mono.
export function writeWav(file, { seconds, rate = 44100, sample = () => 0 }) {
  const frames = Math.round(seconds * rate);
  const fd = openSync(file, 'w');
  try {
    writeSync(fd, header(frames, rate, 1));
    const chunk = Buffer.alloc(2 * 65536);
    for (let start = 0; start < frames; start += 65536) {
      const n = Math.min(65536, frames - start);
      for (let i = 0; i < n; ++i) chunk.writeInt16LE(Math.max(-32767, Math.min(32767, Math.round(32767 * sample((start + i) / rate)))), 2 * i);
      writeSync(fd, chunk, 0, 2 * n);
    }
  } finally {
    closeSync(fd);
  }
  return file;
}

// A generated song: kick on the beat, a bass note per bar, a melody; tempo and keys by seed.
export function songSample(seed) {
  const bpm = 96 + 9 * (seed % 5);
  const beat = 60 / bpm;
  const root = 55 * 2 ** ((seed * 5 % 12) / 12);
  return (t) => {
    const inBeat = t % beat;
    const kick = Math.exp(-inBeat * 30) * Math.sin(2 * Math.PI * 60 * inBeat);
    const bar = Math.floor(t / (4 * beat));
    const bass = 0.25 * Math.sin(2 * Math.PI * root * (1 + (bar % 3) / 4) * t);
    const step = Math.floor(t / (beat / 2));
    const melody = 0.15 * Math.sin(2 * Math.PI * root * 4 * 2 ** (((step * (seed + 3)) % 7) / 12) * t) * Math.exp(-(t % (beat / 2)) * 6);
    return 0.6 * kick + bass + melody;
  };
}
