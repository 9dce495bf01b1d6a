// Records the stage and the song together into a WebM the visitor downloads: the canvas's frames
// (captureStream) and what is heard (the engine's delayed playback, so the file has the sync the
// visitor saw). The data come in chunks each second, so a long recording is never one buffer.
const TYPES = ['video/webm;codecs=vp8,opus', 'video/webm;codecs=vp9,opus', 'video/webm'];
const FRAME_RATE = 30;

export class VideoRecorder {
  static get supported() {
    return typeof MediaRecorder !== 'undefined' && typeof HTMLCanvasElement.prototype.captureStream === 'function'
      && TYPES.some((type) => MediaRecorder.isTypeSupported(type));
  }

  constructor(canvas, engine) {
    this.canvas = canvas;
    this.engine = engine;
    this.active = null;
  }

  get recording() { return this.active !== null; }

  async start() {
    if (this.active) return;
    if (!VideoRecorder.supported) throw new Error('this browser cannot record video of the page');
    const heard = await this.engine.heardStream();
    const video = this.canvas.captureStream(FRAME_RATE);
    const stream = new MediaStream([...video.getVideoTracks(), ...heard.stream.getAudioTracks()]);
    const recorder = new MediaRecorder(stream, { mimeType: TYPES.find((type) => MediaRecorder.isTypeSupported(type)) });
    const chunks = [];
    recorder.ondataavailable = (event) => { if (event.data.size > 0) chunks.push(event.data); };
    const stopped = new Promise((resolve) => { recorder.onstop = resolve; });
    recorder.start(1000);
    this.active = { recorder, stream, heard, chunks, stopped, seconds: 0, since: performance.now() };
  }

  // Playback paused or resumed: the recording follows, so the file has no frozen stretch.
  pause() {
    if (this.active?.recorder.state !== 'recording') return;
    this.active.recorder.pause();
    this.active.seconds += (performance.now() - this.active.since) / 1000;
  }

  resume() {
    if (this.active?.recorder.state !== 'paused') return;
    this.active.recorder.resume();
    this.active.since = performance.now();
  }

  // Ends the recording: resolves with { blob, seconds } (seconds recorded, pauses left out), or
  // null when none was running.
  async stop() {
    const active = this.active;
    if (!active) return null;
    this.active = null;
    if (active.recorder.state === 'recording') active.seconds += (performance.now() - active.since) / 1000;
    active.recorder.stop();
    await active.stopped;
    active.stream.getTracks().forEach((track) => track.stop());
    active.heard.release();
    return { blob: new Blob(active.chunks, { type: active.recorder.mimeType }), seconds: active.seconds };
  }
}
