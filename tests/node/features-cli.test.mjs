// Tier 3 (native side): `groovenet features` on good and bad input. Bad input gives a clear
// error naming the file and exits 1, never a crash or a half-written output; odd but valid input
// (8 channels, 8 kHz, 192 kHz, silence) gives finite frames.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { nativeCli } from './wasm-module.mjs';
import { readDescriptorFile } from './descriptor-module-loader.mjs';

// Interleaved 32-bit float WAV with any number of channels.
function floatWav(channels, sampleRate) {
  const frames = channels[0].length;
  const data = Buffer.alloc(frames * channels.length * 4);
  for (let i = 0; i < frames; ++i) {
    for (let c = 0; c < channels.length; ++c) data.writeFloatLE(channels[c][i], 4 * (i * channels.length + c));
  }
  const header = Buffer.alloc(44);
  header.write('RIFF', 0, 'ascii');
  header.writeUInt32LE(36 + data.length, 4);
  header.write('WAVEfmt ', 8, 'ascii');
  header.writeUInt32LE(16, 16);
  header.writeUInt16LE(3, 20);
  header.writeUInt16LE(channels.length, 22);
  header.writeUInt32LE(sampleRate, 24);
  header.writeUInt32LE(sampleRate * 4 * channels.length, 28);
  header.writeUInt16LE(4 * channels.length, 32);
  header.writeUInt16LE(32, 34);
  header.write('data', 36, 'ascii');
  header.writeUInt32LE(data.length, 40);
  return Buffer.concat([header, data]);
}

function tone(hz, seconds, sampleRate, amplitude = 0.4) {
  const x = new Float32Array(Math.round(seconds * sampleRate));
  for (let i = 0; i < x.length; ++i) x[i] = amplitude * Math.sin((2 * Math.PI * hz * i) / sampleRate);
  return x;
}

function features(dir, input, output = path.join(dir, 'out.f32')) {
  const run = spawnSync(nativeCli, ['features', input, '-o', output, '--quiet'], { encoding: 'utf8' });
  return { ...run, output };
}

function withDir(fn) {
  const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-features-'));
  try {
    return fn(dir);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

function assertFiniteFrames(file, expectedFrames) {
  const { header, frames } = readDescriptorFile(readFileSync(file));
  assert.equal(header.frames, expectedFrames);
  assert.equal(frames.length, expectedFrames * 61);
  for (let i = 0; i < frames.length; ++i) assert.ok(Number.isFinite(frames[i]), `value ${i} (${header.names[i % 61]}) is ${frames[i]}`);
  return { header, frames };
}

for (const [label, bytes, message] of [
  ['an empty file', Buffer.alloc(0), /cannot read audio/],
  ['a text file', Buffer.from('this is not audio at all\n'.repeat(20)), /cannot read audio/],
  ['a corrupt header', Buffer.concat([Buffer.from('RIFF\x10\x00\x00\x00WAVEfmt '), Buffer.alloc(64, 0xff)]), /cannot read audio|invalid audio header/],
]) {
  test(`${label} is refused with a message naming the file, and no output is left`, () => withDir((dir) => {
    const input = path.join(dir, 'bad.wav');
    writeFileSync(input, bytes);
    const run = features(dir, input);
    assert.equal(run.status, 1, run.stderr);
    assert.match(run.stderr, new RegExp(`^groovenet: ${input.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}: `));
    assert.match(run.stderr, message);
    assert.deepEqual(readdirSync(dir), ['bad.wav']);
  }));
}

test('a truncated file gives the frames of the samples that are there', () => withDir((dir) => {
  const whole = floatWav([tone(440, 1, 48000)], 48000);
  const input = path.join(dir, 'truncated.wav');
  writeFileSync(input, whole.subarray(0, 44 + 4 * 24000)); // header promises 48000 samples, 24000 present
  const run = features(dir, input);
  assert.equal(run.status, 0, run.stderr);
  assertFiniteFrames(run.output, Math.floor(24000 / 800) + 1);
}));

test('8 channels are mixed to mono: the frames equal those of the mono mix', () => withDir((dir) => {
  const channels = Array.from({ length: 8 }, (_, c) => tone(220 * (c + 1), 1, 48000, 0.1));
  const mix = new Float32Array(48000);
  for (let i = 0; i < mix.length; ++i) {
    let sum = 0;
    for (const channel of channels) sum += channel[i];
    mix[i] = sum / 8;
  }
  writeFileSync(path.join(dir, 'eight.wav'), floatWav(channels, 48000));
  writeFileSync(path.join(dir, 'mono.wav'), floatWav([mix], 48000));
  const eight = features(dir, path.join(dir, 'eight.wav'), path.join(dir, 'eight.f32'));
  const mono = features(dir, path.join(dir, 'mono.wav'), path.join(dir, 'mono.f32'));
  assert.equal(eight.status, 0, eight.stderr);
  assert.equal(mono.status, 0, mono.stderr);
  const a = assertFiniteFrames(eight.output, 61);
  const b = assertFiniteFrames(mono.output, 61);
  assert.equal(a.header.source_channels, 8);
  for (let i = 0; i < a.frames.length; ++i) assert.ok(Math.abs(a.frames[i] - b.frames[i]) <= 1e-5 * Math.max(1, Math.abs(b.frames[i])), `value ${i}`);
}));

for (const rate of [8000, 192000]) {
  test(`${rate} Hz input gives finite frames at 60 fps, pitch of a 440 Hz tone included`, () => withDir((dir) => {
    const input = path.join(dir, 'tone.wav');
    writeFileSync(input, floatWav([tone(440, 1, rate)], rate));
    const run = features(dir, input);
    assert.equal(run.status, 0, run.stderr);
    const hop = Math.round(rate / 60);
    const { header, frames } = assertFiniteFrames(run.output, Math.floor(rate / hop) + 1);
    assert.equal(header.sample_rate, rate);
    const pitch = frames[30 * 61 + header.names.indexOf('pitch')];
    assert.ok(Math.abs(pitch - 440) < 3, `pitch ${pitch}`);
  }));
}

test('silence gives finite frames: zero RMS and pitch, no NaN', () => withDir((dir) => {
  const input = path.join(dir, 'silence.wav');
  writeFileSync(input, floatWav([new Float32Array(44100)], 44100));
  const run = features(dir, input);
  assert.equal(run.status, 0, run.stderr);
  const { header, frames } = assertFiniteFrames(run.output, Math.floor(44100 / 735) + 1);
  assert.equal(frames[20 * 61 + header.names.indexOf('rms')], 0);
  assert.equal(frames[20 * 61 + header.names.indexOf('pitch')], 0);
}));

test('CSV output has a time column and the 61 named columns', () => withDir((dir) => {
  const input = path.join(dir, 'tone.wav');
  writeFileSync(input, floatWav([tone(440, 0.5, 44100)], 44100));
  const run = features(dir, input, path.join(dir, 'out.csv'));
  assert.equal(run.status, 0, run.stderr);
  const lines = readFileSync(run.output, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  assert.equal(header.length, 62);
  assert.equal(header[0], 'time_s');
  assert.equal(header[1], 'rms');
  assert.equal(lines.length, 1 + Math.floor(22050 / 735) + 1);
  assert.equal(lines[31].split(',')[0], '0.500000'); // frame 30 is centred on 0.5 s
}));

test('an unknown output type or an unwritable output is refused by message', () => withDir((dir) => {
  const input = path.join(dir, 'tone.wav');
  writeFileSync(input, floatWav([tone(440, 0.5, 44100)], 44100));
  const wrongType = features(dir, input, path.join(dir, 'out.txt'));
  assert.equal(wrongType.status, 1);
  assert.match(wrongType.stderr, /out\.txt: output must end in \.csv or \.f32/);
  const nowhere = features(dir, input, path.join(dir, 'missing', 'out.f32'));
  assert.equal(nowhere.status, 1);
  assert.match(nowhere.stderr, /missing\/out\.f32: cannot open for writing/);
  assert.ok(!existsSync(path.join(dir, 'missing')));
}));

test('--plot x.png writes a PNG of the chart (1200 wide, 120 rows a panel), other types are refused', () => withDir((dir) => {
  const input = path.join(dir, 'tone.wav');
  writeFileSync(input, floatWav([tone(440, 0.5, 44100)], 44100));
  const png = path.join(dir, 'plot.png');
  const run = spawnSync(nativeCli, ['features', input, '-o', path.join(dir, 'out.f32'), '--quiet', '--plot', png,
    '--plot-descriptors', 'rms,pitch'], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  const bytes = readFileSync(png);
  assert.deepEqual([...bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  assert.equal(bytes.toString('ascii', 12, 16), 'IHDR');
  assert.equal(bytes.readUInt32BE(16), 1200);
  assert.equal(bytes.readUInt32BE(20), 2 * 120 + 30);
  const jpeg = spawnSync(nativeCli, ['features', input, '-o', path.join(dir, 'out2.f32'), '--quiet', '--plot',
    path.join(dir, 'plot.jpg')], { encoding: 'utf8' });
  assert.equal(jpeg.status, 1);
  assert.match(jpeg.stderr, /plot\.jpg: --plot writes SVG or PNG/);
}));
