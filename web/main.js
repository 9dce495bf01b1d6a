// Boots the page: the scene with the avatar, the WASM core, the audio engine, the drop zone,
// the controls and the HUD.
import { Stage } from './scene/stage.js';
import { Trails, leafJoints } from './scene/trails.js';
import { DanceLoop } from './dance/dance-loop.js';
import { restSkeleton } from './scene/rest-skeleton.js';
import { DescriptorPlot } from './hud/descriptor-plot.js';
import { loadGrooveNet } from './wasm-loader.js';
import { AudioEngine } from './audio/engine.js';
import { SongElement } from './audio/song-element.js';
import { SilenceWatch } from './audio/silence-watch.js';
import { VideoRecorder } from './record/video-recorder.js';
import { setUpPanels } from './hud/panels.js';
import { StyleMeter } from './hud/style-meter.js';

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
const styleMeter = new StyleMeter($('style-heard'));
let plottedIndices = [0, 0, 0];

let latestRms = 0;
let framesReceived = 0;
let dance = null;      // the DanceLoop of the chosen model, once loaded
let silence = null;    // the SilenceWatch of the song that plays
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
    if (engine.sourceKind === 'file' && silence?.push(latestRms)) refuseSilent(nowPlaying);
    plottedIndices.forEach((index, k) => { plotValues[k] = message.values[index]; });
    plot.push(plotValues);
    if (dance && engine.sourceKind) {
      const now = performance.now() / 1000;
      dance.onDescriptorFrame(message.values, now, engine.lateness(message));
    }
  },
  onError: (error) => showStatus(error.message, { error: true }),
  onStopped: () => { finishRecording(); updateControls(); },
  onEnded: ({ name, at, error }) => {
    if (name !== nowPlaying) return;
    nowPlaying = null;
    if (silence?.silentSoFar) showStatus(`${name} is silent: there is nothing to dance to`, { error: true });
    else if (error) showStatus(`${name} stopped at ${clock(at)}: the browser could not read further (${error.message}); drop another song`, { error: true });
    else if (dance?.styles.length > 0 && dance.styleEvidence < 1) showStatus(`Finished ${name}: too short to settle a style (the model listens for about 6 s), so its styles stayed blended; drop another song.`);
    else showStatus(`Finished ${name}: drop another song.`);
  },
});

// Nothing to dance to in the first seconds of a song: stop it, say so, and wait for the next.
function refuseSilent(name) {
  dropGeneration += 1;
  nowPlaying = null;
  engine.stop();
  showStatus(`${name} is silent: there is nothing to dance to`, { error: true });
}

function updateControls() {
  const state = engine.state;
  $('play-pause').disabled = state === 'stopped';
  $('play-pause').textContent = state === 'paused' ? 'Play' : 'Pause';
  $('stop').disabled = state === 'stopped';
  $('record').disabled = engine.sourceKind !== 'file' && !recorder.recording;
  $('record').textContent = recorder.recording ? 'Stop recording' : 'Record a video';
  $('record').setAttribute('aria-pressed', String(recorder.recording));
}

// The video of the dance (stage and song), made while a song plays; tests take the file instead.
const recorder = new VideoRecorder($('stage'), engine);
$('record').hidden = !VideoRecorder.supported;
let deliverRecording = ({ blob }) => download(blob, 'groovenet-dance.webm');
async function finishRecording() {
  if (!recorder.recording) return;
  try {
    const recording = await recorder.stop();
    updateControls();
    if (recording) deliverRecording(recording);
  } catch (error) {
    showStatus(`The recording failed: ${error.message}`, { error: true });
  }
}
$('record').addEventListener('click', async () => {
  if (recorder.recording) { await finishRecording(); return; }
  try {
    await recorder.start();
    if (engine.state === 'paused') recorder.pause();
  } catch (error) {
    showStatus(`Cannot record: ${error.message}`, { error: true });
  }
  updateControls();
});

function download(blob, name) {
  const link = Object.assign(document.createElement('a'), { href: URL.createObjectURL(blob), download: name });
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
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
  if (dance && dance.styles.length > 0) styleMeter.show(dance.styleProbabilities(), dance.frames > 0 ? dance.styleEvidence : 0);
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
  styleMeter.setStyles(dance.styles);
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

// A song streams (SongElement), so its length costs no memory: any length plays. One shorter than
// this would end before the analysis has a frame to dance to.
const MIN_SECONDS = 0.5;
const MODEL_MAGIC = 'GRVNFCRB';

const megabytes = (bytes) => `${(bytes / 1e6).toFixed(bytes < 1e7 ? 1 : 0)} MB`;
const clock = (seconds) => `${Math.floor(seconds / 60)}:${String(Math.floor(seconds % 60)).padStart(2, '0')}`;

// Timestamps (performance.now(), ms) of the latest drop, for the end-to-end tests' budgets.
const timeline = { name: null, dropped: null, opened: null, playing: null, firstStep: null, firstDrawn: null };

// Only the newest drop plays: a slow opening of an earlier file must not start after it.
let dropGeneration = 0;
let nowPlaying = null;
async function playFile(file) {
  if (!file) return;
  const generation = ++dropGeneration;
  Object.assign(timeline, { name: file.name, dropped: performance.now(), opened: null, playing: null, firstStep: null, firstDrawn: null });
  let opening = null;     // the SongElement, until the engine owns it
  try {
    if (file.size === 0) throw new Error(`${file.name} is empty`);
    // The song opens while its first bytes are read to tell a model file: a song starts sooner.
    opening = SongElement.open(file, file.name);
    opening.catch(() => {});  // a model file is no song: its failure is never read
    const head = await file.slice(0, 8).arrayBuffer();
    if (generation !== dropGeneration) return;
    if (new TextDecoder().decode(head) === MODEL_MAGIC) {
      await useDroppedModel(file);
      return;
    }
    showStatus(`Opening ${file.name} (${megabytes(file.size)})…`, { error: false });
    const song = await opening;
    if (generation !== dropGeneration) return;
    timeline.opened = performance.now();
    if (song.duration < MIN_SECONDS) throw new Error(`${file.name}: too short to dance to (${song.duration.toFixed(2)} s; the page needs ${MIN_SECONDS} s or more)`);
    plot.clear();
    dance?.reset();
    silence = new SilenceWatch(engine.analysis.fps);
    nowPlaying = file.name;
    opening = null;  // the engine owns the song now, and closes it when it stops
    await engine.play(song);
    if (generation !== dropGeneration) return;
    timeline.playing = performance.now();
    showStatus(`Playing ${file.name}${Number.isFinite(song.duration) ? ` (${Math.round(song.duration)} s)` : ''}`);
  } catch (error) {
    if (generation === dropGeneration) {
      nowPlaying = null;
      showStatus(error.message, { error: true });
    }
  } finally {
    opening?.then((song) => song.close(), () => {});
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
  if (engine.state === 'paused') {
    await engine.resume();
    recorder.resume();
  } else {
    recorder.pause();
    await engine.pause();
  }
  updateControls();
});
// The free song the site ships (scripts/build-site.mjs copies it in): played as a dropped file.
$('sample').addEventListener('click', async () => {
  const url = $('sample').dataset.src;
  const name = url.split('/').pop();
  try {
    const response = await fetch(url);
    if (!response.ok) throw new Error(`HTTP ${response.status}`);
    const blob = await response.blob();
    await playFile(new File([blob], name, { type: blob.type }));
  } catch (error) {
    showStatus(`The sample ${name} could not be loaded: ${error.message}`, { error: true });
  }
});
$('stop').addEventListener('click', () => { dropGeneration += 1; nowPlaying = null; engine.stop(); showStatus('Stopped: drop a song.'); });
$('microphone').addEventListener('click', async () => {
  dropGeneration += 1;
  nowPlaying = null;
  silence = null;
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
    download(new Blob([dance.bvh()], { type: 'text/plain' }), 'groovenet-dance.bvh');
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
    recorder,
    // Where a finished recording goes (a download); the tests take it instead.
    setRecordingSink: (sink) => { deliverRecording = sink; },
  },
}));
