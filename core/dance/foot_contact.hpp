#pragma once
// Foot-contact clean-up after generation (GrooveNet's foot sliding, issue 8's list): a foot on the
// floor should not slide, so each shown frame the whole body is shifted on the floor, and with
// `hold_turns` also turned about the vertical, by the rigid motion that best puts the feet in
// contact back where they were shown on the previous frame (weighted least squares, in closed
// form). Turning is optional because it also undoes the turns a dancer makes on planted feet:
// measured on the models of issue 8 it removes most of the sliding that is left after the shift,
// but it also breaks the dance's beat (models/tang-beat-clock.md, "What was tried"). A foot joint is
// held fully while it is within `contact_height` of the floor (the foot-skating metric's
// threshold, references.md) and released linearly over the next contact height. With one foot
// down the body stays on it; with two, on both as well as a rigid motion can; in the air nothing
// changes. A total contact weight under 1 holds in proportion. The floor is the lowest foot
// height shown since reset, as the metric takes the clip's lowest. Causal, one frame at a time,
// so the Performer and the page run it; allocates only in configure().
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

struct FootCleanupSettings {
  double contact_height = 0;  // 0: off
  bool hold_turns = false;
};

class FootContactCleanup {
 public:
  // `contact_height` in the positions' units; 0 turns the clean-up off. Throws groovenet::Error
  // for a negative height, or a height with no feet.
  void configure(const std::vector<int>& foot_joints, const FootCleanupSettings& settings);
  bool enabled() const { return contact_height_ > 0; }
  double contact_height() const { return contact_height_; }
  bool holds_turns() const { return hold_turns_; }
  void reset();

  // This frame's joint positions (3 x joints, y up) as decoded; returns the move to apply to
  // every joint (and the root's heading), and remembers the feet where they will be shown.
  FloorMove move_for(const Eigen::Matrix3Xd& positions);

 private:
  std::vector<int> feet_;
  std::vector<Eigen::Vector2d> shown_;  // each foot joint's (x, z) as last shown
  std::vector<double> weights_;
  double contact_height_ = 0;
  bool hold_turns_ = false;
  double floor_ = 0;
  bool started_ = false;
};

}  // namespace groovenet::dance
