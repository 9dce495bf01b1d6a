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

const char* turn_hold_name(TurnHold hold) {
  switch (hold) {
    case TurnHold::none: return "none";
    case TurnHold::two_feet: return "two-feet";
    case TurnHold::always: return "always";
  }
  return "none";
}

TurnHold turn_hold_from_name(const std::string& name) {
  for (TurnHold hold : kTurnHolds)
    if (name == turn_hold_name(hold)) return hold;
  throw Error("foot-contact clean-up: turns must be none, two-feet or always, got '" + name + "'");
}

std::vector<int> feet_of(const std::vector<int>& foot_joints, const std::vector<int>& parents) {
  const auto is_joint = [&](int j) { return j >= 0 && std::size_t(j) < parents.size(); };
  for (int foot : foot_joints)
    if (!is_joint(foot)) throw Error("foot-contact clean-up: foot joint " + std::to_string(foot) + " is not a joint");
  // A foot is named by the limb it hangs from: the child of the root that its path to the root
  // passes (a toe and the foot's side, siblings under the ankle, are one foot; the two legs are
  // two). The walk is bounded so that a parent cycle cannot hang it.
  std::vector<int> tops(foot_joints.size());
  for (std::size_t i = 0; i < foot_joints.size(); ++i) {
    int top = foot_joints[i];
    for (std::size_t steps = 0; steps <= parents.size(); ++steps) {
      const int parent = parents[std::size_t(top)];
      if (!is_joint(parent) || !is_joint(parents[std::size_t(parent)])) break;
      top = parent;
    }
    tops[i] = top;
  }
  std::vector<int> distinct, feet(foot_joints.size());
  for (std::size_t i = 0; i < tops.size(); ++i) {
    auto found = std::find(distinct.begin(), distinct.end(), tops[i]);
    if (found == distinct.end()) found = distinct.insert(distinct.end(), tops[i]);
    feet[i] = int(found - distinct.begin());
  }
  return feet;
}

void FootContactCleanup::configure(const std::vector<int>& foot_joints, const FootCleanupSettings& settings,
                                   const std::vector<int>& foot_of_joint) {
  const double contact_height = settings.contact_height;
  if (!(contact_height >= 0)) throw Error("foot-contact clean-up: the contact height must be >= 0, got " + std::to_string(contact_height));
  if (contact_height > 0 && foot_joints.empty()) throw Error("foot-contact clean-up: the skeleton names no foot joints");
  for (int foot : foot_joints)
    if (foot < 0) throw Error("foot-contact clean-up: foot joint " + std::to_string(foot) + " is not a joint");
  if (!foot_of_joint.empty() && foot_of_joint.size() != foot_joints.size())
    throw Error("foot-contact clean-up: " + std::to_string(foot_of_joint.size()) + " feet named for " + std::to_string(foot_joints.size()) +
                " foot joints");
  feet_ = foot_joints;
  shown_.assign(feet_.size(), Eigen::Vector2d::Zero());
  weights_.assign(feet_.size(), 0.0);
  foot_of_joint_.resize(feet_.size());
  for (std::size_t f = 0; f < feet_.size(); ++f) {
    foot_of_joint_[f] = foot_of_joint.empty() ? int(f) : foot_of_joint[f];
    if (foot_of_joint_[f] < 0 || std::size_t(foot_of_joint_[f]) >= feet_.size())
      throw Error("foot-contact clean-up: foot " + std::to_string(foot_of_joint_[f]) + " is not one of the feet");
  }
  foot_weights_.assign(feet_.size(), 0.0);
  contact_height_ = contact_height;
  turns_ = settings.turns;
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
    // How much of the turn is held: all of it with every foot's hold, or only as far as a second
    // foot is down.
    double turn_hold = 0;
    if (turns_ == TurnHold::always) turn_hold = hold;
    if (turns_ == TurnHold::two_feet) {
      std::fill(foot_weights_.begin(), foot_weights_.end(), 0.0);
      for (std::size_t f = 0; f < feet_.size(); ++f) {
        double& foot = foot_weights_[std::size_t(foot_of_joint_[f])];
        foot = std::max(foot, weights_[f]);
      }
      double first = 0, second = 0;
      for (double w : foot_weights_) {
        if (w > first) {
          second = first;
          first = w;
        } else if (w > second) {
          second = w;
        }
      }
      turn_hold = second;
    }
    if (turn_hold > 0) {
      // The turn that best maps the held joints about their centre onto where they were shown
      // (2-D Procrustes): maximise sum w b . R a, a = here - centre, b = shown - target.
      double dot = 0, cross = 0;
      for (std::size_t f = 0; f < feet_.size(); ++f) {
        const Eigen::Vector2d a = here(f) - centre, b = shown_[f] - target;
        dot += weights_[f] * a.dot(b);
        cross += weights_[f] * (b.x() * a.y() - b.y() * a.x());
      }
      if (dot != 0 || cross != 0) move.turn = turn_hold * std::atan2(cross, dot);
    }
    move.pivot = centre;
    move.offset = hold * (target - centre);
  }
  for (std::size_t f = 0; f < feet_.size(); ++f) shown_[f] = move.apply(here(f));
  started_ = true;
  return move;
}

}  // namespace groovenet::dance
