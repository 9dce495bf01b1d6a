// The page's audio side: one AudioContext, the descriptor worklet fed by whatever plays, and
// playback of a song streamed from a media element (SongElement). The visitor's file is played
// in the page and never uploaded. Everything heard passes through one node (`heard`), which the
// video recorder taps.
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
      this.heard = new GainNode(this.context);
      this.heard.connect(this.context.destination);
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

  get state() {
    if (!this.source) return 'stopped';
    return this.context.state === 'suspended' ? 'paused' : 'playing';
  }

  get sourceKind() { return this.source?.kind ?? null; }

  // The context's sample rate (48 kHz until a context exists: the usual rate of a sound card).
  get sampleRate() { return this.context?.sampleRate ?? 48000; }

  // How late a descriptor frame (the worklet's message) arrives against the moment its audio is
  // heard, in seconds: the audio/motion sync. The worklet completes a frame `latencySeconds` after
  // the audio it centres on entered it, and what is heard is delayed by as much: that audio is
  // heard at the context time the frame was completed (message.time), whatever the pauses before.
  lateness(message) {
    if (this.source?.kind !== 'file') return 0;
    return this.context.currentTime - message.time;
  }

  // Plays a SongElement (which this engine then owns and closes on stop()). Resolves once it plays;
  // a song that cannot start is closed and its error thrown. onEnded({ name, at, error }) follows
  // its end (at: seconds played); error is set when the browser could not read on (damaged data).
  async play(song) {
    await this.start();
    await this.context.resume();
    const node = await this.createDescriptorNode();
    this.stop();  // after the awaits: a play() begun meanwhile must not keep sounding
    const source = new MediaElementAudioSourceNode(this.context, { mediaElement: song.element });
    const delay = new DelayNode(this.context, { maxDelayTime: Math.max(1, this.latencySeconds), delayTime: this.latencySeconds });
    source.connect(node);
    source.connect(delay).connect(this.heard);
    this.source = { kind: 'file', song, source, node, delay };
    const finish = (error) => {
      if (this.source?.song !== song) return;
      const at = song.currentTime;
      this.stop();
      this.onEnded({ name: song.name, at, error });
    };
    song.element.onended = () => finish(null);
    song.element.onerror = () => finish(new Error(song.errorText()));
    try {
      await song.element.play();
    } catch (error) {
      if (this.source?.song === song) this.stop(); else song.close();
      throw new Error(`${song.name}: this browser cannot play it (${error.message})`);
    }
  }

  // A MediaStream of what is heard, for the video recorder; release() disconnects it.
  async heardStream() {
    await this.start();
    const destination = new MediaStreamAudioDestinationNode(this.context);
    this.heard.connect(destination);
    return { stream: destination.stream, release: () => this.heard.disconnect(destination) };
  }

  // Live input: the microphone feeds the descriptor worklet but is not played back (no feedback).
  async listen() {
    if (!navigator.mediaDevices?.getUserMedia) throw new Error('this browser gives the page no microphone');
    let stream;
    try {
      stream = await navigator.mediaDevices.getUserMedia({ audio: { echoCancellation: false, noiseSuppression: false, autoGainControl: false } });
    } catch (error) {
      if (error.name === 'NotAllowedError') throw new Error('the microphone was denied: allow it in the browser\'s settings for this site to dance to it');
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
    const { source, node, stream, delay, song } = this.source;
    this.source = null;
    source.disconnect();
    delay?.disconnect();
    song?.close();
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
