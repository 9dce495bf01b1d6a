// Tier 3: the production site's budget, before compression (scripts/build-site.mjs bundles and
// minifies it): its WASM and JavaScript at most 1.5 MB, and the whole site with the default
// model at most 3 MB. The site ships only what the page runs: the default model alone, no model
// cards, no test hooks.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { projectRoot } from './wasm-module.mjs';

const siteDir = process.env.GROOVENET_SITE_DIR ?? path.join(projectRoot, 'build', 'wasm', 'site');
const skip = !existsSync(siteDir) && `${siteDir} is missing: build the WASM target first`;
const CODE_BUDGET = 1.5e6;
const SITE_BUDGET = 3e6;

// Every file a browser may be sent as itself: precompressed copies (.br, .gz) stand for their
// original, and a sample song, should the site carry one, is not the page's to count.
function siteFiles(dir = siteDir, prefix = '') {
  return readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? siteFiles(path.join(dir, e.name), `${prefix}${e.name}/`) : [`${prefix}${e.name}`]))
    .filter((f) => !/\.(br|gz)$/.test(f) && !/\.(ogg|mp3|wav|flac|opus|m4a)$/i.test(f));
}
const sizeOf = (files) => files.map((f) => [f, statSync(path.join(siteDir, f)).size]).sort((a, b) => b[1] - a[1]);
const total = (sizes) => sizes.reduce((sum, [, n]) => sum + n, 0);
const listed = (sizes) => sizes.map(([f, n]) => `${f} ${(n / 1e3).toFixed(0)} kB`).join(', ');

test('the site\'s WASM and JavaScript fit in 1.5 MB, and the whole site with the default model in 3 MB', { skip }, () => {
  const manifest = JSON.parse(readFileSync(path.join(siteDir, 'files.json'), 'utf8'));
  assert.equal(manifest.bundled, true, 'the site is not bundled: install esbuild (scripts/setup does) and rebuild');
  const files = siteFiles();
  const code = sizeOf(files.filter((f) => /\.(js|mjs|wasm)$/.test(f)));
  const site = sizeOf(files);
  const message = `site WASM + JS ${(total(code) / 1e6).toFixed(3)} MB (budget 1.5: ${listed(code)}); ` +
    `whole site ${(total(site) / 1e6).toFixed(3)} MB (budget 3, ${files.length} files, largest ${listed(site.slice(0, 3))})`;
  console.log(`# ${message}`);
  assert.ok(total(code) <= CODE_BUDGET, message);
  assert.ok(total(site) <= SITE_BUDGET, message);
  // Every file the page loads is in the site and in the service worker's list.
  for (const file of ['index.html', 'main.js', 'audio/descriptor-worklet.js', 'wasm/groovenet.wasm', 'wasm/groovenet-worklet.wasm', 'models/index.json', 'models/tang-beat-timbre.gnm']) {
    assert.ok(manifest.files.includes(file), `${file} is not in files.json`);
  }
});

// The page starts with the index's first model, which must be the default README.md names; the
// other shipped models and the cards stay out of the site.
test('the site carries the default model alone, and its index offers it', { skip }, () => {
  const index = JSON.parse(readFileSync(path.join(siteDir, 'models', 'index.json'), 'utf8'));
  assert.deepEqual(index.map((m) => m.file), ['tang-beat-timbre.gnm']);
  assert.equal(index[0].bytes, statSync(path.join(projectRoot, 'models', 'tang-beat-timbre.gnm')).size);
  assert.deepEqual(siteFiles().filter((f) => f.startsWith('models/')).sort(), ['models/index.json', 'models/tang-beat-timbre.gnm']);
  assert.match(readFileSync(path.join(projectRoot, 'README.md'), 'utf8'), /`models\/tang-beat-timbre\.gnm`[^.]*is\s+what\s+the\s+page\s+dances\s+with/);
});

// The e2e harness injects the page's test hooks (tests/e2e/page-hooks.js): no served file has them.
test('the site ships no test hooks', { skip }, () => {
  const withHooks = siteFiles().filter((f) => /\.(js|mjs|html)$/.test(f) && readFileSync(path.join(siteDir, f), 'utf8').includes('grooveNetDebug'));
  assert.deepEqual(withHooks, []);
});
