// WASM ms/frame of the Dancer under node, for a model file written by the native bench:
//   build/native/bin/groovenet bench --no-training --save-model /tmp/bench.gnm
//   node --no-experimental-fetch bench/fcrbm_wasm_bench.mjs /tmp/bench.gnm [frames] [rounds] [gibbs]
// Same inputs as native/commands/bench.cpp; prints the median over rounds.
import { readFileSync } from 'node:fs';
import { performance } from 'node:perf_hooks';
import { loadGrooveNetForModel, benchHistory, benchContext } from '../tests/node/fcrbm-wasm-loader.mjs';

const [modelPath, framesArg = '300', roundsArg = '5', gibbsArg = '30'] = process.argv.slice(2);
if (!modelPath) {
  console.error('usage: fcrbm_wasm_bench.mjs MODEL.gnm [frames] [rounds] [gibbs]');
  process.exit(2);
}
const frames = Number(framesArg), rounds = Number(roundsArg), gibbs = Number(gibbsArg);
const gn = await loadGrooveNetForModel();
const model = new gn.FcrbmModel(new Uint8Array(readFileSync(modelPath)), modelPath);
const setupStart = performance.now();
const dancer = new gn.Dancer(model, { gibbsIterations: gibbs, initNoise: 0.05, seed: 1 });
const setupMs = performance.now() - setupStart;
const contexts = Array.from({ length: frames }, (_, t) => benchContext(model.context, t));
// Wall time, and the process's CPU time (user + system, as the native bench's std::clock): on a
// shared machine the CPU time is the fairer figure for this single-threaded loop.
const perFrame = [], perFrameCpu = [];
for (let r = 0; r <= rounds; ++r) {
  dancer.historyView().set(benchHistory(model.visible, model.order));
  dancer.seedHistory();
  const start = performance.now(), cpuStart = process.cpuUsage();
  for (let t = 0; t < frames; ++t) {
    dancer.contextView().set(contexts[t]);
    dancer.step();
  }
  const cpu = process.cpuUsage(cpuStart);
  if (r > 0) perFrame.push((performance.now() - start) / frames);
  if (r > 0) perFrameCpu.push((cpu.user + cpu.system) / 1000 / frames);
}
perFrame.sort((a, b) => a - b);
perFrameCpu.sort((a, b) => a - b);
console.log(`WASM (node ${process.version}) Dancer D=${model.visible} H=${model.hidden} F=${model.factors} N=${model.order} K=${model.context}, ${gibbs} Gibbs: ` +
  `median ${perFrame[perFrame.length >> 1].toFixed(4)} ms/frame wall, ${perFrameCpu[perFrameCpu.length >> 1].toFixed(4)} ms/frame CPU over ${rounds} rounds of ${frames} frames (setup ${setupMs.toFixed(0)} ms)`);
dancer.delete();
model.delete();
