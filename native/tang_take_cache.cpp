#include "tang_take_cache.hpp"

#include "motion/bvh.hpp"
#include "text_files.hpp"
#include "util/error.hpp"
#include "util/version.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace groovenet::cli {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
// 2: the bone offsets and the frame time are stored bit-exact beside the skeleton's BVH text.
constexpr const char* kFormat = "groovenet-tang-cache-2";

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string file_stamp(const fs::path& path) {
  std::error_code error;
  const auto size = fs::file_size(path, error);
  if (error) return path.string() + ":absent";
  const auto time = fs::last_write_time(path, error).time_since_epoch().count();
  return path.string() + ":" + std::to_string(size) + ":" + std::to_string(time);
}

std::vector<std::uint8_t> exact_offsets(const motion::Skeleton& skeleton) {
  std::vector<std::uint8_t> bytes(skeleton.joint_count() * 3 * sizeof(double));
  for (std::size_t j = 0; j < skeleton.joint_count(); ++j)
    std::memcpy(bytes.data() + j * 3 * sizeof(double), skeleton.joint(j).offset.data(), 3 * sizeof(double));
  return bytes;
}

void restore_exact_offsets(motion::Motion& motion, const std::vector<std::uint8_t>& bytes, const std::string& take) {
  std::vector<motion::Joint> joints = motion.skeleton.joints();
  if (bytes.size() != joints.size() * 3 * sizeof(double)) throw Error("offsets of " + take + " have a wrong size");
  for (std::size_t j = 0; j < joints.size(); ++j)
    std::memcpy(joints[j].offset.data(), bytes.data() + j * 3 * sizeof(double), 3 * sizeof(double));
  motion.skeleton = motion::Skeleton(std::move(joints));
}
}  // namespace

std::string default_cache_folder() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "groovenet").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "groovenet").string();
  return "";
}

std::string tang_cache_path(const std::string& folder, const std::string& root, const std::vector<std::string>& names,
                            const DescriptorConfig& config) {
  std::ostringstream key;
  key.precision(17);
  key << kFormat << '|' << version() << '|' << config.fps << '|' << config.window_seconds << '|' << config.lowpass_hz << '|'
      << config.lowpass_delay_frames;
  // Oversampled analyses were added later: the keys of one window per frame stay as they were.
  for (const std::string& name : names) {
    const fs::path take = fs::absolute(fs::path(root) / name);
    key << '|' << name << '|' << file_stamp(take / "skeletons.json") << '|' << file_stamp(take / "config.json") << '|'
        << file_stamp(take / "audio.mp3");
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key.str())));
  return (fs::path(folder) / (std::string("tang-") + hex + ".cbor")).string();
}

std::optional<LoadedTakes> read_tang_cache(const std::string& path, std::string* why) {
  if (!fs::exists(path)) {
    if (why) *why = "no cache yet";
    return std::nullopt;
  }
  try {
    const std::string bytes = read_text_file(path);
    const json j = json::from_cbor(bytes);
    if (j.value("format", "") != kFormat) throw Error("not a cache of this version");
    LoadedTakes loaded;
    loaded.foot_joints = j.at("foot_joints").get<std::vector<int>>();
    for (const json& t : j.at("takes")) {
      dance::DanceTake take;
      take.name = t.at("name").get<std::string>();
      // The skeleton comes from a one-frame BVH, whose text rounds the offsets to 10 digits; the
      // offsets, the frame time and the frames are kept bit-exact beside it, so that a run from
      // the cache trains exactly as a run without it.
      take.motion = motion::parse_bvh(t.at("skeleton_bvh").get<std::string>(), path + " (" + take.name + ")");
      restore_exact_offsets(take.motion, t.at("offsets").get_binary(), take.name);
      take.motion.frame_time = t.at("frame_time").get<double>();
      const auto& frames = t.at("frames").get_binary();
      const auto rows = t.at("frame_count").get<Eigen::Index>(), cols = take.motion.frames.cols();
      if (rows < 1 || frames.size() != std::size_t(rows * cols) * sizeof(double)) throw Error("motion block of " + take.name + " has a wrong size");
      take.motion.frames.resize(rows, cols);
      std::memcpy(take.motion.frames.data(), frames.data(), frames.size());
      const auto& blob = t.at("descriptors").get_binary();
      take.descriptor_dimension = t.at("descriptor_dimension").get<std::size_t>();
      take.song_offset_frames = t.at("song_offset_frames").get<std::size_t>();
      if (take.descriptor_dimension == 0 || blob.size() % (sizeof(float) * take.descriptor_dimension) != 0)
        throw Error("descriptor block of " + take.name + " has a wrong size");
      take.descriptors.resize(blob.size() / sizeof(float));
      std::memcpy(take.descriptors.data(), blob.data(), blob.size());
      (t.at("validation").get<bool>() ? loaded.validation : loaded.train).push_back(std::move(take));
    }
    return loaded;
  } catch (const std::exception& e) {
    if (why) *why = std::string("unreadable (") + e.what() + "); rebuilding it";
    return std::nullopt;
  }
}

void write_tang_cache(const std::string& path, const LoadedTakes& loaded) {
  json j = {{"format", kFormat}, {"foot_joints", loaded.foot_joints}, {"takes", json::array()}};
  auto add = [&](const dance::DanceTake& take, bool validation) {
    std::vector<std::uint8_t> blob(take.descriptors.size() * sizeof(float));
    std::memcpy(blob.data(), take.descriptors.data(), blob.size());
    motion::Motion first = take.motion;
    first.frames.conservativeResize(1, Eigen::NoChange);
    std::vector<std::uint8_t> frames(std::size_t(take.motion.frames.size()) * sizeof(double));
    std::memcpy(frames.data(), take.motion.frames.data(), frames.size());
    j["takes"].push_back({{"name", take.name},
                          {"validation", validation},
                          {"skeleton_bvh", motion::write_bvh(first)},
                          {"offsets", json::binary(exact_offsets(take.motion.skeleton))},
                          {"frame_time", take.motion.frame_time},
                          {"frame_count", take.motion.frames.rows()},
                          {"frames", json::binary(std::move(frames))},
                          {"descriptor_dimension", take.descriptor_dimension},
                          {"song_offset_frames", take.song_offset_frames},
                          {"descriptors", json::binary(std::move(blob))}});
  };
  for (const auto& take : loaded.train) add(take, false);
  for (const auto& take : loaded.validation) add(take, true);
  fs::create_directories(fs::path(path).parent_path());
  const std::vector<std::uint8_t> bytes = json::to_cbor(j);
  write_file_atomically(path, bytes.data(), bytes.size());
}

}  // namespace groovenet::cli
