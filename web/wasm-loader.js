// Loads the page's WASM module (the core compiled with emcc) next to this file.
import createGrooveNet from './wasm/groovenet.mjs';

export function loadGrooveNet() {
  return createGrooveNet({ locateFile: (file) => new URL(`./wasm/${file}`, import.meta.url).href });
}
