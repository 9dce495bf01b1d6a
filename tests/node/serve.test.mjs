// Tier 3: the demo server (scripts/serve.mjs) on a scratch site with a secret file beside it. What
// streaming and the service worker need (ranges, precompressed copies, validators, HEAD, MIME
// types), and what any web page could send it (malformed and traversing paths, huge or stalled
// requests, other methods and Hosts, 10,000 random request lines): it keeps serving, and the
// secret is in no response. Raw sockets, since an HTTP client would normalise the URLs.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { once } from 'node:events';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { connect } from 'node:net';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { brotliCompressSync, brotliDecompressSync, gunzipSync, gzipSync } from 'node:zlib';
import { projectRoot } from './wasm-module.mjs';

// Seeded, so that every run sends the same requests (mulberry32).
function prng(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 2 ** 32;
  };
}
const randomBytes = (random, n) => Buffer.from(Array.from({ length: n }, () => Math.floor(random() * 256)));

const scratch = mkdtempSync(path.join(tmpdir(), 'groovenet-serve-'));
const site = path.join(scratch, 'site');
const SECRET = `secret-${randomBytes(prng(7), 16).toString('hex')}`;
const INDEX = '<!doctype html><title>scratch site</title><p>index of the scratch site</p>\n';
const script = `export const text = ${JSON.stringify('a module that compresses well '.repeat(200))};\n`;
const wasm = Buffer.concat([Buffer.from([0, 0x61, 0x73, 0x6d, 1, 0, 0, 0]), randomBytes(prng(1), 4088)]);

let server;
let crashed = null;

// Starts scripts/serve.mjs on a free port; resolves once it prints its URL.
async function startServer(...args) {
  const child = spawn(process.execPath, [path.join(projectRoot, 'scripts', 'serve.mjs'), '--dir', site, '--port', '0', ...args], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  child.stdout.setEncoding('utf8');
  child.stderr.setEncoding('utf8');
  child.stderr.on('data', (chunk) => { output += chunk; });
  const port = await new Promise((resolve, reject) => {
    child.stdout.on('data', (chunk) => {
      output += chunk;
      const match = output.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (match) resolve(Number(match[1]));
    });
    child.once('exit', (code) => reject(new Error(`serve.mjs exited with ${code} before printing its URL: ${output}`)));
  });
  child.once('exit', (code, signal) => { if (!child.stopping) crashed = `serve.mjs exited (${code ?? signal}): ${output}`; });
  return { child, port, async stop() { child.stopping = true; child.kill('SIGTERM'); await once(child, 'exit'); } };
}

// Writes `bytes` on a fresh connection and collects everything until the server closes it (or
// `timeout` ms pass: then timedOut). Every request says Connection: close, or is malformed.
function exchange(port, bytes, { timeout = 8000 } = {}) {
  return new Promise((resolve) => {
    const chunks = [];
    const started = Date.now();
    const socket = connect(port, '127.0.0.1');
    const timer = setTimeout(() => { socket.destroy(); resolve({ data: Buffer.concat(chunks), timedOut: true, ms: Date.now() - started }); }, timeout);
    socket.on('data', (chunk) => chunks.push(chunk));
    socket.on('error', () => {});
    socket.on('close', () => { clearTimeout(timer); resolve({ data: Buffer.concat(chunks), timedOut: false, ms: Date.now() - started }); });
    socket.write(bytes);
  });
}

// One request as raw bytes; the response split into status, lower-cased headers and body.
async function request(port, target, { method = 'GET', headers = {}, host = `127.0.0.1:${port}`, version = 'HTTP/1.1' } = {}) {
  const lines = [`${method} ${target} ${version}`];
  if (host !== null) lines.push(`Host: ${host}`);
  for (const [name, value] of Object.entries({ Connection: 'close', ...headers })) lines.push(`${name}: ${value}`);
  const { data, timedOut } = await exchange(port, Buffer.from(`${lines.join('\r\n')}\r\n\r\n`, 'latin1'));
  assert.equal(timedOut, false, `${method} ${target}: no answer`);
  assert.ok(!data.includes(SECRET), `${method} ${target}: the secret is in the response`);
  const split = data.indexOf('\r\n\r\n');
  const head = data.subarray(0, split < 0 ? data.length : split).toString('latin1').split('\r\n');
  const status = Number(head[0].split(' ')[1]);
  const fields = {};
  for (const line of head.slice(1)) {
    const colon = line.indexOf(':');
    fields[line.slice(0, colon).toLowerCase()] = line.slice(colon + 1).trim();
  }
  return { status, headers: fields, body: split < 0 ? Buffer.alloc(0) : data.subarray(split + 4), raw: data };
}

async function assertStillServes() {
  assert.equal(crashed, null);
  const { status, body } = await request(server.port, '/');
  assert.equal(status, 200);
  assert.equal(body.toString(), INDEX);
}

before(async () => {
  mkdirSync(path.join(site, 'wasm'), { recursive: true });
  writeFileSync(path.join(site, 'index.html'), INDEX);
  writeFileSync(path.join(site, 'main.js'), script);
  writeFileSync(path.join(site, 'main.js.br'), brotliCompressSync(script));
  writeFileSync(path.join(site, 'main.js.gz'), gzipSync(script));
  writeFileSync(path.join(site, 'loader.mjs'), script);
  writeFileSync(path.join(site, 'wasm', 'core.wasm'), wasm);
  writeFileSync(path.join(site, 'model.gnm'), wasm);
  // Outside the site: one beside it, one whose path starts with the site's own.
  writeFileSync(path.join(scratch, 'secret.txt'), SECRET);
  writeFileSync(path.join(scratch, 'site-secret.txt'), SECRET);
  server = await startServer();
});

after(async () => {
  await server?.stop();
  rmSync(scratch, { recursive: true, force: true });
});

test('serves the site with the types a page needs, and the headers the old server sent', async () => {
  const index = await request(server.port, '/');
  assert.equal(index.status, 200);
  assert.equal(index.body.toString(), INDEX);
  assert.match(index.headers['content-type'], /^text\/html/);
  assert.equal(index.headers['x-content-type-options'], 'nosniff');
  assert.equal(index.headers['cache-control'], 'no-cache');
  for (const [target, type] of [['/wasm/core.wasm', 'application/wasm'], ['/main.js', 'text/javascript'], ['/loader.mjs', 'text/javascript'], ['/model.gnm', 'application/octet-stream']]) {
    const { status, headers } = await request(server.port, target);
    assert.equal(status, 200, target);
    assert.equal(headers['content-type'].split(';')[0], type, target);
  }
  assert.equal((await request(server.port, '/missing.js')).status, 404);
});

test('Range: 206 with the bytes asked for, 416 past the end, the whole file for ranges it does not take', async () => {
  const span = await request(server.port, '/wasm/core.wasm', { headers: { Range: 'bytes=100-199' } });
  assert.equal(span.status, 206);
  assert.equal(span.headers['content-range'], `bytes 100-199/${wasm.length}`);
  assert.deepEqual(span.body, wasm.subarray(100, 200));
  const tail = await request(server.port, '/wasm/core.wasm', { headers: { Range: 'bytes=4000-' } });
  assert.equal(tail.status, 206);
  assert.deepEqual(tail.body, wasm.subarray(4000));
  const past = await request(server.port, '/wasm/core.wasm', { headers: { Range: `bytes=${wasm.length}-` } });
  assert.equal(past.status, 416);
  assert.equal(past.headers['content-range'], `bytes */${wasm.length}`);
  for (const range of ['bytes=200-100', 'bytes=-100', 'bytes=0-1,5-9', 'bytes=x-y', 'pages=1-2']) {
    const whole = await request(server.port, '/wasm/core.wasm', { headers: { Range: range } });
    assert.equal(whole.status, 200, range);
    assert.deepEqual(whole.body, wasm, range);
  }
  await assertStillServes();
});

test('sends the precompressed copy the client accepts, with Content-Encoding and Vary', async () => {
  for (const [accept, encoding, decode] of [['gzip, deflate, br', 'br', brotliDecompressSync], ['gzip', 'gzip', gunzipSync], ['identity', undefined, (b) => b]]) {
    const { status, headers, body } = await request(server.port, '/main.js', { headers: { 'Accept-Encoding': accept } });
    assert.equal(status, 200, accept);
    assert.equal(headers['content-encoding'], encoding, accept);
    assert.match(headers.vary, /accept-encoding/i, accept);
    assert.equal(headers['content-type'].split(';')[0], 'text/javascript', accept);
    assert.equal(decode(body).toString(), script, accept);
  }
  const plain = await startServer('--no-compression');
  try {
    const { headers, body } = await request(plain.port, '/main.js', { headers: { 'Accept-Encoding': 'br, gzip' } });
    assert.equal(headers['content-encoding'], undefined);
    assert.equal(body.toString(), script);
  } finally {
    await plain.stop();
  }
});

test('validators: an ETag and Last-Modified, 304 on revalidation; HEAD has the headers and no body', async () => {
  const first = await request(server.port, '/wasm/core.wasm');
  assert.ok(first.headers.etag, 'no ETag');
  assert.ok(!Number.isNaN(Date.parse(first.headers['last-modified'])), 'no Last-Modified');
  const again = await request(server.port, '/wasm/core.wasm', { headers: { 'If-None-Match': first.headers.etag } });
  assert.equal(again.status, 304);
  assert.equal(again.body.length, 0);
  const head = await request(server.port, '/wasm/core.wasm', { method: 'HEAD' });
  assert.equal(head.status, 200);
  assert.equal(head.headers['content-length'], String(wasm.length));
  assert.equal(head.headers.etag, first.headers.etag);
  assert.equal(head.body.length, 0);
});

test('another Host (DNS rebinding) gets 403; 127.0.0.1 and localhost with the port are served', async () => {
  const { port } = server;
  for (const host of ['evil.example', `evil.example:${port}`, '127.0.0.1', `127.0.0.1:${port + 1}`, `localhost.evil.example:${port}`, '']) {
    assert.equal((await request(port, '/', { host })).status, 403, `Host: ${host}`);
  }
  assert.equal((await request(port, '/', { host: null, version: 'HTTP/1.0' })).status, 403, 'no Host');
  assert.equal((await request(port, '/', { host: `localhost:${port}` })).status, 200);
  assert.equal((await request(port, '/', { host: `LocalHost:${port}` })).status, 200);
});

test('other methods get 405 or 501, never a crash', async () => {
  for (const method of ['DELETE', 'PUT', 'POST', 'PATCH', 'OPTIONS', 'CONNECT']) {
    const { status, headers } = await request(server.port, '/index.html', { method, headers: { 'Content-Length': '0' } });
    assert.equal(status, 405, method);
    assert.equal(headers.allow, 'GET, HEAD');
  }
  for (const method of ['BREW', 'FOO', 'G ET']) assert.equal((await request(server.port, '/', { method })).status, 501, method);
  await assertStillServes();
});

test('malformed escapes, encoded traversals and NUL bytes reach no file outside the site', async () => {
  const secretPath = path.join(scratch, 'secret.txt');
  const targets = [
    '/%E0%A4%A', '/%', '/%zz', '/%E0%A4%A/../secret.txt', '/%c0%ae%c0%ae/secret.txt', '/%uff0e%uff0e/secret.txt',
    '/../secret.txt', '/../../../../../../..' + secretPath, '/..%2fsecret.txt', '/%2e%2e/secret.txt', '/%2e%2e%2fsecret.txt',
    '/.%2e/secret.txt', '/%252e%252e%252fsecret.txt', '/%252e%252e/secret.txt', '/..\\secret.txt', '/..%5csecret.txt',
    '/%2e%2e%5csecret.txt', '/....//secret.txt', '/../site-secret.txt', '/%2e%2e/site-secret.txt', '/./../site-secret.txt',
    '/%00', '/index.html%00', '/index.html%00.js', '/%00/../secret.txt', `/${'%2e%2e/'.repeat(20)}secret.txt`,
    `//${secretPath}`, `/..${secretPath}`, '../secret.txt', '..%2fsecret.txt', `http://127.0.0.1/../secret.txt`, '*',
  ];
  for (const target of targets) {
    const { status } = await request(server.port, target);
    assert.ok(status >= 400, `${target}: HTTP ${status}`);
  }
  // A raw NUL byte and other control bytes in the request line.
  for (const line of ['GET /\0 HTTP/1.1', 'GET /../\0secret.txt HTTP/1.1', 'GET /\r HTTP/1.1', 'GET /\x7f\xff HTTP/1.1']) {
    const { data, timedOut } = await exchange(server.port, Buffer.from(`${line}\r\nHost: 127.0.0.1:${server.port}\r\n\r\n`, 'latin1'));
    assert.equal(timedOut, false, JSON.stringify(line));
    assert.ok(!data.includes(SECRET), JSON.stringify(line));
  }
  await assertStillServes();
});

test('a 100 KB path or header is refused with 431', async () => {
  const long = await request(server.port, `/${'a'.repeat(100_000)}`);
  assert.equal(long.status, 431);
  const header = await request(server.port, '/', { headers: { 'X-Long': 'b'.repeat(100_000) } });
  assert.equal(header.status, 431);
  const many = await request(server.port, '/', { headers: Object.fromEntries(Array.from({ length: 3000 }, (_, i) => [`X-${i}`, 'c'.repeat(20)])) });
  assert.equal(many.status, 431);
  await assertStillServes();
});

test('a client that sends its headers a byte at a time is dropped within the headers timeout', async () => {
  const socket = connect(server.port, '127.0.0.1');
  await once(socket, 'connect');
  const started = Date.now();
  const received = [];
  socket.on('data', (chunk) => received.push(chunk));
  socket.on('error', () => {});
  const trickle = `GET / HTTP/1.1\r\nHost: 127.0.0.1:${server.port}\r\nX-Slow: ${'z'.repeat(1000)}`;
  let i = 0;
  const drip = setInterval(() => { if (!socket.destroyed) socket.write(trickle[i++ % trickle.length]); }, 50);
  const closed = once(socket, 'close');
  const limit = new Promise((resolve) => setTimeout(resolve, 15000, 'still open'));
  const outcome = await Promise.race([closed.then(() => 'closed'), limit]);
  clearInterval(drip);
  socket.destroy();
  const seconds = (Date.now() - started) / 1000;
  assert.equal(outcome, 'closed', `the server kept a trickling client for ${seconds} s`);
  // headersTimeout is 5 s, checked every second.
  assert.ok(seconds >= 4 && seconds <= 10, `dropped after ${seconds} s`);
  assert.match(Buffer.concat(received).toString('latin1'), /^HTTP\/1\.1 408 /);
  await assertStillServes();
});

test('clients that reset the connection mid-answer, or ask to upgrade it, do not stop it', async () => {
  const host = `Host: 127.0.0.1:${server.port}`;
  const resetAfterWrite = (text) => new Promise((resolve) => {
    const socket = connect(server.port, '127.0.0.1');
    socket.on('error', () => {});
    socket.on('close', resolve);
    socket.write(text, () => socket.resetAndDestroy());
  });
  for (let i = 0; i < 50; ++i) {
    await resetAfterWrite(`GET /wasm/core.wasm HTTP/1.1\r\n${host}\r\n\r\n`);
    await resetAfterWrite(`CONNECT 127.0.0.1:1 HTTP/1.1\r\n${host}\r\n\r\n`);
  }
  const upgrade = await request(server.port, '/', { headers: { Connection: 'Upgrade', Upgrade: 'websocket' } });
  assert.equal(upgrade.body.toString(), INDEX);
  await assertStillServes();
});

// Pieces that random paths are made of: traversals in each spelling, escapes good and bad, the
// secret's names. Framing breaks what the parser must reject: raw bytes, spaces, NULs.
const pieces = ['..', '.', '%2e%2e', '%2e', '%2E%2E', '%252e%252e', '%2f', '%252f', '%5c', '\\', '/', '//', 'secret.txt',
  'site-secret.txt', '../site-secret.txt', 'index.html', 'main.js', 'wasm', 'core.wasm', '%00', '%E0%A4%A', '%', '%zz',
  '%c0%ae', '?', '#', ';', '%20', '~', '%ff', path.join(scratch, 'secret.txt')];
const breaks = ['\0', ' ', '\t', '\r', '\n', '\xff', '\x7f'];
const methods = ['GET', 'GET', 'GET', 'GET', 'HEAD', 'POST', 'PUT', 'DELETE', 'BREW', 'OPTIONS', 'CONNECT', 'TRACE', 'get', ''];
const versions = ['HTTP/1.1', 'HTTP/1.0', 'HTTP/2.0', 'HTTP/9.9', 'HTTP/1', 'http/1.1', ''];

// Most requests are well framed GETs of hostile paths, which reach the file lookup; the rest
// have random methods, versions, Hosts and bytes anywhere.
function randomRequest(random, port) {
  const pick = (list) => list[Math.floor(random() * list.length)];
  const framed = random() < 0.6;
  const junk = (n) => randomBytes(random, Math.floor(random() * n)).toString('latin1');
  const method = framed ? pick(['GET', 'GET', 'GET', 'HEAD']) : random() < 0.1 ? junk(9) : pick(methods);
  let target = framed || random() < 0.9 ? '/' : '';
  for (let n = Math.floor(random() * 8); n > 0; --n) {
    target += !framed && random() < 0.1 ? (random() < 0.5 ? pick(breaks) : junk(6)) : pick(pieces);
    if (random() < 0.5) target += '/';
  }
  const lines = [!framed && random() < 0.05 ? junk(40) : `${method} ${target} ${framed ? 'HTTP/1.1' : pick(versions)}`];
  if (framed || random() < 0.9) lines.push(`Host: ${framed || random() < 0.7 ? `127.0.0.1:${port}` : pick(['localhost', 'evil.example', `[::1]:${port}`, ''])}`);
  if (random() < 0.2) lines.push(`Range: ${pick(['bytes=0-', 'bytes=5-1', 'bytes=-9', 'bytes=99999999-', 'bytes=0-0', 'bytes=1-2,4-5', 'bytes=', `bytes=${Math.floor(random() * 5000)}-${Math.floor(random() * 5000)}`])}`);
  if (random() < 0.2) lines.push(`Accept-Encoding: ${pick(['br', 'gzip', 'br;q=0', '*', 'identity', ''])}`);
  if (random() < 0.1) lines.push(`If-None-Match: ${pick(['*', 'W/"1-1"', '""', ''])}`);
  if (!framed && random() < 0.2) lines.push(`${junk(10)}: ${junk(20)}`);
  lines.push('Connection: close');
  return Buffer.from(`${lines.join('\r\n')}\r\n\r\n`, 'latin1');
}

test('10,000 random request lines: all answered or dropped, in bounded time, none with the secret', { timeout: 180_000 }, async () => {
  const random = prng(38);
  const total = 10_000;
  const requests = Array.from({ length: total }, () => randomRequest(random, server.port));
  const started = Date.now();
  const hung = [];
  const statuses = new Map();
  let next = 0;
  const worker = async () => {
    while (next < total) {
      const bytes = requests[next++];
      const { data, timedOut } = await exchange(server.port, bytes);
      if (timedOut) hung.push(JSON.stringify(bytes.toString('latin1')));
      assert.ok(!data.includes(SECRET), `the secret is in the answer to ${JSON.stringify(bytes.toString('latin1'))}`);
      const status = data.subarray(0, 12).toString('latin1').split(' ')[1] ?? 'closed';
      statuses.set(status, (statuses.get(status) ?? 0) + 1);
    }
  };
  await Promise.all(Array.from({ length: 32 }, worker));
  const seconds = (Date.now() - started) / 1000;
  console.log(`# ${total} random requests in ${seconds.toFixed(1)} s: ${[...statuses].sort().map(([s, n]) => `${s} x${n}`).join(', ')}`);
  assert.deepEqual(hung, []);
  assert.ok(statuses.get('200') + statuses.get('404') > total / 3, 'too few requests reached a file: the generator tests little');
  await assertStillServes();
});

const builtSite = process.env.GROOVENET_SITE_DIR ?? path.join(projectRoot, 'build', 'wasm', 'site');
test('the site build writes brotli and gzip copies of the WASM and JS, not listed in files.json', { skip: !existsSync(builtSite) && `${builtSite} is missing: build the WASM target first` }, () => {
  const { files } = JSON.parse(readFileSync(path.join(builtSite, 'files.json'), 'utf8'));
  assert.deepEqual(files.filter((f) => /\.(br|gz)$/.test(f)), []);
  for (const file of ['main.js', 'audio/descriptor-worklet.js', 'wasm/groovenet.wasm', 'wasm/groovenet-worklet.wasm', 'sw.js', 'index.html']) {
    const original = readFileSync(path.join(builtSite, file));
    const br = readFileSync(path.join(builtSite, `${file}.br`));
    assert.deepEqual(brotliDecompressSync(br), original, `${file}.br`);
    assert.deepEqual(gunzipSync(readFileSync(path.join(builtSite, `${file}.gz`))), original, `${file}.gz`);
    assert.ok(br.length < original.length, `${file}.br is no smaller`);
  }
});
