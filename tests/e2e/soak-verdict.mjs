// The page soak's verdict from its samples: pure functions, so that the criteria can be tested
// without a browser (tests/node/soak-verdict.test.mjs). A sample is what soak-page.mjs measures
// every few seconds: t (s since the first song started), heapMb (JS heap after a forced GC),
// wasmMb (the page module's WASM memory), rssMb (all Chromium processes), fps, stepMs, and the watch's
// window (maxFrameGap, maxDrawGap, maxStill, maxRoot, minHeight, maxHeight, meanSpeed, audioRate)
// and totals (totalFrames, playingSeconds and audioSeconds: the time played by the wall clock and
// by the audio clock, nonFinite).

export const DEFAULT_LIMITS = {
  // Memory is compared after a warm-up (caches, JIT, the first decodes): the median over the window
  // starting at a third of the run against the median over the run's last window, each a tenth of
  // the run. For 30 minutes: minutes 10-13 against 27-30, i.e. growth over the last 20 minutes.
  heapSlackMb: 2, heapSlackShare: 0.1,
  wasmSlackMb: 1,                                   // WASM memory only grows, by whole pages
  rssSlackMb: 50, rssSlackShare: 0.1,
  maxFrameGapSeconds: 2, maxDrawGapSeconds: 2, maxStillSeconds: 2,
  // The floor is a 20 m grid centred on the origin (web/scene/stage.js): within 10 m the dancer
  // stays on it. The follow camera keeps the root framed wherever it goes.
  rootBoundM: 10, minHeightM: -0.5, maxHeightM: 3,
  // Danced frames / (seconds played by the audio clock × model fps). By the audio clock: on a
  // starved machine the audio itself runs slow, and the dance rightly follows it.
  minFrameShare: 0.95,
};

const middle = (values) => {
  const sorted = values.filter((v) => v !== null && Number.isFinite(v)).sort((a, b) => a - b);
  return sorted.length === 0 ? null : sorted[Math.floor(sorted.length / 2)];
};

// Median of `key` over the samples with from <= t <= to; the sample nearest the window's middle
// when none falls in it (a short run has few samples).
export function windowMedian(samples, key, from, to) {
  const inside = samples.filter((s) => s.t >= from && s.t <= to);
  if (inside.length > 0) return middle(inside.map((s) => s[key]));
  if (samples.length === 0) return null;
  const mid = (from + to) / 2;
  return samples.reduce((best, s) => (Math.abs(s.t - mid) < Math.abs(best.t - mid) ? s : best))[key];
}

export function memoryWindows(durationSeconds) {
  const width = durationSeconds / 10;
  return { early: [durationSeconds / 3, durationSeconds / 3 + width], late: [durationSeconds - width, durationSeconds] };
}

const fixed = (v, digits = 1) => (v === null || v === undefined ? '—' : v.toFixed(digits));

// { checks: [{ name, ok, detail }], ok, figures } for the samples of a run of durationSeconds at
// a model of modelFps; errors: what the page logged or the harness could not do (each fails).
export function soakVerdict(samples, { durationSeconds, modelFps, errors = [], limits = {} }) {
  const L = { ...DEFAULT_LIMITS, ...limits };
  const checks = [];
  const add = (name, ok, detail) => checks.push({ name, ok, detail });
  const addErrors = () => add('no page errors', errors.length === 0, errors.length === 0 ? 'none' : errors.slice(0, 5).join('; ') + (errors.length > 5 ? ` (and ${errors.length - 5} more)` : ''));
  if (samples.length === 0) {
    add('samples', false, 'no sample was taken');
    addErrors();
    return { checks, ok: false, figures: {} };
  }
  const { early, late } = memoryWindows(durationSeconds);
  const at = (key, [from, to]) => windowMedian(samples, key, from, to);
  const first = samples[0], last = samples[samples.length - 1];
  const max = (key) => Math.max(...samples.map((s) => s[key] ?? 0));
  const figures = {
    heap: { first: first.heapMb, last: last.heapMb, early: at('heapMb', early), late: at('heapMb', late) },
    wasm: { first: first.wasmMb, last: last.wasmMb, early: at('wasmMb', early), late: at('wasmMb', late) },
    rss: { first: first.rssMb, last: last.rssMb, max: max('rssMb'), early: at('rssMb', early), late: at('rssMb', late) },
    fps: { median: middle(samples.map((s) => s.fps)), min: Math.min(...samples.map((s) => s.fps)), early: at('fps', early), late: at('fps', late) },
    stepMs: { median: middle(samples.map((s) => s.stepMs)), max: max('stepMs'), early: at('stepMs', early), late: at('stepMs', late) },
    frames: last.totalFrames, playingSeconds: last.playingSeconds, audioSeconds: last.audioSeconds, nonFinite: last.nonFinite,
    audioRate: { overall: last.playingSeconds > 0 ? last.audioSeconds / last.playingSeconds : null, min: Math.min(...samples.map((s) => s.audioRate ?? Infinity)) },
    maxFrameGap: max('maxFrameGap'), maxDrawGap: max('maxDrawGap'), maxStill: max('maxStill'),
    maxRoot: max('maxRoot'),
    minHeight: Math.min(...samples.map((s) => s.minHeight ?? Infinity)),
    maxHeight: Math.max(...samples.map((s) => s.maxHeight ?? -Infinity)),
    meanSpeed: middle(samples.map((s) => s.meanSpeed)),
  };

  const grew = (name, { early: e, late: l }, slackMb, share = 0) => {
    const allowed = e + Math.max(slackMb, share * e);
    add(name, l !== null && e !== null && l <= allowed,
      `median ${fixed(e, 2)} MB at ${fixed(early[0] / 60)}-${fixed(early[1] / 60)} min, ${fixed(l, 2)} MB at ${fixed(late[0] / 60)}-${fixed(late[1] / 60)} min (${l >= e ? '+' : ''}${fixed(l - e, 2)}; allowed up to ${fixed(allowed, 2)})`);
  };
  grew('JS heap flat', figures.heap, L.heapSlackMb, L.heapSlackShare);
  grew('WASM memory flat', figures.wasm, L.wasmSlackMb);
  grew('Chromium RSS flat', figures.rss, L.rssSlackMb, L.rssSlackShare);
  add('no NaN', figures.nonFinite === 0, `${figures.nonFinite} drawn poses with a non-finite value`);
  add('no freeze: model frames', figures.maxFrameGap <= L.maxFrameGapSeconds,
    `longest wait for a model frame while playing ${fixed(figures.maxFrameGap, 2)} s (limit ${L.maxFrameGapSeconds})`);
  add('no freeze: drawing', figures.maxDrawGap <= L.maxDrawGapSeconds,
    `longest gap between drawn frames while playing ${fixed(figures.maxDrawGap, 2)} s (limit ${L.maxDrawGapSeconds})`);
  add('no freeze: motion', figures.maxStill <= L.maxStillSeconds,
    `longest span under the stillness speed while playing ${fixed(figures.maxStill, 2)} s (limit ${L.maxStillSeconds}); median mean joint speed ${fixed(figures.meanSpeed, 3)} m/s`);
  const expected = figures.audioSeconds * modelFps;
  add('frames keep up with the music', expected > 0 && figures.frames >= L.minFrameShare * expected,
    `${figures.frames} frames danced in ${fixed(figures.audioSeconds)} s of music by the audio clock at ${modelFps} fps (${fixed(100 * figures.frames / Math.max(expected, 1))}% of ${Math.round(expected)}; at least ${100 * L.minFrameShare}%); the audio clock ran at ${fixed(100 * (figures.audioRate.overall ?? 0))}% of the wall clock's rate (${fixed(figures.playingSeconds)} s)`);
  add('root within bounds', figures.maxRoot <= L.rootBoundM && figures.minHeight >= L.minHeightM && figures.maxHeight <= L.maxHeightM,
    `root at most ${fixed(figures.maxRoot, 2)} m from the origin (bound ${L.rootBoundM}), height ${fixed(figures.minHeight, 2)}..${fixed(figures.maxHeight, 2)} m (bound ${L.minHeightM}..${L.maxHeightM})`);
  addErrors();
  return { checks, ok: checks.every((c) => c.ok), figures };
}
