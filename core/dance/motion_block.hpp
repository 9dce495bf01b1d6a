#pragma once
// What a dancing model needs beyond the FCRBM's weights: the motion representation its visible
// units speak (with the skeleton), the history it starts from, and the skeleton's units. Stored
// in the model file's "skeleton" header entry (ModelMetadata::skeleton), so a model file alone
// is enough to dance, natively or in the page.
#include "motion/representation.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace groovenet::dance {

struct MotionBlock {
  motion::MotionRepresentation representation;
  Eigen::MatrixXf seed_history;     // D x N z-scored frames, oldest first
  double units_per_metre = 100.0;   // the Tang data is in centimetres
  std::vector<int> foot_joints;     // joints whose height and speed define foot contact
};

nlohmann::json motion_block_to_json(const MotionBlock& block);
// `source` names the model in error messages.
MotionBlock motion_block_from_json(const nlohmann::json& json, const std::string& source);

}  // namespace groovenet::dance
