// Loads the page/node WASM module (build/wasm/wasm/groovenet.mjs) in node for tier-3 tests.
// emscripten 3.1.6's ES-module loader expects CommonJS globals in node and, with node 20's
// global fetch, would fetch the .wasm by file path: so the globals are set here and the bytes
// are read and handed over as wasmBinary (../shared/notes/toolchain.md).
import { createRequire } from 'node:module';
import { readFileSync, existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const projectRoot = path.resolve(here, '..', '..');
export const wasmDir = process.env.GROOVENET_WASM_DIR ?? path.join(projectRoot, 'build', 'wasm', 'wasm');
export const nativeCli = path.join(process.env.GROOVENET_NATIVE_BUILD_DIR ?? path.join(projectRoot, 'build', 'native'), 'bin', 'groovenet');
export const sharedData = path.resolve(projectRoot, '..', 'shared', 'data');

export async function loadGrooveNet() {
  const modulePath = path.join(wasmDir, 'groovenet.mjs');
  if (!existsSync(modulePath)) throw new Error(`${modulePath} is missing: build the WASM module first (scripts/test does)`);
  globalThis.require ??= createRequire(import.meta.url);
  globalThis.__dirname ??= wasmDir;
  const { default: createGrooveNet } = await import(pathToFileURL(modulePath).href);
  return createGrooveNet({ wasmBinary: readFileSync(path.join(wasmDir, 'groovenet.wasm')) });
}

// Runs fn(object) and always frees the embind object, as every test must.
export function using(object, fn) {
  try {
    return fn(object);
  } finally {
    object.delete();
  }
}
