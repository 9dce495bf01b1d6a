#include "audio/descriptor_layout_json.hpp"

#include "util/error.hpp"

namespace groovenet {

nlohmann::json descriptor_layout_to_json(const DescriptorConfig& config) {
  return {{"fps", config.fps},
          {"window_seconds", config.window_seconds},
          {"lowpass_hz", config.lowpass_hz},
          {"delay_frames", config.delay_frames()},
          {"oversampling", config.oversampling},
          {"names", DescriptorConfig::names()}};
}

std::optional<std::size_t> oversampling_from_json(const nlohmann::json& value) {
  if (!value.is_number_unsigned()) return std::nullopt;
  const auto oversampling = value.get<std::size_t>();
  if (oversampling < 1 || oversampling > DescriptorConfig::kMaxOversampling) return std::nullopt;
  return oversampling;
}

std::string oversampling_rule() { return "a whole number 1.." + std::to_string(DescriptorConfig::kMaxOversampling); }

DescriptorConfig descriptor_layout_from_json(const nlohmann::json& layout, const std::string& source) {
  const std::string where = source + ": descriptor layout";
  if (!layout.is_object()) throw Error(where + " is not a JSON object");
  auto number = [&](const char* field) {
    if (!layout.contains(field) || !layout[field].is_number()) {
      throw Error(where + ": field '" + field + "' is missing or not a number");
    }
    return layout[field].get<double>();
  };
  DescriptorConfig config;
  config.fps = number("fps");
  config.window_seconds = number("window_seconds");
  config.lowpass_hz = number("lowpass_hz");
  const double delay = number("delay_frames");
  if (delay < 0 || delay > 1000 || delay != double(std::size_t(delay))) {
    throw Error(where + ": field 'delay_frames' must be a whole number 0..1000");
  }
  config.lowpass_delay_frames = std::size_t(delay);
  // Layouts written before oversampling existed analysed one window per frame.
  if (layout.contains("oversampling")) {
    const std::optional<std::size_t> oversampling = oversampling_from_json(layout["oversampling"]);
    if (!oversampling) throw Error(where + ": field 'oversampling' must be " + oversampling_rule());
    config.oversampling = *oversampling;
  }
  try {
    config.validate();
  } catch (const Error& error) {
    throw Error(where + ": " + error.what());
  }
  if (config.delay_frames() != std::size_t(delay)) {
    throw Error(where + ": 'delay_frames' is " + std::to_string(std::size_t(delay)) +
                " but 'lowpass_hz' 0 means no filter");
  }
  if (!layout.contains("names") || !layout["names"].is_array()) {
    throw Error(where + ": field 'names' is missing or not an array");
  }
  const auto expected = DescriptorConfig::names();
  const auto& names = layout["names"];
  for (std::size_t i = 0; i < std::max(names.size(), expected.size()); ++i) {
    const std::string stored = i < names.size() && names[i].is_string() ? names[i].get<std::string>() : "(none)";
    const std::string ours = i < expected.size() ? expected[i] : "(none)";
    if (stored != ours) {
      throw Error(where + ": descriptor " + std::to_string(i) + " is '" + stored + "', this build has '" + ours +
                  "' there (" + std::to_string(names.size()) + " stored, " + std::to_string(expected.size()) +
                  " in this build)");
    }
  }
  return config;
}

}  // namespace groovenet
