#pragma once
// Descriptor frames of a whole audio file (read block by block), and the two file formats the
// CLI writes them in:
//   CSV  - header "time_s,<name>,...", one row per frame, time = k / fps (frame centre);
//   F32  - "GNDF" magic, uint32 version 1, uint32 JSON header length, the JSON header (config,
//          names, frames, dimension, source), zero padding to a multiple of 64 bytes, then
//          frames x dimension little-endian float32.
// Files are written to "<path>.tmp" and renamed, so a failure never leaves a half-written file.
#include "audio/descriptor_config.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace groovenet::cli {

struct DescriptorTable {
  DescriptorConfig config;
  std::vector<float> frames;  // row-major, frames() x dimension()
  std::string source;
  std::size_t source_samples = 0;
  int source_channels = 0;

  std::size_t dimension() const { return DescriptorConfig::size(); }
  std::size_t frame_count() const { return frames.size() / dimension(); }
};

// config.sample_rate is replaced by the file's rate. progress(fraction) is called now and then.
DescriptorTable extract_file_descriptors(const std::string& path, DescriptorConfig config,
                                         const std::function<void(double)>& progress = {});

void write_descriptor_csv(const DescriptorTable& table, const std::string& path);
void write_descriptor_f32(const DescriptorTable& table, const std::string& path);
// Reads an F32 file back (for tests and tools); throws groovenet::Error naming the problem.
DescriptorTable read_descriptor_f32(const std::string& path);

}  // namespace groovenet::cli
