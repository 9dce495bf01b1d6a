#pragma once
// The paper's motion representation (Alemi, Francoise & Pasquier 2017, after Taylor's CRBM
// preprocessing) and its inverse.
//
// Per frame, in the full layout before constant dimensions are dropped:
//   root.yaw_velocity          rotation speed about the vertical axis (Y), radians per second
//   root.floor_velocity.{x,z}  floor-plane velocity in the body's heading frame (the heading
//                              halfway through the step), units per second
//   root.height                the root's Y coordinate
//   root.tilt.{x,y,z}          the root's rotation with its heading removed, as an exp map
//   <joint>.rot.{x,y,z}        every other joint's local rotation as an exp map
//   <joint>.pos.{x,y,z}        position channels of non-root joints, as they are
// Exp maps use Grassia's reparameterisation along the clip (each frame's map is the member of
// its family nearest the previous frame's), so sequences stay continuous through pi.
//
// The heading is the twist of the root's local rotation about its parent's Y axis
// (q = yaw(Y) * tilt, tilt about a horizontal axis). Velocities of frame 0 repeat those of
// frame 1; the inverse instead starts from an explicit RootState and integrates frames 1..T-1.
//
// The "root" is the topmost joint that moves: joints above it (Bandai's joint_Root) must be
// constant and their channels are restored from the stored constants.
#include "motion/skeleton.hpp"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace groovenet::motion {

using FeatureFrames = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Where the integration of root velocities starts.
struct RootState {
  double yaw = 0;      // radians about Y
  double x = 0, z = 0; // floor position
};

struct FeatureClip {
  FeatureFrames frames;  // frame_count x dimension()
  RootState start;       // the root's heading and floor position in frame 0
};

struct RepresentationOptions {
  int root_joint = -1;              // -1: the topmost joint whose channels vary
  double constant_tolerance = 1e-6; // a dimension whose range over the data is below this is dropped
};

class MotionRepresentation {
 public:
  MotionRepresentation() = default;

  // Chooses the root and the constant dimensions from the clips (all on `skeleton`).
  static MotionRepresentation fit(const Skeleton& skeleton, const std::vector<const Motion*>& clips,
                                  const RepresentationOptions& options = {});

  const Skeleton& skeleton() const { return skeleton_; }
  int root_joint() const { return root_; }
  std::size_t dimension() const { return kept_.size(); }
  std::size_t full_dimension() const { return full_names_.size(); }
  // Names of the kept dimensions, e.g. "root.yaw_velocity", "Spine.rot.x".
  std::vector<std::string> names() const;
  const std::vector<std::size_t>& kept() const { return kept_; }

  FeatureClip encode(const Motion& motion) const;
  Motion decode(const FeatureClip& clip, double frame_time) const;

  // Full-layout features of one frame (used by encode and by the decoder); `previous_full`
  // holds the previous frame's full features (exp-map continuity); null pointers for frame 0.
  void full_features(const double* frame, const double* previous_frame, const double* previous_full,
                     double frame_time, double* full_out) const;
  const std::vector<double>& constants() const { return constants_; }
  // First full-layout index of a joint's features; -1 for the root and joints without channels.
  int joint_offset(std::size_t joint) const { return joint_feature_offset_[joint]; }

  friend void to_json(nlohmann::json& json, const MotionRepresentation& representation);
  friend void from_json(const nlohmann::json& json, MotionRepresentation& representation);

 private:
  void build_layout();

  Skeleton skeleton_;
  int root_ = 0;
  std::vector<std::string> full_names_;
  std::vector<int> joint_feature_offset_;  // per joint: first full-layout index, -1 for none
  std::vector<std::size_t> kept_;
  std::vector<double> constants_;  // full layout; used for the dropped dimensions
};

// Streaming inverse for a generator: one feature frame in, one frame of channel values out.
// Allocates only in the constructor.
class PoseDecoder {
 public:
  PoseDecoder(const MotionRepresentation& representation, double frame_time);
  void reset(const RootState& start);
  // `features` has representation.dimension() values; `channels` receives channel_count().
  void decode(const double* features, double* channels);

  // Floor keeping. The representation is position-free by design (velocities in the heading
  // frame), so nothing in a model knows where on the floor it is, and a generated dance wanders
  // like a random walk: metres per minute, while the captured dancers stayed within about 3 m of
  // the centre. Beyond `radius` from the origin (skeleton units), a root that travels outwards
  // turns its heading towards the centre, at up to max_turn radians per second, reached
  // `ramp` units past the radius: a dancer turning at the edge of the floor. Turning about the
  // root moves the feet far less than pulling the root back would. 0 (the default) is off.
  void set_floor_keeping(double radius, double ramp, double max_turn = 1.0);
  const RootState& root() const { return state_; }
  // Turns the root's heading by `turn` and puts it at (x, z) on the floor, from the next frame on
  // (the foot-contact clean-up moves the shown body; the decoder integrates on from there).
  void place_root(double turn, double x, double z) {
    state_.yaw += turn;
    state_.x = x;
    state_.z = z;
  }

 private:
  const MotionRepresentation& representation_;
  double frame_time_;
  RootState state_;
  bool first_ = true;
  double floor_radius_ = 0, floor_ramp_ = 1, floor_max_turn_ = 1;
  std::vector<double> full_;
  std::vector<double> previous_channels_;
};

void to_json(nlohmann::json& json, const MotionRepresentation& representation);
void from_json(const nlohmann::json& json, MotionRepresentation& representation);

}  // namespace groovenet::motion
