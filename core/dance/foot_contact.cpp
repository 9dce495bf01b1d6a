#include "dance/foot_contact.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::dance {

void FootContactCleanup::configure(const std::vector<int>& foot_joints, double contact_height) {
  if (!(contact_height >= 0)) throw Error("foot-contact clean-up: the contact height must be >= 0, got " + std::to_string(contact_height));
  if (contact_height > 0 && foot_joints.empty()) throw Error("foot-contact clean-up: the skeleton names no foot joints");
  for (int foot : foot_joints)
    if (foot < 0) throw Error("foot-contact clean-up: foot joint " + std::to_string(foot) + " is not a joint");
  feet_ = foot_joints;
  shown_.assign(feet_.size(), Eigen::Vector2d::Zero());
  contact_height_ = contact_height;
  reset();
}

void FootContactCleanup::reset() { started_ = false; }

Eigen::Vector2d FootContactCleanup::shift_for(const Eigen::Matrix3Xd& positions) {
  if (!enabled()) return Eigen::Vector2d::Zero();
  double lowest = positions(1, feet_.front());
  for (int foot : feet_) lowest = std::min(lowest, positions(1, foot));
  floor_ = started_ ? std::min(floor_, lowest) : lowest;

  Eigen::Vector2d pull = Eigen::Vector2d::Zero();
  double weight_sum = 0;
  if (started_) {
    for (std::size_t f = 0; f < feet_.size(); ++f) {
      const double height = positions(1, feet_[f]) - floor_;
      if (height >= contact_height_) continue;
      const double weight = std::clamp(2.0 - std::pow(2.0, height / contact_height_), 0.0, 1.0);
      const Eigen::Vector2d here(positions(0, feet_[f]), positions(2, feet_[f]));
      pull += weight * (shown_[f] - here);
      weight_sum += weight;
    }
  }
  // A foot half on the floor is held half; two feet down share the hold.
  const Eigen::Vector2d shift = weight_sum > 0 ? Eigen::Vector2d(pull / std::max(1.0, weight_sum)) : Eigen::Vector2d::Zero();
  for (std::size_t f = 0; f < feet_.size(); ++f) shown_[f] = Eigen::Vector2d(positions(0, feet_[f]), positions(2, feet_[f])) + shift;
  started_ = true;
  return shift;
}

}  // namespace groovenet::dance
