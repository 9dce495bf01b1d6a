#include "motion/representation.hpp"

#include "motion/kinematics.hpp"
#include "motion/rotation.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace groovenet::motion {
namespace {
constexpr double kPi = 3.14159265358979323846;

double wrap_angle(double a) { return a - 2 * kPi * std::round(a / (2 * kPi)); }

// q = yaw(Y) * tilt with tilt about a horizontal axis: the twist about Y is the projection of
// q's vector part onto Y.
double heading_of(const Eigen::Quaterniond& q) { return 2.0 * std::atan2(q.y(), q.w()); }

Eigen::Quaterniond yaw_rotation(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY())); }

bool has_full_root_channels(const Joint& joint) {
  int positions = 0, rotations = 0;
  for (Channel c : joint.channels) (is_rotation(c) ? rotations : positions)++;
  return positions == 3 && rotations == 3;
}
}  // namespace

void MotionRepresentation::build_layout() {
  full_names_ = {"root.yaw_velocity", "root.floor_velocity.x", "root.floor_velocity.z", "root.height",
                 "root.tilt.x",       "root.tilt.y",  "root.tilt.z"};
  joint_feature_offset_.assign(skeleton_.joint_count(), -1);
  for (std::size_t j = 0; j < skeleton_.joint_count(); ++j) {
    const Joint& joint = skeleton_.joint(j);
    if (int(j) == root_ || joint.channels.empty()) continue;
    joint_feature_offset_[j] = int(full_names_.size());
    bool rotates = false;
    for (Channel c : joint.channels) rotates = rotates || is_rotation(c);
    if (rotates) {
      for (const char* axis : {"x", "y", "z"}) full_names_.push_back(joint.name + ".rot." + axis);
    }
    for (Channel c : joint.channels) {
      if (!is_rotation(c)) full_names_.push_back(joint.name + ".pos." + std::string(1, char('x' + channel_axis(c))));
    }
  }
}

void MotionRepresentation::full_features(const double* frame, const double* previous_frame, const double* previous_full,
                                         double frame_time, double* out) const {
  const std::size_t root = std::size_t(root_);
  const Eigen::Quaterniond q = local_rotation(skeleton_, root, frame);
  const Eigen::Vector3d p = local_translation(skeleton_, root, frame);
  const double yaw = heading_of(q);
  const Eigen::Quaterniond tilt = yaw_rotation(-yaw) * q;
  if (previous_frame) {
    const double previous_yaw = heading_of(local_rotation(skeleton_, root, previous_frame));
    const Eigen::Vector3d previous_p = local_translation(skeleton_, root, previous_frame);
    const double turn = wrap_angle(yaw - previous_yaw);
    out[0] = turn / frame_time;
    Eigen::Vector3d step = p - previous_p;
    step.y() = 0;
    // In the heading halfway through the step: a body turning as it walks sees its chord
    // straight ahead.
    const Eigen::Vector3d local = yaw_rotation(-(previous_yaw + 0.5 * turn)) * step;
    out[1] = local.x() / frame_time;
    out[2] = local.z() / frame_time;
  } else {
    out[0] = out[1] = out[2] = 0;
  }
  out[3] = p.y();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const Eigen::Vector3d tilt_map =
      exp_map_closest_to(tilt, previous_full ? Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(previous_full + 4)) : zero);
  for (int a = 0; a < 3; ++a) out[4 + a] = tilt_map[a];
  for (std::size_t j = 0; j < skeleton_.joint_count(); ++j) {
    int k = joint_feature_offset_[j];
    if (k < 0) continue;
    const Joint& joint = skeleton_.joint(j);
    bool rotates = false;
    for (Channel c : joint.channels) rotates = rotates || is_rotation(c);
    if (rotates) {
      const Eigen::Vector3d r = exp_map_closest_to(local_rotation(skeleton_, j, frame),
                                                   previous_full ? Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(previous_full + k)) : zero);
      for (int a = 0; a < 3; ++a) out[k++] = r[a];
    }
    const double* values = frame + skeleton_.channel_offset(j);
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      if (!is_rotation(joint.channels[c])) out[k++] = values[c];
    }
  }
}

MotionRepresentation MotionRepresentation::fit(const Skeleton& skeleton, const std::vector<const Motion*>& clips,
                                               const RepresentationOptions& options) {
  if (clips.empty()) throw Error("motion representation: no clips to fit");
  for (const Motion* clip : clips) {
    if (std::size_t(clip->frames.cols()) != skeleton.channel_count()) {
      throw Error("motion representation: a clip has " + std::to_string(clip->frames.cols()) +
                  " channels, the skeleton has " + std::to_string(skeleton.channel_count()));
    }
    if (clip->frames.rows() == 0) throw Error("motion representation: a clip has zero frames");
  }
  auto channel_varies = [&](std::size_t channel) {
    for (const Motion* clip : clips) {
      const auto column = clip->frames.col(Eigen::Index(channel));
      if (column.maxCoeff() - column.minCoeff() > options.constant_tolerance) return true;
    }
    return clips.size() > 1 && [&] {
      for (const Motion* clip : clips) {
        if (std::abs(clip->frames(0, Eigen::Index(channel)) - clips[0]->frames(0, Eigen::Index(channel))) >
            options.constant_tolerance) return true;
      }
      return false;
    }();
  };

  MotionRepresentation r;
  r.skeleton_ = skeleton;
  if (options.root_joint >= 0) {
    if (std::size_t(options.root_joint) >= skeleton.joint_count()) throw Error("motion representation: root joint out of range");
    r.root_ = options.root_joint;
  } else {
    // Walk down single-child chains from joint 0 while nothing moves.
    std::size_t j = 0;
    while (true) {
      bool moves = false;
      for (std::size_t c = 0; c < skeleton.joint(j).channels.size(); ++c) moves = moves || channel_varies(skeleton.channel_offset(j) + c);
      if (moves) break;
      std::size_t children = 0, child = 0;
      for (std::size_t k = j + 1; k < skeleton.joint_count(); ++k) {
        if (skeleton.joint(k).parent == int(j)) { ++children; child = k; }
      }
      if (children != 1) break;
      j = child;
    }
    r.root_ = int(j);
  }
  if (!has_full_root_channels(skeleton.joint(std::size_t(r.root_)))) {
    throw Error("motion representation: root joint '" + skeleton.joint(std::size_t(r.root_)).name +
                "' needs three position and three rotation channels");
  }
  r.build_layout();

  // Range of every full dimension over all clips: encode with every dimension kept.
  const std::size_t d = r.full_dimension();
  r.kept_.resize(d);
  for (std::size_t k = 0; k < d; ++k) r.kept_[k] = k;
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(Eigen::Index(d), INFINITY);
  Eigen::VectorXd hi = Eigen::VectorXd::Constant(Eigen::Index(d), -INFINITY);
  for (const Motion* clip : clips) {
    const FeatureClip features = r.encode(*clip);
    lo = lo.cwiseMin(features.frames.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(features.frames.colwise().maxCoeff().transpose());
  }
  r.kept_.clear();
  r.constants_.assign(d, 0.0);
  for (std::size_t k = 0; k < d; ++k) {
    if (hi[Eigen::Index(k)] - lo[Eigen::Index(k)] > options.constant_tolerance) {
      r.kept_.push_back(k);
    } else {
      r.constants_[k] = 0.5 * (lo[Eigen::Index(k)] + hi[Eigen::Index(k)]);
    }
  }
  return r;
}

std::vector<std::string> MotionRepresentation::names() const {
  std::vector<std::string> names;
  for (std::size_t k : kept_) names.push_back(full_names_[k]);
  return names;
}

FeatureClip MotionRepresentation::encode(const Motion& motion) const {
  if (std::size_t(motion.frames.cols()) != skeleton_.channel_count()) {
    throw Error("motion representation: the clip has " + std::to_string(motion.frames.cols()) +
                " channels, the representation's skeleton has " + std::to_string(skeleton_.channel_count()));
  }
  const Eigen::Index frames = motion.frames.rows();
  if (frames == 0) throw Error("motion representation: zero frames");
  FeatureClip clip;
  clip.frames.resize(frames, Eigen::Index(kept_.size()));
  const std::size_t d = full_dimension();
  std::vector<double> full(d), previous(d);
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double* frame = motion.frames.row(f).data();
    full_features(frame, f > 0 ? motion.frames.row(f - 1).data() : nullptr, f > 0 ? previous.data() : nullptr,
                  motion.frame_time, full.data());
    for (std::size_t k = 0; k < kept_.size(); ++k) clip.frames(f, Eigen::Index(k)) = full[kept_[k]];
    previous.swap(full);
  }
  // Frame 0's velocities repeat frame 1's (the kept ones among the first three dimensions).
  if (frames > 1) {
    for (std::size_t k = 0; k < kept_.size() && kept_[k] < 3; ++k) clip.frames(0, Eigen::Index(k)) = clip.frames(1, Eigen::Index(k));
  }
  const std::size_t root = std::size_t(root_);
  const double* first = motion.frames.row(0).data();
  clip.start.yaw = heading_of(local_rotation(skeleton_, root, first));
  const Eigen::Vector3d p = local_translation(skeleton_, root, first);
  clip.start.x = p.x();
  clip.start.z = p.z();
  return clip;
}

Motion MotionRepresentation::decode(const FeatureClip& clip, double frame_time) const {
  if (std::size_t(clip.frames.cols()) != kept_.size()) {
    throw Error("motion representation: feature frames have " + std::to_string(clip.frames.cols()) +
                " dimensions, expected " + std::to_string(kept_.size()));
  }
  Motion motion;
  motion.skeleton = skeleton_;
  motion.frame_time = frame_time;
  motion.frames.resize(clip.frames.rows(), Eigen::Index(skeleton_.channel_count()));
  PoseDecoder decoder(*this, frame_time);
  decoder.reset(clip.start);
  for (Eigen::Index f = 0; f < clip.frames.rows(); ++f) decoder.decode(clip.frames.row(f).data(), motion.frames.row(f).data());
  return motion;
}

PoseDecoder::PoseDecoder(const MotionRepresentation& representation, double frame_time)
    : representation_(representation),
      frame_time_(frame_time),
      full_(representation.full_dimension()),
      previous_channels_(representation.skeleton().channel_count(), 0.0) {
  if (!(frame_time > 0)) throw Error("pose decoder: frame time must be positive");
}

void PoseDecoder::reset(const RootState& start) {
  state_ = start;
  first_ = true;
  std::fill(previous_channels_.begin(), previous_channels_.end(), 0.0);
}

void PoseDecoder::set_floor_keeping(double radius, double ramp, double max_turn) {
  if (!(radius >= 0) || !(ramp > 0) || !(max_turn > 0)) throw Error("pose decoder: floor keeping needs radius >= 0, ramp > 0 and max_turn > 0");
  floor_radius_ = radius;
  floor_ramp_ = ramp;
  floor_max_turn_ = max_turn;
}

void PoseDecoder::decode(const double* features, double* channels) {
  const MotionRepresentation& r = representation_;
  const Skeleton& skeleton = r.skeleton();
  const std::vector<std::size_t>& kept = r.kept();
  std::copy(r.constants().begin(), r.constants().end(), full_.begin());
  for (std::size_t k = 0; k < kept.size(); ++k) full_[kept[k]] = features[k];

  if (!first_) {
    double turn = full_[0] * frame_time_;
    const Eigen::Vector3d velocity(full_[1], 0, full_[2]);
    auto step_for = [&](double t) { return Eigen::Vector3d(yaw_rotation(state_.yaw + 0.5 * t) * velocity * frame_time_); };
    const double distance = std::hypot(state_.x, state_.z);
    if (floor_radius_ > 0 && distance > floor_radius_) {
      const Eigen::Vector3d outward(state_.x / distance, 0, state_.z / distance);
      if (step_for(turn).dot(outward) > 0) {
        // Whichever way of turning takes the step less outward, as fast as the overshoot asks.
        const double rate = floor_max_turn_ * std::min(1.0, (distance - floor_radius_) / floor_ramp_) * frame_time_;
        turn += step_for(turn + rate).dot(outward) < step_for(turn - rate).dot(outward) ? rate : -rate;
      }
    }
    const Eigen::Vector3d step = step_for(turn);
    state_.yaw += turn;
    state_.x += step.x();
    state_.z += step.z();
  }
  first_ = false;

  // Start from the previous frame's channels so Euler angles stay continuous, then overwrite.
  std::copy(previous_channels_.begin(), previous_channels_.end(), channels);
  const std::size_t root = std::size_t(r.root_joint());
  const Eigen::Quaterniond tilt = exp_map_to_quaternion(Eigen::Vector3d(full_[4], full_[5], full_[6]));
  set_local_rotation(skeleton, root, yaw_rotation(state_.yaw) * tilt, channels);
  set_local_translation(skeleton, root, Eigen::Vector3d(state_.x, full_[3], state_.z), channels);
  for (std::size_t j = 0; j < skeleton.joint_count(); ++j) {
    const Joint& joint = skeleton.joint(j);
    if (int(j) == r.root_joint() || joint.channels.empty()) continue;
    // Walk the joint's slice of the full layout in the order build_layout() wrote it.
    std::size_t k = std::size_t(r.joint_offset(j));
    bool rotates = false;
    for (Channel c : joint.channels) rotates = rotates || is_rotation(c);
    if (rotates) {
      set_local_rotation(skeleton, j, exp_map_to_quaternion(Eigen::Vector3d(full_[k], full_[k + 1], full_[k + 2])), channels);
      k += 3;
    }
    double* values = channels + skeleton.channel_offset(j);
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      if (!is_rotation(joint.channels[c])) values[c] = full_[k++];
    }
  }
  std::copy(channels, channels + previous_channels_.size(), previous_channels_.begin());
}

void to_json(nlohmann::json& json, const MotionRepresentation& r) {
  json = {{"skeleton", r.skeleton_},
          {"root_joint", r.root_},
          {"names", r.names()},
          {"kept", r.kept_},
          {"constants", r.constants_}};
}

void from_json(const nlohmann::json& json, MotionRepresentation& r) {
  try {
    r.skeleton_ = json.at("skeleton").get<Skeleton>();
    r.root_ = json.at("root_joint").get<int>();
    if (r.root_ < 0 || std::size_t(r.root_) >= r.skeleton_.joint_count()) throw Error("root_joint out of range");
    r.build_layout();
    r.kept_ = json.at("kept").get<std::vector<std::size_t>>();
    r.constants_ = json.at("constants").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& error) {
    throw Error(std::string("motion representation JSON: ") + error.what());
  } catch (const Error& error) {
    throw Error(std::string("motion representation JSON: ") + error.what());
  }
  if (r.constants_.size() != r.full_dimension()) {
    throw Error("motion representation JSON: 'constants' has " + std::to_string(r.constants_.size()) +
                " values, the skeleton's layout has " + std::to_string(r.full_dimension()));
  }
  for (std::size_t k : r.kept_) {
    if (k >= r.full_dimension()) throw Error("motion representation JSON: 'kept' index " + std::to_string(k) + " out of range");
  }
}

}  // namespace groovenet::motion
