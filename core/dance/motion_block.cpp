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
  if (!(block.units_per_metre > 0)) throw Error(source + ": header 'skeleton': units_per_metre must be positive");
  for (int joint : block.foot_joints) {
    if (joint < 0 || std::size_t(joint) >= block.representation.skeleton().joint_count()) {
      throw Error(source + ": header 'skeleton': foot joint " + std::to_string(joint) + " is not a joint of the skeleton");
    }
  }
  return block;
}

}  // namespace groovenet::dance
