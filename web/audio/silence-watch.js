// Tells a silent song from a quiet start while it plays: the song is silent when every
// descriptor frame of its first `seconds` has an RMS below -80 dB (or all of it, if it ends
// sooner). Nothing is decoded ahead, so this is the only look at the samples the page gets.
export const SILENT_RMS = 1e-4;

export class SilenceWatch {
  constructor(fps, seconds = 4) {
    this.frames = 0;
    this.needed = Math.ceil(fps * seconds);
    this.seconds = seconds;
    this.heard = false;
  }

  // One frame's RMS; true once, when the first `seconds` have all been silent.
  push(rms) {
    if (this.heard || this.frames >= this.needed) return false;
    if (rms > SILENT_RMS) this.heard = true;
    this.frames += 1;
    return !this.heard && this.frames === this.needed;
  }

  // At the song's end: whether nothing of it was heard.
  get silentSoFar() { return !this.heard; }
}
