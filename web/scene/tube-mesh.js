// One mesh of many closed tubes, each a stack of elliptical rings capped by a pole at both ends:
// limbs, torso and head of the avatar alike. The layout (index buffer, colours) is fixed at
// construction; each frame sets the rings and poles, update() recomputes the normals and shade()
// lights the vertices. One geometry and one draw call for the whole body, and no allocation per
// frame. The lighting is per vertex, here, on an unlit material: software WebGL (SwiftShader)
// spends several times the whole frame's budget lighting the body per pixel, and a smooth body
// of a thousand vertices shows no difference.
import * as THREE from '../vendor/three/three.module.js';

export class TubeMesh {
  // parts: [{ rings, segments, color: THREE.Color, ringColors: [THREE.Color per ring] (optional) }],
  // addressed by their index in that list.
  constructor(parts, material) {
    this.parts = [];
    let vertices = 0, triangles = 0;
    for (const { rings, segments, color, ringColors } of parts) {
      this.parts.push({ first: vertices, rings, segments, colorOf: (k) => ringColors?.[Math.min(Math.max(k, 0), rings - 1)] ?? color });
      vertices += rings * segments + 2;
      triangles += 2 * segments * rings;  // (rings - 1) bands of 2 per segment, and two pole fans
    }
    this.position = new Float32Array(3 * vertices);
    this.normal = new Float32Array(3 * vertices);
    const colors = new Float32Array(3 * vertices);
    this.albedo = colors;
    this.shaded = new Float32Array(3 * vertices);
    const index = new (vertices > 65535 ? Uint32Array : Uint16Array)(3 * triangles);
    let t = 0;
    const tri = (a, b, c) => { index[t++] = a; index[t++] = b; index[t++] = c; };
    for (const { first, rings, segments, colorOf } of this.parts) {
      const at = (k, i) => first + 1 + k * segments + (i % segments);
      const start = first, end = first + 1 + rings * segments;
      for (let i = 0; i < segments; ++i) {
        // Counter-clockwise seen from outside, the rings running from the start pole to the end one.
        tri(start, at(0, i + 1), at(0, i));
        for (let k = 0; k + 1 < rings; ++k) {
          tri(at(k, i), at(k, i + 1), at(k + 1, i));
          tri(at(k, i + 1), at(k + 1, i + 1), at(k + 1, i));
        }
        tri(end, at(rings - 1, i), at(rings - 1, i + 1));
      }
      for (let v = first; v <= end; ++v) colorOf(Math.floor((v - first - 1) / segments)).toArray(colors, 3 * v);
    }
    this.index = index;
    this.geometry = new THREE.BufferGeometry();
    this.positionAttribute = new THREE.BufferAttribute(this.position, 3).setUsage(THREE.DynamicDrawUsage);
    this.normalAttribute = new THREE.BufferAttribute(this.normal, 3).setUsage(THREE.DynamicDrawUsage);
    this.geometry.setAttribute('position', this.positionAttribute);
    this.geometry.setAttribute('normal', this.normalAttribute);
    this.colorAttribute = new THREE.BufferAttribute(this.shaded, 3).setUsage(THREE.DynamicDrawUsage);
    this.geometry.setAttribute('color', this.colorAttribute);
    this.geometry.setIndex(new THREE.BufferAttribute(index, 1));
    this.mesh = new THREE.Mesh(this.geometry, material);
    this.mesh.frustumCulled = false;  // the vertices move; the geometry's bounds would go stale
    this.cosines = new Map();
    for (const { segments } of this.parts) {
      if (!this.cosines.has(segments)) {
        const table = new Float32Array(2 * segments);
        for (let i = 0; i < segments; ++i) { table[2 * i] = Math.cos(2 * Math.PI * i / segments); table[2 * i + 1] = Math.sin(2 * Math.PI * i / segments); }
        this.cosines.set(segments, table);
      }
    }
  }

  // Ring k of a part: centre c, half-axes a along u and b along v, with u, v, u x v right-handed
  // and u x v pointing from the start pole towards the end pole.
  setRing(part, k, c, u, v, a, b) {
    const { first, segments } = this.parts[part];
    const table = this.cosines.get(segments);
    const p = this.position;
    let o = 3 * (first + 1 + k * segments);
    for (let i = 0; i < segments; ++i, o += 3) {
      const x = a * table[2 * i], y = b * table[2 * i + 1];
      p[o] = c.x + x * u.x + y * v.x;
      p[o + 1] = c.y + x * u.y + y * v.y;
      p[o + 2] = c.z + x * u.z + y * v.z;
    }
  }

  setPoles(part, start, end) {
    const { first, rings, segments } = this.parts[part];
    start.toArray(this.position, 3 * first);
    end.toArray(this.position, 3 * (first + 1 + rings * segments));
  }

  // Area-weighted vertex normals from the triangles, then the upload.
  update() {
    const p = this.position, n = this.normal, index = this.index;
    n.fill(0);
    for (let t = 0; t < index.length; t += 3) {
      const a = 3 * index[t], b = 3 * index[t + 1], c = 3 * index[t + 2];
      const e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
      const e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
      const nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
      n[a] += nx; n[a + 1] += ny; n[a + 2] += nz;
      n[b] += nx; n[b + 1] += ny; n[b + 2] += nz;
      n[c] += nx; n[c + 1] += ny; n[c + 2] += nz;
    }
    for (let o = 0; o < n.length; o += 3) {
      const length = Math.hypot(n[o], n[o + 1], n[o + 2]) || 1;
      n[o] /= length; n[o + 1] /= length; n[o + 2] /= length;
    }
    this.positionAttribute.needsUpdate = true;
    this.normalAttribute.needsUpdate = true;
  }

  // Lambert lighting per vertex: a hemisphere (sky above, ground below), directional lights
  // ({ direction: unit vector towards the light, color: linear THREE.Color scaled by intensity })
  // and a rim that brightens the silhouette as seen from `eye` (a point).
  shade({ sky, ground, lights, rim, eye }) {
    const p = this.position, n = this.normal, albedo = this.albedo, out = this.shaded;
    for (let o = 0; o < n.length; o += 3) {
      const nx = n[o], ny = n[o + 1], nz = n[o + 2];
      const up = 0.5 + 0.5 * ny;
      let r = ground.r + up * (sky.r - ground.r), g = ground.g + up * (sky.g - ground.g), b = ground.b + up * (sky.b - ground.b);
      for (let l = 0; l < lights.length; ++l) {
        const { direction: d, color: c } = lights[l];
        const lambert = nx * d.x + ny * d.y + nz * d.z;
        if (lambert > 0) { r += lambert * c.r; g += lambert * c.g; b += lambert * c.b; }
      }
      const vx = eye.x - p[o], vy = eye.y - p[o + 1], vz = eye.z - p[o + 2];
      const vl = Math.hypot(vx, vy, vz) || 1;
      const facing = Math.max(0, 1 - Math.abs(nx * vx + ny * vy + nz * vz) / vl);
      const edge = facing * facing * facing;
      out[o] = albedo[o] * r + edge * rim.r;
      out[o + 1] = albedo[o + 1] * g + edge * rim.g;
      out[o + 2] = albedo[o + 2] * b + edge * rim.b;
    }
    this.colorAttribute.needsUpdate = true;
  }

  dispose() {
    this.geometry.dispose();
    this.mesh.removeFromParent();
  }
}
