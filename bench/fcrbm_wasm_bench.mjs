// WASM ms/frame of the page's Performer under node: one model step per descriptor frame, as the
// page takes them. Compare with the native figure of the same model file:
//   build/native/bin/groovenet bench --no-training --no-reference --model models/tang-beat-timbre.gnm
//   node --no-experimental-fetch bench/fcrbm_wasm_bench.mjs [MODEL.gnm] [frames] [rounds] [gibbs]
// The model defaults to the page's (models/tang-beat-timbre.gnm); it must be a full model file
// (skeleton and descriptor layout), as the Performer needs. Prints the median over rounds.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { loadGrooveNet, projectRoot } from '../tests/node/wasm-module.mjs';

const [modelPath = path.join(projectRoot, 'models', 'tang-beat-timbre.gnm'), framesArg = '300', roundsArg = '5', gibbsArg = '30'] = process.argv.slice(2);
const frames = Number(framesArg), rounds = Number(roundsArg), gibbs = Number(gibbsArg);
const gn = await loadGrooveNet();
const setupStart = performance.now();
const performer = new gn.Performer(new Uint8Array(readFileSync(modelPath)), gibbs, 1);
const setupMs = performance.now() - setupStart;
// Deterministic descriptor frames that move (a pattern model takes a label instead).
const inputs = Array.from({ length: frames }, (_, t) =>
  Float32Array.from({ length: performer.descriptorDimension }, (_, k) => Math.sin(0.1 * t + 0.5 * k)));
const step = performer.labelCount > 0
  ? () => performer.stepLabel(0)
  : (t) => { performer.inputView().set(inputs[t]); performer.step(); };
// Wall time, and the process's CPU time (user + system, as the native bench's std::clock): on a
// shared machine the CPU time is the fairer figure for this single-threaded loop.
const perFrame = [], perFrameCpu = [];
for (let r = 0; r <= rounds; ++r) {
  performer.reset();
  const start = performance.now(), cpuStart = process.cpuUsage();
  for (let t = 0; t < frames; ++t) step(t);
  const cpu = process.cpuUsage(cpuStart);
  if (r > 0) perFrame.push((performance.now() - start) / frames);
  if (r > 0) perFrameCpu.push((cpu.user + cpu.system) / 1000 / frames);
}
perFrame.sort((a, b) => a - b);
perFrameCpu.sort((a, b) => a - b);
console.log(`WASM (node ${process.version}) Performer ${path.basename(modelPath)}, ${gibbs} Gibbs: ` +
  `median ${perFrame[perFrame.length >> 1].toFixed(4)} ms/frame wall, ${perFrameCpu[perFrameCpu.length >> 1].toFixed(4)} ms/frame CPU over ${rounds} rounds of ${frames} frames (setup ${setupMs.toFixed(0)} ms)`);
performer.delete();
