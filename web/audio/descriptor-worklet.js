// AudioWorkletProcessor: computes descriptor frames in WASM as the audio plays and posts each
// frame to the main thread. The WASM module is compiled on the main thread and handed over in
// processorOptions, then instantiated synchronously here. Chrome's AudioWorkletGlobalScope has
// no URL, fetch, TextDecoder or performance: the loader gets a locateFile that needs none.
// process() allocates nothing in steady state; a {type: 'stop'} message lets it return false.
import createGrooveNetWorklet from '../wasm/groovenet-worklet.mjs';

class DescriptorProcessor extends AudioWorkletProcessor {
  constructor(options) {
    super();
    const { wasmModule, windowSeconds, fps } = options.processorOptions;
    this.module = createGrooveNetWorklet({
      locateFile: (file) => file,
      instantiateWasm(imports, receiveInstance) {
        const instance = new WebAssembly.Instance(wasmModule, imports);
        receiveInstance(instance, wasmModule);
        return instance.exports;
      },
    });
    const window = Math.round(windowSeconds * sampleRate);
    const hop = Math.round(sampleRate / fps);
    this.meter = new this.module.RmsMeter(window, hop, 128);
    this.input = this.meter.inputView();
    this.output = this.meter.outputView();
    this.frame = 0;
    this.stopped = false;
    this.port.onmessage = (event) => {
      if (event.data?.type === 'stop') this.stopped = true;
    };
    this.port.postMessage({ type: 'ready', sampleRate, window, hop });
  }

  process(inputs) {
    if (this.stopped) {
      this.meter.delete();
      this.port.postMessage({ type: 'stopped', frames: this.frame });
      return false;
    }
    const channels = inputs[0];
    if (channels.length === 0) return true;  // nothing connected yet
    if (this.input.byteLength === 0) {        // WASM memory grew: views are detached
      this.input = this.meter.inputView();
      this.output = this.meter.outputView();
    }
    const n = channels[0].length;
    const input = this.input;
    const scale = 1 / channels.length;
    for (let i = 0; i < n; ++i) {
      let sum = 0;
      for (let c = 0; c < channels.length; ++c) sum += channels[c][i];
      input[i] = sum * scale;
    }
    const produced = this.meter.push(n);
    for (let k = 0; k < produced; ++k) {
      this.port.postMessage({ type: 'frame', frame: this.frame++, time: currentTime, rms: this.output[k] });
    }
    return true;
  }
}

registerProcessor('groovenet-descriptors', DescriptorProcessor);
