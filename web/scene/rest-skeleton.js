// The avatar's skeleton before a model supplies one: a humanoid with the joints of the Tang
// dance data, in an A-pose, in metres with y up. Each joint names its parent (-1 for the root).
export const restSkeleton = {
  names: [
    'hips', 'spine', 'chest', 'neck', 'head',
    'left_shoulder', 'left_elbow', 'left_wrist', 'left_hand',
    'right_shoulder', 'right_elbow', 'right_wrist', 'right_hand',
    'left_hip', 'left_knee', 'left_ankle', 'left_toe',
    'right_hip', 'right_knee', 'right_ankle', 'right_toe',
  ],
  parents: [-1, 0, 1, 2, 3, 2, 5, 6, 7, 2, 9, 10, 11, 0, 13, 14, 15, 0, 17, 18, 19],
  positions: new Float32Array([
    0, 0.96, 0, 0, 1.18, 0, 0, 1.40, 0, 0, 1.52, 0, 0, 1.70, 0.02,
    0.18, 1.44, 0, 0.27, 1.17, 0, 0.33, 0.93, 0.02, 0.35, 0.85, 0.03,
    -0.18, 1.44, 0, -0.27, 1.17, 0, -0.33, 0.93, 0.02, -0.35, 0.85, 0.03,
    0.10, 0.92, 0, 0.11, 0.50, 0.01, 0.12, 0.08, 0, 0.12, 0.02, 0.15,
    -0.10, 0.92, 0, -0.11, 0.50, 0.01, -0.12, 0.08, 0, -0.12, 0.02, 0.15,
  ]),
};
