#pragma once
// The pattern experiment's data (train_patterns.cpp, eval_patterns.cpp): one Tang take cut into
// labelled contiguous parts, and the description of those parts that a pattern model stores in
// its header (provenance "patterns", and one name per label in "label_names").
#include "metrics/patterns.hpp"
#include "model/model_file.hpp"
#include "tang_takes.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace groovenet::cli {

struct PatternSegment {
  std::string name;
  std::size_t first = 0, frames = 0;  // motion frames of the take
};

struct PatternSpec {
  std::string take;
  double fps = 25;
  std::vector<PatternSegment> segments;
  nlohmann::json segmentation = nlohmann::json::object();  // how the parts were found
};

nlohmann::json pattern_spec_to_json(const PatternSpec& spec);
// Throws groovenet::Error naming `source` when the model has no (or a malformed) description.
PatternSpec pattern_spec_from_model(const ModelFile& file, const std::string& source);

// One take of the Tang data, fitted on its own skeleton (load_tang_takes with only that take),
// refusing the validation takes. The take is `train.front()`.
LoadedTakes load_pattern_take(const std::string& data, const std::string& take, const std::string& cache);

// Global joint positions of a take in metres, frame-major x y z per joint.
struct PositionClip {
  std::vector<float> xyz;
  std::size_t joints = 0;
  double fps = 0;
  std::size_t frames() const { return joints ? xyz.size() / (3 * joints) : 0; }
  metrics::JointPositions view() const { return {xyz.data(), frames(), joints, fps}; }
};
PositionClip take_positions(const dance::DanceTake& take, double units_per_metre, double fps);

}  // namespace groovenet::cli
