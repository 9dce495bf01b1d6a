#pragma once
// Foot-contact clean-up after generation: a foot on the floor should not slide, so each shown
// frame the whole body is shifted on the floor by the move that best puts the feet in contact
// back where they were shown on the previous frame (weighted least squares, in closed form). The
// dancer's own turns are left alone: holding them on planted feet also breaks the dance's beat.
// A foot joint is held fully while it is within `contact_height` of the floor (the foot-skating
// metric's threshold) and released linearly over the next contact height. With one foot down
// the body stays on it; with two, between them; in the air nothing changes. A total contact
// weight under 1 holds in proportion. The floor is the lowest foot height shown since reset, as
// the metric takes the clip's lowest. Causal, one frame at a time, so the Performer and the page
// run it; allocates only in configure().
#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

// A rigid motion of the floor plane: (x, z) -> R(turn) ((x, z) - pivot) + pivot + offset, where
// R(turn) turns about +y as motion::yaw_rotation(turn) does.
struct FloorMove {
  double turn = 0;
  Eigen::Vector2d pivot = Eigen::Vector2d::Zero(), offset = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& xz) const;
  bool is_identity() const { return turn == 0 && offset.isZero(); }
};

class FootContactCleanup {
 public:
  // `contact_height` in the positions' units; 0 turns the clean-up off. Throws groovenet::Error
  // for a negative height, a height with no feet, or a foot joint that is not one of the
  // skeleton's `joint_count`.
  void configure(const std::vector<int>& foot_joints, double contact_height, std::size_t joint_count);
  bool enabled() const { return contact_height_ > 0; }
  double contact_height() const { return contact_height_; }
  void reset();

  // This frame's joint positions (3 x joints, y up) as decoded; returns the move to apply to
  // every joint (and the root's heading), and remembers the feet where they will be shown.
  FloorMove move_for(const Eigen::Matrix3Xd& positions);

 private:
  std::vector<int> feet_;
  std::vector<Eigen::Vector2d> shown_;  // each foot joint's (x, z) as last shown
  std::vector<double> weights_;
  double contact_height_ = 0;
  double floor_ = 0;
  bool started_ = false;
};

}  // namespace groovenet::dance
