#!/usr/bin/env node
// Serves the assembled site on 127.0.0.1 only, through sirv (npm): ranges, precompressed .br/.gz
// copies, ETags and 304s, MIME types. This wrapper only guards what any web page the visitor has
// open could send: another Host (DNS rebinding), other methods, Range headers sirv misreads,
// stalled clients. Prints the URL on its first line of output.
//   node scripts/serve.mjs [--dir build/wasm/site] [--port 8080] [--no-compression]
//   (--port 0 picks a free port; --no-compression ignores the .br/.gz copies)
import { createServer, STATUS_CODES } from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseArgs } from 'node:util';
import { lookup } from 'mrmime';
import sirv from 'sirv';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const { values } = parseArgs({
  options: {
    dir: { type: 'string', default: path.join(root, 'build', 'wasm', 'site') },
    port: { type: 'string', default: process.env.PORT ?? '8080' },
    'no-compression': { type: 'boolean', default: false },
  },
});
const compress = !values['no-compression'];

// dev: files are looked up on disk per request (a rebuilt site is served at once, never from a
// stale list); with etag it also sends Cache-Control: no-cache, so the page and its service
// worker revalidate every file and see a new deployment.
const serveFile = sirv(path.resolve(values.dir), {
  dev: true, etag: true, brotli: compress, gzip: compress, extensions: ['html'],
  setHeaders(response, pathname) {
    response.setHeader('X-Content-Type-Options', 'nosniff');
    response.setHeader('Accept-Ranges', 'bytes');
    // sirv sends an empty type for extensions it does not know (the models' .gnm).
    if (path.extname(pathname) && !lookup(pathname)) response.setHeader('Content-Type', 'application/octet-stream');
  },
});

// One range "bytes=first-" or "bytes=first-last": what media elements send. sirv reads others
// wrongly (a suffix range as a prefix, first > last as a negative length that throws), so they
// are dropped and the whole file is sent, as RFC 9110 allows.
const singleRange = /^bytes=(\d+)-(\d*)$/;
function rangeIsSimple(range) {
  const match = singleRange.exec(range);
  return Boolean(match) && (match[2] === '' || Number(match[2]) >= Number(match[1]));
}

function refuse(response, status, headers = {}) {
  response.writeHead(status, { 'Content-Type': 'text/plain; charset=utf-8', ...headers }).end(`${STATUS_CODES[status]}\n`);
}

let allowedHosts = new Set();
const server = createServer({ headersTimeout: 5000, requestTimeout: 10000, connectionsCheckingInterval: 1000 }, (request, response) => {
  // A page served from another name that resolves to 127.0.0.1 sends its own Host.
  if (!allowedHosts.has(String(request.headers.host).toLowerCase())) return refuse(response, 403);
  if (request.method !== 'GET' && request.method !== 'HEAD') return refuse(response, 405, { Allow: 'GET, HEAD' });
  if (!request.url.startsWith('/')) return refuse(response, 400);
  if (request.headers.range !== undefined && !rangeIsSimple(request.headers.range)) delete request.headers.range;
  // A file that goes between sirv's stat and its read (a rebuild) would otherwise throw unheard.
  response.on('pipe', (source) => source.on('error', () => response.destroy()));
  try {
    serveFile(request, response);
  } catch (error) {
    console.error(`serve: ${request.url}: ${error.message}`);
    if (!response.headersSent) refuse(response, 500);
    else response.destroy();
  }
});

// Requests node's parser rejects: an unknown method is 501, not the generic 400.
const parserStatus = { HPE_INVALID_METHOD: 501, HPE_HEADER_OVERFLOW: 431, ERR_HTTP_REQUEST_TIMEOUT: 408 };
server.on('clientError', (error, socket) => {
  const status = parserStatus[error.code] ?? 400;
  if (socket.writable && socket.bytesWritten === 0) {
    socket.write(`HTTP/1.1 ${status} ${STATUS_CODES[status]}\r\nConnection: close\r\nContent-Length: 0\r\n\r\n`);
  }
  socket.destroy();
});

// CONNECT (a proxy's method) would otherwise drop the connection without a word.
server.on('connect', (request, socket) => {
  socket.on('error', () => socket.destroy());  // node's own handlers left it with the request
  socket.end('HTTP/1.1 405 Method Not Allowed\r\nAllow: GET, HEAD\r\nConnection: close\r\nContent-Length: 0\r\n\r\n');
});

server.listen(Number(values.port), '127.0.0.1', () => {
  const { port } = server.address();
  allowedHosts = new Set([`127.0.0.1:${port}`, `localhost:${port}`]);
  console.log(`GrooveNet demo: http://127.0.0.1:${port}/`);
});
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => server.close(() => process.exit(0)));
