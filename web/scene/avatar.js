// The dancer: a lit, shaded mannequin dressed on the model's skeleton. setPose() takes global
// joint positions (what both a BVH and the model's inverse representation give); from them each
// frame the torso is lofted between the hips and the shoulders (so it twists and leans with
// them), the limbs are tapered capsules along their bones, and the head an ellipsoid over the
// neck. All of it is one TubeMesh: one draw call, plus one for the shadow, lit per vertex.
import * as THREE from '../vendor/three/three.module.js';
import { bodyRig } from './body-rig.js';
import { TubeMesh } from './tube-mesh.js';

const SHIRT = new THREE.Color(0xb8283c), TROUSERS = new THREE.Color(0x2b2f3f);
const SKIN = new THREE.Color(0xd8a27c), SHOES = new THREE.Color(0x18181c);
// Capsule radii (m) at the start and the end of each bone down a limb, and the limb's colours.
const ARM = { radii: [[0.05, 0.041], [0.041, 0.033], [0.032, 0.037]], colors: [SHIRT, SHIRT, SKIN] };
const LEG = { radii: [[0.085, 0.056], [0.056, 0.043], [0.043, 0.034]], colors: [TROUSERS, TROUSERS, SHOES] };
const PLAIN = [0.03, 0.03];
// Torso rings from the crotch to the base of the neck: position along hips -> shoulders (0 at
// the hip joints, 1 at the shoulders), half width beyond the hip or shoulder joints, half depth;
// trousers up to the waistband, the shirt above it.
const TORSO = [
  { s: -0.2, hip: -0.01, depth: 0.085 }, { s: -0.08, hip: 0.065, depth: 0.11 }, { s: 0.1, hip: 0.06, depth: 0.105 },
  { s: 0.16, hip: 0.052, depth: 0.102, shirt: true }, { s: 0.4, waist: 0.128, depth: 0.096, shirt: true },
  { s: 0.62, shoulder: 0.03, depth: 0.11, shirt: true }, { s: 0.83, shoulder: 0.055, depth: 0.105, shirt: true },
  { s: 0.97, shoulder: 0.045, depth: 0.085, shirt: true }, { s: 1.05, shoulder: -0.04, depth: 0.065, shirt: true },
];
const TORSO_POLES = [-0.24, 1.09];
const HEAD = { width: 0.078, depth: 0.094, height: 0.112, rings: 7 };
const CAPSULE_RINGS = [-60, -30, 0, 0, 30, 60].map((deg) => (deg * Math.PI) / 180);

export class Avatar {
  constructor(skeleton) {
    this.skeleton = skeleton;
    this.rig = bodyRig(skeleton);
    this.group = new THREE.Group();
    this.group.name = 'avatar';
    this.material = new THREE.MeshBasicMaterial({ vertexColors: true });  // lit per vertex: TubeMesh.shade

    // The parts, in the TubeMesh's order: capsules [a, b, rA, rB], then torso and head.
    const parts = [];
    this.capsules = [];
    const capsule = (a, b, [ra, rb], color) => {
      this.capsules.push({ a, b, ra, rb, part: parts.length, u: new THREE.Vector3(1, 0, 0) });
      parts.push({ rings: CAPSULE_RINGS.length, segments: 10, color });
    };
    const { legs, arms, neck, head, others } = this.rig;
    for (const { joints, heel } of legs) {
      joints.slice(1).forEach((j, k) => capsule(joints[k], j, LEG.radii[k] ?? PLAIN, LEG.colors[k] ?? SHOES));
      // A heel gives the shoe its sole: heel to toe, and the ankle down to the heel.
      if (heel >= 0 && joints.length >= 4) {
        capsule(heel, joints[3], [0.036, 0.033], SHOES);
        capsule(joints[2], heel, [0.042, 0.036], SHOES);
      }
    }
    for (const { joints } of arms) joints.slice(1).forEach((j, k) => capsule(joints[k], j, ARM.radii[k] ?? PLAIN, ARM.colors[k] ?? SKIN));
    for (const [a, b] of others) capsule(a, b, PLAIN, SKIN);
    this.headCentre = new THREE.Vector3();
    if (head.length > 0 && neck >= 0) {
      this.neckCapsule = this.capsules.length;
      capsule(neck, -1, [0.052, 0.046], SKIN);  // to the head's centre, set each frame
      this.headPart = parts.length;
      parts.push({ rings: HEAD.rings, segments: 14, color: SKIN });
    }
    if (legs.length === 2 && arms.length === 2) {
      this.hips = legs.map((leg) => leg.joints[0]);
      this.shoulders = arms.map((arm) => arm.joints[0]);
      this.torsoPart = parts.length;
      parts.push({ rings: TORSO.length, segments: 16, color: SHIRT, ringColors: TORSO.map((ring) => (ring.shirt ? SHIRT : TROUSERS)) });
    }
    this.tubes = new TubeMesh(parts, this.material);
    this.tubes.mesh.castShadow = true;
    this.tubes.mesh.name = 'body';
    this.group.add(this.tubes.mesh);

    this.positions = new Float32Array(skeleton.positions);
    this.root = new THREE.Vector3();
    this.scratch = {
      a: new THREE.Vector3(), b: new THREE.Vector3(), w: new THREE.Vector3(), u: new THREE.Vector3(), v: new THREE.Vector3(),
      c: new THREE.Vector3(), p: new THREE.Vector3(), q: new THREE.Vector3(), hip: new THREE.Vector3(), shoulder: new THREE.Vector3(),
      hipSide: new THREE.Vector3(), shoulderSide: new THREE.Vector3(),
    };
    this.setPose(skeleton.positions);
  }

  joint(j, out) { return out.fromArray(this.positions, 3 * j); }

  // positions: global joint positions in metres, x y z per joint, in skeleton order.
  setPose(positions) {
    this.positions.set(positions);
    this.root.fromArray(positions, 3 * Math.max(0, this.rig.root));
    const { a, b, c } = this.scratch;
    if (this.headPart !== undefined) {
      this.headCentre.set(0, 0, 0);
      for (let i = 0; i < this.rig.head.length; ++i) this.headCentre.add(this.joint(this.rig.head[i], c));
      this.headCentre.divideScalar(this.rig.head.length);
    }
    for (let i = 0; i < this.capsules.length; ++i) {
      const cap = this.capsules[i];
      this.joint(cap.a, a);
      if (cap.b < 0) b.copy(this.headCentre); else this.joint(cap.b, b);
      this.placeCapsule(cap, a, b);
    }
    if (this.headPart !== undefined) this.placeHead();
    if (this.torsoPart !== undefined) this.placeTorso();
    this.tubes.update();
  }

  // A tapered capsule from a to b: a hemisphere of radius ra at a, one of rb at b. Its ring axes
  // are carried over from the previous frame (parallel transport), so the rings never spin.
  placeCapsule(cap, a, b) {
    const { w, v, c, p, q } = this.scratch;
    w.subVectors(b, a);
    const length = w.length();
    if (length > 1e-6) w.divideScalar(length); else w.set(0, 1, 0);
    const u = cap.u;
    u.addScaledVector(w, -u.dot(w));
    if (u.lengthSq() < 1e-6) u.set(Math.abs(w.x) < 0.9 ? 1 : 0, Math.abs(w.x) < 0.9 ? 0 : 1, 0).addScaledVector(w, -(Math.abs(w.x) < 0.9 ? w.x : w.y));
    u.normalize();
    v.crossVectors(w, u);
    for (let k = 0; k < CAPSULE_RINGS.length; ++k) {
      const phi = CAPSULE_RINGS[k], atStart = k < CAPSULE_RINGS.length / 2;
      const r = atStart ? cap.ra : cap.rb;
      c.copy(atStart ? a : b).addScaledVector(w, r * Math.sin(phi));
      this.tubes.setRing(cap.part, k, c, u, v, r * Math.cos(phi), r * Math.cos(phi));
    }
    this.tubes.setPoles(cap.part, p.copy(a).addScaledVector(w, -cap.ra), q.copy(b).addScaledVector(w, cap.rb));
  }

  // The side vector (left to right) through a pair of joints, flattened against the axis w.
  side(left, right, w, out) {
    this.joint(right, out).sub(this.joint(left, this.scratch.p));
    out.addScaledVector(w, -out.dot(w));
    if (out.lengthSq() < 1e-8) out.set(1, 0, 0).addScaledVector(w, -w.x);
    return out.normalize();
  }

  placeHead() {
    const { w, u, v, c, p, q } = this.scratch;
    const centre = this.headCentre;
    w.subVectors(centre, this.joint(this.rig.neck, p)).normalize();
    if (this.shoulders) this.side(this.shoulders[0], this.shoulders[1], w, u); else u.set(1, 0, 0).addScaledVector(w, -w.x).normalize();
    v.crossVectors(w, u);
    for (let k = 0; k < HEAD.rings; ++k) {
      const phi = Math.PI * ((k + 1) / (HEAD.rings + 1) - 0.5);
      c.copy(centre).addScaledVector(w, HEAD.height * Math.sin(phi));
      this.tubes.setRing(this.headPart, k, c, u, v, HEAD.width * Math.cos(phi), HEAD.depth * Math.cos(phi));
    }
    this.tubes.setPoles(this.headPart, p.copy(centre).addScaledVector(w, -HEAD.height), q.copy(centre).addScaledVector(w, HEAD.height));
  }

  // The torso: rings along the line from the hips' midpoint to the shoulders', each turned
  // between the hips' side vector (below) and the shoulders' (above).
  placeTorso() {
    const { w, u, v, c, p, q, hip, shoulder, hipSide, shoulderSide } = this.scratch;
    const [leftLeg, rightLeg] = this.hips, [leftArm, rightArm] = this.shoulders;
    hip.addVectors(this.joint(leftLeg, p), this.joint(rightLeg, q)).multiplyScalar(0.5);
    const hipHalf = p.distanceTo(q) / 2;
    shoulder.addVectors(this.joint(leftArm, p), this.joint(rightArm, q)).multiplyScalar(0.5);
    const shoulderHalf = p.distanceTo(q) / 2;
    w.subVectors(shoulder, hip);
    const length = w.length();
    w.divideScalar(length || 1);
    this.side(leftLeg, rightLeg, w, hipSide);
    this.side(leftArm, rightArm, w, shoulderSide);
    for (let k = 0; k < TORSO.length; ++k) {
      const ring = TORSO[k];
      const turn = THREE.MathUtils.clamp(ring.s / 0.85, 0, 1);
      u.copy(hipSide).lerp(shoulderSide, turn).normalize();
      v.crossVectors(w, u);
      c.copy(hip).addScaledVector(w, ring.s * length);
      const half = ring.hip !== undefined ? hipHalf + ring.hip : ring.shoulder !== undefined ? shoulderHalf + ring.shoulder : ring.waist;
      this.tubes.setRing(this.torsoPart, k, c, u, v, half, ring.depth);
    }
    this.tubes.setPoles(this.torsoPart, p.copy(hip).addScaledVector(w, TORSO_POLES[0] * length), q.copy(hip).addScaledVector(w, TORSO_POLES[1] * length));
  }

  // Lights the body for this frame (TubeMesh.shade's lighting), seen from `eye` (world space).
  shade(lighting, eye) {
    lighting.eye = this.group.worldToLocal(this.scratch.c.copy(eye));
    this.tubes.shade(lighting);
  }

  dispose() {
    this.tubes.dispose();
    this.material.dispose();
    this.group.removeFromParent();
  }
}
