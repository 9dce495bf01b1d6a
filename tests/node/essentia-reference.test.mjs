// Tier 3: every descriptor, frame by frame, against essentia.js (npm devDependency, a test-time
// reference only) on real music: a Tang ballroom song and a free Debian track. Issue 4 asks for
// Pearson r >= 0.99 and a median relative error <= 2% where the definitions are the same; the
// definitions are the same for all 61 (docs/audio-descriptors.md), so all 61 are held to it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { loadGrooveNet, using } from './wasm-module.mjs';
import { compareFrames, essentiaFrames, loadEssentia } from './essentia-reference.mjs';
import { debianTrack, decodeExcerpt, tangSong } from './audio-files.mjs';
import { extractBlocks } from '../../wasm/descriptor-extractor.js';

const grooveNet = await loadGrooveNet();
const essentia = loadEssentia();

for (const [label, file, start] of [['Tang DANCE_C_7', tangSong, 40], ['Debian race1-jt.ogg', debianTrack, 20]]) {
  test(`descriptors match essentia.js on ${label} (5 s excerpt)`, (t) => {
    if (!essentia) return t.skip('essentia.js is not installed (npm install): comparison skipped');
    const dir = mkdtempSync(path.join(tmpdir(), 'groovenet-essentia-'));
    try {
      const audio = decodeExcerpt(file, dir, start, 5);
      if (!audio) return t.skip(`${file} or the native CLI is absent: comparison skipped`);
      const config = { ...grooveNet.defaultDescriptorConfig(), sampleRate: audio.sampleRate, lowpassHz: 0 };
      const ours = using(new grooveNet.DescriptorExtractor(config, 128), (e) => extractBlocks(e, audio.samples, 128));
      const reference = essentiaFrames(essentia, audio.samples, audio.sampleRate);
      const rows = compareFrames(ours, reference, grooveNet.descriptorNames());
      assert.equal(rows.length, 61);
      for (const row of rows) {
        assert.ok(row.frames >= 290, `${row.name}: only ${row.frames} comparable frames`);
        assert.ok(row.r >= 0.99, `${row.name}: Pearson r ${row.r}`);
        assert.ok(row.medianRelativeError <= 0.02, `${row.name}: median relative error ${row.medianRelativeError}`);
      }
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
}
