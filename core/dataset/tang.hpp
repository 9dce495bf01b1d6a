#pragma once
// Importer for the "Dance with Melody" data (Tang, Jia & Mao, ACM MM 2018): 23 joint positions
// per frame at 25 fps, no rotations. A rotational skeleton is fitted to them:
//
//  * one fixed skeleton for the whole dataset, bone lengths and rigid offsets from medians over
//    all takes (TangFitter::build), or the same skeleton with one take's proportions
//    (with_proportions_of);
//  * per frame, every joint's frame from its bone direction (swing) and a neighbouring line for
//    the twist: the hip line, the shoulder line, the two foot points, the hand-direction point,
//    the two head points;
//  * a constant per-joint correction makes the dataset's mean pose the rest pose, so that local
//    rotations stay small (exp maps far from pi) and the BVH opens as a standing figure;
//  * a few Gauss-Newton steps per frame then move every rotation and the root position to the
//    least-squares fit of all 23 points (fixed bone lengths cannot follow the data's length
//    noise exactly; this spreads the residual instead of piling it up at the chain ends).
//
// Which side is the dancer's right is not documented; the side of points 3-11 and 22 is named
// "Right" because the toe points (11, 20) and the knees lie ahead of the body on that reading.
// The core parses JSON text handed in; the CLI reads the files.
#include "motion/skeleton.hpp"

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace groovenet::dataset {

constexpr int kTangPoints = 23;
constexpr double kTangFps = 25.0;

struct TangTake {
  std::string name;
  int start_position = 0;  // song frame (25 fps) of motion frame 0
  int end_position = 0;
  // frame_count x 69: global positions in cm (center + skeleton point), Y up.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> points;

  Eigen::Index frame_count() const { return points.rows(); }
  Eigen::Vector3d point(Eigen::Index frame, int k) const {
    return Eigen::Vector3d(points(frame, 3 * k), points(frame, 3 * k + 1), points(frame, 3 * k + 2));
  }
  // The audio span of the motion: (S + i) / 25 s for frame i.
  double audio_start_seconds() const { return start_position / kTangFps; }
  double audio_end_seconds() const { return (start_position + double(frame_count())) / kTangFps; }
};

// `name` prefixes error messages ("DANCE_C_2/skeletons.json: skeletons[3][4] ...").
TangTake parse_tang_take(std::string_view skeletons_json, std::string_view config_json, const std::string& name);

struct FitError {
  double mean_cm = 0;      // over all points of all frames
  double worst_cm = 0;     // worst point of the worst frame
  Eigen::Index worst_frame = 0;
  int worst_point = 0;
  std::vector<double> point_mean_cm;  // per point, over all frames
  // Frames whose worst point is further than 8 cm from the data.
  Eigen::Index frames_over_8cm = 0;
  // The data's own largest deviation of a bone length from the skeleton's, over all frames and
  // bones between two data points. A rigid skeleton cannot get its worst point closer than
  // about half of this: the take has frames where a bone stretches by 20 cm.
  double largest_bone_stretch_cm = 0;
};

class TangFitter {
 public:
  // Medians over every `stride`-th frame of all takes.
  static TangFitter build(const std::vector<const TangTake*>& takes, int stride = 4);

  // The same topology, channels and rest orientation with the bone lengths and offsets of one
  // take's dancer. The data holds (at least) three bodies whose thighs differ by 9 cm, which no
  // single skeleton fits to 2 cm; rotations fitted this way mean the same on every take.
  TangFitter with_proportions_of(const TangTake& take) const;

  const motion::Skeleton& skeleton() const { return skeleton_; }
  // Skeleton joint that sits on each of the 23 points.
  const std::vector<int>& point_joints() const { return point_joint_; }

  // Rotations (and root positions) for every frame, at 25 fps. gauss_newton_steps = 0 gives the
  // direct swing/twist fit alone.
  motion::Motion fit(const TangTake& take, int gauss_newton_steps = 3) const;
  FitError error(const TangTake& take, const motion::Motion& motion) const;

 private:
  motion::Skeleton skeleton_;
  std::vector<int> point_joint_;
  std::vector<Eigen::Quaterniond> correction_;  // K_j per joint
  int stride_ = 4;
};

}  // namespace groovenet::dataset
