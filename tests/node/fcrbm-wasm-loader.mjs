// Loads the page/node WASM module in node for the FCRBM tests and the WASM benchmark.
// (A small loader of its own: emscripten 3.1.6's ES module needs CommonJS globals in node, and
// the .wasm bytes handed over as wasmBinary; ../shared/notes/toolchain.md.)
import { createRequire } from 'node:module';
import { readFileSync, existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const projectRoot = path.resolve(here, '..', '..');
export const wasmDir = process.env.GROOVENET_WASM_DIR ?? path.join(projectRoot, 'build', 'wasm', 'wasm');

export async function loadGrooveNetForModel() {
  const modulePath = path.join(wasmDir, 'groovenet.mjs');
  if (!existsSync(modulePath)) throw new Error(`${modulePath} is missing: build the WASM module first`);
  globalThis.require ??= createRequire(import.meta.url);
  globalThis.__dirname ??= wasmDir;
  const { default: createGrooveNet } = await import(pathToFileURL(modulePath).href);
  return createGrooveNet({ wasmBinary: readFileSync(path.join(wasmDir, 'groovenet.wasm')) });
}

// The deterministic bench inputs (native/commands/bench.cpp: history_value, context_value).
export function benchHistory(visible, order) {
  const history = new Float32Array(visible * order);
  for (let n = 0; n < order; ++n)
    for (let d = 0; d < visible; ++d) history[n * visible + d] = Math.fround(0.5 * Math.sin(Math.fround(Math.fround(0.37 * d) + Math.fround(0.11 * n))));
  return history;
}
export function benchContext(context, t) {
  const out = new Float32Array(context);
  for (let k = 0; k < context; ++k) out[k] = Math.sin(Math.fround(Math.fround(0.1 * t) + Math.fround(0.5 * k)));
  return out;
}
