#!/usr/bin/env node
// Assembles the static site: web/ as it is, the WASM modules and their JS facade under wasm/,
// Three.js from node_modules under vendor/three/, and the shipped models under models/. The
// result is a folder of static files that any static host can serve.
//   node scripts/build-site.mjs [--wasm-dir build/wasm/wasm] [--out build/wasm/site]
// The WASM build runs it as its `site` target.
import { cpSync, existsSync, mkdirSync, readdirSync, rmSync, renameSync, statSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { values } = parseArgs({
  options: {
    'wasm-dir': { type: 'string', default: path.join(root, 'build', 'wasm', 'wasm') },
    out: { type: 'string', default: path.join(root, 'build', 'wasm', 'site') },
  },
});
const out = path.resolve(values.out);
const wasmDir = path.resolve(values['wasm-dir']);
const three = path.join(root, 'node_modules', 'three', 'build');

for (const [what, file] of [['the WASM build', path.join(wasmDir, 'groovenet.mjs')], ['Three.js (npm ci)', path.join(three, 'three.module.js')]]) {
  if (!existsSync(file)) {
    console.error(`build-site: ${file} is missing: run scripts/setup and build ${what} first`);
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
// models/: every shipped model with its card, and an index the page reads to offer the choice.
mkdirSync(path.join(staging, 'models'));
const models = [];
if (existsSync(path.join(root, 'models'))) {
  for (const file of readdirSync(path.join(root, 'models')).sort()) {
    cpSync(path.join(root, 'models', file), path.join(staging, 'models', file), { recursive: true });
    if (file.endsWith('.gnm')) models.push({ file, name: file.replace(/\.gnm$/, ''), bytes: statSync(path.join(root, 'models', file)).size });
  }
}
writeFileSync(path.join(staging, 'models', 'index.json'), `${JSON.stringify(models, null, 1)}\n`);
rmSync(out, { recursive: true, force: true });
renameSync(staging, out);
console.log(`build-site: ${out}`);
