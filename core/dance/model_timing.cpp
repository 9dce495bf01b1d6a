#include "dance/model_timing.hpp"

#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace groovenet::dance {
namespace {
constexpr const char* kClock = "beat_clock";
constexpr const char* kWarp = "tempo_warp";
constexpr const char* kLock = "tempo_lock";

// A number from an object entry of the provenance, with the entry named in the error.
double number(const nlohmann::json& object, const char* entry, const char* key, double fallback) {
  if (!object.contains(key)) return fallback;
  const nlohmann::json& value = object[key];
  if (!value.is_number()) throw Error(std::string("model: provenance.") + entry + "." + key + " must be a number");
  return value.get<double>();
}
bool flag(const nlohmann::json& object, const char* entry, const char* key, bool fallback) {
  if (!object.contains(key)) return fallback;
  const nlohmann::json& value = object[key];
  if (!value.is_boolean()) throw Error(std::string("model: provenance.") + entry + "." + key + " must be true or false");
  return value.get<bool>();
}
const nlohmann::json* entry(const ModelFile& file, const char* name) {
  const nlohmann::json& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains(name)) return nullptr;
  if (!provenance[name].is_object()) throw Error(std::string("model: provenance.") + name + " must be an object");
  return &provenance[name];
}
}  // namespace

BeatClockSettings beat_clock_settings_for(const ModelFile& file) {
  BeatClockSettings settings;
  if (const nlohmann::json* clock = entry(file, kClock)) {
    settings.tempo_prior_seconds = number(*clock, kClock, "tempo_prior_seconds", settings.tempo_prior_seconds);
    settings.tempo_prior_octaves = number(*clock, kClock, "tempo_prior_octaves", settings.tempo_prior_octaves);
    settings.octave_floor_seconds = number(*clock, kClock, "octave_floor_seconds", settings.octave_floor_seconds);
    settings.period_memory_seconds = number(*clock, kClock, "period_memory_seconds", settings.period_memory_seconds);
    if (const std::string problem = beat_clock_timing_problem(settings); !problem.empty())
      throw Error(std::string("model: provenance.") + kClock + ": " + problem);
  }
  return settings;
}

void store_beat_clock_settings(const BeatClockSettings& settings, ModelFile& file) {
  file.metadata.provenance[kClock] = {{"tempo_prior_seconds", settings.tempo_prior_seconds},
                                      {"tempo_prior_octaves", settings.tempo_prior_octaves},
                                      {"octave_floor_seconds", settings.octave_floor_seconds},
                                      {"period_memory_seconds", settings.period_memory_seconds}};
}

std::optional<TempoWarpSettings> tempo_warp_for(const ModelFile& file) {
  const nlohmann::json* warp = entry(file, kWarp);
  if (!warp) return std::nullopt;
  TempoWarpSettings settings;
  settings.reference_period_s = number(*warp, kWarp, "reference_period_s", settings.reference_period_s);
  settings.min_rate = number(*warp, kWarp, "min_rate", settings.min_rate);
  settings.max_rate = number(*warp, kWarp, "max_rate", settings.max_rate);
  settings.smoothing_seconds = number(*warp, kWarp, "smoothing_seconds", settings.smoothing_seconds);
  settings.context_between_frames = flag(*warp, kWarp, "context_between_frames", settings.context_between_frames);
  settings.cubic_display = flag(*warp, kWarp, "cubic_display", settings.cubic_display);
  try {
    TempoWarp check(file.metadata.fps > 0 ? file.metadata.fps : 25.0, settings);
  } catch (const Error& e) {
    throw Error(std::string("model: provenance.tempo_warp: ") + e.what());
  }
  return settings;
}

void store_tempo_warp(const TempoWarpSettings& settings, ModelFile& file) {
  file.metadata.provenance[kWarp] = {{"reference_period_s", settings.reference_period_s},
                                     {"min_rate", settings.min_rate},
                                     {"max_rate", settings.max_rate},
                                     {"smoothing_seconds", settings.smoothing_seconds},
                                     {"context_between_frames", settings.context_between_frames},
                                     {"cubic_display", settings.cubic_display}};
}

std::optional<TempoLockSettings> tempo_lock_for(const ModelFile& file) {
  const nlohmann::json* lock = entry(file, kLock);
  if (!lock) return std::nullopt;
  TempoLockSettings settings;
  settings.window_seconds = number(*lock, kLock, "window_seconds", settings.window_seconds);
  settings.smoothing_seconds = number(*lock, kLock, "smoothing_seconds", settings.smoothing_seconds);
  if (const std::string problem = tempo_lock_problem(settings); !problem.empty())
    throw Error(std::string("model: provenance.") + kLock + ": " + problem);
  return settings;
}

void store_tempo_lock(const std::optional<TempoLockSettings>& settings, ModelFile& file) {
  if (!settings) {
    if (file.metadata.provenance.is_object()) file.metadata.provenance.erase(kLock);
    return;
  }
  if (const std::string problem = tempo_lock_problem(*settings); !problem.empty()) throw Error("tempo lock: " + problem);
  file.metadata.provenance[kLock] = {{"window_seconds", settings->window_seconds}, {"smoothing_seconds", settings->smoothing_seconds}};
}

}  // namespace groovenet::dance
