// Boots the page: the scene with the avatar, the WASM core, the audio engine, the drop zone,
// the controls and the HUD.
import { Stage } from './scene/stage.js';
import { Trails } from './scene/trails.js';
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
const trailJoints = ['head', 'left_hand', 'right_hand', 'left_toe', 'right_toe'].map((name) => restSkeleton.names.indexOf(name));
const trails = new Trails(trailJoints);
stage.scene.add(trails.group);
const plot = new DescriptorPlot($('hud-plot'), [{ name: 'rms', color: '#4ff3ff' }]);

let latestRms = 0;
let framesReceived = 0;
const engine = new AudioEngine({
  onFrame: (message) => {
    if (message.type !== 'frame') return;
    latestRms = message.rms;
    framesReceived += 1;
    plot.push([message.rms]);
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
  trails.push(stage.avatar.positions);
  $('hud-fps').textContent = stage.fps.toFixed(0);
  $('hud-rms').textContent = latestRms.toFixed(3);
  plot.draw();
});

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
$('file-input').addEventListener('change', (e) => playFile(e.target.files[0]));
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

const ready = loadGrooveNet().then((grooveNet) => {
  $('hud-wasm').textContent = grooveNet.version();
  showStatus('Ready: drop a song.');
  return grooveNet;
}).catch((error) => {
  showStatus(`Could not load the WASM core: ${error.message}`, { error: true });
  throw error;
});

// A small surface for the end-to-end tests and for people poking at the page in devtools.
window.grooveNetDebug = {
  ready: ready.then((grooveNet) => ({ version: grooveNet.version() })),
  fps: () => stage.fps,
  state: () => ({ playback: engine.state, source: engine.sourceKind, framesReceived, rms: latestRms, status: statusLine.textContent, error: statusLine.classList.contains('error') }),
  setAvatarVisible: (visible) => { stage.avatar.group.visible = visible; trails.group.visible = visible; },
  // Plays a tone through the descriptor worklet and resolves with the RMS frames it posted.
  async probeWorklet({ frequency = 440, amplitude = 0.5, seconds = 0.5 } = {}) {
    await engine.start();
    await engine.context.resume();
    const frames = [];
    const node = await engine.createDescriptorNode((message) => { if (message.type === 'frame') frames.push(message.rms); });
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
