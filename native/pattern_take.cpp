#include "pattern_take.hpp"

#include "audio/descriptor_config.hpp"
#include "console_progress.hpp"
#include "dance/playback_config.hpp"
#include "metrics/motion_quality.hpp"
#include "motion/kinematics.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <algorithm>
#include <cstdio>

namespace groovenet::cli {
using nlohmann::json;

json pattern_spec_to_json(const PatternSpec& spec) {
  json segments = json::array();
  for (std::size_t i = 0; i < spec.segments.size(); ++i) {
    const PatternSegment& s = spec.segments[i];
    segments.push_back({{"label", i},
                        {"name", s.name},
                        {"first_frame", s.first},
                        {"frames", s.frames},
                        {"start_seconds", double(s.first) / spec.fps},
                        {"end_seconds", double(s.first + s.frames) / spec.fps}});
  }
  return {{"take", spec.take}, {"fps", spec.fps}, {"segments", segments}, {"segmentation", spec.segmentation}};
}

PatternSpec pattern_spec_from_model(const ModelFile& file, const std::string& source) {
  if (!file.model.dims.label_mode()) throw Error(source + ": not a label-mode model (it is driven by music, not by pattern labels)");
  const json& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains("patterns")) {
    throw Error(source + ": the header has no provenance 'patterns' (the take and its parts); was it made by `groovenet train-patterns`?");
  }
  const json& p = provenance["patterns"];
  PatternSpec spec;
  try {
    spec.take = p.at("take").get<std::string>();
    spec.fps = p.at("fps").get<double>();
    for (const json& s : p.at("segments")) {
      spec.segments.push_back({s.at("name").get<std::string>(), s.at("first_frame").get<std::size_t>(), s.at("frames").get<std::size_t>()});
    }
    if (p.contains("segmentation")) spec.segmentation = p["segmentation"];
  } catch (const json::exception& e) {
    throw Error(source + ": malformed provenance 'patterns': " + e.what());
  }
  const std::optional<dance::PatternClock> clock = dance::playback_config_for(file, source).pattern_clock;
  const int patterns = file.model.dims.labels / (clock ? clock->bins : 1);
  if (int(spec.segments.size()) != patterns) {
    throw Error(source + ": provenance 'patterns' has " + std::to_string(spec.segments.size()) + " parts, the model " +
                std::to_string(patterns) + " patterns");
  }
  if (!(spec.fps > 0)) throw Error(source + ": provenance 'patterns' has a frame rate that is not positive");
  for (const PatternSegment& s : spec.segments)
    if (s.frames == 0) throw Error(source + ": provenance 'patterns': part '" + s.name + "' has no frames");
  return spec;
}

LoadedTakes load_pattern_take(const std::string& data, const std::string& take, const std::string& cache) {
  if (is_validation_take(take)) {
    throw Error(take + " is a validation take (C_7, R_8, W_28, W_29 are never trained on); choose a training take");
  }
  const TangFolders folders = list_tang_folders(data);
  if (std::find(folders.with_motion.begin(), folders.with_motion.end(), take) == folders.with_motion.end()) {
    throw Error(data + ": no take " + take + " with motion (skeletons.json)");
  }
  DescriptorConfig descriptors;
  descriptors.fps = 25.0;  // the data's rate, as `groovenet train` (the cache is shared with it)
  const Progress progress = console_progress("patterns");
  LoadedTakes loaded = load_tang_takes(data, descriptors, {take}, progress, cache);
  if (loaded.train.size() != 1) throw Error(data + ": loading " + take + " gave " + std::to_string(loaded.train.size()) + " takes");
  return loaded;
}

PositionClip take_positions(const dance::DanceTake& take, double units_per_metre, double fps) {
  const Eigen::MatrixXd p = motion::joint_positions(take.motion);  // 3J x frames, skeleton units
  PositionClip clip{std::vector<float>(std::size_t(p.size())), std::size_t(p.rows() / 3), fps};
  for (Eigen::Index t = 0; t < p.cols(); ++t)
    for (Eigen::Index i = 0; i < p.rows(); ++i) clip.xyz[std::size_t(t * p.rows() + i)] = float(p(i, t) / units_per_metre);
  return clip;
}

PositionClip pattern_take_positions(const std::string& data, const PatternSpec& spec, const dance::Performer& performer,
                                    const std::string& cache, const std::string& source) {
  const LoadedTakes loaded = load_pattern_take(data, spec.take, cache);
  PositionClip real = take_positions(loaded.train.front(), performer.motion_block().units_per_metre, performer.fps());
  if (real.joints != performer.joint_count())
    throw Error(source + ": its skeleton has " + std::to_string(performer.joint_count()) + " joints, " + spec.take + "'s " +
                std::to_string(real.joints) + "; was it trained on this take?");
  return real;
}

std::vector<double> part_median_speeds(const PositionClip& take, const PatternSpec& spec) {
  const std::vector<double> energy = metrics::motion_energy(take.view());  // frame t to t + 1
  std::vector<double> speeds;
  for (const PatternSegment& part : spec.segments) {
    if (part.first + part.frames > take.frames())
      throw Error(spec.take + ": part '" + part.name + "' ends after the take's " + std::to_string(take.frames()) + " frames");
    speeds.push_back(median(std::vector<double>(energy.begin() + long(part.first), energy.begin() + long(part.first + part.frames - 1))));
  }
  return speeds;
}

namespace {
std::vector<metrics::FrameWindow> part_windows(const PatternSpec& spec, const PositionClip& real, std::size_t window, std::size_t hop,
                                               const std::string& source, std::vector<int>& labels) {
  std::vector<metrics::FrameWindow> windows;
  for (std::size_t k = 0; k < spec.segments.size(); ++k) {
    const PatternSegment& s = spec.segments[k];
    if (s.first + s.frames > real.frames()) throw Error(source + ": part '" + s.name + "' ends after the take's " + std::to_string(real.frames()) + " frames");
    const auto w = metrics::sliding_windows(s.first, s.first + s.frames, window, hop);
    if (w.empty()) throw Error(source + ": part '" + s.name + "' is shorter than one window of " + std::to_string(window) + " frames");
    windows.insert(windows.end(), w.begin(), w.end());
    labels.insert(labels.end(), w.size(), int(k));
  }
  return windows;
}
}  // namespace

PatternReference::PatternReference(const PatternSpec& spec, const PositionClip& real, std::size_t window, std::size_t hop,
                                   const std::string& source)
    : windows(part_windows(spec, real, window, hop, source, labels)),
      raw(metrics::window_pattern_features(real.view(), windows)),
      normaliser(raw),
      features(normaliser.apply(raw)),
      classifier(features, labels, int(spec.segments.size())) {}

}  // namespace groovenet::cli
