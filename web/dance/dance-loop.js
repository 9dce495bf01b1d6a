// The dancer loop on the main thread: each descriptor frame from the worklet steps the model's
// Performer (WASM) once; the avatar is drawn at display rate, interpolating between the two
// newest model frames. Keeps the HUD's figures: ms per model step and the audio/motion sync.
// A label-mode model ("patterns") is fed the chosen label at each frame instead of the
// descriptors: the music then only sets the pace of the frames.
export class DanceLoop {
  constructor(grooveNet, modelBytes, { gibbs, seed = 1 } = {}) {
    this.grooveNet = grooveNet;
    this.bytes = modelBytes;
    this.seed = seed;
    this.performer = new grooveNet.Performer(modelBytes, gibbs ?? 30, seed);
    const skeleton = JSON.parse(this.performer.skeletonJson());
    this.skeleton = {
      names: skeleton.joints.map((j) => j.name),
      parents: skeleton.joints.map((j) => j.parent),
    };
    this.labels = this.performer.labelCount > 0 ? JSON.parse(this.performer.labelNamesJson()) : [];
    // The dance styles the model hears in the music (none for a model without a classifier).
    this.styles = JSON.parse(this.performer.styleNamesJson());
    this.label = 0;
    this.fed = this.labels.map(() => 0);  // frames generated per label (label mode)
    const joints = this.performer.jointCount;
    this.previous = new Float32Array(3 * joints);
    this.next = new Float32Array(3 * joints);
    this.blended = new Float32Array(3 * joints);
    this.nextArrival = 0;
    this.stepTimes = [];
    this.syncErrors = [];
    this.frames = 0;
    // The rest of the model's seed: one step from neutral input, then back to the start.
    this.restPose = new Float32Array(this.stepOnce(null));
    this.performer.reset();
    this.fed.fill(0);
    this.skeleton.positions = this.restPose;
    this.previous.set(this.restPose);
    this.next.set(this.restPose);
  }

  get fps() { return this.performer.fps; }
  get gibbs() { return this.performer.gibbs; }
  get analysis() {
    const { fps, windowSeconds, lowpassHz } = this.performer;
    return { fps, windowSeconds, lowpassHz };
  }

  get labelMode() { return this.labels.length > 0; }

  // Label mode: the pattern the next frames are generated for.
  setLabel(label) {
    if (!this.labelMode) throw new Error('this model has no pattern labels');
    if (!(label >= 0 && label < this.labels.length)) throw new Error(`pattern ${label} is not one of the model's ${this.labels.length}`);
    this.label = label;
  }

  stepOnce(values) {
    if (this.labelMode) {
      this.performer.stepLabel(this.label);
      this.fed[this.label] += 1;
      return this.performer.positionsView();
    }
    const input = this.performer.inputView();
    if (values) input.set(values); else input.fill(0);
    this.performer.step();
    return this.performer.positionsView();
  }

  // One descriptor frame (Float32Array) that the worklet posted; `lateBy` is how late it arrived
  // relative to when its audio is heard (seconds, positive = dance behind the music).
  onDescriptorFrame(values, now, lateBy) {
    const started = performance.now();
    const positions = this.stepOnce(values);
    this.stepTimes.push(performance.now() - started);
    if (this.stepTimes.length > 120) this.stepTimes.shift();
    this.previous.set(this.blendAt(now));
    this.next.set(positions);
    this.nextArrival = now;
    this.frames += 1;
    if (this.frames === 1) this.firstFrameAt = performance.now();
    this.syncErrors.push(lateBy);
    if (this.syncErrors.length > 120) this.syncErrors.shift();
  }

  // Joint positions to draw at time `now` (seconds, the page clock).
  blendAt(now) {
    const alpha = Math.min(1, Math.max(0, (now - this.nextArrival) * this.performer.fps));
    for (let i = 0; i < this.blended.length; ++i) this.blended[i] = this.previous[i] + alpha * (this.next[i] - this.previous[i]);
    return this.blended;
  }

  reset() {
    this.performer.reset();
    this.previous.set(this.restPose);
    this.next.set(this.restPose);
    this.frames = 0;
    this.syncErrors.length = 0;
    this.firstFrameAt = null;
  }

  // The styles heard so far: a view of one probability per style, valid until the next step.
  styleProbabilities() { return this.performer.styleProbabilitiesView(); }
  get styleEvidence() { return this.performer.styleEvidence; }

  medianStepMs() { return median(this.stepTimes); }
  medianSyncMs() { return 1000 * median(this.syncErrors); }
  bvh() { return this.performer.bvh(); }

  dispose() { this.performer?.delete(); this.performer = null; }
}

function median(values) {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}
