#pragma once
// The pattern experiment's data (train_patterns.cpp, eval_patterns.cpp): one Tang take cut into
// labelled contiguous parts, and the description of those parts that a pattern model stores in
// its header (provenance "patterns", and one name per label in "label_names").
#include "dance/performer.hpp"
#include "metrics/kinetic_features.hpp"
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

// The model's take (spec.take) loaded as load_pattern_take does, in metres at the model's frame
// rate: what eval-patterns and fit-motion-gain set a pattern model's dance against. Throws
// groovenet::Error naming `source` when the take's skeleton has other joints than the model's.
PositionClip pattern_take_positions(const std::string& data, const PatternSpec& spec, const dance::Performer& performer,
                                    const std::string& cache, const std::string& source);

// Each part's median joint speed (metrics::motion_energy, m/s) over its frames of `take`.
// Throws groovenet::Error when a part lies outside it.
std::vector<double> part_median_speeds(const PositionClip& take, const PatternSpec& spec);

// The windows eval-patterns classifies, and that fit-motion-gain fits a pattern model's gains on.
constexpr double kPatternWindowSeconds = 2.0, kPatternHopSeconds = 0.5;

// The real parts of a take as the pattern measures see them: windows of `window` frames every
// `hop` frames inside each part, their pattern features (metrics/patterns.hpp) z-scored by the
// real windows' own statistics, and the nearest-centroid classifier built on them. Throws
// groovenet::Error naming `source` when a part lies outside the take or is shorter than a window.
struct PatternReference {
  PatternReference(const PatternSpec& spec, const PositionClip& real, std::size_t window, std::size_t hop, const std::string& source);
  // In this order: the constructor fills labels while it cuts the windows.
  std::vector<int> labels;  // each window's part
  std::vector<metrics::FrameWindow> windows;
  Eigen::MatrixXd raw;  // pattern features, a row per window
  metrics::FeatureNormaliser normaliser;
  Eigen::MatrixXd features;  // z-scored, a row per window
  metrics::NearestCentroid classifier;
};

}  // namespace groovenet::cli
