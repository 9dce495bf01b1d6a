#!/usr/bin/env node
// The site's first load over loopback, with and without the precompressed copies: cold (a fresh
// browser context: no cache, no service worker; it installs one, which copies the whole site),
// warm (a context whose service worker holds the site), and with service workers blocked (what
// the page itself fetches). Two servers run side by side (scripts/serve.mjs, one with
// --no-compression) and the loads alternate between them. Per load: the time from navigation to
// the page's ready state (grooveNetDebug.ready: WASM loaded, default model chosen, what the e2e
// tests wait for) and the bytes the server wrote to its sockets until then (its /proc/<pid>/io
// wchar: headers and bodies; so Linux only). Cold loads also give the bytes until the service
// worker holds the whole site; the last column is the Content-Encoding of the .wasm files
// fetched from the network.
//   node bench/site-load.mjs [--loads 7]     (needs scripts/build wasm; GROOVENET_SITE_DIR)
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { launchBrowser, median, startServer } from '../tests/e2e/browser.mjs';

const { values } = parseArgs({ options: { loads: { type: 'string', default: '7' } } });
const loads = Number(values.loads);

const written = (pid) => Number(readFileSync(`/proc/${pid}/io`, 'utf8').match(/wchar: (\d+)/)[1]);

// Loads the page in `context` (a fresh page) and waits for it to be ready; with `install`, also
// for the service worker to hold the site. Returns ms to ready and the server's bytes.
async function load(server, context, { install = false } = {}) {
  const start = written(server.pid);
  const page = await context.newPage();
  const encodings = new Set();
  page.on('response', async (response) => {
    if (/\.wasm$/.test(response.url()) && response.status() === 200 && !response.fromServiceWorker()) encodings.add((await response.allHeaders())['content-encoding'] ?? 'identity');
  });
  await page.goto(server.url);
  const ms = await page.evaluate(async () => { await window.grooveNetDebug.ready; return performance.now(); });
  const toReady = written(server.pid) - start;
  let withInstall = null;
  if (install) {
    if (!(await page.evaluate(() => window.grooveNetDebug.offlineReady()))) throw new Error('the service worker did not take over');
    withInstall = written(server.pid) - start;
  }
  await page.close();
  return { ms, bytes: toReady, withInstall, encodings: [...encodings] };
}

const browser = await launchBrowser();
const version = browser.version();
const servers = { on: await startServer(), off: await startServer('--no-compression') };
const states = ['blocked', 'cold', 'warm'];
const results = { on: { blocked: [], cold: [], warm: [] }, off: { blocked: [], cold: [], warm: [] } };
const seen = { on: new Set(), off: new Set() };
try {
  // One context per server whose service worker is installed by a first load, then kept.
  const warmContexts = {};
  for (const mode of ['on', 'off']) {
    warmContexts[mode] = await browser.newContext();
    await load(servers[mode], warmContexts[mode], { install: true });
  }
  for (let i = 0; i < loads; ++i) {
    for (const mode of ['on', 'off']) {
      const blockedContext = await browser.newContext({ serviceWorkers: 'block' });
      results[mode].blocked.push(await load(servers[mode], blockedContext));
      await blockedContext.close();
      const context = await browser.newContext();
      const cold = await load(servers[mode], context, { install: true });
      await context.close();
      results[mode].cold.push(cold);
      const warm = await load(servers[mode], warmContexts[mode]);
      results[mode].warm.push(warm);
      for (const e of cold.encodings) seen[mode].add(e);
    }
  }
} finally {
  await browser.close();
  await Promise.all(Object.values(servers).map((s) => s.close()));
}

const kb = (n) => (n / 1e3).toFixed(0);
console.log(`site load over loopback, medians of ${loads} loads (Chromium ${version})`);
console.log('| compression | service worker | ms to ready | kB to ready | kB with the worker\'s copy | .wasm encoding |');
console.log('|---|---|---|---|---|---|');
for (const mode of ['on', 'off']) {
  for (const sw of states) {
    const runs = results[mode][sw];
    const install = sw === 'cold' ? kb(median(runs.map((r) => r.withInstall))) : '';
    console.log(`| ${mode} | ${sw} | ${median(runs.map((r) => r.ms)).toFixed(0)} | ${kb(median(runs.map((r) => r.bytes)))} | ${install} | ${[...seen[mode]].join(', ')} |`);
  }
}
