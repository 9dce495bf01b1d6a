#include "dance/pose_output.hpp"

#include "motion/kinematics.hpp"
#include "util/error.hpp"

namespace groovenet::dance {

PoseOutput::PoseOutput(const MotionBlock& block, double fps, double foot_contact_height_m)
    : block_(block), decoder_(block.representation, 1.0 / fps) {
  if (!(foot_contact_height_m >= 0)) throw Error("performer: the foot-contact height must be >= 0 metres");
  decoder_.set_floor_keeping(kFloorRadiusMetres * block.units_per_metre, kFloorRampMetres * block.units_per_metre);
  const motion::Skeleton& skeleton = block.representation.skeleton();
  foot_cleanup_.configure(block.foot_joints, foot_contact_height_m * block.units_per_metre, skeleton.joint_count());
  channels_.resize(Eigen::Index(skeleton.channel_count()));
  positions_.resize(3, Eigen::Index(skeleton.joint_count()));
  positions_out_.resize(Eigen::Index(3 * skeleton.joint_count()));
  reset();
}

void PoseOutput::reset() {
  decoder_.reset(motion::RootState{});
  foot_cleanup_.reset();
}

const float* PoseOutput::show(const Eigen::VectorXd& features) {
  decoder_.decode(features.data(), channels_.data());
  motion::forward_kinematics(block_.representation.skeleton(), channels_.data(), positions_);
  if (foot_cleanup_.enabled()) apply_floor_move(foot_cleanup_.move_for(positions_));
  const double scale = 1.0 / block_.units_per_metre;
  for (Eigen::Index j = 0; j < positions_.cols(); ++j)
    for (int axis = 0; axis < 3; ++axis) positions_out_[3 * j + axis] = float(positions_(axis, j) * scale);
  return positions_out_.data();
}

void PoseOutput::apply_floor_move(const FloorMove& move) {
  if (move.is_identity()) return;
  for (Eigen::Index j = 0; j < positions_.cols(); ++j) {
    const Eigen::Vector2d xz = move.apply(Eigen::Vector2d(positions_(0, j), positions_(2, j)));
    positions_(0, j) = xz.x();
    positions_(2, j) = xz.y();
  }
  // The root is the top of the skeleton: its local translation and rotation are global.
  const motion::Skeleton& figure = block_.representation.skeleton();
  const std::size_t root = std::size_t(block_.representation.root_joint());
  const Eigen::Vector3d at = motion::local_translation(figure, root, channels_.data());
  const Eigen::Vector2d xz = move.apply(Eigen::Vector2d(at.x(), at.z()));
  motion::set_local_translation(figure, root, Eigen::Vector3d(xz.x(), at.y(), xz.y()), channels_.data());
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(move.turn, Eigen::Vector3d::UnitY()));
  motion::set_local_rotation(figure, root, turn * motion::local_rotation(figure, root, channels_.data()), channels_.data());
  decoder_.place_root(move.turn, xz.x(), xz.y());
}

}  // namespace groovenet::dance
