#pragma once
// A joint hierarchy as a BVH file describes it, and a clip of motion on it.
//
// Joints are stored parents first (a joint's parent index is smaller than its own). A BVH
// "End Site" is a joint of its own with end_site = true and no channels, so forward kinematics
// gives its position like any other joint's.
//
// Position channels of a joint *replace* the matching component of its offset (the BVH
// convention that Blender, MotionBuilder and the Bandai files follow: their values equal the
// offset on joints that do not move).
//
// to_json/from_json (nlohmann) store the skeleton in a model file; the JSON also gives the web
// page what it needs to draw an avatar: joint names, parent indices, offsets.
#include "motion/rotation.hpp"

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace groovenet::motion {

enum class Channel { x_position, y_position, z_position, x_rotation, y_rotation, z_rotation };

// "Xposition" ... "Zrotation"; throws groovenet::Error on any other name.
Channel parse_channel(const std::string& name);
const char* channel_name(Channel channel);
inline bool is_rotation(Channel c) { return c >= Channel::x_rotation; }
inline int channel_axis(Channel c) { return static_cast<int>(c) % 3; }

struct Joint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<Channel> channels;
  bool end_site = false;
};

class Skeleton {
 public:
  Skeleton() = default;
  explicit Skeleton(std::vector<Joint> joints);  // validates names, parents and channels

  const std::vector<Joint>& joints() const { return joints_; }
  std::size_t joint_count() const { return joints_.size(); }
  const Joint& joint(std::size_t index) const { return joints_[index]; }
  // Index of the joint's first channel in a frame of channel values.
  std::size_t channel_offset(std::size_t joint) const { return channel_offsets_[joint]; }
  std::size_t channel_count() const { return channel_count_; }
  // Rotation order of a joint's rotation channels, completed with the missing axes (in XYZ
  // order) when it has fewer than three.
  const EulerOrder& rotation_order(std::size_t joint) const { return rotation_orders_[joint]; }
  // -1 when there is no joint of that name.
  int find(const std::string& name) const;

 private:
  std::vector<Joint> joints_;
  std::vector<std::size_t> channel_offsets_;
  std::vector<EulerOrder> rotation_orders_;
  std::size_t channel_count_ = 0;
};

// Frames of channel values, one row per frame, columns in Skeleton channel order. Rotations
// in degrees (as in BVH files), positions in the file's unit.
using ChannelFrames = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Motion {
  Skeleton skeleton;
  double frame_time = 1.0 / 60.0;  // seconds
  ChannelFrames frames;
};

void to_json(nlohmann::json& json, const Skeleton& skeleton);
void from_json(const nlohmann::json& json, Skeleton& skeleton);

}  // namespace groovenet::motion
