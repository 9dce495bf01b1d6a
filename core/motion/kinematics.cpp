#include "motion/kinematics.hpp"

#include "util/error.hpp"

namespace groovenet::motion {
namespace {
constexpr double kDegrees = 180.0 / 3.14159265358979323846;
}

Eigen::Quaterniond local_rotation(const Skeleton& skeleton, std::size_t joint, const double* frame) {
  const Joint& j = skeleton.joint(joint);
  const double* values = frame + skeleton.channel_offset(joint);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  // Channels compose in the order they are listed: R = R_first * R_second * R_third.
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (!is_rotation(j.channels[c])) continue;
    q = q * axis_rotation(static_cast<Axis>(channel_axis(j.channels[c])), values[c] / kDegrees);
  }
  return q;
}

Eigen::Vector3d local_translation(const Skeleton& skeleton, std::size_t joint, const double* frame) {
  const Joint& j = skeleton.joint(joint);
  const double* values = frame + skeleton.channel_offset(joint);
  Eigen::Vector3d t = j.offset;
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (!is_rotation(j.channels[c])) t[channel_axis(j.channels[c])] = values[c];
  }
  return t;
}

void set_local_rotation(const Skeleton& skeleton, std::size_t joint, const Eigen::Quaterniond& rotation,
                        double* frame) {
  const Joint& j = skeleton.joint(joint);
  double* values = frame + skeleton.channel_offset(joint);
  const EulerOrder& order = skeleton.rotation_order(joint);
  // Previous angles, in rotation_order() sequence, to stay near them.
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  int slot[3] = {-1, -1, -1};
  int n = 0;
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (is_rotation(j.channels[c])) {
      slot[n] = int(c);
      previous[n++] = values[c] / kDegrees;
    }
  }
  if (n == 0) return;
  const Eigen::Vector3d angles = quaternion_to_euler_near(rotation, order, previous);
  for (int k = 0; k < n; ++k) values[slot[k]] = angles[k] * kDegrees;
}

void set_local_translation(const Skeleton& skeleton, std::size_t joint, const Eigen::Vector3d& translation,
                           double* frame) {
  const Joint& j = skeleton.joint(joint);
  double* values = frame + skeleton.channel_offset(joint);
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    if (!is_rotation(j.channels[c])) values[c] = translation[channel_axis(j.channels[c])];
  }
}

void forward_kinematics(const Skeleton& skeleton, const double* frame, Eigen::Ref<Eigen::Matrix3Xd> positions,
                        Eigen::Quaterniond* global_rotations) {
  const std::size_t n = skeleton.joint_count();
  if (std::size_t(positions.cols()) != n) {
    throw Error("forward kinematics: output has " + std::to_string(positions.cols()) + " columns, skeleton has " +
                std::to_string(n) + " joints");
  }
  // Every parent's global rotation is needed by its children; without a caller array they go
  // in a fixed stack buffer, so the call never allocates.
  constexpr std::size_t kStack = 256;
  Eigen::Quaterniond stack_rotations[kStack];
  Eigen::Quaterniond* rotations = global_rotations;
  if (!rotations) {
    if (n > kStack) throw Error("forward kinematics: more than 256 joints needs a rotation array");
    rotations = stack_rotations;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Joint& joint = skeleton.joint(i);
    const Eigen::Quaterniond local = local_rotation(skeleton, i, frame);
    const Eigen::Vector3d t = local_translation(skeleton, i, frame);
    if (joint.parent < 0) {
      rotations[i] = local;
      positions.col(i) = t;
    } else {
      const Eigen::Quaterniond& parent = rotations[joint.parent];
      positions.col(i) = positions.col(joint.parent) + parent * t;
      rotations[i] = parent * local;
    }
  }
}

Eigen::MatrixXd joint_positions(const Motion& motion) {
  const std::size_t n = motion.skeleton.joint_count();
  Eigen::MatrixXd all(3 * n, motion.frames.rows());
  Eigen::Matrix3Xd pose(3, n);
  for (Eigen::Index f = 0; f < motion.frames.rows(); ++f) {
    forward_kinematics(motion.skeleton, motion.frames.row(f).data(), pose);
    all.col(f) = Eigen::Map<const Eigen::VectorXd>(pose.data(), 3 * n);
  }
  return all;
}

}  // namespace groovenet::motion
