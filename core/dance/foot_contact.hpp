#pragma once
// Foot-contact clean-up after generation (GrooveNet's foot sliding, issue 8's list): a foot on the
// floor should not slide, so each shown frame the whole body is shifted on the floor, and with
// `turns` also turned about the vertical, by the rigid motion that best puts the feet in
// contact back where they were shown on the previous frame (weighted least squares, in closed
// form). Turning is optional because it also undoes the turns a dancer makes on planted feet:
// measured on the models of issue 8, holding every turn removes most of the sliding that is left
// after the shift, but it also breaks the dance's beat (models/tang-beat-clock.md, "What was
// tried"). TurnHold::two_feet holds a turn only while two feet are down: a dancer may pivot on one
// foot, but cannot turn on two without sliding them. A foot joint is
// held fully while it is within `contact_height` of the floor (the foot-skating metric's
// threshold, references.md) and released linearly over the next contact height. With one foot
// down the body stays on it; with two, on both as well as a rigid motion can; in the air nothing
// changes. A total contact weight under 1 holds in proportion. The floor is the lowest foot
// height shown since reset, as the metric takes the clip's lowest. Causal, one frame at a time,
// so the Performer and the page run it; allocates only in configure().
#include <Eigen/Core>

#include <string>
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

enum class TurnHold {
  none,      // only shift: every turn is the dancer's
  two_feet,  // turn back in proportion to the second most planted foot's weight
  always,    // turn back whenever a foot is held
};
inline constexpr TurnHold kTurnHolds[] = {TurnHold::none, TurnHold::two_feet, TurnHold::always};
const char* turn_hold_name(TurnHold hold);  // "none", "two-feet", "always"
// Throws groovenet::Error naming the accepted names.
TurnHold turn_hold_from_name(const std::string& name);

struct FootCleanupSettings {
  double contact_height = 0;  // 0: off
  TurnHold turns = TurnHold::none;
};

// Which foot each of `foot_joints` belongs to (0, 1, ...): joints on one limb of the skeleton
// (below one child of the root, as an ankle, its toe and its side) are one foot. parents[j] is
// joint j's parent, -1 for the root. Throws groovenet::Error for a foot joint that is not a joint.
std::vector<int> feet_of(const std::vector<int>& foot_joints, const std::vector<int>& parents);

class FootContactCleanup {
 public:
  // `contact_height` in the positions' units; 0 turns the clean-up off. foot_of_joint[i] is the
  // foot of foot_joints[i] (feet_of); empty: each joint is a foot of its own. Throws
  // groovenet::Error for a negative height, a height with no feet, or a foot list of another size.
  void configure(const std::vector<int>& foot_joints, const FootCleanupSettings& settings, const std::vector<int>& foot_of_joint = {});
  bool enabled() const { return contact_height_ > 0; }
  double contact_height() const { return contact_height_; }
  TurnHold turns() const { return turns_; }
  void reset();

  // This frame's joint positions (3 x joints, y up) as decoded; returns the move to apply to
  // every joint (and the root's heading), and remembers the feet where they will be shown.
  FloorMove move_for(const Eigen::Matrix3Xd& positions);

 private:
  std::vector<int> feet_;
  std::vector<Eigen::Vector2d> shown_;  // each foot joint's (x, z) as last shown
  std::vector<double> weights_;
  std::vector<int> foot_of_joint_;
  std::vector<double> foot_weights_;  // per foot: its most planted joint's weight
  double contact_height_ = 0;
  TurnHold turns_ = TurnHold::none;
  double floor_ = 0;
  bool started_ = false;
};

}  // namespace groovenet::dance
