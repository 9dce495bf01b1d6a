// The page soak's eye inside the page: a requestAnimationFrame loop of its own that looks at every
// drawn pose, because a harness that polls every few seconds would miss a NaN frame or a short
// freeze. It keeps only counters and maxima (nothing that grows with the run, so it cannot be the
// leak it looks for). Install it with page.evaluate(installSoakWatch, options) and read it with
// page.evaluate(takeSoakWindow): totals since the start, and maxima since the previous take.
// Both functions are sent to the page as source text: they must use nothing from this module.

// stillSpeed: mean joint speed (m/s) under which the dancer counts as still, as in `groovenet soak`.
export function installSoakWatch({ stillSpeed = 0.02 } = {}) {
  const debug = window.grooveNetDebug;
  const freshWindow = () => ({
    maxFrameGap: 0, maxDrawGap: 0, maxStill: 0, nonFinite: 0,
    maxRoot: 0, minHeight: Infinity, maxHeight: -Infinity, speedSum: 0, speedCount: 0,
    playingSeconds: 0, audioSeconds: 0,
  });
  const watch = {
    stillSpeed,
    totalFrames: 0,        // model frames danced, summed over songs (the page counts per song)
    playingSeconds: 0,     // time the page played a file, by the drawn frames' clock
    audioSeconds: 0,       // the same time by the audio clock, which drives the descriptor frames
    nonFinite: 0,          // drawn poses with a NaN or infinite value
    window: freshWindow(),
    freshWindow,
    lastCount: 0,
    frameClock: null,      // since when the page waits for its next model frame, while playing
    lastDraw: null,
    lastAudio: null,
    previousPose: null,
    still: 0,
    root: null,
  };
  window.soakWatch = watch;

  function onDraw(now) {
    const w = watch.window;
    const { playback, source } = debug.state();
    const playing = playback === 'playing' && source === 'file';
    const dt = watch.lastDraw === null ? 0 : (now - watch.lastDraw) / 1000;
    watch.lastDraw = now;
    const count = debug.danceFrames();
    if (count < watch.lastCount) {
      // A new song: the page reset the dance. The wait for its first frame starts now.
      watch.frameClock = null;
      watch.previousPose = null;
      watch.still = 0;
      watch.lastCount = 0;
    }
    if (!playing) {
      // Stopped, decoding or between songs: the dance rests with the music, which is no freeze.
      watch.frameClock = null;
      watch.still = 0;
      watch.lastAudio = null;
    } else {
      const audio = debug.audioTime();
      const audioDt = watch.lastAudio === null ? 0 : audio - watch.lastAudio;
      watch.lastAudio = audio;
      watch.playingSeconds += dt;
      watch.audioSeconds += audioDt;
      w.playingSeconds += dt;
      w.audioSeconds += audioDt;
      w.maxDrawGap = Math.max(w.maxDrawGap, dt);
      if (count > watch.lastCount || watch.frameClock === null) watch.frameClock = now;
      // Measured at every draw, so that frames that stop coming count at once, not when they resume.
      w.maxFrameGap = Math.max(w.maxFrameGap, (now - watch.frameClock) / 1000);
    }
    watch.totalFrames += Math.max(0, count - watch.lastCount);
    watch.lastCount = count;

    const pose = debug.pose();
    if (!pose.every(Number.isFinite)) {
      watch.nonFinite += 1;
      w.nonFinite += 1;
    } else {
      // Joint 0 is the root; y is up.
      const [x, y, z] = pose;
      watch.root = { x, y, z, distance: Math.hypot(x, z) };
      if (count > 0) {
        w.maxRoot = Math.max(w.maxRoot, watch.root.distance);
        w.minHeight = Math.min(w.minHeight, y);
        w.maxHeight = Math.max(w.maxHeight, y);
      }
      if (playing && watch.previousPose && dt > 0) {
        let moved = 0;
        for (let i = 0; i < pose.length; i += 3) moved += Math.hypot(pose[i] - watch.previousPose[i], pose[i + 1] - watch.previousPose[i + 1], pose[i + 2] - watch.previousPose[i + 2]);
        const speed = moved / (pose.length / 3) / dt;
        w.speedSum += speed;
        w.speedCount += 1;
        watch.still = speed < watch.stillSpeed ? watch.still + dt : 0;
        w.maxStill = Math.max(w.maxStill, watch.still);
      }
      watch.previousPose = playing ? pose : null;
    }
    requestAnimationFrame(onDraw);
  }
  requestAnimationFrame(onDraw);
}

// Totals, the current root, and the window's maxima (which it then starts again).
export function takeSoakWindow() {
  const watch = window.soakWatch;
  const w = watch.window;
  watch.window = watch.freshWindow();
  return {
    totalFrames: watch.totalFrames, playingSeconds: watch.playingSeconds, audioSeconds: watch.audioSeconds,
    nonFinite: watch.nonFinite,
    root: watch.root,
    maxFrameGap: w.maxFrameGap, maxDrawGap: w.maxDrawGap, maxStill: w.maxStill, windowNonFinite: w.nonFinite,
    maxRoot: w.maxRoot, minHeight: Number.isFinite(w.minHeight) ? w.minHeight : null, maxHeight: Number.isFinite(w.maxHeight) ? w.maxHeight : null,
    meanSpeed: w.speedCount > 0 ? w.speedSum / w.speedCount : null,
    audioRate: w.playingSeconds > 0 ? w.audioSeconds / w.playingSeconds : null,
  };
}
