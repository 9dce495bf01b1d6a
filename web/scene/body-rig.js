// Which joints of a skeleton make which part of a body, from its names, parents and rest pose
// alone, so that the avatar dresses any model's skeleton: the Tang data's (Hips, LeftUpLeg,
// LeftForeArm, HeadA/HeadB, a heel marker named FootSide...) and the page's rest skeleton alike.
// Arms and legs are the chains that hang from the trunk on each side (the lower one is the leg);
// the trunk is every joint without a side below the neck. Bones no part claims are returned as
// `others`, for plain capsules. `facing` is the rest pose's heading about +y (0 facing +z).

const sideOf = (name) => (/left/i.test(name) ? 'left' : /right/i.test(name) ? 'right' : null);
// Markers fitted to the hand's direction carry no volume of their own.
const isMarker = (name) => /direction/i.test(name);
const isHeel = (name) => /heel|side$/i.test(name);

export function bodyRig({ names, parents, positions }) {
  const children = names.map(() => []);
  parents.forEach((p, j) => { if (p >= 0) children[p].push(j); });
  const depth = (j) => 1 + Math.max(0, ...children[j].map(depth));
  // Down a limb: the child that leads furthest, skipping markers and heels.
  const next = (j) => children[j].filter((c) => !isMarker(names[c]) && !isHeel(names[c]))
    .reduce((best, c) => (best < 0 || depth(c) > depth(best) ? c : best), -1);
  const chain = (j) => { const out = []; for (; j >= 0; j = next(j)) out.push(j); return out; };
  const y = (j) => positions[3 * j + 1];

  const rig = { root: parents.indexOf(-1), legs: [], arms: [], trunk: [], neck: -1, head: [], others: [], facing: 0 };
  const tops = names.map((_, j) => j).filter((j) => sideOf(names[j]) && parents[j] >= 0 && !sideOf(names[parents[j]]));
  for (const side of ['left', 'right']) {
    const limbs = tops.filter((j) => sideOf(names[j]) === side).map(chain).filter((c) => c.length >= 3);
    if (limbs.length !== 2) return { ...rig, legs: [], arms: [], others: allBones(parents, names) };
    limbs.sort((a, b) => y(a[a.length - 1]) - y(b[b.length - 1]));
    const [leg, arm] = limbs;
    const ankle = leg[2];
    rig.legs.push({ side, joints: leg, heel: children[ankle].find((c) => isHeel(names[c])) ?? -1 });
    rig.arms.push({ side, joints: arm });
  }
  rig.neck = names.findIndex((n, j) => /neck/i.test(n) && !sideOf(n) && j !== rig.root);
  const below = (j, ancestor) => { for (let p = parents[j]; p >= 0; p = parents[p]) if (p === ancestor) return true; return false; };
  rig.head = names.map((_, j) => j).filter((j) => /head/i.test(names[j]) && !sideOf(names[j]));
  if (rig.head.length === 0 && rig.neck >= 0) rig.head = names.map((_, j) => j).filter((j) => below(j, rig.neck) && children[j].length === 0);
  rig.trunk = names.map((_, j) => j).filter((j) => !sideOf(names[j]) && j !== rig.neck && !rig.head.includes(j) && !(rig.neck >= 0 && below(j, rig.neck)));

  // Where the rest pose faces, on the floor: the way its toes point.
  const toward = (axis) => rig.legs.reduce((sum, { joints }) => sum + positions[3 * joints.at(-1) + axis] - positions[3 * joints.at(-2) + axis], 0);
  const fx = toward(0), fz = toward(2);
  rig.facing = Math.hypot(fx, fz) > 1e-6 ? Math.atan2(fx, fz) : 0;

  const claimed = new Set([...rig.trunk, ...rig.head, ...rig.legs.map((l) => l.joints[0]), ...rig.arms.map((a) => a.joints[0])]);
  if (rig.neck >= 0) claimed.add(rig.neck);
  for (const limb of [...rig.legs, ...rig.arms]) limb.joints.slice(1).forEach((j) => claimed.add(j));
  rig.legs.forEach((l) => { if (l.heel >= 0) claimed.add(l.heel); });
  rig.others = allBones(parents, names).filter(([, child]) => !claimed.has(child));
  return rig;
}

function allBones(parents, names) {
  return parents.map((p, child) => [p, child]).filter(([p, child]) => p >= 0 && !isMarker(names[child]));
}
