#include "dance/playback_config.hpp"

#include "dance/style_units.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <set>

namespace groovenet::dance {
namespace {
using nlohmann::json;
constexpr int kMaxPhaseBins = 64;

// Reads one object of the section; every error names the source and the field's path.
class Fields {
 public:
  Fields(const json& object, std::string path, const std::string& source) : object_(object), path_(std::move(path)), source_(source) {
    if (!object_.is_object()) fail(path_ + " must be an object");
  }
  [[noreturn]] void fail(const std::string& problem) const { throw Error(source_ + ": " + problem); }
  std::string path(const char* key) const { return path_ + "." + key; }
  bool has(const char* key) {
    known_.insert(key);
    return object_.contains(key);
  }
  const json& at(const char* key) {
    if (!has(key)) fail(path(key) + " is missing");
    return object_[key];
  }
  double number(const char* key) {
    const json& value = at(key);
    if (!value.is_number()) fail(path(key) + " must be a number");
    return value.get<double>();
  }
  int integer(const char* key) {
    const json& value = at(key);
    if (!value.is_number_integer()) fail(path(key) + " must be an integer");
    return value.get<int>();
  }
  std::vector<float> numbers(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where + " must be an array of numbers");
    std::vector<float> values;
    for (const json& x : value) {
      if (!x.is_number()) fail(where + " holds a non-number: " + x.dump());
      values.push_back(x.get<float>());
    }
    return values;
  }
  Fields object(const char* key) { return Fields(at(key), path(key), source_); }
  // Refuses a field nobody read: a misspelt setting must not be silently ignored.
  void no_others() const {
    for (auto it = object_.begin(); it != object_.end(); ++it)
      if (!known_.count(it.key())) fail(path_ + "." + it.key() + " is not a playback setting");
  }

 private:
  const json& object_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> known_;
};

MotionGain read_motion_gain(Fields gain) {
  MotionGain settings;
  settings.gain = float(gain.number("gain"));
  settings.mean_seconds = float(gain.number("mean_seconds"));
  settings.per_dimension = gain.numbers(gain.at("per_dimension"), gain.path("per_dimension"));
  const json& patterns = gain.at("per_pattern");
  if (!patterns.is_array()) gain.fail(gain.path("per_pattern") + " must be an array of arrays of numbers");
  for (std::size_t p = 0; p < patterns.size(); ++p)
    settings.per_pattern.push_back(gain.numbers(patterns[p], gain.path("per_pattern") + "[" + std::to_string(p) + "]"));
  gain.no_others();
  return settings;
}

}  // namespace

PlaybackConfig playback_config_for(const ModelFile& file, const std::string& source) {
  const json& section = file.metadata.playback;
  if (section.is_null())
    throw Error(source + ": no playback section (a file written before the playback settings had their own section; retrain or migrate it)");
  Fields playback(section, "playback", source);
  const int version = playback.integer("version");
  if (version != PlaybackConfig::kVersion)
    playback.fail("playback.version is " + std::to_string(version) + "; this build reads version " + std::to_string(PlaybackConfig::kVersion));
  PlaybackConfig config;
  Fields analysis = playback.object("analysis");
  config.analysis.window_seconds = analysis.number("window_seconds");
  config.analysis.lowpass_hz = analysis.number("lowpass_hz");
  analysis.no_others();
  if (playback.has("pattern_clock")) {
    Fields clock = playback.object("pattern_clock");
    config.pattern_clock = PatternClock{clock.integer("bins"), clock.number("period_s")};
    clock.no_others();
  }
  Fields smoothing = playback.object("output_smoothing");
  config.output_smoothing.amount = float(smoothing.number("amount"));
  config.output_smoothing.order = smoothing.integer("order");
  smoothing.no_others();
  config.motion_gain = read_motion_gain(playback.object("motion_gain"));
  config.foot_contact_height_m = playback.number("foot_contact_height_m");
  playback.no_others();
  validate_playback_config(config, file, source);
  return config;
}

void validate_playback_config(const PlaybackConfig& config, const ModelFile& file, const std::string& source) {
  const auto fail = [&](const std::string& problem) { throw Error(source + ": playback." + problem); };
  if (!(config.analysis.window_seconds > 0 && config.analysis.window_seconds < 1))
    fail("analysis.window_seconds must be in (0, 1) seconds");
  if (!(config.analysis.lowpass_hz >= 0)) fail("analysis.lowpass_hz must be >= 0 (0: no low-pass)");

  const FcrbmDims& dims = file.model.dims;

  if (config.pattern_clock) {
    const PatternClock& clock = *config.pattern_clock;
    if (!dims.label_mode()) fail("pattern_clock is given, but the model dances to music, not patterns");
    if (clock.bins < 1 || clock.bins > kMaxPhaseBins) fail("pattern_clock.bins must be 1.." + std::to_string(kMaxPhaseBins));
    if (!(clock.period_s > 0 && clock.period_s < 60)) fail("pattern_clock.period_s must be in (0, 60) seconds");
    if (dims.labels % clock.bins)
      fail("pattern_clock: the model's " + std::to_string(dims.labels) + " labels are not patterns times " + std::to_string(clock.bins) +
           " phase bins");
  }
  const int patterns = pattern_count(dims, config);

  const OutputSmoothing& smoothing = config.output_smoothing;
  if (!(smoothing.amount >= 0 && smoothing.amount < 1)) fail("output_smoothing.amount must be in [0, 1)");
  if (smoothing.order < 1 || smoothing.order > OutputSmoothing::kMaxOrder)
    fail("output_smoothing.order must be 1.." + std::to_string(OutputSmoothing::kMaxOrder));

  // A music model's "patterns" are its styles, when it has style units.
  const std::size_t gain_patterns = config.motion_gain.per_pattern.size();
  const int styles = dims.label_mode() ? 0 : style_unit_count(file);
  if (gain_patterns > 0 && !dims.label_mode() && styles == 0)
    fail("motion_gain.per_pattern is given, but the model dances to music, not patterns");
  if (gain_patterns > 0 && int(gain_patterns) != (dims.label_mode() ? patterns : styles))
    fail("motion_gain.per_pattern has gains for " + std::to_string(gain_patterns) + (dims.label_mode() ? " patterns, the model has " : " styles, the model has ") +
         std::to_string(dims.label_mode() ? patterns : styles));
  validate_motion_gain(config.motion_gain, (source + ": playback.motion_gain").c_str(), dims.visible);

  if (!(config.foot_contact_height_m >= 0 && config.foot_contact_height_m < 1)) fail("foot_contact_height_m must be in [0, 1) metres");
}

void store_playback_config(const PlaybackConfig& config, ModelFile& file) {
  validate_playback_config(config, file, "model");
  json section = {{"version", PlaybackConfig::kVersion},
                  {"analysis", {{"window_seconds", config.analysis.window_seconds}, {"lowpass_hz", config.analysis.lowpass_hz}}},
                  {"output_smoothing", {{"amount", config.output_smoothing.amount}, {"order", config.output_smoothing.order}}},
                  {"motion_gain",
                   {{"gain", config.motion_gain.gain},
                    {"mean_seconds", config.motion_gain.mean_seconds},
                    {"per_dimension", config.motion_gain.per_dimension},
                    {"per_pattern", config.motion_gain.per_pattern}}},
                  {"foot_contact_height_m", config.foot_contact_height_m}};
  if (config.pattern_clock) section["pattern_clock"] = {{"bins", config.pattern_clock->bins}, {"period_s", config.pattern_clock->period_s}};
  file.metadata.playback = std::move(section);
}

int pattern_count(const FcrbmDims& dims, const PlaybackConfig& config) {
  return config.pattern_clock ? dims.labels / config.pattern_clock->bins : dims.labels;
}

MusicAnalysis music_analysis_of(const DescriptorConfig& config) {
  return {config.window_seconds, config.lowpass_hz};
}

DescriptorConfig descriptor_config_of(const PlaybackConfig& config, double fps) {
  DescriptorConfig descriptors;
  descriptors.fps = fps;
  descriptors.window_seconds = config.analysis.window_seconds;
  descriptors.lowpass_hz = config.analysis.lowpass_hz;
  return descriptors;
}

}  // namespace groovenet::dance
