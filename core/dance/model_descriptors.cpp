#include "dance/model_descriptors.hpp"

#include "dance/beat_clock.hpp"
#include "util/error.hpp"

namespace groovenet::dance {

std::vector<std::string> context_layout(bool beat_clock) {
  std::vector<std::string> layout = DescriptorConfig::names();
  if (beat_clock)
    for (const std::string& name : BeatClock::names()) layout.push_back(name);
  layout.push_back(kConstantContextName);
  return layout;
}

bool uses_beat_clock(const ModelFile& file) { return file.metadata.descriptor_layout == context_layout(true); }

DescriptorConfig descriptor_config_for(const ModelFile& file, const std::string& source) {
  if (file.model.dims.label_mode()) throw Error(source + ": a label-mode model takes no descriptors");
  const std::vector<std::string>& theirs = file.metadata.descriptor_layout;
  // The error compares with the layout of the same kind (with or without the beat clock).
  const std::vector<std::string> ours = context_layout(theirs.size() >= context_layout(true).size());
  if (theirs != ours) {
    std::size_t i = 0;
    while (i < theirs.size() && i < ours.size() && theirs[i] == ours[i]) ++i;
    throw Error(source + ": the model's descriptor layout differs from this build's at value " + std::to_string(i) + " ('" +
                (i < theirs.size() ? theirs[i] : "end") + "' in the model, '" + (i < ours.size() ? ours[i] : "end") + "' here)");
  }
  DescriptorConfig config;
  config.fps = file.metadata.fps;
  const nlohmann::json& provenance = file.metadata.provenance;
  config.window_seconds = provenance.value("descriptor_window_seconds", config.window_seconds);
  config.lowpass_hz = provenance.value("lowpass_hz", config.lowpass_hz);
  return config;
}

void store_descriptor_config(const DescriptorConfig& config, ModelFile& file, bool beat_clock) {
  file.metadata.fps = config.fps;
  file.metadata.descriptor_layout = context_layout(beat_clock);
  file.metadata.provenance["descriptor_window_seconds"] = config.window_seconds;
  file.metadata.provenance["lowpass_hz"] = config.lowpass_hz;
}

namespace {
constexpr const char* kRunningSeconds = "context_running_seconds";
}

double context_running_seconds(const ModelFile& file) {
  const auto& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains(kRunningSeconds)) return 0.0;
  const auto& value = provenance[kRunningSeconds];
  if (!value.is_number() || !(value.get<double>() >= 0)) throw Error(std::string("model: provenance.") + kRunningSeconds + " must be a number >= 0");
  return value.get<double>();
}

void store_context_running_seconds(double seconds, ModelFile& file) {
  if (seconds > 0) file.metadata.provenance[kRunningSeconds] = seconds;
}

float output_smoothing_for(const ModelFile& file) {
  const auto& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains("output_smoothing")) return 0.0f;
  const auto& value = provenance["output_smoothing"];
  if (!value.is_number() || !(value.get<double>() >= 0 && value.get<double>() < 1))
    throw Error("model: provenance.output_smoothing must be a number in [0, 1)");
  return value.get<float>();
}

void store_output_smoothing(float smoothing, ModelFile& file) { file.metadata.provenance["output_smoothing"] = smoothing; }

namespace {
constexpr const char* kFootCleanup = "foot_cleanup_height_m";
constexpr const char* kFootCleanupTurns = "foot_cleanup_turns";
}  // namespace

FootCleanupSettings foot_cleanup_for(const ModelFile& file) {
  FootCleanupSettings settings;
  const auto& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains(kFootCleanup)) return settings;
  const auto& height = provenance[kFootCleanup];
  if (!height.is_number() || !(height.get<double>() >= 0 && height.get<double>() < 1)) {
    throw Error(std::string("model: provenance.") + kFootCleanup + " must be a number of metres in [0, 1)");
  }
  settings.contact_height = height.get<double>();
  if (provenance.contains(kFootCleanupTurns)) {
    if (!provenance[kFootCleanupTurns].is_boolean()) throw Error(std::string("model: provenance.") + kFootCleanupTurns + " must be true or false");
    settings.hold_turns = provenance[kFootCleanupTurns].get<bool>();
  }
  return settings;
}

void store_foot_cleanup(const FootCleanupSettings& settings_m, ModelFile& file) {
  if (!(settings_m.contact_height > 0)) return;
  file.metadata.provenance[kFootCleanup] = settings_m.contact_height;
  file.metadata.provenance[kFootCleanupTurns] = settings_m.hold_turns;
}

}  // namespace groovenet::dance
