// Idiomatic JavaScript over the embind classes, shared by the page, the AudioWorklet and the node
// tests. Samples go into the C++-owned input buffer through a typed-array view; the view is
// re-created whenever WASM memory has grown (a grown memory detaches the old buffer).

// Keeps a valid view of a meter's input and output buffers without allocating per call.
export class MeterViews {
  constructor(meter) {
    this.meter = meter;
    this.input = meter.inputView();
    this.output = meter.outputView();
  }

  refresh() {
    if (this.input.byteLength === 0 || this.output.byteLength === 0) {
      this.input = this.meter.inputView();
      this.output = this.meter.outputView();
    }
  }

  // Copies samples[offset, offset + n) in and pushes them; returns the number of frames produced,
  // whose values are this.output[0 .. returned).
  push(samples, offset, n) {
    this.refresh();
    this.input.set(samples.subarray(offset, offset + n));
    const produced = this.meter.push(n);
    this.refresh();
    return produced;
  }
}

// Feeds a whole signal in blocks of blockSize (as the AudioWorklet does, 128 at a time) and
// returns every frame value in order.
export function meterBlocks(meter, samples, blockSize) {
  const views = new MeterViews(meter);
  const frames = [];
  for (let offset = 0; offset < samples.length; offset += blockSize) {
    const n = Math.min(blockSize, samples.length - offset);
    const produced = views.push(samples, offset, n);
    for (let k = 0; k < produced; ++k) frames.push(views.output[k]);
  }
  return frames;
}
