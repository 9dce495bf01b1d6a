// Makes a label-mode model file for tests from a dancing (descriptor-driven) one: the same
// skeleton, motion normaliser and FCRBM weights, dims.labels = n, and a label matrix L (n x K)
// whose row i is a fixed pseudo-random context: the label then stands in for a kind of music,
// and each label gives its own dance. Written here, in the test, so that no label-mode model is
// committed. withPlayback() rewrites a model's playback section the same way. The file format is
// core/model/model_file.hpp's: magic, version, header length, JSON header, 64-byte aligned
// float32 tensors.
const MAGIC = 'GRVNFCRB';

function alignUp(n) { return Math.ceil(n / 64) * 64; }

export function readModelHeader(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const magic = new TextDecoder().decode(bytes.subarray(0, 8));
  if (magic !== MAGIC) throw new Error('not a GrooveNet model file');
  const length = view.getUint32(12, true);
  const header = JSON.parse(new TextDecoder().decode(bytes.subarray(16, 16 + length)));
  return { header, dataStart: alignUp(16 + length) };
}

// names: one per label, or null to leave the page its default names ("pattern 1" ...).
export function labelModelFrom(modelBytes, { labels = 3, names = null, seed = 7, amplitude = 2 } = {}) {
  const { header, dataStart } = readModelHeader(modelBytes);
  if (header.dims.labels !== 0) throw new Error('the model is already a label-mode model');
  const K = header.dims.context;
  const L = new Float32Array(labels * K);
  let state = seed >>> 0;
  const uniform = () => { state = (Math.imul(state, 1664525) + 1013904223) >>> 0; return state / 2 ** 32; };
  for (let i = 0; i < labels; ++i) {
    for (let k = 0; k < K - 1; ++k) L[i * K + k] = amplitude * (2 * uniform() - 1);
    L[i * K + K - 1] = 1;  // the dancing model's constant context unit
  }
  const next = structuredClone(header);
  next.dims.labels = labels;
  next.descriptor_layout = [];
  next.normalizer.audio = { mean: [], std: [] };
  if (names) next.label_names = names;
  next.provenance = { ...next.provenance, made_by: 'tests/node/label-model.mjs (label mode from a dancing model)' };
  const offset = header.data_bytes;  // a multiple of 64 already: every tensor is aligned
  next.tensors = [...header.tensors, { name: 'L', shape: [labels, K], offset }];
  next.data_bytes = alignUp(offset + L.byteLength);
  const { bytes, start } = assemble(next, modelBytes.subarray(dataStart, dataStart + header.data_bytes));
  const data = new DataView(bytes.buffer, start + offset);
  L.forEach((value, i) => data.setFloat32(4 * i, value, true));
  return bytes;
}

// The same model with `changes` merged into its header's playback section (the tensors
// untouched); a change of undefined removes that field.
export function withPlayback(modelBytes, changes) {
  const { header, dataStart } = readModelHeader(modelBytes);
  const next = structuredClone(header);
  next.playback = { ...next.playback, ...changes };
  for (const [key, value] of Object.entries(changes)) if (value === undefined) delete next.playback[key];
  return assemble(next, modelBytes.subarray(dataStart, dataStart + header.data_bytes)).bytes;
}

// A model file of `header` whose tensors start with `data` (header.data_bytes bytes in all).
function assemble(header, data) {
  const text = new TextEncoder().encode(JSON.stringify(header));
  const start = alignUp(16 + text.length);
  const bytes = new Uint8Array(start + header.data_bytes);
  bytes.set(new TextEncoder().encode(MAGIC), 0);
  const view = new DataView(bytes.buffer);
  view.setUint32(8, 1, true);
  view.setUint32(12, text.length, true);
  bytes.set(text, 16);
  bytes.set(data, start);
  return { bytes, start };
}
