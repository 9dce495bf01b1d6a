// Loads the page's WASM module (the core compiled with emcc) from the site's wasm/ folder
// (relative to the page: the production site bundles this module into main.js).
import createGrooveNet from './wasm/groovenet.mjs';

export function loadGrooveNet() {
  return createGrooveNet({ locateFile: (file) => new URL(`wasm/${file}`, document.baseURI).href });
}
