#pragma once
// The weights of the style classifier (style_classifier.hpp), one versioned JSON object that
// lives in a file of its own or as "classifier" in the "style" section of a model file's header:
//   {"version": 1, "styles": ["cha-cha", "rumba", "tango", "waltz"], "fps": 25,
//    "descriptor_layout": [...the extractor's names...], "window_seconds": w, "settle_seconds": s,
//    "features": [...], "mean": [...], "std": [...], "weights": [[...] per style], "bias": [...]}
// The features are window statistics of the music (style_features.hpp) named in their order;
// a file whose names differ from this build's was trained on other features and is refused.
#include "model/model_file.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace groovenet::dance {

constexpr std::size_t kStyleCount = 4;
// The order of every probability vector: the dataset's C, R, T and W.
const std::array<std::string, kStyleCount>& style_names();
// The style of a Tang take folder ("DANCE_W_28" or "W_28": waltz), or -1.
int style_of_take(const std::string& name);

struct StyleModel {
  static constexpr int kVersion = 1;
  double fps = 25.0;
  std::vector<std::string> descriptor_layout;  // the extractor frame it reads
  double window_seconds = 4.0;                 // time constant of its running statistics
  double settle_seconds = 6.0;                 // heard less than this, it leans to uniform
  std::vector<std::string> features;
  std::vector<float> mean, std;                          // one per feature
  std::array<std::vector<float>, kStyleCount> weights;   // one row of features per style
  std::array<float, kStyleCount> bias{};
};

// Throws groovenet::Error naming `source` and the field ("style.json: style.std[3] must be
// positive").
StyleModel style_model_from_json(const nlohmann::json& json, const std::string& source);
nlohmann::json style_model_to_json(const StyleModel& model);
// The same checks on a model built in code.
void validate_style_model(const StyleModel& model, const std::string& source);

// A model file's classifier (style.classifier), or nothing when it has none; storing one keeps
// the section's style units (style_units.hpp).
std::optional<StyleModel> style_model_of(const ModelFile& file, const std::string& source);
void store_style_model(const StyleModel& model, ModelFile& file);

}  // namespace groovenet::dance
