// Boots the page: the scene with the avatar, the WASM core, the audio engine and the drop zone.
import { Stage } from './scene/stage.js';
import { restSkeleton } from './scene/rest-skeleton.js';
import { loadGrooveNet } from './wasm-loader.js';
import { AudioEngine } from './audio/engine.js';

const $ = (id) => document.getElementById(id);
const statusLine = $('status');

function showStatus(message, { error = false } = {}) {
  statusLine.textContent = message;
  statusLine.classList.toggle('error', error);
}

const stage = new Stage($('stage'), restSkeleton);
let latestRms = 0;
const engine = new AudioEngine({
  onFrame: (message) => { if (message.type === 'frame') latestRms = message.rms; },
  onError: (error) => showStatus(error.message, { error: true }),
});

stage.onFrame(() => {
  $('hud-fps').textContent = stage.fps.toFixed(0);
  $('hud-rms').textContent = latestRms.toFixed(3);
  $('hud-level').value = latestRms;
});

async function playFile(file) {
  if (!file) return;
  showStatus(`Decoding ${file.name}…`);
  try {
    const buffer = await engine.decode(file);
    if (buffer.duration < 0.5) throw new Error(`${file.name}: too short to dance to (${buffer.duration.toFixed(2)} s)`);
    await engine.play(buffer);
    showStatus(`Playing ${file.name} (${buffer.duration.toFixed(0)} s)`);
  } catch (error) {
    showStatus(error.message, { error: true });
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
  setAvatarVisible: (visible) => { stage.avatar.group.visible = visible; },
  playFile,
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
