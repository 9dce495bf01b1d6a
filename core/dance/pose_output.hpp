#pragma once
// The Performer's last stage: a shaped frame of the representation decoded into BVH channels
// (the streaming decoder integrates the root's velocities and keeps the dancer on the floor),
// posed by forward kinematics, its feet held by the foot-contact clean-up (foot_contact.hpp), and
// given out in metres. Allocates only in the constructor.
#include "dance/foot_contact.hpp"
#include "dance/motion_block.hpp"

#include <Eigen/Core>

namespace groovenet::dance {

// Floor keeping (motion::PoseDecoder::set_floor_keeping): the captured dancers stayed within
// about 3 m of their floor's centre; past that radius the dancer turns back in, fully at 1 m
// beyond it.
constexpr double kFloorRadiusMetres = 3.0;
constexpr double kFloorRampMetres = 1.0;

class PoseOutput {
 public:
  // `block` must outlive this stage. foot_contact_height_m 0: no clean-up. Throws
  // groovenet::Error for a negative height.
  PoseOutput(const MotionBlock& block, double fps, double foot_contact_height_m);

  std::size_t joint_count() const { return std::size_t(positions_.cols()); }
  double foot_contact_height_m() const { return foot_cleanup_.contact_height() / block_.units_per_metre; }
  // Back at the origin, facing +z.
  void reset();
  // Joint positions in metres, x y z per joint, for one frame of the representation; valid until
  // the next call.
  const float* show(const Eigen::VectorXd& features);
  // The last frame as BVH channel values, in skeleton units.
  const double* channels() const { return channels_.data(); }

 private:
  void apply_floor_move(const FloorMove& move);  // to the positions, the root's channels and the decoder

  const MotionBlock& block_;
  motion::PoseDecoder decoder_;
  FootContactCleanup foot_cleanup_;
  Eigen::VectorXd channels_;
  Eigen::Matrix3Xd positions_;
  Eigen::VectorXf positions_out_;
};

}  // namespace groovenet::dance
