#include "dance/model_descriptors.hpp"

#include "audio/descriptor_layout_json.hpp"
#include "dance/beat_clock.hpp"
#include "util/error.hpp"

namespace groovenet::dance {
namespace {
constexpr const char* kOversampling = "descriptor_oversampling";
}  // namespace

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
  return recorded_descriptor_config(file, source);
}

DescriptorConfig recorded_descriptor_config(const ModelFile& file, const std::string& source) {
  DescriptorConfig config;
  config.fps = file.metadata.fps;
  const nlohmann::json& provenance = file.metadata.provenance;
  config.window_seconds = provenance.value("descriptor_window_seconds", config.window_seconds);
  config.lowpass_hz = provenance.value("lowpass_hz", config.lowpass_hz);
  // Models trained before oversampling existed analysed one window per frame.
  if (provenance.is_object() && provenance.contains(kOversampling)) {
    const std::optional<std::size_t> oversampling = oversampling_from_json(provenance[kOversampling]);
    if (!oversampling) throw Error(source + ": provenance." + kOversampling + " must be " + oversampling_rule());
    config.oversampling = *oversampling;
  }
  return config;
}

void store_descriptor_config(const DescriptorConfig& config, ModelFile& file, bool beat_clock) {
  file.metadata.fps = config.fps;
  file.metadata.descriptor_layout = context_layout(beat_clock);
  file.metadata.provenance["descriptor_window_seconds"] = config.window_seconds;
  file.metadata.provenance["lowpass_hz"] = config.lowpass_hz;
  file.metadata.provenance[kOversampling] = config.oversampling;
}

namespace {
constexpr const char* kRunningSeconds = "context_running_seconds";
constexpr const char* kFootCleanup = "foot_cleanup_height_m";
constexpr const char* kFootCleanupTurns = "foot_cleanup_turns";
constexpr const char* kOutputSmoothing = "output_smoothing";
constexpr const char* kOutputSmoothingOrder = "output_smoothing_order";
constexpr const char* kMotionGain = "motion_gain";

// The number stored in the provenance under `key`, or 0 when there is none. Throws
// "model: provenance.<key> must be <rule>" when it is not a number or `valid` refuses it.
template <class Valid>
double optional_provenance_number(const ModelFile& file, const char* key, Valid valid, const char* rule) {
  const auto& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains(key)) return 0.0;
  const auto& value = provenance[key];
  if (!value.is_number() || !valid(value.get<double>())) throw Error(std::string("model: provenance.") + key + " must be " + rule);
  return value.get<double>();
}

bool in_unit_interval(double x) { return x >= 0 && x < 1; }
}  // namespace

double context_running_seconds(const ModelFile& file) {
  return optional_provenance_number(file, kRunningSeconds, [](double x) { return x >= 0; }, "a number >= 0");
}

void store_context_running_seconds(double seconds, ModelFile& file) {
  if (seconds > 0) file.metadata.provenance[kRunningSeconds] = seconds;
}

OutputSmoothing output_smoothing_for(const ModelFile& file) {
  OutputSmoothing smoothing;
  smoothing.amount = float(optional_provenance_number(file, kOutputSmoothing, in_unit_interval, "a number in [0, 1)"));
  const auto& provenance = file.metadata.provenance;
  if (provenance.is_object() && provenance.contains(kOutputSmoothingOrder)) {
    const auto& order = provenance[kOutputSmoothingOrder];
    if (!order.is_number_integer() || order.get<long long>() < 1 || order.get<long long>() > OutputSmoothing::kMaxOrder)
      throw Error(std::string("model: provenance.") + kOutputSmoothingOrder + " must be an integer from 1 to " +
                  std::to_string(OutputSmoothing::kMaxOrder));
    smoothing.order = order.get<int>();
  }
  return smoothing;
}

void store_output_smoothing(const OutputSmoothing& smoothing, ModelFile& file) {
  validate_output_smoothing(smoothing, "model");
  file.metadata.provenance[kOutputSmoothing] = smoothing.amount;
  file.metadata.provenance[kOutputSmoothingOrder] = smoothing.order;
}

MotionGain motion_gain_for(const ModelFile& file, long dimension) {
  MotionGain settings;
  const auto& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains(kMotionGain)) return settings;
  const auto& entry = provenance[kMotionGain];
  const std::string where = std::string("model: provenance.") + kMotionGain;
  if (!entry.is_object()) throw Error(where + " must be an object");
  const auto number = [&](const char* key) {
    if (!entry.contains(key) || !entry[key].is_number()) throw Error(where + "." + key + " must be a number");
    return entry[key].get<float>();
  };
  settings.gain = number("gain");
  settings.mean_seconds = number("mean_seconds");
  const auto numbers = [&](const nlohmann::json& gains, const std::string& key) {
    if (!gains.is_array()) throw Error(where + "." + key + " must be an array of numbers");
    std::vector<float> values;
    for (const auto& gain : gains) {
      if (!gain.is_number()) throw Error(where + "." + key + " holds a non-number: " + gain.dump());
      values.push_back(gain.get<float>());
    }
    return values;
  };
  if (entry.contains("per_dimension")) settings.per_dimension = numbers(entry["per_dimension"], "per_dimension");
  if (entry.contains("per_pattern")) {
    const auto& patterns = entry["per_pattern"];
    if (!patterns.is_array()) throw Error(where + ".per_pattern must be an array of arrays of numbers");
    for (std::size_t p = 0; p < patterns.size(); ++p)
      settings.per_pattern.push_back(numbers(patterns[p], "per_pattern[" + std::to_string(p) + "]"));
  }
  validate_motion_gain(settings, "model", dimension);
  return settings;
}

void store_motion_gain(const MotionGain& settings, ModelFile& file) {
  validate_motion_gain(settings, "model", file.model.dims.visible);
  if (!settings.enabled()) {
    if (file.metadata.provenance.is_object()) file.metadata.provenance.erase(kMotionGain);
    return;
  }
  file.metadata.provenance[kMotionGain] = {
      {"gain", settings.gain}, {"mean_seconds", settings.mean_seconds}, {"per_dimension", settings.per_dimension}};
  if (!settings.per_pattern.empty()) file.metadata.provenance[kMotionGain]["per_pattern"] = settings.per_pattern;
}

FootCleanupSettings foot_cleanup_for(const ModelFile& file) {
  FootCleanupSettings settings;
  settings.contact_height = optional_provenance_number(file, kFootCleanup, in_unit_interval, "a number of metres in [0, 1)");
  const auto& provenance = file.metadata.provenance;
  if (provenance.is_object() && provenance.contains(kFootCleanup) && provenance.contains(kFootCleanupTurns)) {
    // Models written before TurnHold::two_feet stored true (every turn held) or false.
    const auto& turns = provenance[kFootCleanupTurns];
    if (turns.is_boolean()) {
      settings.turns = turns.get<bool>() ? TurnHold::always : TurnHold::none;
    } else {
      const std::string bad = std::string("model: provenance.") + kFootCleanupTurns + " must be none, two-feet or always";
      if (!turns.is_string()) throw Error(bad);
      try {
        settings.turns = turn_hold_from_name(turns.get<std::string>());
      } catch (const Error&) {
        throw Error(bad + ", got '" + turns.get<std::string>() + "'");
      }
    }
  }
  return settings;
}

void store_foot_cleanup(const FootCleanupSettings& settings_m, ModelFile& file) {
  if (!(settings_m.contact_height > 0)) return;
  file.metadata.provenance[kFootCleanup] = settings_m.contact_height;
  file.metadata.provenance[kFootCleanupTurns] = turn_hold_name(settings_m.turns);
}

}  // namespace groovenet::dance
