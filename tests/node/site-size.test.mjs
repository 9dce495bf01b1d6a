// Tier 3: the production site's budget, before compression (scripts/build-site.mjs bundles and
// minifies it): its WASM and JavaScript at most 1.5 MB, and the whole site with the default
// model and the sample song at most 6 MB. The site ships only what the page runs: the default
// model alone, the sample song with its credits, no model cards, no test hooks.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { projectRoot } from './wasm-module.mjs';

const siteDir = process.env.GROOVENET_SITE_DIR ?? path.join(projectRoot, 'build', 'wasm', 'site');
const skip = !existsSync(siteDir) && `${siteDir} is missing: build the WASM target first`;
const CODE_BUDGET = 1.5e6;
const SITE_BUDGET = 6e6;

// Every file a browser may be sent as itself: precompressed copies (.br, .gz) stand for their
// original.
function siteFiles(dir = siteDir, prefix = '') {
  return readdirSync(dir, { withFileTypes: true })
    .flatMap((e) => (e.isDirectory() ? siteFiles(path.join(dir, e.name), `${prefix}${e.name}/`) : [`${prefix}${e.name}`]))
    .filter((f) => !/\.(br|gz)$/.test(f));
}
const sizeOf = (files) => files.map((f) => [f, statSync(path.join(siteDir, f)).size]).sort((a, b) => b[1] - a[1]);
const total = (sizes) => sizes.reduce((sum, [, n]) => sum + n, 0);
const listed = (sizes) => sizes.map(([f, n]) => `${f} ${(n / 1e3).toFixed(0)} kB`).join(', ');

test('the site\'s WASM and JavaScript fit in 1.5 MB, and the whole site with the default model and the sample song in 6 MB', { skip }, () => {
  const manifest = JSON.parse(readFileSync(path.join(siteDir, 'files.json'), 'utf8'));
  assert.equal(manifest.bundled, true, 'the site is not bundled: install esbuild (scripts/setup does) and rebuild');
  const files = siteFiles();
  const code = sizeOf(files.filter((f) => /\.(js|mjs|wasm)$/.test(f)));
  const site = sizeOf(files);
  const message = `site WASM + JS ${(total(code) / 1e6).toFixed(3)} MB (budget 1.5: ${listed(code)}); ` +
    `whole site ${(total(site) / 1e6).toFixed(3)} MB (budget 6, ${files.length} files, largest ${listed(site.slice(0, 3))})`;
  console.log(`# ${message}`);
  assert.ok(total(code) <= CODE_BUDGET, message);
  assert.ok(total(site) <= SITE_BUDGET, message);
  // Every file the page loads is in the site and in the service worker's list.
  for (const file of ['index.html', 'main.js', 'audio/descriptor-worklet.js', 'wasm/groovenet.wasm', 'wasm/groovenet-worklet.wasm', 'models/index.json', 'models/tang-beat-timbre.gnm',
    'sample/race1-jt.ogg', 'sample/CREDITS.txt', 'sample/GPL-2.txt']) {
    assert.ok(manifest.files.includes(file), `${file} is not in files.json`);
  }
});

// The page starts with the index's first model, which must be the default README.md and
// models/default-model name; the style model follows; the pattern model and the cards stay out.
test('the site carries the default model first and the style model, and its index offers them', { skip }, () => {
  const index = JSON.parse(readFileSync(path.join(siteDir, 'models', 'index.json'), 'utf8'));
  assert.deepEqual(index.map((m) => m.file), ['tang-beat-timbre.gnm', 'tang-style.gnm']);
  assert.equal(readFileSync(path.join(projectRoot, 'models', 'default-model'), 'utf8').trim(), 'tang-beat-timbre.gnm');
  assert.equal(index[0].bytes, statSync(path.join(projectRoot, 'models', 'tang-beat-timbre.gnm')).size);
  assert.deepEqual(siteFiles().filter((f) => f.startsWith('models/')).sort(), ['models/index.json', 'models/tang-beat-timbre.gnm', 'models/tang-style.gnm']);
  assert.match(readFileSync(path.join(projectRoot, 'README.md'), 'utf8'), /`models\/tang-beat-timbre\.gnm`[^.]*is\s+what\s+the\s+page\s+dances\s+with/);
});

// The e2e harness injects the page's test hooks (tests/e2e/page-hooks.js): no served file has them.
test('the site ships no test hooks', { skip }, () => {
  const withHooks = siteFiles().filter((f) => /\.(js|mjs|html)$/.test(f) && readFileSync(path.join(siteDir, f), 'utf8').includes('grooveNetDebug'));
  assert.deepEqual(withHooks, []);
});

// The sample song is the one the page's button names, copied whole, with its credit and licence.
test('the site carries the sample song the page names, with its credit and licence', { skip }, () => {
  const html = readFileSync(path.join(siteDir, 'index.html'), 'utf8');
  assert.match(html, /id="sample"[^>]*data-src="sample\/race1-jt\.ogg"/);
  assert.equal(statSync(path.join(siteDir, 'sample', 'race1-jt.ogg')).size, statSync('/usr/share/games/etr/music/race1-jt.ogg').size);
  const credits = readFileSync(path.join(siteDir, 'sample', 'CREDITS.txt'), 'utf8');
  assert.match(credits, /Joseph Toscano/);
  assert.match(credits, /GPL-2\+/);
  assert.match(readFileSync(path.join(siteDir, 'sample', 'GPL-2.txt'), 'utf8'), /GNU GENERAL PUBLIC LICENSE\s+Version 2/);
  assert.match(html, /id="sample-credit"[^>]*>[^<]*Joseph Toscano[^<]*GPL-2\+/);
});
