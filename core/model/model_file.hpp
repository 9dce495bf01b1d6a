#pragma once
// The self-describing model file (".gnm"), read from and written to byte buffers:
//
//   offset 0   8 bytes  magic "GRVNFCRB"
//          8   uint32   format version (little-endian), 1
//         12   uint32   header length in bytes (little-endian)
//         16   UTF-8 JSON header: dims, fps, descriptor layout, normaliser statistics, skeleton,
//              playback settings (dance/playback_config.hpp), for a model with style units
//              its style section (dance/style_units.hpp), training provenance, optional
//              training state, and the tensor table
//              [{"name","shape","offset"}], plus "data_bytes"
//   then zero padding to a multiple of 64: the data section. Each tensor is float32
//   little-endian, row-major (C order, as numpy reads it), at a 64-byte aligned offset relative
//   to the data section. The file ends exactly at the end of the data section.
//
// The loader checks every name, shape, offset and value and throws groovenet::Error with the
// source name and the precise problem ("model.gnm: tensor 'Wh' has shape [500,400], expected
// [500,500]"). Checkpoints are model files with a "training" header entry and one
// "increment.<name>" tensor per parameter (the momentum state), so training resumes exactly.
#include "model/cd_trainer.hpp"
#include "model/fcrbm.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace groovenet {

constexpr std::uint32_t kModelFileVersion = 1;
constexpr std::size_t kModelTensorAlignment = 64;
// The loader refuses tensor values beyond this magnitude (no trained FCRBM comes near it).
constexpr float kModelMaxAbsValue = 1e6f;

struct Normalizer {
  std::vector<float> mean, std;  // both empty (not set) or both of the stream's dimension
};
// One of a normaliser's statistics as a vector of `expected` values: `fallback` each when none
// are stored. Throws groovenet::Error naming `source` and `what` for another count.
Eigen::VectorXf normaliser_values(const std::vector<float>& values, std::size_t expected, const std::string& what,
                                  const std::string& source, float fallback);

struct ModelMetadata {
  double fps = 60.0;
  std::vector<std::string> descriptor_layout;  // one name per context dimension (real-valued mode)
  Normalizer motion;                           // D values each
  Normalizer audio;                            // K values each (real-valued mode)
  std::vector<std::string> label_names;        // label mode: optional, one name per label
  nlohmann::json skeleton;                     // opaque: whatever the motion importer stores
  nlohmann::json playback;  // null or an object, read by dance/playback_config.hpp alone
  nlohmann::json style;     // null or an object: the style units (dance/style_units.hpp) and the classifier (dance/style_model.hpp)
  nlohmann::json provenance = nlohmann::json::object();  // data, options, code version, dates...
};

struct TrainingState {
  int epochs_done = 0;
  TrainingOptions options;
  FcrbmParams increments;
};

struct ModelFile {
  Fcrbm model;
  ModelMetadata metadata;
  std::optional<TrainingState> training;  // present in checkpoints
};

std::vector<std::uint8_t> encode_model_file(const ModelFile& file);
ModelFile decode_model_file(const std::uint8_t* bytes, std::size_t size, const std::string& source);

nlohmann::json training_options_to_json(const TrainingOptions& options);
TrainingOptions training_options_from_json(const nlohmann::json& json, const std::string& where);

}  // namespace groovenet
