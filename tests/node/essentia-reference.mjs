// The same descriptor frames computed by essentia.js 0.1.3 (npm, AGPL: a test-time reference,
// never shipped), one Essentia algorithm per descriptor, with the parameters the core uses
// (core/audio/frame_analyzer.cpp, docs/audio-descriptors.md). Frames are cut as the core cuts
// them: frame k centred on sample k * hop, zeros outside the signal. Raw frames (no low-pass).
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { projectRoot } from './wasm-module.mjs';

const essentiaPath = path.join(projectRoot, 'node_modules', 'essentia.js');

export function loadEssentia() {
  if (!existsSync(essentiaPath)) return null;
  const require = createRequire(import.meta.url);
  const { Essentia, EssentiaWASM } = require(essentiaPath);
  return new Essentia(EssentiaWASM);
}

const DISSONANCE_PEAK_FLOOR = 0.0316227766; // -30 dB below the spectrum maximum, as the core

// The core's FFT size rule (DescriptorConfig::fft_size): a multiple of 4, factors 2, 3 and 5.
function isFastSize(n) {
  if (n % 4 !== 0) return false;
  for (const p of [2, 3, 5]) while (n % p === 0) n /= p;
  return n === 1;
}

export function essentiaFrames(essentia, samples, sampleRate, { fps = 60, windowSeconds = 0.0667 } = {}) {
  const window = Math.round(windowSeconds * sampleRate);
  const hop = Math.round(sampleRate / fps);
  let fft = 4;
  while (!isFastSize(fft) || fft < window) fft += 4;
  const bins = fft / 2 + 1;
  const nyquist = sampleRate / 2;
  const count = Math.floor(samples.length / hop) + 1;
  const out = new Float32Array(count * 61);
  const frame = new Float32Array(window);
  let previous = new Float32Array(bins);
  // The core reports band energies as mean squares: Essentia's sums of |X_k|^2 times
  // 2 / (N sum w^2) for Essentia's normalised Hann window w (docs/audio-descriptors.md).
  let area = 0, squares = 0;
  const hann = Array.from({ length: window }, (_, i) => 0.5 - 0.5 * Math.cos((2 * Math.PI * i) / (window - 1)));
  for (const h of hann) area += h;
  for (const h of hann) squares += (2 * h / area) ** 2;
  const powerScale = 2 / (fft * squares);
  // Bark bands: the core counts edge bins fractionally instead of rounding the edges as
  // Essentia's BarkBands does (docs/audio-descriptors.md), so they are formed here from
  // Essentia's spectrum the same way (Essentia's Crest then takes them, as in its extractor).
  const edges = [0, 50, 100, 150, 200, 300, 400, 510, 630, 770, 920, 1080, 1270, 1480, 1720, 2000, 2320, 2700, 3150, 3700, 4400, 5300, 6400, 7700, 9500, 12000, 15500, 20500, 27000];
  const binHz = nyquist / (bins - 1);
  const barkBand = (spectrum, b) => {
    const lo = edges[b] / binHz, hi = Math.min(edges[b + 1] / binHz, bins - 1 + 0.5);
    let energy = 0;
    for (let k = Math.min(Math.floor(lo + 0.5), bins); k < bins && k - 0.5 < hi; ++k) {
      const share = Math.max(0, Math.min(1, Math.min(hi, k + 0.5) - Math.max(lo, k - 0.5)));
      energy += spectrum[k] * spectrum[k] * share;
    }
    return energy * powerScale;
  };
  const vec = (a) => essentia.arrayToVector(a);
  const arr = (v) => essentia.vectorToArray(v);
  for (let k = 0; k < count; ++k) {
    const start = k * hop - Math.floor(window / 2);
    for (let i = 0; i < window; ++i) {
      const j = start + i;
      frame[i] = j >= 0 && j < samples.length ? samples[j] : 0;
    }
    const f = out.subarray(k * 61, (k + 1) * 61);
    const frameVector = vec(frame);
    f[0] = essentia.RMS(frameVector).rms;
    const windowed = essentia.Windowing(frameVector, true, window, 'hann', fft - window, true).frame;
    const spectrumVector = essentia.Spectrum(windowed, fft).spectrum;
    const spectrum = arr(spectrumVector);
    for (let b = 0; b < 27; ++b) f[1 + b] = barkBand(spectrum, b);
    [[20, 150], [150, 800], [800, 4000], [4000, 20000]].forEach(([lo, hi], b) => {
      f[28 + b] = lo < nyquist ? powerScale * essentia.EnergyBand(spectrumVector, sampleRate, lo, Math.min(hi, nyquist)).energyBand : 0;
    });
    f[32] = essentia.Centroid(spectrumVector, nyquist).centroid;
    const shape = essentia.DistributionShape(essentia.CentralMoments(spectrumVector, 'pdf', nyquist).centralMoments);
    f[33] = shape.spread;
    f[34] = shape.skewness;
    f[35] = shape.kurtosis;
    f[36] = essentia.RollOff(spectrumVector, 0.85, sampleRate).rollOff;
    f[37] = essentia.Crest(vec(f.subarray(1, 28))).crest; // as Essentia's LowLevelSpectralExtractor: of the Bark bands
    // essentia.js builds a fresh Flux per call (no memory): the L2 difference with the previous
    // spectrum is computed here, as Essentia's Flux defines it.
    let flux = 0;
    for (let i = 0; i < bins; ++i) flux += (spectrum[i] - previous[i]) ** 2;
    f[38] = Math.sqrt(flux * powerScale);
    previous = spectrum;
    f[39] = essentia.SpectralComplexity(spectrumVector, 0.005, sampleRate).spectralComplexity;
    const mfcc = essentia.MFCC(spectrumVector, 2, Math.min(11000, 0.95 * nyquist), bins, 0, 'dbamp', 0, 'unit_sum', 40, 13, sampleRate);
    f.set(arr(mfcc.mfcc), 40);
    const pitch = essentia.PitchYinFFT(spectrumVector, fft, true, Math.min(22050, nyquist), 20, sampleRate, 1);
    f[56] = pitch.pitch;
    f[58] = pitch.pitchConfidence;
    f[57] = essentia.PitchSalience(spectrumVector, Math.min(5000, 0.95 * nyquist), 100, sampleRate).pitchSalience;
    const peaks = essentia.SpectralPeaks(spectrumVector, 0, 5000, 100, 20, 'frequency', sampleRate);
    if (pitch.pitch > 0 && peaks.frequencies.size() > 0) {
      const harmonics = essentia.HarmonicPeaks(peaks.frequencies, peaks.magnitudes, pitch.pitch, 20, 0.2);
      try {
        f.set(arr(essentia.Tristimulus(harmonics.harmonicFrequencies, harmonics.harmonicMagnitudes).tristimulus), 53);
      } catch {
        f[53] = f[54] = f[55] = NaN; // Essentia refuses unordered harmonic frequencies
      }
      f[59] = essentia.Inharmonicity(harmonics.harmonicFrequencies, harmonics.harmonicMagnitudes).inharmonicity;
    }
    let peak = 0;
    for (const v of spectrum) peak = Math.max(peak, v);
    const strong = essentia.SpectralPeaks(spectrumVector, DISSONANCE_PEAK_FLOOR * peak, 5000, 100, 20, 'frequency', sampleRate);
    f[60] = essentia.Dissonance(strong.frequencies, strong.magnitudes).dissonance;
  }
  return out;
}

function pearson(a, b) {
  const n = a.length;
  let ma = 0, mb = 0;
  for (let i = 0; i < n; ++i) { ma += a[i]; mb += b[i]; }
  ma /= n; mb /= n;
  let sab = 0, saa = 0, sbb = 0;
  for (let i = 0; i < n; ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) ** 2;
    sbb += (b[i] - mb) ** 2;
  }
  if (saa === 0 && sbb === 0) return 1; // both constant
  return sab / Math.sqrt(saa * sbb);
}

// Per descriptor: Pearson r over frames, and the median over frames of |ours - ref| / |ref|,
// skipping frames where either side is not finite (Essentia's refusals) or the reference is 0.
export function compareFrames(ours, reference, names) {
  const dimension = names.length;
  const frames = ours.length / dimension;
  return names.map((name, d) => {
    const a = [], b = [], relative = [];
    for (let k = 0; k < frames; ++k) {
      const x = ours[k * dimension + d], y = reference[k * dimension + d];
      if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
      a.push(x);
      b.push(y);
      if (y !== 0) relative.push(Math.abs(x - y) / Math.abs(y));
      else relative.push(x === 0 ? 0 : 1);
    }
    relative.sort((p, q) => p - q);
    return { name, r: pearson(a, b), medianRelativeError: relative.length ? relative[Math.floor(relative.length / 2)] : NaN, frames: a.length };
  });
}
