// Test hooks of the page for the end-to-end tier and scripts/soak-page: the harness
// (browser.mjs) injects this file with addInitScript, so it runs before the page's own modules
// and never ships in the site. main.js hands over its parts with the 'groovenet:page' event;
// this defines window.grooveNetDebug from them.
window.addEventListener('groovenet:page', ({ detail: page }) => {
  const { ready, offline, stage, engine, timeline, DanceLoop } = page;
  const statusLine = document.getElementById('status');
  let recordings = [];
  window.grooveNetDebug = {
    ready: ready.then((grooveNet) => ({ version: grooveNet.version() })),
    // Resolves true once the service worker holds the site's files (and controls this page).
    offlineReady: async () => {
      if (!(await offline)) return false;
      if (!navigator.serviceWorker.controller) await new Promise((resolve) => navigator.serviceWorker.addEventListener('controllerchange', resolve, { once: true }));
      return true;
    },
    fps: () => stage.fps,
    pose: () => Array.from(stage.avatar.positions),
    danceFrames: () => page.dance()?.frames ?? 0,
    bvh: () => page.dance().bvh(),
    model: () => {
      const dance = page.dance();
      return dance ? { fps: dance.fps, joints: dance.skeleton.names.length, gibbs: dance.gibbs, stepMs: dance.medianStepMs(), syncMs: dance.medianSyncMs(), latency: engine.latencySeconds } : null;
    },
    state: () => {
      const { framesReceived, rms } = page.meter();
      return { playback: engine.state, source: engine.sourceKind, framesReceived, rms, status: statusLine.textContent, error: statusLine.classList.contains('error') };
    },
    // Label mode: the pattern names (empty for a music-driven model), the chosen one, choosing one.
    patterns: () => {
      const dance = page.dance();
      return dance?.labelMode ? { names: dance.labels, label: dance.label, fed: [...dance.fed] } : { names: [], label: null, fed: [] };
    },
    // The joint positions of `frames` steps of the current model for one pattern, from a fresh
    // Performer with the page's seed: the same label gives the same stream, another label another.
    async poseStream(label, frames = 25) {
      const dance = page.dance();
      const probe = new DanceLoop(await ready, dance.bytes, { gibbs: dance.gibbs });
      try {
        probe.setLabel(label);
        const out = [];
        for (let t = 0; t < frames; ++t) out.push(...probe.stepOnce(null));
        return out;
      } finally {
        probe.dispose();
      }
    },
    // Drop to first danced frame, in ms since the drop: the song's metadata read, playing, first
    // model step, first frame drawn with a danced pose.
    timeline: () => {
      const since = (t) => (t === null || timeline.dropped === null ? null : t - timeline.dropped);
      return { name: timeline.name, opened: since(timeline.opened), playing: since(timeline.playing), firstStep: since(page.dance()?.firstFrameAt ?? null), firstDrawn: since(timeline.firstDrawn) };
    },
    // What the page did before it streamed songs, for the budgets' comparison: ms to decode the
    // first file of an <input type=file> whole (decodeAudioData), and the seconds decoded.
    async wholeFileDecode(selector) {
      await engine.start();
      const file = document.querySelector(selector).files[0];
      const started = performance.now();
      const buffer = await engine.context.decodeAudioData(await file.arrayBuffer());
      return { ms: performance.now() - started, seconds: buffer.duration };
    },
    // The song that plays: its media element's position and state, or null.
    song: () => {
      const song = engine.source?.song;
      return song ? { name: song.name, currentTime: song.currentTime, duration: song.duration, paused: song.element.paused } : null;
    },
    // Video recordings: from capture() on, a finished recording is kept here instead of downloaded.
    // recordings() gives each as { seconds (recorded), type, bytes (base64) }.
    captureRecordings() {
      recordings = [];
      page.setRecordingSink(async ({ blob, seconds }) => {
        const bytes = new Uint8Array(await blob.arrayBuffer());
        let binary = '';
        for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
        recordings.push({ seconds, type: blob.type, bytes: btoa(binary) });
      });
    },
    recordings: () => recordings,
    recording: () => page.recorder.recording,
    wasmMemoryBytes: async () => (await ready).HEAP8.buffer.byteLength,
    // The audio clock (AudioContext.currentTime, s): on a starved machine it falls behind the wall
    // clock, and the descriptor frames, hence the dance, with it.
    audioTime: () => engine.context?.currentTime ?? 0,
    // The descriptor worklet's cost per 128-sample block: renders `seconds` of a test signal
    // offline through it and without it (best of `repeats`), and returns ms per block and the
    // share of the real-time budget of a block (128 / sampleRate). Medians of `repeats` runs.
    async measureWorklet({ seconds = 20, repeats = 3 } = {}) {
      await engine.start();
      const rate = engine.sampleRate;
      const length = Math.round(seconds * rate);
      const render = async (withWorklet) => {
        const offline = new OfflineAudioContext({ numberOfChannels: 2, length, sampleRate: rate });
        const buffer = offline.createBuffer(2, length, rate);
        for (let c = 0; c < 2; ++c) {
          const data = buffer.getChannelData(c);
          let noise = 12345 + c;
          for (let i = 0; i < length; ++i) {
            noise = (Math.imul(noise, 1103515245) + 12345) >>> 0;
            const beat = (i / rate) % 0.5 < 0.05 ? 0.5 : 0;
            data[i] = 0.2 * Math.sin(2 * Math.PI * 220 * i / rate) + beat * (noise / 2 ** 32 - 0.5);
          }
        }
        const source = new AudioBufferSourceNode(offline, { buffer });
        if (withWorklet) {
          await offline.audioWorklet.addModule(new URL('audio/descriptor-worklet.js', document.baseURI));
          const node = new AudioWorkletNode(offline, 'groovenet-descriptors', {
            numberOfInputs: 1, numberOfOutputs: 1, outputChannelCount: [1],
            processorOptions: { wasmModule: engine.wasmModule, ...engine.analysis },
          });
          let frames = 0;
          node.port.onmessage = (event) => { if (event.data.type === 'frame') frames += 1; };
          source.connect(node).connect(offline.destination);
          source.start();
          const started = performance.now();
          await offline.startRendering();
          const ms = performance.now() - started;
          // The render can end before the audio thread's last messages arrive: count them all.
          for (let seen = -1; seen !== frames;) {
            seen = frames;
            await new Promise((resolve) => setTimeout(resolve, 100));
          }
          return { ms, frames };
        }
        source.connect(offline.destination);
        source.start();
        const started = performance.now();
        await offline.startRendering();
        return { ms: performance.now() - started, frames: 0 };
      };
      const withIt = [], without = [];
      for (let r = 0; r < repeats; ++r) { withIt.push(await render(true)); without.push((await render(false)).ms); }
      const blocks = length / 128;
      const middle = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
      const best = middle(withIt.map((x) => x.ms)), baseline = middle(without);
      const msPerBlock = Math.max(0, best - baseline) / blocks;
      return { sampleRate: rate, blocks, renderMs: best, baselineMs: baseline, msPerBlock, budgetPercent: 100 * msPerBlock / (1000 * 128 / rate), frames: withIt[0].frames };
    },
    setAvatarVisible: (visible) => { stage.avatar.group.visible = visible; page.trails().group.visible = visible; },
    // The dancer's joints as drawn: CSS pixels from the canvas's top left (behind: true for one
    // behind the camera), and the canvas's size.
    screenJoints: () => {
      const canvas = stage.renderer.domElement;
      const v = stage.camera.position.clone();
      const positions = stage.avatar.positions;
      const joints = [];
      for (let j = 0; j < positions.length / 3; ++j) {
        stage.avatar.group.localToWorld(v.fromArray(positions, 3 * j));
        const behind = v.clone().applyMatrix4(stage.camera.matrixWorldInverse).z > 0;
        v.project(stage.camera);
        joints.push({ x: (v.x + 1) / 2 * canvas.clientWidth, y: (1 - v.y) / 2 * canvas.clientHeight, behind });
      }
      return { joints, width: canvas.clientWidth, height: canvas.clientHeight };
    },
    // The lowest point of the dancer's body mesh above the floor (m; the floor is y = 0).
    bodyLowest: () => {
      const { position } = stage.avatar.tubes;
      let lowest = Infinity;
      for (let o = 1; o < position.length; o += 3) lowest = Math.min(lowest, position[o]);
      return lowest + stage.avatar.group.position.y;
    },
    // Plays a tone through a fresh descriptor worklet for `seconds`, then stops it. With
    // fedAfterStop > 0 the tone stays connected that many seconds after the stop message, as when
    // the message reaches the audio thread before a disconnect does: Chrome then calls process()
    // again although it returned false. Returns the RMS frames, the 'stopped' messages and any
    // processor errors.
    async probeWorklet({ frequency = 440, amplitude = 0.5, seconds = 0.5, fedAfterStop = 0 } = {}) {
      await engine.start();
      await engine.context.resume();
      const frames = [];
      let stopped = 0;
      const node = await engine.createDescriptorNode((message) => {
        if (message.type === 'frame') frames.push(message.values[0]);
        if (message.type === 'stopped') stopped += 1;
      });
      const errors = [];
      node.onprocessorerror = (event) => errors.push(event.message ?? 'processor error');
      const gain = new GainNode(engine.context, { gain: amplitude });
      const tone = new OscillatorNode(engine.context, { frequency });
      tone.connect(gain).connect(node);
      tone.start();
      const wait = (s) => new Promise((resolve) => setTimeout(resolve, s * 1000));
      await wait(seconds);
      node.port.postMessage({ type: 'stop' });
      await wait(fedAfterStop);
      tone.stop();
      tone.disconnect();
      node.disconnect();
      await wait(0.1);  // the last messages from the audio thread
      return { frames, stopped, errors, sampleRate: engine.context.sampleRate };
    },
  };
}, { once: true });
