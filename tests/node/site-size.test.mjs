// Tier 3: the production site's size budget: its WASM and JavaScript, models excluded, at most
// 1.5 MB before compression (the site is bundled and minified by scripts/build-site.mjs); and its
// model index, which puts the default first.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { projectRoot } from './wasm-module.mjs';

const siteDir = process.env.GROOVENET_SITE_DIR ?? path.join(projectRoot, 'build', 'wasm', 'site');
const BUDGET = 1.5e6;

function walk(dir, prefix = '') {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? walk(path.join(dir, e.name), `${prefix}${e.name}/`) : [`${prefix}${e.name}`]));
}

test('the site\'s WASM and JavaScript, models excluded, fit in 1.5 MB', { skip: !existsSync(siteDir) && `${siteDir} is missing: build the WASM target first` }, () => {
  const manifest = JSON.parse(readFileSync(path.join(siteDir, 'files.json'), 'utf8'));
  assert.equal(manifest.bundled, true, 'the site is not bundled: install esbuild (scripts/setup does) and rebuild');
  const code = walk(siteDir).filter((f) => !f.startsWith('models/') && /\.(js|mjs|wasm)$/.test(f));
  const sizes = code.map((f) => [f, statSync(path.join(siteDir, f)).size]).sort((a, b) => b[1] - a[1]);
  const total = sizes.reduce((sum, [, n]) => sum + n, 0);
  console.log(`# site WASM + JS: ${(total / 1e6).toFixed(3)} MB (budget 1.5): ${sizes.map(([f, n]) => `${f} ${(n / 1e3).toFixed(0)} kB`).join(', ')}`);
  assert.ok(total <= BUDGET, `${total} bytes of WASM and JS`);
  // Every file the page loads is in the site and in the service worker's list.
  for (const file of ['index.html', 'main.js', 'audio/descriptor-worklet.js', 'wasm/groovenet.wasm', 'wasm/groovenet-worklet.wasm', 'models/index.json']) {
    assert.ok(manifest.files.includes(file), `${file} is not in files.json`);
  }
});

// The page starts with the index's first model, so the default README.md names must come first,
// and every model in models/ must be offered.
test('the site offers every shipped model, the default first', { skip: !existsSync(siteDir) && `${siteDir} is missing: build the WASM target first` }, () => {
  const index = JSON.parse(readFileSync(path.join(siteDir, 'models', 'index.json'), 'utf8'));
  const shipped = readdirSync(path.join(projectRoot, 'models')).filter((f) => f.endsWith('.gnm')).sort();
  assert.deepEqual(index.map((m) => m.file).sort(), shipped);
  assert.equal(index[0].file, 'tang-beat-timbre.gnm');
  assert.match(readFileSync(path.join(projectRoot, 'README.md'), 'utf8'), /`models\/tang-beat-timbre\.gnm`[^.]*is\s+what\s+the\s+page\s+dances\s+with/);
});
