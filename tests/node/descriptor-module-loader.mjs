// Loads the AudioWorklet build (groovenet-worklet.mjs: ENVIRONMENT=shell, synchronous
// instantiation) in node, so tier 3 checks that the worklet's module computes the same frames as
// the page/node module. The same locateFile the worklet needs (no URL there) is passed.
import { createRequire } from 'node:module';
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { wasmDir } from './wasm-module.mjs';

export async function loadWorkletModule() {
  const modulePath = path.join(wasmDir, 'groovenet-worklet.mjs');
  if (!existsSync(modulePath)) throw new Error(`${modulePath} is missing: build the WASM modules first`);
  globalThis.require ??= createRequire(import.meta.url);
  globalThis.__dirname ??= wasmDir;
  const { default: createGrooveNetWorklet } = await import(pathToFileURL(modulePath).href);
  return createGrooveNetWorklet({
    wasmBinary: readFileSync(path.join(wasmDir, 'groovenet-worklet.wasm')),
    locateFile: (file) => file,
  });
}

// Reads a GNDF descriptor file written by `groovenet features -o x.f32` (native/file_descriptors.hpp).
export function readDescriptorFile(bytes) {
  const magic = bytes.subarray(0, 4).toString('ascii');
  if (magic !== 'GNDF') throw new Error(`not a GNDF file (magic '${magic}')`);
  const version = bytes.readUInt32LE(4);
  if (version !== 1) throw new Error(`GNDF version ${version} unsupported`);
  const headerLength = bytes.readUInt32LE(8);
  const header = JSON.parse(bytes.subarray(12, 12 + headerLength).toString('utf8'));
  const offset = Math.ceil((12 + headerLength) / 64) * 64;
  const count = header.frames * header.dimension;
  const frames = new Float32Array(count);
  for (let i = 0; i < count; ++i) frames[i] = bytes.readFloatLE(offset + 4 * i);
  return { header, frames };
}
