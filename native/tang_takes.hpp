#pragma once
// Loads the "Dance with Melody" takes for training and evaluation: motion fitted to one
// skeleton (built from the training takes only) and the song's descriptors aligned with it.
#include "audio/descriptor_config.hpp"
#include "dance/training_set.hpp"
#include "dataset/tang.hpp"

#include <functional>
#include <string>
#include <vector>

namespace groovenet::cli {

// The validation split of ../shared/data/README.md: never trained on.
bool is_validation_take(const std::string& name);

struct TangFolders {
  std::vector<std::string> with_motion;  // DANCE_* folders with skeletons.json, sorted
  std::vector<std::string> songs_only;   // DANCE_* folders with audio only
};
TangFolders list_tang_folders(const std::string& root);

struct LoadedTakes {
  // Motion on one skeleton, built from the training takes' median proportions.
  std::vector<dance::DanceTake> train, validation;
  std::vector<int> foot_joints;
};

using Progress = std::function<void(const std::string& what, std::size_t done, std::size_t total)>;

// Reads, fits and describes every take under root. `only` restricts to the named folders;
// descriptors are computed with `config` (its sample_rate is replaced by each file's). With a
// cache folder, the result is read from there when its inputs are unchanged, and stored there
// otherwise (tang_take_cache.hpp).
LoadedTakes load_tang_takes(const std::string& root, const DescriptorConfig& config, const std::vector<std::string>& only,
                            const Progress& progress, const std::string& cache_folder = "");

// Descriptor frames of a whole audio file (offline, aligned: frame k at time k / fps).
std::vector<float> describe_audio_file(const std::string& path, DescriptorConfig config, double* duration_seconds = nullptr);

}  // namespace groovenet::cli
