#include "motion/resample.hpp"

#include "motion/kinematics.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace groovenet::motion {

namespace {
// Output frame k is the input at fractional frame index positions[k], clamped to the clip.
Motion frames_at(const Motion& motion, const std::vector<double>& positions, double frame_time) {
  const Eigen::Index in_frames = motion.frames.rows();
  const Skeleton& skeleton = motion.skeleton;
  Motion out;
  out.skeleton = skeleton;
  out.frame_time = frame_time;
  out.frames.resize(Eigen::Index(positions.size()), motion.frames.cols());
  for (Eigen::Index k = 0; k < out.frames.rows(); ++k) {
    const double t = positions[std::size_t(k)];
    if (!std::isfinite(t)) throw Error("resample: a frame position is not finite");
    Eigen::Index i = std::clamp(Eigen::Index(std::floor(t + 1e-9)), Eigen::Index(0), in_frames - 1);
    double a = std::clamp(t - double(i), 0.0, 1.0);
    if (i == in_frames - 1) a = 0;
    const Eigen::Index i1 = std::min(i + 1, in_frames - 1);
    const double* f0 = motion.frames.row(i).data();
    const double* f1 = motion.frames.row(i1).data();
    double* o = out.frames.row(k).data();
    // Linear for every channel first (exact for positions), then rotations replaced by slerp,
    // near the linear angles so the Euler values stay on the same branch as the input.
    for (Eigen::Index c = 0; c < motion.frames.cols(); ++c) o[c] = (1 - a) * f0[c] + a * f1[c];
    if (a == 0) continue;
    for (std::size_t j = 0; j < skeleton.joint_count(); ++j) {
      bool rotates = false;
      for (Channel c : skeleton.joint(j).channels) rotates = rotates || is_rotation(c);
      if (!rotates) continue;
      const Eigen::Quaterniond q = local_rotation(skeleton, j, f0).slerp(a, local_rotation(skeleton, j, f1));
      set_local_rotation(skeleton, j, q, o);
    }
  }
  return out;
}

}  // namespace

Motion resample(const Motion& motion, double frame_time) {
  if (!(frame_time > 0) || !std::isfinite(frame_time)) throw Error("resample: frame time must be positive");
  const Eigen::Index in_frames = motion.frames.rows();
  if (in_frames == 0) throw Error("resample: zero frames");
  const double duration = double(in_frames - 1) * motion.frame_time;
  // A tiny slack so 1901 frames at 1/30 s give exactly 3801 at 1/60 s despite rounding.
  const auto out_frames = Eigen::Index(std::floor(duration / frame_time + 1e-6)) + 1;
  std::vector<double> positions(static_cast<std::size_t>(out_frames));
  for (Eigen::Index k = 0; k < out_frames; ++k) positions[std::size_t(k)] = double(k) * frame_time / motion.frame_time;
  return frames_at(motion, positions, frame_time);
}

}  // namespace groovenet::motion
