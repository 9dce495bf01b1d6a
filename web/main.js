// Boots the page: the scene with the avatar, the WASM core, the audio engine, the drop zone,
// the controls and the HUD.
import { Stage } from './scene/stage.js';
import { Trails, leafJoints } from './scene/trails.js';
import { DanceLoop } from './dance/dance-loop.js';
import { restSkeleton } from './scene/rest-skeleton.js';
import { DescriptorPlot } from './hud/descriptor-plot.js';
import { loadGrooveNet } from './wasm-loader.js';
import { AudioEngine } from './audio/engine.js';

const $ = (id) => document.getElementById(id);
const statusLine = $('status');

function showStatus(message, { error = false } = {}) {
  statusLine.textContent = message;
  statusLine.classList.toggle('error', error);
}

const stage = new Stage($('stage'), restSkeleton);
let trails = new Trails(leafJoints(restSkeleton.parents));
stage.scene.add(trails.group);
// RMS, spectral flux and centroid: loudness, onsets and brightness, each on its own scale.
const PLOTTED = [{ name: 'rms', color: '#4ff3ff' }, { name: 'spectral_flux', color: '#ff7ad9' }, { name: 'spectral_centroid', color: '#ffd36b' }];
const plot = new DescriptorPlot($('hud-plot'), PLOTTED);
let plottedIndices = [0, 0, 0];

let latestRms = 0;
let framesReceived = 0;
let dance = null;      // the DanceLoop of the chosen model, once loaded
const plotValues = new Float32Array(PLOTTED.length);
const engine = new AudioEngine({
  onFrame: (message) => {
    if (message.type === 'ready') {
      plottedIndices = PLOTTED.map((p) => Math.max(0, message.names.findIndex((n) => n.toLowerCase().includes(p.name.replace('spectral_', '')))));
      return;
    }
    if (message.type !== 'frame') return;
    latestRms = message.values[0];
    framesReceived += 1;
    plottedIndices.forEach((index, k) => { plotValues[k] = message.values[index]; });
    plot.push(plotValues);
    if (dance && engine.sourceKind) {
      const now = performance.now() / 1000;
      dance.onDescriptorFrame(message.values, now, engine.lateness(message.frame, dance.fps));
    }
  },
  onError: (error) => showStatus(error.message, { error: true }),
  onStopped: () => updateControls(),
});

function updateControls() {
  const state = engine.state;
  $('play-pause').disabled = state === 'stopped';
  $('play-pause').textContent = state === 'paused' ? 'Play' : 'Pause';
  $('stop').disabled = state === 'stopped';
}

stage.onFrame(() => {
  if (dance) stage.avatar.setPose(dance.blendAt(performance.now() / 1000));
  trails.push(stage.avatar.positions);
  $('hud-fps').textContent = stage.fps.toFixed(0);
  $('hud-rms').textContent = latestRms.toFixed(3);
  $('hud-step').textContent = dance ? dance.medianStepMs().toFixed(2) : '—';
  $('hud-sync').textContent = dance && dance.frames > 0 ? dance.medianSyncMs().toFixed(0) : '—';
  plot.draw();
});

// Loads a model from models/, builds its Performer and avatar, and sets the audio analysis
// (frame rate, window, low-pass) and the playback delay that keeps dance and music in sync.
async function loadModel(grooveNet, file, { gibbs } = {}) {
  const response = await fetch(`models/${file}`);
  if (!response.ok) throw new Error(`models/${file}: HTTP ${response.status}`);
  const bytes = new Uint8Array(await response.arrayBuffer());
  const next = new DanceLoop(grooveNet, bytes, { gibbs });
  dance?.dispose();
  dance = next;
  stage.setSkeleton(dance.skeleton);
  trails.dispose();
  trails = new Trails(leafJoints(dance.skeleton.parents));
  stage.scene.add(trails.group);
  const probe = new grooveNet.DescriptorExtractor({ ...grooveNet.defaultDescriptorConfig(), ...dance.analysis, sampleRate: engine.sampleRate }, 128);
  engine.configure(dance.analysis, probe.latencySeconds);
  probe.delete();
  $('gibbs').value = String(dance.gibbs);
  $('gibbs-value').textContent = String(dance.gibbs);
  $('download-bvh').disabled = false;
  return dance;
}

// Only the newest drop plays: a slow decode of an earlier file must not start after it.
let dropGeneration = 0;
async function playFile(file) {
  if (!file) return;
  const generation = ++dropGeneration;
  showStatus(`Decoding ${file.name}…`);
  try {
    const buffer = await engine.decode(file);
    if (generation !== dropGeneration) return;
    if (buffer.duration < 0.5) throw new Error(`${file.name}: too short to dance to (${buffer.duration.toFixed(2)} s)`);
    plot.clear();
    dance?.reset();
    await engine.play(buffer);
    showStatus(`Playing ${file.name} (${Math.round(buffer.duration)} s)`);
  } catch (error) {
    if (generation === dropGeneration) showStatus(error.message, { error: true });
  } finally {
    updateControls();
  }
}

const dropZone = $('drop-zone');
window.addEventListener('dragover', (e) => { e.preventDefault(); dropZone.classList.add('dragging'); });
window.addEventListener('dragleave', () => dropZone.classList.remove('dragging'));
window.addEventListener('drop', (e) => {
  e.preventDefault();
  dropZone.classList.remove('dragging');
  playFile(e.dataTransfer?.files?.[0]);
});
$('file-input').addEventListener('change', (e) => {
  playFile(e.target.files[0]);
  e.target.value = '';  // so that choosing the same file again plays it again
});
$('play-pause').addEventListener('click', async () => {
  if (engine.state === 'paused') await engine.resume(); else await engine.pause();
  updateControls();
});
$('stop').addEventListener('click', () => { dropGeneration += 1; engine.stop(); showStatus('Stopped: drop a song.'); });
$('microphone').addEventListener('click', async () => {
  dropGeneration += 1;
  try {
    await engine.listen();
    plot.clear();
    showStatus('Listening to the microphone: nothing is recorded or sent.');
  } catch (error) {
    showStatus(error.message, { error: true });
  }
  updateControls();
});

const ready = loadGrooveNet().then(async (grooveNet) => {
  $('hud-wasm').textContent = grooveNet.version();
  const models = await (await fetch('models/index.json')).json();
  const select = $('model-select');
  for (const model of models) select.add(new Option(model.name, model.file));
  select.addEventListener('change', () => loadModel(grooveNet, select.value).catch((error) => showStatus(error.message, { error: true })));
  $('gibbs').addEventListener('change', () => {
    $('gibbs-value').textContent = $('gibbs').value;
    if (select.value) loadModel(grooveNet, select.value, { gibbs: Number($('gibbs').value) }).catch((error) => showStatus(error.message, { error: true }));
  });
  if (models.length > 0) {
    await loadModel(grooveNet, models[0].file);
    showStatus('Ready: drop a song.');
  } else {
    showStatus('Ready, but no model is shipped: the avatar will not dance.', { error: true });
  }
  return grooveNet;
}).catch((error) => {
  showStatus(`Could not load the WASM core: ${error.message}`, { error: true });
  throw error;
});

$('download-bvh').addEventListener('click', () => {
  try {
    const blob = new Blob([dance.bvh()], { type: 'text/plain' });
    const link = Object.assign(document.createElement('a'), { href: URL.createObjectURL(blob), download: 'groovenet-dance.bvh' });
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
  } catch (error) {
    showStatus(error.message, { error: true });
  }
});

// A small surface for the end-to-end tests and for people poking at the page in devtools.
window.grooveNetDebug = {
  ready: ready.then((grooveNet) => ({ version: grooveNet.version() })),
  fps: () => stage.fps,
  pose: () => Array.from(stage.avatar.positions),
  danceFrames: () => dance?.frames ?? 0,
  bvh: () => dance.bvh(),
  model: () => (dance ? { fps: dance.fps, joints: dance.skeleton.names.length, gibbs: dance.gibbs, stepMs: dance.medianStepMs(), syncMs: dance.medianSyncMs(), latency: engine.latencySeconds } : null),
  state: () => ({ playback: engine.state, source: engine.sourceKind, framesReceived, rms: latestRms, status: statusLine.textContent, error: statusLine.classList.contains('error') }),
  setAvatarVisible: (visible) => { stage.avatar.group.visible = visible; trails.group.visible = visible; },
  // Plays a tone through the descriptor worklet and resolves with the RMS frames it posted.
  async probeWorklet({ frequency = 440, amplitude = 0.5, seconds = 0.5 } = {}) {
    await engine.start();
    await engine.context.resume();
    const frames = [];
    const node = await engine.createDescriptorNode((message) => { if (message.type === 'frame') frames.push(message.values[0]); });
    const gain = new GainNode(engine.context, { gain: amplitude });
    const tone = new OscillatorNode(engine.context, { frequency });
    tone.connect(gain).connect(node);
    tone.start();
    await new Promise((resolve) => setTimeout(resolve, seconds * 1000));
    tone.stop();
    tone.disconnect();
    node.port.postMessage({ type: 'stop' });
    node.disconnect();
    return { frames, sampleRate: engine.context.sampleRate };
  },
};
