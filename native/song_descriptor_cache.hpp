#pragma once
// Descriptor frames of whole songs, kept in the cache folder (tang_take_cache.hpp keeps only the
// spans that have motion), so that a second run of `train-style` skips the audio analysis. One
// F32 file per song and settings, named by a hash of the program's version, the settings and the
// file's path, size and modification time; an unreadable or foreign file is rebuilt, never trusted.
#include "audio/descriptor_config.hpp"

#include <string>
#include <vector>

namespace groovenet::cli {

// Frames x DescriptorConfig::size(), aligned with the audio (frame k at k / fps). With an empty
// cache folder, nothing is stored.
std::vector<float> song_descriptors(const std::string& path, const DescriptorConfig& config, const std::string& cache_folder);

}  // namespace groovenet::cli
