// Boots the page: the scene with the avatar, the WASM core, the audio engine, the drop zone,
// the controls and the HUD.
import { Stage } from './scene/stage.js';
import { Trails, leafJoints } from './scene/trails.js';
import { DanceLoop } from './dance/dance-loop.js';
import { restSkeleton } from './scene/rest-skeleton.js';
import { DescriptorPlot } from './hud/descriptor-plot.js';
import { loadGrooveNet } from './wasm-loader.js';
import { AudioEngine } from './audio/engine.js';
import { setUpPanels } from './hud/panels.js';

const $ = (id) => document.getElementById(id);
const statusLine = $('status');

function showStatus(message, { error = false } = {}) {
  statusLine.textContent = message;
  statusLine.classList.toggle('error', error);
}

const stage = new Stage($('stage'), restSkeleton);
setUpPanels([[$('title'), 'about'], [$('drop-zone'), 'controls'], [$('hud'), 'status']], $('stage'), (area) => stage.setFreeArea(area));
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
  onEnded: () => { if (nowPlaying) showStatus(`Finished ${nowPlaying}: drop another song.`); nowPlaying = null; },
});

function updateControls() {
  const state = engine.state;
  $('play-pause').disabled = state === 'stopped';
  $('play-pause').textContent = state === 'paused' ? 'Play' : 'Pause';
  $('stop').disabled = state === 'stopped';
}

stage.onFrame(() => {
  // The dance once the song's first frame is in; until then, and when it stops, the idle.
  stage.showPose(dance && dance.frames > 0 && engine.state !== 'stopped' ? dance.blendAt(performance.now() / 1000) : null);
  if (dance && dance.frames > 0 && timeline.firstDrawn === null && timeline.playing !== null) timeline.firstDrawn = performance.now();
  trails.push(stage.avatar.positions);
  $('hud-fps').textContent = stage.fps.toFixed(0);
  $('hud-rms').textContent = latestRms.toFixed(3);
  $('hud-step').textContent = dance && dance.stepTimes.length > 0 ? dance.medianStepMs().toFixed(2) : '—';
  $('hud-sync').textContent = dance && dance.frames > 0 ? dance.medianSyncMs().toFixed(0) : '—';
  plot.draw();
});

// The models the page can dance with: the site's default (models/index.json) and any the
// visitor dropped (a .gnm file), by the key of their <select> option.
const modelBytes = new Map();
async function modelBytesFor(key) {
  if (!modelBytes.has(key)) {
    const response = await fetch(`models/${key}`);
    if (!response.ok) throw new Error(`models/${key}: HTTP ${response.status}`);
    modelBytes.set(key, new Uint8Array(await response.arrayBuffer()));
  }
  return modelBytes.get(key);
}

// Loads a model, builds its Performer and avatar, and sets the audio analysis (frame rate,
// window, low-pass) and the playback delay that keeps dance and music in sync.
async function loadModel(grooveNet, key, { gibbs } = {}) {
  const bytes = await modelBytesFor(key);
  const label = dance?.labelMode ? dance.label : 0;
  const next = new DanceLoop(grooveNet, bytes, { gibbs });
  dance?.dispose();
  dance = next;
  if (dance.labelMode && label < dance.labels.length) dance.setLabel(label);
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
  showPatterns();
  return dance;
}

// One button per pattern label of a label-mode model; none for a model driven by the music.
function showPatterns() {
  const group = $('patterns');
  group.replaceChildren();
  group.hidden = !dance?.labelMode;
  if (!dance?.labelMode) return;
  group.append(Object.assign(document.createElement('span'), { textContent: 'Pattern ' }));
  dance.labels.forEach((name, label) => {
    const button = Object.assign(document.createElement('button'), { type: 'button', textContent: name });
    button.dataset.label = String(label);
    button.setAttribute('aria-pressed', String(label === dance.label));
    button.addEventListener('click', () => choosePattern(label));
    group.append(button);
  });
}

function choosePattern(label) {
  dance.setLabel(label);
  for (const button of $('patterns').querySelectorAll('button')) button.setAttribute('aria-pressed', String(Number(button.dataset.label) === label));
}

// WebAudio decodes a whole file into float samples, so long files cost a lot of memory: they are
// refused by size before reading, by a WAV header's duration before decoding, else after it.
const MAX_SECONDS = 15 * 60;
const MAX_BYTES = 150 * 1024 * 1024;
const MODEL_MAGIC = 'GRVNFCRB';

// Duration in seconds from a PCM WAV header (the first kilobytes of the file), or null.
function wavSeconds(head) {
  const view = new DataView(head);
  const tag = (at) => String.fromCharCode(...new Uint8Array(head, at, 4));
  if (head.byteLength < 12 || tag(0) !== 'RIFF' || tag(8) !== 'WAVE') return null;
  let byteRate = 0;
  for (let at = 12; at + 8 <= head.byteLength;) {
    const size = view.getUint32(at + 4, true);
    if (tag(at) === 'fmt ' && at + 20 <= head.byteLength) byteRate = view.getUint32(at + 16, true);
    if (tag(at) === 'data') return byteRate > 0 ? size / byteRate : null;
    at += 8 + size + (size & 1);
  }
  return null;
}

// Whether every sample is below -80 dB (a strided look is enough for hours of audio).
function isSilent(buffer) {
  const stride = buffer.length > 4e6 ? 7 : 1;
  for (let c = 0; c < buffer.numberOfChannels; ++c) {
    const samples = buffer.getChannelData(c);
    for (let i = 0; i < samples.length; i += stride) if (Math.abs(samples[i]) > 1e-4) return false;
  }
  return true;
}

const megabytes = (bytes) => `${(bytes / 1e6).toFixed(bytes < 1e7 ? 1 : 0)} MB`;
const minutes = (seconds) => `${Math.round(seconds / 60)} min`;

// Timestamps (performance.now(), ms) of the latest drop, for the end-to-end tests' budgets.
const timeline = { name: null, dropped: null, decoded: null, playing: null, firstStep: null, firstDrawn: null };

// Only the newest drop plays: a slow decode of an earlier file must not start after it.
let dropGeneration = 0;
let nowPlaying = null;
async function playFile(file) {
  if (!file) return;
  const generation = ++dropGeneration;
  Object.assign(timeline, { name: file.name, dropped: performance.now(), decoded: null, playing: null, firstStep: null, firstDrawn: null });
  try {
    const head = await file.slice(0, 4096).arrayBuffer();
    if (generation !== dropGeneration) return;
    if (new TextDecoder().decode(head.slice(0, 8)) === MODEL_MAGIC) {
      await useDroppedModel(file);
      return;
    }
    if (file.size === 0) throw new Error(`${file.name} is empty`);
    if (file.size > MAX_BYTES) throw new Error(`${file.name} is too large (${megabytes(file.size)}): the page takes songs up to ${megabytes(MAX_BYTES)} and ${minutes(MAX_SECONDS)}`);
    const headerSeconds = wavSeconds(head);
    if (headerSeconds !== null && headerSeconds > MAX_SECONDS) throw new Error(`${file.name} is too long (${minutes(headerSeconds)}): the page takes songs up to ${minutes(MAX_SECONDS)}`);
    showStatus(`Decoding ${file.name} (${megabytes(file.size)})…`, { error: false });
    const buffer = await engine.decode(file);
    if (generation !== dropGeneration) return;
    timeline.decoded = performance.now();
    if (buffer.duration > MAX_SECONDS) throw new Error(`${file.name} is too long (${minutes(buffer.duration)}): the page takes songs up to ${minutes(MAX_SECONDS)}`);
    if (buffer.duration < 0.5) throw new Error(`${file.name}: too short to dance to (${buffer.duration.toFixed(2)} s)`);
    if (isSilent(buffer)) throw new Error(`${file.name} is silent: there is nothing to dance to`);
    plot.clear();
    dance?.reset();
    await engine.play(buffer);
    if (generation !== dropGeneration) return;
    timeline.playing = performance.now();
    nowPlaying = file.name;
    showStatus(`Playing ${file.name} (${Math.round(buffer.duration)} s)`);
  } catch (error) {
    if (generation === dropGeneration) showStatus(error.message, { error: true });
  } finally {
    updateControls();
  }
}

// A dropped model file (.gnm): checked by the WASM core, offered in the model list, and chosen.
async function useDroppedModel(file) {
  const grooveNet = await ready;
  const bytes = new Uint8Array(await file.arrayBuffer());
  const key = `dropped:${file.name}`;
  const previous = modelBytes.get(key);
  modelBytes.set(key, bytes);
  try {
    await loadModel(grooveNet, key);
  } catch (error) {
    if (previous) modelBytes.set(key, previous); else modelBytes.delete(key);
    throw new Error(`${file.name}: not a model this page can dance with: ${error.message}`);
  }
  const select = $('model-select');
  if (![...select.options].some((option) => option.value === key)) select.add(new Option(`${file.name} (yours)`, key));
  select.value = key;
  showStatus(`Dancing with your model ${file.name}${dance.labelMode ? `: ${dance.labels.length} patterns` : ''}. Drop a song.`);
}

const dropZone = $('drop-zone');
window.addEventListener('dragover', (e) => { e.preventDefault(); dropZone.classList.add('dragging'); });
window.addEventListener('dragleave', () => dropZone.classList.remove('dragging'));
window.addEventListener('drop', (e) => {
  e.preventDefault();
  dropZone.classList.remove('dragging');
  playFile(e.dataTransfer?.files?.[0]);
});
// The file chooser from the keyboard: Enter or Space on the drop zone opens it.
dropZone.addEventListener('keydown', (e) => {
  if (e.target !== dropZone || (e.key !== 'Enter' && e.key !== ' ')) return;
  e.preventDefault();
  $('file-input').click();
});
$('file-input').addEventListener('change', (e) => {
  playFile(e.target.files[0]);
  e.target.value = '';  // so that choosing the same file again plays it again
});
$('play-pause').addEventListener('click', async () => {
  if (engine.state === 'paused') await engine.resume(); else await engine.pause();
  updateControls();
});
$('stop').addEventListener('click', () => { dropGeneration += 1; nowPlaying = null; engine.stop(); showStatus('Stopped: drop a song.'); });
$('microphone').addEventListener('click', async () => {
  dropGeneration += 1;
  nowPlaying = null;
  try {
    await engine.listen();
    plot.clear();
    showStatus('Listening to the microphone: nothing is recorded or sent.');
  } catch (error) {
    showStatus(error.message, { error: true });
  }
  updateControls();
});

// Offline once loaded: a service worker keeps the site's files (sw.js). Where there is none (an
// insecure origin, a browser without them) the page still works online.
const offline = ('serviceWorker' in navigator && window.isSecureContext)
  ? navigator.serviceWorker.register('sw.js').then(() => navigator.serviceWorker.ready).then(() => true).catch(() => false)
  : Promise.resolve(false);

const ready = loadGrooveNet().then(async (grooveNet) => {
  $('hud-wasm').textContent = grooveNet.version();
  const models = await (await fetch('models/index.json')).json();
  const select = $('model-select');
  for (const model of models) select.add(new Option(model.name, model.file));
  engine.start().catch(() => {});  // the worklet and its WASM now, not at the first drop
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

// The end-to-end harness injects its test hooks (tests/e2e/page-hooks.js) before this module
// runs, and they ask for the page's parts through this event: nothing of the page is global.
window.dispatchEvent(new CustomEvent('groovenet:page', {
  detail: {
    ready, offline, stage, engine, timeline, DanceLoop,
    dance: () => dance,
    trails: () => trails,
    meter: () => ({ framesReceived, rms: latestRms }),
  },
}));
