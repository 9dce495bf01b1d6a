#include "motion/skeleton.hpp"

#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace groovenet::motion {
namespace {
const char* const kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                     "Xrotation", "Yrotation", "Zrotation"};
}

Channel parse_channel(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kChannelNames[i]) return static_cast<Channel>(i);
  }
  throw Error("unknown channel name '" + name + "' (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
}

const char* channel_name(Channel channel) { return kChannelNames[static_cast<int>(channel)]; }

Skeleton::Skeleton(std::vector<Joint> joints) : joints_(std::move(joints)) {
  if (joints_.empty()) throw Error("skeleton: no joints");
  channel_offsets_.reserve(joints_.size());
  rotation_orders_.reserve(joints_.size());
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& joint = joints_[i];
    const std::string where = "skeleton: joint " + std::to_string(i) + " '" + joint.name + "'";
    if (joint.name.empty()) throw Error("skeleton: joint " + std::to_string(i) + " has no name");
    if (i == 0 ? joint.parent != -1 : (joint.parent < 0 || joint.parent >= int(i))) {
      throw Error(where + ": parent " + std::to_string(joint.parent) + " is not an earlier joint");
    }
    if (!joint.offset.allFinite()) throw Error(where + ": offset is not finite");
    if (joint.end_site && !joint.channels.empty()) throw Error(where + ": an end site has no channels");
    bool seen[6] = {false, false, false, false, false, false};
    EulerOrder order{};
    int rotations = 0;
    bool axis_used[3] = {false, false, false};
    for (Channel c : joint.channels) {
      if (seen[int(c)]) throw Error(where + ": channel " + channel_name(c) + " repeated");
      seen[int(c)] = true;
      if (is_rotation(c)) {
        order[rotations++] = static_cast<Axis>(channel_axis(c));
        axis_used[channel_axis(c)] = true;
      }
    }
    for (int a = 0; a < 3; ++a) {
      if (!axis_used[a]) order[rotations++] = static_cast<Axis>(a);
    }
    channel_offsets_.push_back(channel_count_);
    rotation_orders_.push_back(order);
    channel_count_ += joint.channels.size();
    for (std::size_t k = 0; k < i; ++k) {
      if (joints_[k].name == joint.name) throw Error(where + ": name used twice");
    }
  }
}

int Skeleton::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return int(i);
  }
  return -1;
}

void to_json(nlohmann::json& json, const Skeleton& skeleton) {
  json = nlohmann::json::object();
  nlohmann::json joints = nlohmann::json::array();
  for (const Joint& joint : skeleton.joints()) {
    nlohmann::json channels = nlohmann::json::array();
    for (Channel c : joint.channels) channels.push_back(channel_name(c));
    joints.push_back({{"name", joint.name},
                      {"parent", joint.parent},
                      {"offset", {joint.offset.x(), joint.offset.y(), joint.offset.z()}},
                      {"channels", channels},
                      {"end_site", joint.end_site}});
  }
  json["joints"] = std::move(joints);
}

void from_json(const nlohmann::json& json, Skeleton& skeleton) {
  if (!json.is_object() || !json.contains("joints") || !json["joints"].is_array()) {
    throw Error("skeleton JSON: expected an object with a 'joints' array");
  }
  std::vector<Joint> joints;
  const auto& list = json["joints"];
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto& item = list[i];
    const std::string where = "skeleton JSON: joints[" + std::to_string(i) + "]";
    try {
      Joint joint;
      joint.name = item.at("name").get<std::string>();
      joint.parent = item.at("parent").get<int>();
      const auto& offset = item.at("offset");
      if (!offset.is_array() || offset.size() != 3) throw Error(where + ".offset: expected 3 numbers");
      for (int a = 0; a < 3; ++a) joint.offset[a] = offset[a].get<double>();
      for (const auto& c : item.at("channels")) joint.channels.push_back(parse_channel(c.get<std::string>()));
      joint.end_site = item.value("end_site", false);
      joints.push_back(std::move(joint));
    } catch (const nlohmann::json::exception& error) {
      throw Error(where + ": " + error.what());
    } catch (const Error& error) {
      throw Error(where + ": " + error.what());
    }
  }
  skeleton = Skeleton(std::move(joints));
}

}  // namespace groovenet::motion
