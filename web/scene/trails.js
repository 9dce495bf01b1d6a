// Motion trails: a fading ribbon of the last positions of a few joints (hands, feet, head), the
// light-painting look of the installation. Buffers are allocated once; each frame shifts them.
import * as THREE from '../vendor/three/three.module.js';

// The joints worth a trail: the ends of the chains (head, hands, feet), as the parents list tells.
export function leafJoints(parents) {
  const hasChild = new Set(parents.filter((p) => p >= 0));
  return parents.map((_, j) => j).filter((j) => !hasChild.has(j));
}

export class Trails {
  constructor(jointIndices, { length = 48, color = new THREE.Color(0x4ff3ff) } = {}) {
    this.jointIndices = jointIndices;
    this.length = length;
    this.group = new THREE.Group();
    this.group.name = 'trails';
    this.lines = jointIndices.map(() => {
      const positions = new Float32Array(3 * length);
      const colors = new Float32Array(3 * length);
      for (let i = 0; i < length; ++i) {
        const fade = (1 - i / length) ** 2;  // newest point brightest
        colors.set([color.r * fade, color.g * fade, color.b * fade], 3 * i);
      }
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3).setUsage(THREE.DynamicDrawUsage));
      geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
      const material = new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, blending: THREE.AdditiveBlending, depthWrite: false });
      const line = new THREE.Line(geometry, material);
      line.frustumCulled = false;
      this.group.add(line);
      return { positions, geometry, material, filled: 0 };
    });
  }

  // Adds the newest joint positions (the same array the avatar gets).
  push(jointPositions) {
    this.lines.forEach((line, k) => {
      const j = this.jointIndices[k];
      line.positions.copyWithin(3, 0, 3 * (this.length - 1));
      line.positions[0] = jointPositions[3 * j];
      line.positions[1] = jointPositions[3 * j + 1];
      line.positions[2] = jointPositions[3 * j + 2];
      if (line.filled < this.length) {
        // Until the trail is full, park the unused tail on the newest point.
        line.filled += 1;
        for (let i = line.filled; i < this.length; ++i) line.positions.copyWithin(3 * i, 0, 3);
      }
      line.geometry.attributes.position.needsUpdate = true;
    });
  }

  reset() { this.lines.forEach((line) => { line.filled = 0; }); }

  dispose() {
    this.lines.forEach((line) => { line.geometry.dispose(); line.material.dispose(); });
    this.group.removeFromParent();
  }
}
