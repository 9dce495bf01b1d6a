#include "tang_takes.hpp"

#include "audio/descriptor_extractor.hpp"
#include "audio_file.hpp"
#include "tang_take_cache.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <filesystem>

namespace groovenet::cli {
namespace fs = std::filesystem;

bool is_validation_take(const std::string& name) {
  static const char* const kValidation[] = {"DANCE_C_7", "DANCE_R_8", "DANCE_W_28", "DANCE_W_29"};
  return std::find(std::begin(kValidation), std::end(kValidation), name) != std::end(kValidation);
}

TangFolders list_tang_folders(const std::string& root) {
  if (!fs::is_directory(root)) throw Error(root + ": not a directory");
  TangFolders folders;
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("DANCE_", 0) != 0) continue;
    if (fs::exists(entry.path() / "skeletons.json")) {
      folders.with_motion.push_back(name);
    } else if (fs::exists(entry.path() / "audio.mp3")) {
      folders.songs_only.push_back(name);
    }
  }
  std::sort(folders.with_motion.begin(), folders.with_motion.end());
  std::sort(folders.songs_only.begin(), folders.songs_only.end());
  if (folders.with_motion.empty()) throw Error(root + ": no DANCE_* folder with skeletons.json");
  return folders;
}

std::vector<float> describe_audio_file(const std::string& path, DescriptorConfig config, double* duration_seconds) {
  const MonoAudio audio = read_mono_audio(path);
  config.sample_rate = audio.sample_rate;
  config.validate();
  if (duration_seconds) *duration_seconds = double(audio.samples.size()) / audio.sample_rate;
  return extract_descriptors(audio.samples.data(), audio.samples.size(), config);
}

namespace {
// The motion and its song's descriptors, cut to the span they share; first: the song frame
// where the motion starts.
dance::DanceTake align_with_song(dance::DanceTake take, const std::vector<float>& song, std::size_t first) {
  const std::size_t dimension = DescriptorConfig::size();
  const std::size_t song_frames = song.size() / dimension;
  if (first >= song_frames) throw Error(take.name + ": the motion starts after the end of the song");
  const std::size_t frames = std::min<std::size_t>(std::size_t(take.motion.frames.rows()), song_frames - first);
  take.motion.frames.conservativeResize(Eigen::Index(frames), Eigen::NoChange);
  take.descriptors.assign(song.begin() + std::ptrdiff_t(first * dimension), song.begin() + std::ptrdiff_t((first + frames) * dimension));
  take.descriptor_dimension = dimension;
  take.song_offset_frames = first;
  return take;
}

}  // namespace

LoadedTakes load_tang_takes(const std::string& root, const DescriptorConfig& config, const std::vector<std::string>& only,
                            const Progress& progress, const std::string& cache_folder) {
  std::vector<std::string> names = list_tang_folders(root).with_motion;
  if (!only.empty()) {
    names.erase(std::remove_if(names.begin(), names.end(),
                               [&](const std::string& n) { return std::find(only.begin(), only.end(), n) == only.end(); }),
                names.end());
    if (names.empty()) throw Error(root + ": none of the requested takes has motion");
  }
  std::string cache;
  if (!cache_folder.empty()) {
    cache = tang_cache_path(cache_folder, root, names, config);
    std::string why;
    if (std::optional<LoadedTakes> cached = read_tang_cache(cache, &why)) {
      progress("loaded from cache", names.size(), names.size());
      return std::move(*cached);
    }
    if (why != "no cache yet") std::fprintf(stderr, "train: cache %s %s\n", cache.c_str(), why.c_str());
  }
  std::vector<dataset::TangTake> takes;
  for (std::size_t i = 0; i < names.size(); ++i) {
    progress("reading motion", i, names.size());
    const fs::path folder = fs::path(root) / names[i];
    takes.push_back(dataset::parse_tang_take(read_text_file((folder / "skeletons.json").string()),
                                             read_text_file((folder / "config.json").string()), folder.string()));
    takes.back().name = names[i];
  }
  std::vector<const dataset::TangTake*> training_takes;
  for (const auto& take : takes)
    if (!is_validation_take(take.name)) training_takes.push_back(&take);
  if (training_takes.empty()) throw Error(root + ": only validation takes were selected; training needs others");

  const dataset::TangFitter fitter = dataset::TangFitter::build(training_takes);
  LoadedTakes loaded;
  // The foot points (10, 11 and 19, 20) define contact with the floor.
  for (int point : {10, 11, 19, 20}) loaded.foot_joints.push_back(fitter.point_joints()[std::size_t(point)]);

  for (std::size_t i = 0; i < takes.size(); ++i) {
    const dataset::TangTake& take = takes[i];
    progress("fitting and describing", i, takes.size());
    dance::DanceTake dance_take;
    dance_take.name = take.name;
    // Each take's own proportions fit its points best; the motion then lives on the shared
    // skeleton, so that every take's rotations mean the same.
    dance_take.motion = fitter.with_proportions_of(take).fit(take);
    dance_take.motion.skeleton = fitter.skeleton();
    if (std::abs(config.fps - dataset::kTangFps) > 1e-9) {
      throw Error("training at " + std::to_string(config.fps) + " fps: the Tang data is 25 fps and resampling is not wired in yet");
    }
    const MonoAudio audio = read_mono_audio((fs::path(root) / take.name / "audio.mp3").string());
    DescriptorConfig song_config = config;
    song_config.sample_rate = audio.sample_rate;
    song_config.validate();
    const std::size_t first = std::size_t(take.start_position);
    (is_validation_take(take.name) ? loaded.validation : loaded.train)
        .push_back(align_with_song(std::move(dance_take), extract_descriptors(audio.samples.data(), audio.samples.size(), song_config), first));
  }
  progress("loaded", takes.size(), takes.size());
  if (!cache.empty()) {
    try {
      write_tang_cache(cache, loaded);
    } catch (const std::exception& e) {  // a cache that cannot be written only costs time
      std::fprintf(stderr, "train: could not write the cache %s: %s\n", cache.c_str(), e.what());
    }
  }
  return loaded;
}

}  // namespace groovenet::cli
