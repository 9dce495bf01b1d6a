// The page's audio side: one AudioContext, the descriptor worklet fed by whatever plays, and
// playback of a decoded song. The visitor's file is decoded in memory and never uploaded.
// Relative to the page, not to this module: the production site bundles the modules into one.
const WORKLET_URL = new URL('audio/descriptor-worklet.js', document.baseURI);
const WORKLET_WASM_URL = new URL('wasm/groovenet-worklet.wasm', document.baseURI);

// The descriptor settings when no model says otherwise (a model brings its own).
export const DEFAULT_ANALYSIS = { windowSeconds: 0.0667, fps: 60, lowpassHz: 5 };

export class AudioEngine {
  constructor({ onFrame = () => {}, onError = () => {}, onStopped = () => {}, onEnded = () => {} } = {}) {
    this.onFrame = onFrame;
    this.onEnded = onEnded;
    this.onError = onError;
    this.onStopped = onStopped;
    this.context = null;
    this.wasmModule = null;
    this.source = null;
    this.analysis = DEFAULT_ANALYSIS;
    this.latencySeconds = 0;
  }

  // The descriptor settings of the model that dances (fps, windowSeconds, lowpassHz), and the
  // extractor's latency: what is heard is delayed by it, so that dance and music stay in sync.
  configure(analysis, latencySeconds) {
    this.analysis = analysis;
    this.latencySeconds = latencySeconds;
  }

  // Creates the context and loads the worklet and its WASM, once (concurrent calls share it).
  start() {
    this.starting ??= (async () => {
      this.context = new AudioContext({ latencyHint: 'interactive' });
      const [module] = await Promise.all([
        WebAssembly.compileStreaming(fetch(WORKLET_WASM_URL)),
        this.context.audioWorklet.addModule(WORKLET_URL),
      ]);
      this.wasmModule = module;
    })();
    return this.starting;
  }

  // A descriptor node: connect a source to it; it posts frames to onFrame. Its output is silent
  // and goes to the destination only so that the graph pulls it.
  async createDescriptorNode(onFrame = this.onFrame) {
    await this.start();
    const node = new AudioWorkletNode(this.context, 'groovenet-descriptors', {
      numberOfInputs: 1, numberOfOutputs: 1, outputChannelCount: [1],
      processorOptions: { wasmModule: this.wasmModule, ...this.analysis },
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

  // The context's sample rate (48 kHz until a context exists: the usual rate of a sound card).
  get sampleRate() { return this.context?.sampleRate ?? 48000; }

  // How late descriptor frame k arrives against the moment its audio is heard, in seconds: the
  // audio/motion sync. Heard: start + k / fps + the playback delay; arrived: now.
  lateness(frame, fps) {
    if (!this.source?.startedAt) return 0;
    return this.context.currentTime - (this.source.startedAt + frame / fps + this.latencySeconds);
  }

  async play(buffer) {
    this.stop();
    await this.context.resume();
    const node = await this.createDescriptorNode();
    const source = new AudioBufferSourceNode(this.context, { buffer });
    const delay = new DelayNode(this.context, { maxDelayTime: Math.max(1, this.latencySeconds), delayTime: this.latencySeconds });
    source.connect(node);
    source.connect(delay).connect(this.context.destination);
    source.onended = () => { if (this.source?.source === source) { this.stop(); this.onEnded(); } };
    source.start();
    this.source = { kind: 'file', source, node, delay, startedAt: this.context.currentTime };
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
    const { source, node, stream, delay } = this.source;
    this.source = null;
    source.onended = null;
    try { source.stop?.(); } catch { /* already stopped */ }
    source.disconnect();
    delay?.disconnect();
    stream?.getTracks().forEach((track) => track.stop());
    node.port.postMessage({ type: 'stop' });
    node.port.onmessage = null;  // frames still queued from this song must not reach the next
    // A failure of a stopped song's worklet is not the next song's: it must not take over the
    // status line while the next song dances, but it is a defect and is logged.
    node.onprocessorerror = (event) => console.error(`a stopped descriptor worklet failed: ${event.message ?? 'processor error'}`);
    node.disconnect();
    this.onStopped();
  }
}
