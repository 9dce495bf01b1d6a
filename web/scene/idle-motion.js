// What the dancer does when no song plays: it stands on its rest pose, breathes and shifts its
// weight from foot to foot, and it blends into the dance when one starts and back out of it when
// the dance stops. Procedural rather than the model run on silence: a model fed no music wanders
// or freezes, while this keeps both feet planted (the legs are re-solved to the moved pelvis) and
// costs nothing. Works on joint positions alone (x y z per joint, y up), with the body rig's
// roles; allocates only in the constructor.

const TAU = 2 * Math.PI;
const SWAY_M = 0.028, SWAY_PERIOD = 5.6;        // pelvis side to side, over the standing foot
const SETTLE_M = 0.014;                         // soft knees: the pelvis a little lower
const BREATH_M = 0.006, BREATH_PERIOD = 4.2;    // shoulders rise and fall
const TILT = 0.025, NOD = 0.03, ARM_SWING = 0.05;  // radians: counter-balance, head, arms
const FADE_IN = 0.5, FADE_OUT = 1.0;            // seconds into the dance, and back to standing

const smooth = (x) => { const t = Math.min(1, Math.max(0, x)); return t * t * (3 - 2 * t); };

// Rotates joint j of `p` about the axis (unit ax, ay, az) through (cx, cy, cz) by `angle`.
function rotateJoint(p, j, cx, cy, cz, ax, ay, az, angle) {
  const x = p[3 * j] - cx, y = p[3 * j + 1] - cy, z = p[3 * j + 2] - cz;
  const c = Math.cos(angle), s = Math.sin(angle), dot = (ax * x + ay * y + az * z) * (1 - c);
  p[3 * j] = cx + x * c + (ay * z - az * y) * s + ax * dot;
  p[3 * j + 1] = cy + y * c + (az * x - ax * z) * s + ay * dot;
  p[3 * j + 2] = cz + z * c + (ax * y - ay * x) * s + az * dot;
}

const distance = (p, i, j) => Math.hypot(p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]);

export class IdleMotion {
  // rig: bodyRig(skeleton); floor: the height the soles stand on; sole: how far below its lowest
  // foot joint a sole is.
  constructor(skeleton, rig, { floor = 0, sole = 0.035 } = {}) {
    this.rig = rig;
    const n = skeleton.names.length;
    const children = skeleton.names.map(() => []);
    skeleton.parents.forEach((p, j) => { if (p >= 0) children[p].push(j); });
    const subtree = (j, out = []) => { out.push(j); children[j].forEach((c) => subtree(c, out)); return out; };
    this.legJoints = new Set(rig.legs.flatMap(({ joints }) => subtree(joints[1])));
    this.armJoints = rig.arms.map(({ joints }) => subtree(joints[1]));
    this.headJoints = rig.head.slice();
    // What breathing lifts: the shoulders with the arms, the neck and head, and the chest.
    const y = (j) => skeleton.positions[3 * j + 1];
    const mean = (joints) => joints.reduce((sum, j) => sum + y(j), 0) / Math.max(1, joints.length);
    const hipY = mean(rig.legs.map(({ joints }) => joints[0])), shoulderY = mean(rig.arms.map(({ joints }) => joints[0]));
    this.breathing = new Set([...rig.arms.flatMap(({ joints }) => subtree(joints[0])), ...rig.head, ...(rig.neck >= 0 ? [rig.neck] : []),
      ...rig.trunk.filter((j) => y(j) > hipY + 0.6 * (shoulderY - hipY))]);
    [this.hipL, this.hipR] = rig.legs.map(({ joints }) => joints[0]);
    this.shoulders = rig.arms.map(({ joints }) => joints[0]);
    this.knees = rig.legs.map(({ joints }) => joints.slice(0, 3));
    this.feet = rig.legs.flatMap(({ joints, heel }) => [joints[2], joints[3], heel]).filter((j) => j >= 0);
    // The rest pose, stood on the floor.
    this.rest = new Float32Array(skeleton.positions);
    if (this.feet.length > 0) {
      const lowest = Math.min(...this.feet.map((j) => this.rest[3 * j + 1]));
      for (let j = 0; j < n; ++j) this.rest[3 * j + 1] += floor + sole - lowest;
    }
    this.base = new Float32Array(this.rest);
    this.idle = new Float32Array(3 * n);
    this.out = new Float32Array(3 * n);
    this.from = new Float32Array(3 * n);   // the dance's last pose, when it stops
    this.dancing = false;
    this.since = -Infinity;                // when the latest switch happened (s)
    this.restYaw = this.yaw(this.rest);
  }

  // The facing of a pose about +y: the angle of its hips' left-to-right vector on the floor.
  yaw(p) {
    if (this.rig.legs.length !== 2) return 0;
    const [l, r] = this.rig.legs.map(({ joints }) => joints[0]);
    return Math.atan2(-(p[3 * r + 2] - p[3 * l + 2]), p[3 * r] - p[3 * l]);
  }

  // The pose to draw at time t (s): the idle, the dance (`dance`, or null when none plays), or
  // a blend of the two while one hands over to the other.
  frame(t, dance) {
    if (Boolean(dance) !== this.dancing) {
      this.dancing = Boolean(dance);
      this.since = t;
      if (!this.dancing) { this.from.set(this.out); this.standAt(this.out); }
    }
    const out = this.out;
    if (this.dancing) {
      const w = smooth((t - this.since) / FADE_IN);
      if (w >= 1) { out.set(dance); return out; }
      this.pose(t, this.idle);
      for (let i = 0; i < out.length; ++i) out[i] = this.idle[i] + w * (dance[i] - this.idle[i]);
      return out;
    }
    this.pose(t, this.idle);
    const w = smooth((t - this.since) / FADE_OUT);
    for (let i = 0; i < out.length; ++i) out[i] = this.from[i] + w * (this.idle[i] - this.from[i]);
    return out;
  }

  // The rest pose moved to stand where pose p stands, facing where it faces.
  standAt(p) {
    const root = Math.max(0, this.rig.root);
    const turn = this.yaw(p) - this.restYaw;
    const cx = this.rest[3 * root], cz = this.rest[3 * root + 2];
    const dx = p[3 * root] - cx, dz = p[3 * root + 2] - cz;
    this.base.set(this.rest);
    for (let j = 0; j < this.base.length / 3; ++j) {
      rotateJoint(this.base, j, cx, 0, cz, 0, 1, 0, turn);
      this.base[3 * j] += dx;
      this.base[3 * j + 2] += dz;
    }
  }

  // The idle at time t, from this.base, into `out`.
  pose(t, out) {
    out.set(this.base);
    if (this.rig.legs.length !== 2) return;
    const b = this.base, l = this.hipL, r = this.hipR;
    // The hips' side vector on the floor, and forward (side x up).
    let sx = b[3 * r] - b[3 * l], sz = b[3 * r + 2] - b[3 * l + 2];
    const length = Math.hypot(sx, sz) || 1;
    sx /= length; sz /= length;
    const fx = -sz, fz = sx;
    const sway = Math.sin((TAU * t) / SWAY_PERIOD);
    const breath = Math.sin((TAU * t) / BREATH_PERIOD);
    const dx = SWAY_M * sway * sx, dz = SWAY_M * sway * sz;
    const dy = -SETTLE_M - 0.4 * SETTLE_M * sway * sway;
    const n = out.length / 3;
    for (let j = 0; j < n; ++j) {
      if (this.legJoints.has(j)) continue;
      out[3 * j] += dx; out[3 * j + 1] += dy; out[3 * j + 2] += dz;
    }
    // The upper body leans a little against the sway, about the hips' centre.
    const cx = 0.5 * (out[3 * l] + out[3 * r]), cy = 0.5 * (out[3 * l + 1] + out[3 * r + 1]), cz = 0.5 * (out[3 * l + 2] + out[3 * r + 2]);
    for (let j = 0; j < n; ++j) {
      if (this.legJoints.has(j) || j === l || j === r) continue;
      rotateJoint(out, j, cx, cy, cz, fx, 0, fz, TILT * sway);
      if (this.breathing.has(j)) out[3 * j + 1] += BREATH_M * breath;
    }
    // Arms swing gently from the shoulders, in turn; the head nods slowly.
    for (let k = 0; k < this.shoulders.length; ++k) {
      const s = this.shoulders[k], arm = this.armJoints[k];
      const angle = ARM_SWING * Math.sin((TAU * t) / 3.3 + k * Math.PI);
      for (let i = 0; i < arm.length; ++i) rotateJoint(out, arm[i], out[3 * s], out[3 * s + 1], out[3 * s + 2], sx, 0, sz, angle);
    }
    const neck = this.rig.neck;
    for (let i = 0; neck >= 0 && i < this.headJoints.length; ++i) {
      rotateJoint(out, this.headJoints[i], out[3 * neck], out[3 * neck + 1], out[3 * neck + 2], sx, 0, sz, NOD * Math.sin((TAU * t) / 6.7));
    }
    for (let i = 0; i < this.knees.length; ++i) { const q = this.knees[i]; this.solveKnee(b, out, q[0], q[1], q[2]); }
  }

  // Two-bone IK: the knee k placed for the moved hip h and the planted ankle a, its bones'
  // lengths and its bending side those of the base pose.
  solveKnee(b, out, h, k, a) {
    const upper = distance(b, h, k), lower = distance(b, k, a);
    let ex = out[3 * a] - out[3 * h], ey = out[3 * a + 1] - out[3 * h + 1], ez = out[3 * a + 2] - out[3 * h + 2];
    const reach = Math.min(Math.max(Math.hypot(ex, ey, ez), Math.abs(upper - lower) + 1e-4), upper + lower - 1e-4);
    const e = Math.hypot(ex, ey, ez) || 1;
    ex /= e; ey /= e; ez /= e;
    // The bend: the base knee's offset from the hip, square to the hip-ankle line.
    let nx = b[3 * k] - b[3 * h], ny = b[3 * k + 1] - b[3 * h + 1], nz = b[3 * k + 2] - b[3 * h + 2];
    const along = nx * ex + ny * ey + nz * ez;
    nx -= along * ex; ny -= along * ey; nz -= along * ez;
    const nl = Math.hypot(nx, ny, nz) || 1;
    const cos = (upper * upper + reach * reach - lower * lower) / (2 * upper * reach);
    const sin = Math.sqrt(Math.max(0, 1 - cos * cos));
    out[3 * k] = out[3 * h] + upper * (cos * ex + (sin * nx) / nl);
    out[3 * k + 1] = out[3 * h + 1] + upper * (cos * ey + (sin * ny) / nl);
    out[3 * k + 2] = out[3 * h + 2] + upper * (cos * ez + (sin * nz) / nl);
  }
}
