// A stylized, holographic dancer: glowing bones between joint positions, brighter joints and a
// soft halo around each bone. It knows nothing of rotations: setPose() takes global joint
// positions, which is what both a BVH and the model's inverse representation give.
import * as THREE from '../vendor/three/three.module.js';

const UP = new THREE.Vector3(0, 1, 0);

export class Avatar {
  constructor(skeleton, { color = 0x4ff3ff } = {}) {
    this.skeleton = skeleton;
    this.group = new THREE.Group();
    this.group.name = 'avatar';
    const core = new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.95, blending: THREE.AdditiveBlending, depthWrite: false });
    const halo = new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.18, blending: THREE.AdditiveBlending, depthWrite: false });
    const joint = new THREE.MeshBasicMaterial({ color: 0xe8fdff, transparent: true, opacity: 0.95, blending: THREE.AdditiveBlending, depthWrite: false });
    this.materials = [core, halo, joint];

    const boneGeometry = new THREE.CylinderGeometry(1, 1, 1, 10, 1, true);
    const jointGeometry = new THREE.SphereGeometry(1, 16, 12);
    this.geometries = [boneGeometry, jointGeometry];

    this.joints = skeleton.names.map((name) => {
      const mesh = new THREE.Mesh(jointGeometry, joint);
      mesh.name = `joint:${name}`;
      mesh.scale.setScalar(/^head$/i.test(name) ? 0.07 : 0.022);
      this.group.add(mesh);
      return mesh;
    });
    this.bones = [];
    skeleton.parents.forEach((parent, child) => {
      if (parent < 0) return;
      const coreMesh = new THREE.Mesh(boneGeometry, core);
      const haloMesh = new THREE.Mesh(boneGeometry, halo);
      this.group.add(coreMesh, haloMesh);
      this.bones.push({ parent, child, core: coreMesh, halo: haloMesh });
    });
    this.positions = new Float32Array(skeleton.positions);
    this.root = new THREE.Vector3();
    this.scratch = { a: new THREE.Vector3(), b: new THREE.Vector3(), dir: new THREE.Vector3(), unit: new THREE.Vector3() };
    this.setPose(skeleton.positions);
  }

  // positions: global joint positions in metres, x y z per joint, in skeleton order.
  setPose(positions) {
    this.positions.set(positions);
    const { a, b, dir, unit } = this.scratch;
    this.joints.forEach((mesh, j) => mesh.position.fromArray(positions, 3 * j));
    for (const bone of this.bones) {
      a.fromArray(positions, 3 * bone.parent);
      b.fromArray(positions, 3 * bone.child);
      dir.subVectors(b, a);
      const length = dir.length();
      for (const [mesh, radius] of [[bone.core, 0.012], [bone.halo, 0.035]]) {
        mesh.position.addVectors(a, b).multiplyScalar(0.5);
        if (length > 1e-6) mesh.quaternion.setFromUnitVectors(UP, unit.copy(dir).divideScalar(length));
        mesh.scale.set(radius, Math.max(length, 1e-6), radius);
      }
    }
    this.root.fromArray(positions, 0);
  }

  dispose() {
    this.geometries.forEach((g) => g.dispose());
    this.materials.forEach((m) => m.dispose());
    this.group.removeFromParent();
  }
}
