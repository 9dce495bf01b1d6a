// A stylized, holographic dancer: glowing bones between joint positions, brighter joints and a
// soft halo around each bone. It knows nothing of rotations: setPose() takes global joint
// positions, which is what both a BVH and the model's inverse representation give. Joints,
// bones and halos are three instanced meshes, three draw calls whatever the skeleton: software
// WebGL (headless Chromium, old laptops) keeps its frame rate.
import * as THREE from '../vendor/three/three.module.js';

const UP = new THREE.Vector3(0, 1, 0);
const BONE_RADIUS = 0.012;
const HALO_RADIUS = 0.035;

export class Avatar {
  constructor(skeleton, { color = 0x4ff3ff } = {}) {
    this.skeleton = skeleton;
    this.group = new THREE.Group();
    this.group.name = 'avatar';
    const additive = { transparent: true, blending: THREE.AdditiveBlending, depthWrite: false };
    const core = new THREE.MeshBasicMaterial({ color, opacity: 0.95, ...additive });
    const halo = new THREE.MeshBasicMaterial({ color, opacity: 0.18, ...additive });
    const joint = new THREE.MeshBasicMaterial({ color: 0xe8fdff, opacity: 0.95, ...additive });
    this.materials = [core, halo, joint];
    const boneGeometry = new THREE.CylinderGeometry(1, 1, 1, 10, 1, true);
    const jointGeometry = new THREE.SphereGeometry(1, 16, 12);
    this.geometries = [boneGeometry, jointGeometry];

    this.bonePairs = [];
    skeleton.parents.forEach((parent, child) => { if (parent >= 0) this.bonePairs.push([parent, child]); });
    const joints = skeleton.names.length;
    this.jointMesh = new THREE.InstancedMesh(jointGeometry, joint, joints);
    this.coreMesh = new THREE.InstancedMesh(boneGeometry, core, Math.max(1, this.bonePairs.length));
    this.haloMesh = new THREE.InstancedMesh(boneGeometry, halo, Math.max(1, this.bonePairs.length));
    for (const mesh of [this.jointMesh, this.coreMesh, this.haloMesh]) {
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.frustumCulled = false;  // the instances move; the geometry's bounds do not
      this.group.add(mesh);
    }
    this.coreMesh.count = this.haloMesh.count = this.bonePairs.length;
    this.jointRadius = skeleton.names.map((name) => (/^head$/i.test(name) ? 0.07 : 0.022));
    this.positions = new Float32Array(skeleton.positions);
    this.root = new THREE.Vector3();
    this.scratch = {
      a: new THREE.Vector3(), b: new THREE.Vector3(), dir: new THREE.Vector3(), mid: new THREE.Vector3(),
      scale: new THREE.Vector3(), quaternion: new THREE.Quaternion(), matrix: new THREE.Matrix4(),
    };
    this.setPose(skeleton.positions);
  }

  // positions: global joint positions in metres, x y z per joint, in skeleton order.
  setPose(positions) {
    this.positions.set(positions);
    const { a, b, dir, mid, scale, quaternion, matrix } = this.scratch;
    quaternion.identity();
    this.jointRadius.forEach((radius, j) => {
      a.fromArray(positions, 3 * j);
      matrix.compose(a, quaternion, scale.setScalar(radius));
      this.jointMesh.setMatrixAt(j, matrix);
    });
    this.bonePairs.forEach(([parent, child], k) => {
      a.fromArray(positions, 3 * parent);
      b.fromArray(positions, 3 * child);
      dir.subVectors(b, a);
      const length = dir.length();
      mid.addVectors(a, b).multiplyScalar(0.5);
      if (length > 1e-6) quaternion.setFromUnitVectors(UP, dir.divideScalar(length)); else quaternion.identity();
      matrix.compose(mid, quaternion, scale.set(BONE_RADIUS, Math.max(length, 1e-6), BONE_RADIUS));
      this.coreMesh.setMatrixAt(k, matrix);
      matrix.compose(mid, quaternion, scale.set(HALO_RADIUS, Math.max(length, 1e-6), HALO_RADIUS));
      this.haloMesh.setMatrixAt(k, matrix);
    });
    for (const mesh of [this.jointMesh, this.coreMesh, this.haloMesh]) mesh.instanceMatrix.needsUpdate = true;
    this.root.fromArray(positions, 0);
  }

  dispose() {
    this.geometries.forEach((g) => g.dispose());
    this.materials.forEach((m) => m.dispose());
    for (const mesh of [this.jointMesh, this.coreMesh, this.haloMesh]) mesh.dispose();
    this.group.removeFromParent();
  }
}
