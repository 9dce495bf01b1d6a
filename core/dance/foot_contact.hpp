#pragma once
// Foot-contact clean-up after generation (GrooveNet's foot sliding, issue 8's list): while a foot
// is on the floor it should not slide, so each shown frame the whole body is shifted
// horizontally by what keeps the feet in contact where they were on the previous frame. A foot's
// contact weight follows the rule of the foot-skating metric (references.md): 1 on the floor,
// falling to 0 at `contact_height` above it, w = clamp(2 - 2^(h / H), 0, 1). With one foot down
// the body pivots on it; with two, on their weighted mean; in the air nothing changes. The floor
// is the lowest foot height shown since reset, as the metric takes the clip's lowest. Causal, one
// frame at a time, so the Performer and the page run it; allocates only in configure().
#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

class FootContactCleanup {
 public:
  // `contact_height` in the positions' units; 0 turns the clean-up off. Throws groovenet::Error
  // for a negative height, or a height with no feet.
  void configure(const std::vector<int>& foot_joints, double contact_height);
  bool enabled() const { return contact_height_ > 0; }
  double contact_height() const { return contact_height_; }
  void reset();

  // This frame's joint positions (3 x joints, y up) as decoded; returns the horizontal shift
  // (x, z) to add to every joint, and remembers the feet where they will be shown.
  Eigen::Vector2d shift_for(const Eigen::Matrix3Xd& positions);

 private:
  std::vector<int> feet_;
  std::vector<Eigen::Vector2d> shown_;  // each foot's (x, z) as last shown
  double contact_height_ = 0;
  double floor_ = 0;
  bool started_ = false;
};

}  // namespace groovenet::dance
