#include "song_descriptor_cache.hpp"

#include "file_descriptors.hpp"
#include "util/version.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace groovenet::cli {
namespace fs = std::filesystem;

namespace {
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string cache_path(const std::string& folder, const std::string& path, const DescriptorConfig& config) {
  const fs::path file = fs::absolute(path);
  std::ostringstream key;
  key.precision(17);
  key << "groovenet-song-descriptors-1|" << version() << '|' << config.fps << '|' << config.window_seconds << '|' << config.lowpass_hz
      << '|' << config.lowpass_delay_frames << '|' << file.string() << '|' << fs::file_size(file) << '|'
      << fs::last_write_time(file).time_since_epoch().count();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key.str())));
  return (fs::path(folder) / (std::string("song-") + hex + ".f32")).string();
}
}  // namespace

std::vector<float> song_descriptors(const std::string& path, const DescriptorConfig& config, const std::string& cache_folder) {
  const std::string cached = cache_folder.empty() ? "" : cache_path(cache_folder, path, config);
  if (!cached.empty() && fs::exists(cached)) {
    try {
      DescriptorTable table = read_descriptor_f32(cached);
      if (table.config.fps == config.fps && table.config.window_seconds == config.window_seconds &&
          table.config.lowpass_hz == config.lowpass_hz && !table.frames.empty())
        return std::move(table.frames);
    } catch (const std::exception&) {
      // Rebuilt below.
    }
  }
  DescriptorTable table = extract_file_descriptors(path, config);
  if (!cached.empty()) {
    fs::create_directories(cache_folder);
    write_descriptor_f32(table, cached);
  }
  return std::move(table.frames);
}

}  // namespace groovenet::cli
