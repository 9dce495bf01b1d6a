// Tier 3: the page's scene pieces that need no browser: the body rig found on the shipped
// model's skeleton and on the page's rest skeleton, the idle (feet planted, bones kept, blends
// without a jump) and the free area the panels leave for the dancer.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { projectRoot } from './wasm-module.mjs';
import { bodyRig } from '../../web/scene/body-rig.js';
import { IdleMotion } from '../../web/scene/idle-motion.js';
import { restSkeleton } from '../../web/scene/rest-skeleton.js';
import { freeArea } from '../../web/hud/free-area.js';

// The shipped model's skeleton, from its file's JSON header, posed by its offsets alone (metres).
function modelSkeleton() {
  const text = readFileSync(path.join(projectRoot, 'models', 'tang-beat-timbre.gnm')).toString('latin1');
  const start = text.indexOf('{');
  let depth = 0, end = start;
  for (; end < text.length; ++end) {
    if (text[end] === '{') depth += 1;
    if (text[end] === '}' && --depth === 0) break;
  }
  const { joints } = JSON.parse(text.slice(start, end + 1)).skeleton.representation.skeleton;
  const positions = new Float32Array(3 * joints.length);
  joints.forEach((joint, j) => {
    for (let a = 0; a < 3; ++a) positions[3 * j + a] = (joint.parent >= 0 ? positions[3 * joint.parent + a] : 0) + joint.offset[a] / 100;
  });
  return { names: joints.map((j) => j.name), parents: joints.map((j) => j.parent), positions };
}

const named = (skeleton, joints) => joints.map((j) => skeleton.names[j]);

test('the body rig of the shipped model: legs with heels, arms, trunk, neck and head, nothing left over', () => {
  const skeleton = modelSkeleton();
  const rig = bodyRig(skeleton);
  assert.deepEqual(rig.legs.map((l) => named(skeleton, l.joints)), [['LeftUpLeg', 'LeftLeg', 'LeftFoot', 'LeftToe'], ['RightUpLeg', 'RightLeg', 'RightFoot', 'RightToe']]);
  assert.deepEqual(rig.legs.map((l) => skeleton.names[l.heel]), ['LeftFootSide', 'RightFootSide']);
  assert.deepEqual(rig.arms.map((a) => named(skeleton, a.joints)), [['LeftArm', 'LeftForeArm', 'LeftHand', 'LeftHandEnd'], ['RightArm', 'RightForeArm', 'RightHand', 'RightHandEnd']]);
  assert.deepEqual(named(skeleton, rig.trunk), ['Hips', 'Spine']);
  assert.equal(skeleton.names[rig.neck], 'Neck');
  assert.deepEqual(named(skeleton, rig.head), ['HeadA', 'HeadB']);
  assert.deepEqual(rig.others, []);
});

test('the body rig of the rest skeleton, and of a skeleton without sides (plain capsules)', () => {
  const rig = bodyRig(restSkeleton);
  assert.deepEqual(rig.legs.map((l) => named(restSkeleton, l.joints)), [['left_hip', 'left_knee', 'left_ankle', 'left_toe'], ['right_hip', 'right_knee', 'right_ankle', 'right_toe']]);
  assert.deepEqual(rig.legs.map((l) => l.heel), [-1, -1]);
  assert.deepEqual(rig.arms.map((a) => named(restSkeleton, a.joints)), [['left_shoulder', 'left_elbow', 'left_wrist', 'left_hand'], ['right_shoulder', 'right_elbow', 'right_wrist', 'right_hand']]);
  assert.deepEqual(named(restSkeleton, rig.trunk), ['hips', 'spine', 'chest']);
  assert.deepEqual(named(restSkeleton, rig.head), ['head']);
  assert.deepEqual(rig.others, []);
  assert.ok(Math.abs(rig.facing) < 1e-6, `the rest skeleton's toes point +z: facing ${rig.facing}`);
  const chain = { names: ['a', 'b', 'c'], parents: [-1, 0, 1], positions: new Float32Array([0, 0, 0, 0, 1, 0, 0, 2, 0]) };
  const plain = bodyRig(chain);
  assert.deepEqual(plain.legs, []);
  assert.deepEqual(plain.others, [[0, 1], [1, 2]]);
});

const distance = (p, i, j) => Math.hypot(p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]);

test('the idle moves the body, keeps the feet planted on the floor and the leg bones their length', () => {
  for (const skeleton of [restSkeleton, modelSkeleton()]) {
    const rig = bodyRig(skeleton);
    const idle = new IdleMotion(skeleton, rig, { floor: 0.1, sole: 0.03 });
    const feet = rig.legs.flatMap((l) => [l.joints[2], l.joints[3], l.heel]).filter((j) => j >= 0);
    const first = new Float32Array(idle.frame(0, null));
    assert.ok(Math.abs(Math.min(...feet.map((j) => first[3 * j + 1])) - 0.13) < 1e-6, 'the lowest foot joint is not a sole above the floor');
    let moved = 0;
    for (let t = 0.25; t < 12; t += 0.25) {
      const pose = idle.frame(t, null);
      for (const j of feet) for (let a = 0; a < 3; ++a) assert.ok(Math.abs(pose[3 * j + a] - first[3 * j + a]) < 1e-6, `${skeleton.names[j]} slid`);
      for (const { joints: [hip, knee, ankle] } of rig.legs) {
        assert.ok(Math.abs(distance(pose, hip, knee) - distance(first, hip, knee)) < 1e-4, `thigh length at ${t} s`);
        assert.ok(Math.abs(distance(pose, knee, ankle) - distance(first, knee, ankle)) < 1e-4, `shin length at ${t} s`);
      }
      moved = Math.max(moved, ...pose.map((v, i) => Math.abs(v - first[i])));
    }
    assert.ok(moved > 0.01 && moved < 0.1, `the idle moves a joint at most ${moved} m`);
  }
});

test('the idle hands over to the dance and back without a jump', () => {
  const rig = bodyRig(restSkeleton);
  const idle = new IdleMotion(restSkeleton, rig);
  const dance = new Float32Array(restSkeleton.positions).map((v, i) => v + (i % 3 === 0 ? 0.3 : 0));  // the dance 30 cm aside
  let previous = new Float32Array(idle.frame(1, null));
  let largest = 0;
  for (let t = 1 + 1 / 60; t < 4; t += 1 / 60) {
    const pose = idle.frame(t, t < 2.5 ? dance : null);
    largest = Math.max(largest, ...pose.map((v, i) => Math.abs(v - previous[i])));
    previous = new Float32Array(pose);
    if (t > 2 && t < 2.5) assert.deepEqual(Array.from(pose), Array.from(dance), 'the dance is not shown once blended in');
  }
  assert.ok(largest < 0.02, `the largest step between two frames at 60 fps: ${largest} m`);
});

test('the free area: beside a desktop\'s panel column and under a phone\'s bars', () => {
  const desktop = freeArea(1280, 720, [{ left: 16, right: 394, top: 16, bottom: 168 }, { left: 16, right: 394, top: 200, bottom: 408 }, { left: 1054, right: 1264, top: 16, bottom: 190 }]);
  assert.deepEqual(desktop, { x: 402, y: 0, width: 644, height: 720 });
  const phone = freeArea(375, 667, [{ left: 8, right: 268, top: 8, bottom: 48 }, { left: 276, right: 367, top: 8, bottom: 48 }, { left: 8, right: 367, top: 456, bottom: 659 }]);
  assert.deepEqual(phone, { x: 0, y: 56, width: 375, height: 392 });
  assert.deepEqual(freeArea(800, 500, []), { x: 0, y: 0, width: 800, height: 500 });
});
