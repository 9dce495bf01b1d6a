#include "dance/foot_contact.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::dance {

Eigen::Vector2d FloorMove::apply(const Eigen::Vector2d& xz) const {
  const double c = std::cos(turn), s = std::sin(turn);
  const Eigen::Vector2d d = xz - pivot;
  // About +y: x' = x cos + z sin, z' = -x sin + z cos.
  return pivot + offset + Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
}

void FootContactCleanup::configure(const std::vector<int>& foot_joints, double contact_height, std::size_t joint_count) {
  if (!(contact_height >= 0)) throw Error("foot-contact clean-up: the contact height must be >= 0, got " + std::to_string(contact_height));
  if (contact_height > 0 && foot_joints.empty()) throw Error("foot-contact clean-up: the skeleton names no foot joints");
  for (int foot : foot_joints)
    if (foot < 0 || std::size_t(foot) >= joint_count) throw Error("foot-contact clean-up: foot joint " + std::to_string(foot) + " is not a joint");
  feet_ = foot_joints;
  shown_.assign(feet_.size(), Eigen::Vector2d::Zero());
  weights_.assign(feet_.size(), 0.0);
  contact_height_ = contact_height;
  reset();
}

void FootContactCleanup::reset() { started_ = false; }

FloorMove FootContactCleanup::move_for(const Eigen::Matrix3Xd& positions) {
  FloorMove move;
  if (!enabled()) return move;
  double lowest = positions(1, feet_.front());
  for (int foot : feet_) lowest = std::min(lowest, positions(1, foot));
  floor_ = started_ ? std::min(floor_, lowest) : lowest;

  auto here = [&](std::size_t f) { return Eigen::Vector2d(positions(0, feet_[f]), positions(2, feet_[f])); };
  double total = 0;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero(), target = Eigen::Vector2d::Zero();
  if (started_) {
    for (std::size_t f = 0; f < feet_.size(); ++f) {
      const double height = positions(1, feet_[f]) - floor_;
      weights_[f] = std::clamp(2.0 - height / contact_height_, 0.0, 1.0);
      total += weights_[f];
      centre += weights_[f] * here(f);
      target += weights_[f] * shown_[f];
    }
  }
  if (total > 0) {
    centre /= total;
    target /= total;
    const double hold = std::min(1.0, total);  // a foot only touching the floor is held in part
    move.pivot = centre;
    move.offset = hold * (target - centre);
  }
  for (std::size_t f = 0; f < feet_.size(); ++f) shown_[f] = move.apply(here(f));
  started_ = true;
  return move;
}

}  // namespace groovenet::dance
