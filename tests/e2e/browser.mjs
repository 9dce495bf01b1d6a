// Harness for the end-to-end tier: serves the assembled site on a free port and drives Debian's
// Chromium through playwright-core. Collects every console error and uncaught page error.
import { spawn } from 'node:child_process';
import { once } from 'node:events';
import { mkdtempSync, readFileSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const siteDir = process.env.GROOVENET_SITE_DIR ?? path.join(root, 'build', 'wasm', 'site');

// `args` go to scripts/serve.mjs (--no-compression); `pid` is the server's process.
export async function startServer(...args) {
  const child = spawn(process.execPath, [path.join(root, 'scripts', 'serve.mjs'), '--dir', siteDir, '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'inherit'] });
  let output = '';
  child.stdout.setEncoding('utf8');
  const url = await new Promise((resolve, reject) => {
    child.stdout.on('data', (chunk) => {
      output += chunk;
      const match = output.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (match) resolve(match[0]);
    });
    child.once('exit', (code) => reject(new Error(`serve.mjs exited with ${code} before printing its URL: ${output}`)));
  });
  return { url, pid: child.pid, async close() { child.kill('SIGTERM'); await once(child, 'exit'); } };
}

// `args`: more Chromium switches (the microphone test's fake capture device).
export async function launchBrowser({ args = [] } = {}) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--no-first-run', '--disable-quic', '--autoplay-policy=no-user-gesture-required', ...args],
  });
}

export async function openPage(browser, url) {
  const context = await browser.newContext({ viewport: { width: 800, height: 500 } });
  // The page's test hooks (window.grooveNetDebug): injected here, so the site never ships them.
  await context.addInitScript({ path: path.join(root, 'tests', 'e2e', 'page-hooks.js') });
  const page = await context.newPage();
  const errors = [];
  // Every request the page, its workers and its service worker make: the privacy tests read it.
  const requests = [];
  context.on('request', (request) => requests.push({ url: request.url(), method: request.method(), postData: request.postDataBuffer()?.length ?? 0, at: Date.now() }));
  page.on('console', (message) => { if (message.type() === 'error') errors.push(`console: ${message.text()}`); });
  page.on('pageerror', (error) => errors.push(`page: ${error.message}`));
  page.on('response', (response) => { if (response.status() >= 400) errors.push(`HTTP ${response.status()}: ${response.url()}`); });
  // A song streams from a blob: URL; stopping it mid-read aborts that read, which is no failure.
  const stoppedStream = (request) => request.url().startsWith('blob:') && request.failure()?.errorText === 'net::ERR_ABORTED';
  page.on('requestfailed', (request) => { if (!stoppedStream(request)) errors.push(`request failed: ${request.url()} ${request.failure()?.errorText}`); });
  await page.goto(url);
  return { page, errors, context, requests };
}

// Decodes a screenshot in the page itself (the browser is the PNG decoder) and counts the pixels
// in the avatar's shirt red, as its lighting draws it.
export async function countAvatarPixels(page) {
  const png = (await page.screenshot({ type: 'png' })).toString('base64');
  return page.evaluate(async (data) => {
    const image = new Image();
    image.src = `data:image/png;base64,${data}`;
    await image.decode();
    const canvas = new OffscreenCanvas(image.width, image.height);
    const context = canvas.getContext('2d');
    context.drawImage(image, 0, 0);
    const { data: rgba } = context.getImageData(0, 0, image.width, image.height);
    let red = 0;
    for (let i = 0; i < rgba.length; i += 4) {
      if (rgba[i] > 100 && rgba[i] > 2 * rgba[i + 1] && rgba[i] > 1.6 * rgba[i + 2]) ++red;
    }
    return red;
  }, png);
}

// One served page in one browser, ready (WASM loaded, model chosen): what every e2e file opens.
export async function startSession({ browserArgs = [] } = {}) {
  const server = await startServer();
  const browser = await launchBrowser({ args: browserArgs });
  const { page, errors, context, requests } = await openPage(browser, server.url);
  await page.evaluate(() => window.grooveNetDebug.ready);
  let serverClosed = false;
  return {
    page, errors, context, requests, browser, url: server.url,
    async stopServer() { if (!serverClosed) { serverClosed = true; await server.close(); } },
    async close() { await browser.close(); if (!serverClosed) await server.close(); },
  };
}

// startSession() with a scratch folder for the test's own files (songs, models), named
// groovenet-<name>-*: close() removes it after the browser and the server are gone, and a session
// that fails to start removes it at once.
export async function startScratchSession(name, options) {
  const scratch = mkdtempSync(path.join(tmpdir(), `groovenet-${name}-`));
  const removeScratch = () => rmSync(scratch, { recursive: true, force: true });
  let session;
  try {
    session = await startSession(options);
  } catch (error) {
    removeScratch();
    throw error;
  }
  return {
    ...session, scratch,
    async close() { try { await session.close(); } finally { removeScratch(); } },
  };
}

// Waits until the page plays `name` (its status says so) and the model has stepped `frames` times.
export async function waitForDance(page, name, frames, timeout = 30000) {
  await page.waitForFunction((n) => window.grooveNetDebug.state().status.startsWith(`Playing ${n}`), name, { timeout });
  await page.waitForFunction((n) => window.grooveNetDebug.danceFrames() >= n, frames, { timeout });
}

export const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

// Resident memory (MB) of the Chromium processes this node process started (its descendants named
// chrom*), summed, from /proc: the worklet's WASM instances and decoded songs live outside the JS heap.
export function browserRssMb(pid = process.pid) {
  const children = new Map();
  for (const entry of readdirSync('/proc')) {
    if (!/^\d+$/.test(entry)) continue;
    try {
      const stat = readFileSync(`/proc/${entry}/stat`, 'utf8');
      const parent = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      if (!children.has(parent)) children.set(parent, []);
      children.get(parent).push(Number(entry));
    } catch { /* gone */ }
  }
  let kb = 0;
  const visit = (p) => {
    try {
      if (/^chrom/.test(readFileSync(`/proc/${p}/comm`, 'utf8'))) kb += Number(readFileSync(`/proc/${p}/status`, 'utf8').match(/VmRSS:\s+(\d+)/)?.[1] ?? 0);
    } catch { /* gone */ }
    for (const c of children.get(p) ?? []) visit(c);
  };
  visit(pid);
  return kb / 1024;
}
