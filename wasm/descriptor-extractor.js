// Idiomatic JavaScript over the embind DescriptorExtractor, for the AudioWorklet, the page and the
// node tests. Samples go into the C++-owned input buffer through a typed-array view, re-created
// only when WASM memory has grown (a grown memory detaches the old buffer), so a block costs no
// allocation in steady state.

export class DescriptorViews {
  constructor(extractor) {
    this.extractor = extractor;
    this.dimension = extractor.dimension;
    this.input = extractor.inputView();
    this.output = extractor.outputView();
  }

  refresh() {
    if (this.input.byteLength === 0 || this.output.byteLength === 0) {
      this.input = this.extractor.inputView();
      this.output = this.extractor.outputView();
    }
  }

  // Copies samples[offset, offset + n) in and pushes them; returns the number of frames
  // completed, which are this.output[0 .. returned * dimension).
  push(samples, offset, n) {
    this.refresh();
    this.input.set(samples.subarray(offset, offset + n));
    const produced = this.extractor.push(n);
    this.refresh();
    return produced;
  }

  // Ends the stream; returns the number of remaining frames, in this.output.
  finish() {
    const produced = this.extractor.finish();
    this.refresh();
    return produced;
  }
}

// Streams a whole signal through the extractor in blocks of blockSize (128 in the worklet),
// finishes it, and returns every frame as one Float32Array (frames × dimension).
export function extractBlocks(extractor, samples, blockSize) {
  const views = new DescriptorViews(extractor);
  const dimension = views.dimension;
  const frames = new Float32Array((Math.floor(samples.length / extractor.hop) + 1) * dimension);
  let filled = 0;
  const take = (produced) => {
    frames.set(views.output.subarray(0, produced * dimension), filled);
    filled += produced * dimension;
  };
  for (let offset = 0; offset < samples.length; offset += blockSize) {
    take(views.push(samples, offset, Math.min(blockSize, samples.length - offset)));
  }
  take(views.finish());
  if (filled !== frames.length) throw new Error(`extractBlocks: expected ${frames.length / dimension} frames, got ${filled / dimension}`);
  return frames;
}
