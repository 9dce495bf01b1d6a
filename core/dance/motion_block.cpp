#include "dance/motion_block.hpp"

#include "util/error.hpp"

namespace groovenet::dance {

nlohmann::json motion_block_to_json(const MotionBlock& block) {
  nlohmann::json history = nlohmann::json::array();
  for (Eigen::Index n = 0; n < block.seed_history.cols(); ++n) {
    std::vector<float> frame(block.seed_history.col(n).data(), block.seed_history.col(n).data() + block.seed_history.rows());
    history.push_back(frame);
  }
  return {{"representation", block.representation},
          {"seed_history", history},
          {"units_per_metre", block.units_per_metre},
          {"foot_joints", block.foot_joints}};
}

namespace {
constexpr float kMaxSeedValue = 1000.0f;
}

MotionBlock motion_block_from_json(const nlohmann::json& json, const std::string& source) {
  MotionBlock block;
  try {
    block.representation = json.at("representation").get<motion::MotionRepresentation>();
    block.units_per_metre = json.at("units_per_metre").get<double>();
    block.foot_joints = json.at("foot_joints").get<std::vector<int>>();
    const auto& history = json.at("seed_history");
    const auto dimension = Eigen::Index(block.representation.dimension());
    block.seed_history.resize(dimension, Eigen::Index(history.size()));
    for (std::size_t n = 0; n < history.size(); ++n) {
      const auto frame = history[n].get<std::vector<float>>();
      if (Eigen::Index(frame.size()) != dimension) {
        throw Error("seed_history[" + std::to_string(n) + "] has " + std::to_string(frame.size()) + " values, the representation has " +
                    std::to_string(dimension));
      }
      block.seed_history.col(Eigen::Index(n)) = Eigen::Map<const Eigen::VectorXf>(frame.data(), dimension);
    }
  } catch (const nlohmann::json::exception& error) {
    throw Error(source + ": header 'skeleton': " + error.what());
  } catch (const Error& error) {
    throw Error(source + ": header 'skeleton': " + error.what());
  }
  // Sizes far outside any body make the forward kinematics overflow (found by fuzzing): refuse them.
  if (!(block.units_per_metre >= 1e-3 && block.units_per_metre <= 1e6))
    throw Error(source + ": header 'skeleton': units_per_metre " + std::to_string(block.units_per_metre) + " is outside [0.001, 1e6]");
  for (const motion::Joint& joint : block.representation.skeleton().joints())
    if (!(joint.offset.cwiseAbs().maxCoeff() <= 1e3 * block.units_per_metre))
      throw Error(source + ": header 'skeleton': joint '" + joint.name + "' has an offset over 1 km");
  if (block.seed_history.size() > 0 && !(block.seed_history.cwiseAbs().maxCoeff() <= kMaxSeedValue))
    throw Error(source + ": header 'skeleton': seed_history holds a value beyond +-" + std::to_string(int(kMaxSeedValue)) +
                " standard deviations");
  for (int joint : block.foot_joints) {
    if (joint < 0 || std::size_t(joint) >= block.representation.skeleton().joint_count()) {
      throw Error(source + ": header 'skeleton': foot joint " + std::to_string(joint) + " is not a joint of the skeleton");
    }
  }
  return block;
}

}  // namespace groovenet::dance
