#!/usr/bin/env node
// Assembles the static site: web/ as it is, the WASM modules and their JS facade under wasm/,
// Three.js from node_modules under vendor/three/, the default model under models/, and the sample
// song with its credits under sample/. The result is a folder of static files that any static
// host can serve.
// With esbuild (Debian's `esbuild`, which scripts/setup installs) the page's modules, Three.js and
// the WASM loader are bundled, tree-shaken and minified into main.js, and the worklet with its
// loader into audio/descriptor-worklet.js; the sources they came from are left out. --no-bundle
// (or no esbuild) copies the modules as they are. Also writes files.json (every file, for the
// service worker sw.js, whose VERSION becomes a hash of the site), and brotli and gzip copies
// (.br, .gz) of the code, text and model files, which scripts/serve.mjs sends to browsers that
// accept them.
//   node scripts/build-site.mjs [--wasm-dir build/wasm/wasm] [--out build/wasm/site] [--no-bundle]
// The WASM build runs it as its `site` target.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { cpSync, existsSync, mkdirSync, readdirSync, readFileSync, rmSync, renameSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { brotliCompressSync, constants as zlibConstants, gzipSync } from 'node:zlib';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { values } = parseArgs({
  options: {
    'wasm-dir': { type: 'string', default: path.join(root, 'build', 'wasm', 'wasm') },
    out: { type: 'string', default: path.join(root, 'build', 'wasm', 'site') },
    'no-bundle': { type: 'boolean', default: false },
  },
});
const out = path.resolve(values.out);
const wasmDir = path.resolve(values['wasm-dir']);
const three = path.join(root, 'node_modules', 'three', 'build');

// The default model is named once, in models/default-model: the CLI dances with it when no -m is given.
const defaultModel = readFileSync(path.join(root, 'models', 'default-model'), 'utf8').split('\n')[0].trim();
const defaultPath = path.join(root, 'models', defaultModel);
// The page also offers the model that dances the style it hears in the music, and shows it.
const offeredModels = [defaultModel, 'tang-style.gnm'];
for (const [what, file] of [['the WASM build', path.join(wasmDir, 'groovenet.mjs')], ['Three.js (npm ci)', path.join(three, 'three.module.js')]]) {
  if (!existsSync(file)) {
    console.error(`build-site: ${file} is missing: run scripts/setup and build ${what} first`);
    process.exit(1);
  }
}
for (const model of offeredModels) {
  const file = path.join(root, 'models', model);
  if (!existsSync(file)) {
    console.error(`build-site: ${file} is missing: the site ships it (${model === defaultModel ? "the page's default model" : 'a model the page offers'})`);
    process.exit(1);
  }
}
// The page's "Try a sample" song: free music from Debian's extremetuxracer-data, copied from the
// installed package (never committed). Without it the build fails rather than ship a page whose
// button fetches nothing: scripts/setup installs the package.
const sampleSong = '/usr/share/games/etr/music/race1-jt.ogg';
const sampleCopyright = '/usr/share/doc/extremetuxracer-data/copyright';
const gpl2 = '/usr/share/common-licenses/GPL-2';
for (const file of [sampleSong, sampleCopyright, gpl2]) {
  if (!existsSync(file)) {
    console.error(`build-site: ${file} is missing: the site ships the sample song race1-jt.ogg and its licence from Debian's extremetuxracer-data (scripts/setup installs it)`);
    process.exit(1);
  }
}

// Build beside the destination, then swap, so a half-built site is never served.
const staging = `${out}.tmp`;
rmSync(staging, { recursive: true, force: true });
mkdirSync(staging, { recursive: true });
cpSync(path.join(root, 'web'), staging, { recursive: true });
mkdirSync(path.join(staging, 'wasm'));
for (const file of readdirSync(wasmDir)) {
  if (/\.(mjs|wasm)$/.test(file)) cpSync(path.join(wasmDir, file), path.join(staging, 'wasm', file));
}
cpSync(path.join(root, 'wasm', 'groovenet.js'), path.join(staging, 'wasm', 'groovenet.js'));
mkdirSync(path.join(staging, 'vendor', 'three'), { recursive: true });
for (const file of ['three.module.js', 'three.core.js']) cpSync(path.join(three, file), path.join(staging, 'vendor', 'three', file));
cpSync(path.join(root, 'node_modules', 'three', 'LICENSE'), path.join(staging, 'vendor', 'three', 'LICENSE'));
// models/: the models the page offers, the default first, and the index the page reads its model
// list from. Cards, reports and the other models stay out of the site; a visitor drops any other
// .gnm on the page.
mkdirSync(path.join(staging, 'models'));
const models = offeredModels.map((model) => {
  cpSync(path.join(root, 'models', model), path.join(staging, 'models', model));
  return { file: model, name: model.replace(/\.gnm$/, ''), bytes: statSync(path.join(root, 'models', model)).size };
});
writeFileSync(path.join(staging, 'models', 'index.json'), `${JSON.stringify(models, null, 1)}\n`);
// sample/: the song index.html's sample button names, its credit, and the package's licence terms.
mkdirSync(path.join(staging, 'sample'));
cpSync(sampleSong, path.join(staging, 'sample', path.basename(sampleSong)));
writeFileSync(path.join(staging, 'sample', 'CREDITS.txt'), `race1-jt.ogg ("Race 1"), the page's sample song
Composed by Joseph Toscano <scarjt@pcom.net> for Extreme Tux Racer.
Licence: GNU General Public License, version 2 or later (GPL-2+); its text is in GPL-2.txt beside this file.
Copied unchanged from Debian's extremetuxracer-data package (${sampleSong}).

The package's copyright file (${sampleCopyright}) follows.

${readFileSync(sampleCopyright, 'utf8')}`);
cpSync(gpl2, path.join(staging, 'sample', 'GPL-2.txt'));

function findEsbuild() {
  for (const candidate of [process.env.ESBUILD, '/usr/bin/esbuild', path.join(root, 'node_modules', '.bin', 'esbuild')]) {
    if (candidate && existsSync(candidate)) return candidate;
  }
  return null;
}
const esbuild = values['no-bundle'] ? null : findEsbuild();
if (!esbuild && !values['no-bundle']) console.warn('build-site: esbuild not found (scripts/setup installs it): the site is not bundled or minified');
if (esbuild) {
  // Emscripten's loader names node's modules for its node branch, which the page never takes.
  const nodeModules = ['fs', 'path', 'crypto', 'url', 'module', 'worker_threads'].map((m) => `--external:${m}`);
  const bundle = (entry, outfile) => execFileSync(esbuild, [path.join(staging, entry), '--bundle', '--minify', '--format=esm',
    '--target=es2020,chrome100', '--legal-comments=none', '--log-level=warning', ...nodeModules, `--outfile=${path.join(staging, outfile)}.bundle`], { stdio: 'inherit' });
  bundle('main.js', 'main.js');
  bundle('audio/descriptor-worklet.js', 'audio/descriptor-worklet.js');
  for (const file of ['main.js', 'audio/descriptor-worklet.js']) renameSync(path.join(staging, `${file}.bundle`), path.join(staging, file));
  // What the bundles hold need not be served.
  for (const part of ['scene', 'dance', 'hud', 'record', 'audio/engine.js', 'audio/song-element.js', 'audio/silence-watch.js', 'wasm-loader.js', 'wasm/groovenet.mjs', 'wasm/groovenet-worklet.mjs',
    'wasm/groovenet.js', 'vendor/three/three.module.js', 'vendor/three/three.core.js']) rmSync(path.join(staging, part), { recursive: true, force: true });
}

// files.json and the service worker's version: every file, and a hash of them all.
function listFiles(dir, prefix = '') {
  return readdirSync(dir, { withFileTypes: true }).sort((a, b) => a.name.localeCompare(b.name)).flatMap((entry) =>
    entry.isDirectory() ? listFiles(path.join(dir, entry.name), `${prefix}${entry.name}/`) : [`${prefix}${entry.name}`]);
}
const files = listFiles(staging).filter((file) => file !== 'sw.js');
const hash = createHash('sha256');
for (const file of files) hash.update(file).update(readFileSync(path.join(staging, file)));
const version = hash.digest('hex').slice(0, 16);
writeFileSync(path.join(staging, 'files.json'), `${JSON.stringify({ version, bundled: Boolean(esbuild), files }, null, 1)}\n`);
const sw = path.join(staging, 'sw.js');
writeFileSync(sw, readFileSync(sw, 'utf8').replace("const VERSION = 'dev';", `const VERSION = '${version}';`));
// Made last, from the final files; not in files.json, since the browser decodes them into the
// file it asked for. A copy that would not be smaller is not written. The models are float
// weights: brotli's higher qualities gain nothing on them and take seconds.
for (const file of [...files, 'sw.js', 'files.json'].filter((f) => /\.(wasm|m?js|css|html|json|svg|md|gnm|txt)$/.test(f))) {
  const bytes = readFileSync(path.join(staging, file));
  const quality = file.endsWith('.gnm') ? 5 : 11;
  const copies = {
    br: brotliCompressSync(bytes, { params: { [zlibConstants.BROTLI_PARAM_QUALITY]: quality, [zlibConstants.BROTLI_PARAM_SIZE_HINT]: bytes.length } }),
    gz: gzipSync(bytes, { level: 9 }),
  };
  for (const [extension, copy] of Object.entries(copies)) {
    if (copy.length < bytes.length) writeFileSync(path.join(staging, `${file}.${extension}`), copy);
  }
}
rmSync(out, { recursive: true, force: true });
renameSync(staging, out);
console.log(`build-site: ${out}`);
