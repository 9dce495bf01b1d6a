// AudioWorkletProcessor: computes the model's descriptor frames in WASM as the audio plays and
// posts each frame to the main thread. The WASM module is compiled on the main thread and handed
// over in processorOptions, then instantiated synchronously here. Chrome's
// AudioWorkletGlobalScope has no URL, fetch, TextDecoder or performance: the loader gets a
// locateFile that needs none. process() allocates nothing in WASM and no views in steady state;
// each completed frame is posted as a copy. A {type: 'stop'} message frees the extractor and lets
// process() return false.
import createGrooveNetWorklet from '../wasm/groovenet-worklet.mjs';

class DescriptorProcessor extends AudioWorkletProcessor {
  constructor(options) {
    super();
    const { wasmModule, fps, windowSeconds, lowpassHz } = options.processorOptions;
    this.module = createGrooveNetWorklet({
      locateFile: (file) => file,
      instantiateWasm(imports, receiveInstance) {
        const instance = new WebAssembly.Instance(wasmModule, imports);
        receiveInstance(instance, wasmModule);
        return instance.exports;
      },
    });
    const config = { ...this.module.defaultDescriptorConfig(), sampleRate, fps, windowSeconds, lowpassHz };
    this.extractor = new this.module.DescriptorExtractor(config, 128);
    this.dimension = this.extractor.dimension;
    this.input = this.extractor.inputView();
    this.output = this.extractor.outputView();
    this.frame = 0;
    this.stopped = false;
    this.port.onmessage = (event) => {
      if (event.data?.type === 'stop') this.stopped = true;
    };
    this.port.postMessage({
      type: 'ready', sampleRate, fps, dimension: this.dimension,
      names: this.module.descriptorNames(), latencySeconds: this.extractor.latencySeconds,
    });
  }

  process(inputs) {
    if (this.stopped) {
      // Chrome calls process() again after it returned false while an input is still connected,
      // and the stop message can arrive before the song's disconnect: free the extractor once.
      if (this.extractor) {
        this.extractor.delete();
        this.extractor = null;
        this.port.postMessage({ type: 'stopped', frames: this.frame });
      }
      return false;
    }
    const channels = inputs[0];
    if (channels.length === 0) return true;  // nothing connected yet
    if (this.input.byteLength === 0 || this.output.byteLength === 0) {  // WASM memory grew
      this.input = this.extractor.inputView();
      this.output = this.extractor.outputView();
    }
    const n = channels[0].length;
    const input = this.input;
    const scale = 1 / channels.length;
    for (let i = 0; i < n; ++i) {
      let sum = 0;
      for (let c = 0; c < channels.length; ++c) sum += channels[c][i];
      input[i] = sum * scale;
    }
    const produced = this.extractor.push(n);
    // The context time at the end of this block, by when the frame's last sample came in.
    const time = currentTime + n / sampleRate;
    for (let k = 0; k < produced; ++k) {
      const values = this.output.slice(k * this.dimension, (k + 1) * this.dimension);
      this.port.postMessage({ type: 'frame', frame: this.frame++, time, values }, [values.buffer]);
    }
    return true;
  }
}

registerProcessor('groovenet-descriptors', DescriptorProcessor);
