// The page's audio side: one AudioContext, the descriptor worklet fed by whatever plays, and
// playback of a decoded song. The visitor's file is decoded in memory and never uploaded.
const WORKLET_URL = new URL('./descriptor-worklet.js', import.meta.url);
const WORKLET_WASM_URL = new URL('../wasm/groovenet-worklet.wasm', import.meta.url);

export const ANALYSIS = { windowSeconds: 0.0667, fps: 60 };

export class AudioEngine {
  constructor({ onFrame = () => {}, onError = () => {}, onStopped = () => {} } = {}) {
    this.onFrame = onFrame;
    this.onError = onError;
    this.onStopped = onStopped;
    this.context = null;
    this.wasmModule = null;
    this.source = null;
    this.analyser = null;
  }

  async start() {
    if (this.context) return;
    this.context = new AudioContext({ latencyHint: 'interactive' });
    const [module] = await Promise.all([
      WebAssembly.compileStreaming(fetch(WORKLET_WASM_URL)),
      this.context.audioWorklet.addModule(WORKLET_URL),
    ]);
    this.wasmModule = module;
  }

  // A descriptor node: connect a source to it; it posts frames to onFrame. Its output is silent
  // and goes to the destination only so that the graph pulls it.
  async createDescriptorNode(onFrame = this.onFrame) {
    await this.start();
    const node = new AudioWorkletNode(this.context, 'groovenet-descriptors', {
      numberOfInputs: 1, numberOfOutputs: 1, outputChannelCount: [1],
      processorOptions: { wasmModule: this.wasmModule, ...ANALYSIS },
    });
    node.port.onmessage = (event) => onFrame(event.data);
    node.onprocessorerror = (event) => this.onError(new Error(`descriptor worklet failed: ${event.message ?? 'processor error'}`));
    node.connect(this.context.destination);
    return node;
  }

  async decode(file) {
    await this.start();
    const bytes = await file.arrayBuffer();
    try {
      return await this.context.decodeAudioData(bytes);
    } catch {
      throw new Error(`${file.name}: this browser cannot decode it as audio`);
    }
  }

  get state() {
    if (!this.source) return 'stopped';
    return this.context.state === 'suspended' ? 'paused' : 'playing';
  }

  get sourceKind() { return this.source?.kind ?? null; }

  async play(buffer) {
    this.stop();
    await this.context.resume();
    const node = await this.createDescriptorNode();
    const source = new AudioBufferSourceNode(this.context, { buffer });
    source.connect(node);
    source.connect(this.context.destination);
    source.onended = () => { if (this.source?.source === source) this.stop(); };
    source.start();
    this.source = { kind: 'file', source, node };
  }

  // Live input: the microphone feeds the descriptor worklet but is not played back (no feedback).
  async listen() {
    if (!navigator.mediaDevices?.getUserMedia) throw new Error('this browser gives the page no microphone');
    let stream;
    try {
      stream = await navigator.mediaDevices.getUserMedia({ audio: { echoCancellation: false, noiseSuppression: false, autoGainControl: false } });
    } catch (error) {
      throw new Error(`microphone not available: ${error.message}`);
    }
    this.stop();
    await this.start();
    await this.context.resume();
    const node = await this.createDescriptorNode();
    const source = new MediaStreamAudioSourceNode(this.context, { mediaStream: stream });
    source.connect(node);
    this.source = { kind: 'microphone', source, node, stream };
  }

  async pause() { if (this.source) await this.context.suspend(); }

  async resume() { if (this.source) await this.context.resume(); }

  stop() {
    if (!this.source) return;
    const { source, node, stream } = this.source;
    this.source = null;
    source.onended = null;
    try { source.stop?.(); } catch { /* already stopped */ }
    source.disconnect();
    stream?.getTracks().forEach((track) => track.stop());
    node.port.postMessage({ type: 'stop' });
    node.disconnect();
    this.onStopped();
  }
}
