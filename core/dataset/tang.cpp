#include "dataset/tang.hpp"

#include "motion/kinematics.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace groovenet::dataset {
namespace {
using motion::Channel;
using motion::Joint;

// Locators: the 23 points, then three midpoints the dataset's own drawing uses.
constexpr int kSpineMid = 23;  // shoulders 3 and 12
constexpr int kHeadMid = 24;   // head points 0 and 1
constexpr int kHipMid = 25;    // hips 7 and 16
constexpr int kParentX = -2;   // twist reference: the parent frame's x axis

enum class Kind { root, rotating, point };

struct JointSpec {
  const char* name;
  const char* parent;
  int locator;             // where the joint sits
  Kind kind;
  int primary_to = -1;     // bone direction: locator(primary_to) - locator
  int secondary_a = -1;    // twist reference: locator(a) - locator(b), or the parent's x axis
  int secondary_b = -1;
};

// Side "Right" = points 3-11 and 22 (see tang.hpp).
const JointSpec kSpecs[] = {
    {"Hips", nullptr, 2, Kind::root, kHipMid, 7, 16},  // up from the hip midpoint; twist from the hip line
    {"Spine", "Hips", 2, Kind::rotating, kSpineMid, 3, 12},  // shoulder line
    {"Neck", "Spine", kSpineMid, Kind::rotating, kHeadMid, 0, 1},
    {"HeadA", "Neck", 0, Kind::point},
    {"HeadB", "Neck", 1, Kind::point},
    {"RightArm", "Spine", 3, Kind::rotating, 4, 3, 12},
    {"RightForeArm", "RightArm", 4, Kind::rotating, 5, kParentX},
    {"RightHand", "RightForeArm", 5, Kind::rotating, 6, 22, 6},  // hand-direction point
    {"RightHandEnd", "RightHand", 6, Kind::point},
    {"RightHandDirection", "RightHand", 22, Kind::point},
    {"LeftArm", "Spine", 12, Kind::rotating, 13, 3, 12},
    {"LeftForeArm", "LeftArm", 13, Kind::rotating, 14, kParentX},
    {"LeftHand", "LeftForeArm", 14, Kind::rotating, 15, 21, 15},
    {"LeftHandEnd", "LeftHand", 15, Kind::point},
    {"LeftHandDirection", "LeftHand", 21, Kind::point},
    {"RightUpLeg", "Hips", 7, Kind::rotating, 8, 7, 16},  // hip line
    {"RightLeg", "RightUpLeg", 8, Kind::rotating, 9, kParentX},
    {"RightFoot", "RightLeg", 9, Kind::rotating, 11, 10, 9},  // the two foot points
    {"RightToe", "RightFoot", 11, Kind::point},
    {"RightFootSide", "RightFoot", 10, Kind::point},
    {"LeftUpLeg", "Hips", 16, Kind::rotating, 17, 7, 16},
    {"LeftLeg", "LeftUpLeg", 17, Kind::rotating, 18, kParentX},
    {"LeftFoot", "LeftLeg", 18, Kind::rotating, 20, 19, 18},
    {"LeftToe", "LeftFoot", 20, Kind::point},
    {"LeftFootSide", "LeftFoot", 19, Kind::point},
};
constexpr int kJoints = int(sizeof kSpecs / sizeof kSpecs[0]);

int parent_index(int j) {
  if (!kSpecs[j].parent) return -1;
  for (int k = 0; k < j; ++k) {
    if (std::string_view(kSpecs[k].name) == kSpecs[j].parent) return k;
  }
  return -1;
}

struct Locators {
  Eigen::Vector3d at[26];
};

Locators locators(const TangTake& take, Eigen::Index f) {
  Locators l;
  for (int k = 0; k < kTangPoints; ++k) l.at[k] = take.point(f, k);
  l.at[kSpineMid] = 0.5 * (l.at[3] + l.at[12]);
  l.at[kHeadMid] = 0.5 * (l.at[0] + l.at[1]);
  l.at[kHipMid] = 0.5 * (l.at[7] + l.at[16]);
  return l;
}

// Orthonormal frame, columns (x, y, z): y along `primary` exactly, x in the plane of `secondary`.
Eigen::Matrix3d frame_from(const Eigen::Vector3d& primary, const Eigen::Vector3d& secondary,
                           const Eigen::Vector3d& fallback) {
  Eigen::Matrix3d F;
  const Eigen::Vector3d y = primary.normalized();
  Eigen::Vector3d x = secondary - secondary.dot(y) * y;
  if (x.norm() < 1e-6 * std::max(1.0, secondary.norm())) x = fallback - fallback.dot(y) * y;
  if (x.norm() < 1e-9) x = y.unitOrthogonal();
  x.normalize();
  F.col(0) = x;
  F.col(1) = y;
  F.col(2) = x.cross(y);
  return F;
}

// The "direct" frame F_j of every rotating joint (and the root) in one frame of data.
void direct_frames(const Locators& l, Eigen::Matrix3d* F) {
  for (int j = 0; j < kJoints; ++j) {
    const JointSpec& s = kSpecs[j];
    if (s.kind == Kind::point) continue;
    const int p = parent_index(j);
    const Eigen::Vector3d parent_x = p >= 0 ? Eigen::Vector3d(F[p].col(0)) : Eigen::Vector3d::UnitX();
    Eigen::Vector3d primary = l.at[s.primary_to] - l.at[s.locator];
    // The pelvis's y axis points up, from the hip midpoint to the pelvis point, so the root's
    // rest frame (K = identity) is upright and its tilt stays far from pi.
    if (s.kind == Kind::root) primary = -primary;
    const Eigen::Vector3d secondary = s.secondary_a == kParentX ? parent_x : Eigen::Vector3d(l.at[s.secondary_a] - l.at[s.secondary_b]);
    F[j] = frame_from(primary, secondary, parent_x);
  }
}

const char* const kRootChannels[] = {"Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation"};
const char* const kJointChannels[] = {"Zrotation", "Xrotation", "Yrotation"};

}  // namespace

TangTake parse_tang_take(std::string_view skeletons_json, std::string_view config_json, const std::string& name) {
  TangTake take;
  take.name = name;
  const std::string config_source = name + "/config.json";
  const std::string skeletons_source = name + "/skeletons.json";
  nlohmann::json config, data;
  try {
    config = nlohmann::json::parse(config_json);
  } catch (const nlohmann::json::exception& error) {  // parse_error, and out_of_range for 1e999
    throw Error(config_source + ": " + error.what());
  }
  for (const char* field : {"start_position", "end_position"}) {
    if (!config.is_object() || !config.contains(field) || !config[field].is_number_integer()) {
      throw Error(config_source + ": field '" + field + "' is missing or not an integer");
    }
  }
  for (const char* field : {"start_position", "end_position"}) {
    const auto value = config[field].get<long long>();
    if (value < 0 || value > 100000000)
      throw Error(config_source + ": field '" + field + "' is " + std::to_string(value) + ", outside 0..100000000");
  }
  take.start_position = config["start_position"].get<int>();
  take.end_position = config["end_position"].get<int>();
  if (take.start_position < 0 || take.end_position <= take.start_position) {
    throw Error(config_source + ": start_position " + std::to_string(take.start_position) + " and end_position " +
                std::to_string(take.end_position) + " do not make a span");
  }
  try {
    data = nlohmann::json::parse(skeletons_json);
  } catch (const nlohmann::json::exception& error) {  // parse_error, and out_of_range for 1e999
    throw Error(skeletons_source + ": " + error.what());
  }
  if (!data.is_object()) throw Error(skeletons_source + ": expected a JSON object");
  for (const char* field : {"length", "skeletons", "center"}) {
    if (!data.contains(field)) throw Error(skeletons_source + ": field '" + field + "' is missing");
  }
  if (!data["length"].is_number_integer()) throw Error(skeletons_source + ": field 'length' is not an integer");
  const long long length = data["length"].get<long long>();
  const auto& skeletons = data["skeletons"];
  const auto& center = data["center"];
  if (!skeletons.is_array()) throw Error(skeletons_source + ": 'skeletons' is not an array");
  if (!center.is_array()) throw Error(skeletons_source + ": 'center' is not an array");
  if (length <= 0) throw Error(skeletons_source + ": 'length' is " + std::to_string(length) + ", the take has no frames");
  if (skeletons.size() != std::size_t(length) || center.size() != std::size_t(length)) {
    throw Error(skeletons_source + ": 'length' is " + std::to_string(length) + " but 'skeletons' has " +
                std::to_string(skeletons.size()) + " frames and 'center' " + std::to_string(center.size()));
  }
  if (length > take.end_position - take.start_position) {
    throw Error(skeletons_source + ": " + std::to_string(length) + " frames do not fit the span " +
                std::to_string(take.start_position) + ".." + std::to_string(take.end_position) + " of " + config_source);
  }
  auto read_vector = [&](const nlohmann::json& item, const std::string& field) {
    if (!item.is_array() || item.size() != 3) throw Error(skeletons_source + ": " + field + " is not 3 numbers");
    Eigen::Vector3d v;
    for (int a = 0; a < 3; ++a) {
      if (!item[std::size_t(a)].is_number()) throw Error(skeletons_source + ": " + field + "[" + std::to_string(a) + "] is not a number");
      v[a] = item[std::size_t(a)].get<double>();
      if (!std::isfinite(v[a])) throw Error(skeletons_source + ": " + field + "[" + std::to_string(a) + "] is not finite");
    }
    return v;
  };
  take.points.resize(Eigen::Index(length), 3 * kTangPoints);
  for (std::size_t f = 0; f < std::size_t(length); ++f) {
    const std::string frame = "[" + std::to_string(f) + "]";
    const Eigen::Vector3d c = read_vector(center[f], "center" + frame);
    const auto& points = skeletons[f];
    if (!points.is_array() || points.size() != std::size_t(kTangPoints)) {
      throw Error(skeletons_source + ": skeletons" + frame + " has " + std::to_string(points.is_array() ? points.size() : 0) +
                  " points, expected 23");
    }
    for (int k = 0; k < kTangPoints; ++k) {
      const std::string field = "skeletons" + frame + "[" + std::to_string(k) + "]";
      const Eigen::Vector3d p = c + read_vector(points[std::size_t(k)], field);
      if (!p.allFinite()) throw Error(skeletons_source + ": " + field + " plus center" + frame + " is not finite");
      for (int a = 0; a < 3; ++a) take.points(Eigen::Index(f), 3 * k + a) = p[a];
    }
  }
  return take;
}

namespace {
// Per joint: offset samples in the parent's direct frame over every `stride`-th frame, and the
// sign-aligned quaternion sum of the direct local rotations (the usual approximation of the mean
// of a tight cluster of rotations).
struct FrameStatistics {
  std::vector<std::vector<double>> samples[3];
  std::vector<std::vector<double>> lengths;
  std::vector<Eigen::Vector4d> rotation_sum;
};

FrameStatistics gather(const std::vector<const TangTake*>& takes, int stride) {
  FrameStatistics st;
  for (auto& s : st.samples) s.resize(kJoints);
  st.lengths.resize(kJoints);
  st.rotation_sum.assign(kJoints, Eigen::Vector4d::Zero());
  Eigen::Matrix3d F[kJoints];
  for (const TangTake* take : takes) {
    for (Eigen::Index f = 0; f < take->frame_count(); f += std::max(1, stride)) {
      const Locators l = locators(*take, f);
      direct_frames(l, F);
      for (int j = 1; j < kJoints; ++j) {
        const int p = parent_index(j);
        const Eigen::Vector3d v = F[p].transpose() * (l.at[kSpecs[j].locator] - l.at[kSpecs[p].locator]);
        for (int a = 0; a < 3; ++a) st.samples[a][j].push_back(v[a]);
        st.lengths[j].push_back(v.norm());
        if (kSpecs[j].kind == Kind::rotating) {
          Eigen::Vector4d c = Eigen::Quaterniond(F[p].transpose() * F[j]).coeffs();
          if (c.dot(st.rotation_sum[j]) < 0) c = -c;
          st.rotation_sum[j] += c;
        }
      }
    }
  }
  return st;
}

motion::Skeleton make_skeleton(FrameStatistics& st, const std::vector<Eigen::Quaterniond>& correction) {
  std::vector<Joint> joints(kJoints);
  for (int j = 0; j < kJoints; ++j) {
    const JointSpec& s = kSpecs[j];
    Joint& joint = joints[j];
    joint.name = s.name;
    joint.parent = parent_index(j);
    if (s.kind == Kind::root) {
      for (const char* c : kRootChannels) joint.channels.push_back(motion::parse_channel(c));
    } else if (s.kind == Kind::rotating) {
      for (const char* c : kJointChannels) joint.channels.push_back(motion::parse_channel(c));
    }
    if (j == 0) continue;
    const int p = joint.parent;
    Eigen::Vector3d offset;
    if (kSpecs[p].primary_to == s.locator) {
      offset = Eigen::Vector3d(0, upper_median(st.lengths[j], 0.0), 0);  // along the bone, the median length
    } else {
      for (int a = 0; a < 3; ++a) offset[a] = upper_median(st.samples[a][j], 0.0);
    }
    joint.offset = correction[p].conjugate() * offset;  // into the corrected frame G_p = F_p K_p
  }
  return motion::Skeleton(std::move(joints));
}
}  // namespace

TangFitter TangFitter::build(const std::vector<const TangTake*>& takes, int stride) {
  if (takes.empty()) throw Error("Tang importer: no takes to build the skeleton from");
  FrameStatistics st = gather(takes, stride);
  TangFitter fitter;
  fitter.stride_ = std::max(1, stride);
  fitter.correction_.assign(kJoints, Eigen::Quaterniond::Identity());
  // K_j = M_j^-1 K_parent makes the mean local rotation the identity (rest pose = mean pose).
  for (int j = 1; j < kJoints; ++j) {
    const int p = parent_index(j);
    if (kSpecs[j].kind == Kind::rotating) {
      Eigen::Quaterniond mean;
      mean.coeffs() = st.rotation_sum[j];
      mean.normalize();
      fitter.correction_[j] = mean.conjugate() * fitter.correction_[p];
    } else {
      fitter.correction_[j] = fitter.correction_[p];
    }
  }
  fitter.skeleton_ = make_skeleton(st, fitter.correction_);
  fitter.point_joint_.assign(kTangPoints, -1);
  for (int j = 0; j < kJoints; ++j) {
    const int loc = kSpecs[j].locator;
    // The first joint on a point stands for it (Hips, not Spine, for the pelvis point 2).
    if (loc < kTangPoints && fitter.point_joint_[loc] < 0) fitter.point_joint_[loc] = j;
  }
  return fitter;
}

TangFitter TangFitter::with_proportions_of(const TangTake& take) const {
  TangFitter fitter = *this;
  FrameStatistics st = gather({&take}, stride_);
  fitter.skeleton_ = make_skeleton(st, correction_);
  return fitter;
}

motion::Motion TangFitter::fit(const TangTake& take, int gauss_newton_steps) const {
  const motion::Skeleton& skeleton = skeleton_;
  motion::Motion out;
  out.skeleton = skeleton;
  out.frame_time = 1.0 / kTangFps;
  out.frames.setZero(take.frame_count(), Eigen::Index(skeleton.channel_count()));

  // Rotating joints carry 3 unknowns each, the root 3 more for its position.
  std::vector<int> unknown_of(kJoints, -1);
  int unknowns = 3;
  for (int j = 0; j < kJoints; ++j) {
    if (kSpecs[j].kind != Kind::point) {
      unknown_of[j] = unknowns;
      unknowns += 3;
    }
  }
  Eigen::Matrix3d F[kJoints];
  Eigen::Quaterniond local[kJoints], global[kJoints];
  Eigen::Vector3d position[kJoints];
  Eigen::MatrixXd J(3 * kTangPoints, unknowns);
  Eigen::VectorXd residual(3 * kTangPoints), weight(3 * kTangPoints), step(unknowns);
  Eigen::MatrixXd weighted_j(3 * kTangPoints, unknowns);
  Eigen::MatrixXd normal(unknowns, unknowns);
  Eigen::LDLT<Eigen::MatrixXd> solver(unknowns);
  // Levenberg damping in cm^2: steers redundant twists (that no point sees) to stay put.
  constexpr double kDamping = 1.0;
  // Scale of the robust weights below (cm). Measured on C_4, R_7, W_1: 1 cm (nearly the sum of
  // distances) gives the lowest mean but 2-3x more frames over 8 cm than plain least squares;
  // plain least squares leaves C_4's mean at 2.000 cm; 4 cm sits between (mean 1.98 cm).
  constexpr double kRobustScale = 4.0;

  for (Eigen::Index f = 0; f < take.frame_count(); ++f) {
    const Locators l = locators(take, f);
    direct_frames(l, F);
    Eigen::Vector3d root = l.at[kSpecs[0].locator];
    for (int j = 0; j < kJoints; ++j) {
      if (kSpecs[j].kind == Kind::point) {
        local[j] = Eigen::Quaterniond::Identity();
        continue;
      }
      const Eigen::Quaterniond G = Eigen::Quaterniond(F[j]) * correction_[j];
      const int p = parent_index(j);
      local[j] = p < 0 ? G : (Eigen::Quaterniond(F[p]) * correction_[p]).conjugate() * G;
      local[j].normalize();
    }
    auto pose = [&] {
      for (int j = 0; j < kJoints; ++j) {
        const int p = parent_index(j);
        if (p < 0) {
          global[j] = local[j];
          position[j] = root;
        } else {
          global[j] = global[p] * local[j];
          position[j] = position[p] + global[p] * skeleton.joint(std::size_t(j)).offset;
        }
      }
    };
    for (int iteration = 0; iteration < gauss_newton_steps; ++iteration) {
      pose();
      J.setZero();
      for (int k = 0; k < kTangPoints; ++k) {
        const int joint = point_joint_[k];
        const Eigen::Vector3d y = position[joint];
        residual.segment<3>(3 * k) = y - l.at[k];
        J.block<3, 3>(3 * k, 0).setIdentity();
        // Every rotating ancestor (the joint itself included when it rotates, though a rotation
        // about its own position does not move it) rotates y about its own position.
        for (int a = joint; a >= 0; a = parent_index(a)) {
          if (unknown_of[a] < 0) continue;
          const Eigen::Vector3d lever = y - position[a];
          Eigen::Matrix3d cross;
          cross << 0, -lever.z(), lever.y(), lever.z(), 0, -lever.x(), -lever.y(), lever.x(), 0;
          J.block<3, 3>(3 * k, unknown_of[a]) = -cross * global[a].toRotationMatrix();
        }
      }
      // Iteratively reweighted (pseudo-Huber): weights 1/sqrt(1 + d^2/s^2) move the steps from
      // least squares towards the sum of point distances (the reported mean error), so one
      // glitched point (the data has frames where a bone stretches by 20 cm) drags the rest less.
      for (int k = 0; k < kTangPoints; ++k) {
        const double w = 1.0 / std::sqrt(residual.segment<3>(3 * k).squaredNorm() / (kRobustScale * kRobustScale) + 1.0);
        weight.segment<3>(3 * k).setConstant(w);
      }
      weighted_j.noalias() = weight.asDiagonal() * J;
      normal.noalias() = J.transpose() * weighted_j;
      normal.diagonal().array() += kDamping * weight.mean();
      solver.compute(normal);
      step = solver.solve(-(weighted_j.transpose() * residual));
      root += step.segment<3>(0);
      for (int j = 0; j < kJoints; ++j) {
        if (unknown_of[j] < 0) continue;
        local[j] = (local[j] * motion::exp_map_to_quaternion(step.segment<3>(unknown_of[j]))).normalized();
      }
    }
    double* frame = out.frames.row(f).data();
    if (f > 0) out.frames.row(f) = out.frames.row(f - 1);  // Euler angles chosen near the last frame's
    motion::set_local_translation(skeleton, 0, root, frame);
    for (int j = 0; j < kJoints; ++j) {
      if (kSpecs[j].kind != Kind::point) motion::set_local_rotation(skeleton, std::size_t(j), local[j], frame);
    }
  }
  return out;
}

FitError TangFitter::error(const TangTake& take, const motion::Motion& motion) const {
  if (motion.frames.rows() != take.frame_count()) {
    throw Error(take.name + ": motion has " + std::to_string(motion.frames.rows()) + " frames, the take " +
                std::to_string(take.frame_count()));
  }
  FitError e;
  Eigen::Matrix3Xd pose(3, motion.skeleton.joint_count());
  double sum = 0;
  e.point_mean_cm.assign(kTangPoints, 0.0);
  for (Eigen::Index f = 0; f < take.frame_count(); ++f) {
    motion::forward_kinematics(motion.skeleton, motion.frames.row(f).data(), pose);
    double frame_worst = 0;
    for (int j = 1; j < kJoints; ++j) {
      const int p = parent_index(j);
      const int a = kSpecs[j].locator, b = kSpecs[p].locator;
      if (a >= kTangPoints || b >= kTangPoints || a == b) continue;
      const double skeleton_length = motion.skeleton.joint(std::size_t(j)).offset.norm();
      const double stretch = std::abs((take.point(f, a) - take.point(f, b)).norm() - skeleton_length);
      e.largest_bone_stretch_cm = std::max(e.largest_bone_stretch_cm, stretch);
    }
    for (int k = 0; k < kTangPoints; ++k) {
      const double d = (pose.col(point_joint_[k]) - take.point(f, k)).norm();
      sum += d;
      e.point_mean_cm[std::size_t(k)] += d / double(take.frame_count());
      frame_worst = std::max(frame_worst, d);
      if (d > e.worst_cm) {
        e.worst_cm = d;
        e.worst_frame = f;
        e.worst_point = k;
      }
    }
    if (frame_worst > 8.0) ++e.frames_over_8cm;
  }
  e.mean_cm = sum / double(take.frame_count() * kTangPoints);
  return e;
}

}  // namespace groovenet::dataset
