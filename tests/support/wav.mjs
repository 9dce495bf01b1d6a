// Writes mono 32-bit float WAV files, so that node tests can hand the native CLI the very samples
// they feed the WASM module.
import { writeFileSync } from 'node:fs';

export function writeFloatWav(path, samples, sampleRate) {
  const dataBytes = samples.length * 4;
  const buffer = Buffer.alloc(44 + dataBytes);
  buffer.write('RIFF', 0, 'ascii');
  buffer.writeUInt32LE(36 + dataBytes, 4);
  buffer.write('WAVE', 8, 'ascii');
  buffer.write('fmt ', 12, 'ascii');
  buffer.writeUInt32LE(16, 16);          // fmt chunk size
  buffer.writeUInt16LE(3, 20);           // WAVE_FORMAT_IEEE_FLOAT
  buffer.writeUInt16LE(1, 22);           // mono
  buffer.writeUInt32LE(sampleRate, 24);
  buffer.writeUInt32LE(sampleRate * 4, 28);
  buffer.writeUInt16LE(4, 32);           // block align
  buffer.writeUInt16LE(32, 34);          // bits per sample
  buffer.write('data', 36, 'ascii');
  buffer.writeUInt32LE(dataBytes, 40);
  Buffer.from(samples.buffer, samples.byteOffset, dataBytes).copy(buffer, 44);
  writeFileSync(path, buffer);
}

// A test signal whose RMS changes over time: a 220 Hz tone under a slow amplitude envelope.
export function envelopedTone(seconds, sampleRate) {
  const samples = new Float32Array(Math.round(seconds * sampleRate));
  for (let i = 0; i < samples.length; ++i) {
    const t = i / sampleRate;
    samples[i] = (0.1 + 0.4 * (0.5 + 0.5 * Math.sin(2 * Math.PI * 1.5 * t))) * Math.sin(2 * Math.PI * 220 * t);
  }
  return samples;
}
