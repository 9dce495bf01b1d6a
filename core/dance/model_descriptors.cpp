#include "dance/model_descriptors.hpp"

#include "util/error.hpp"

namespace groovenet::dance {

DescriptorConfig descriptor_config_for(const ModelFile& file, const std::string& source) {
  if (file.model.dims.label_mode()) throw Error(source + ": a label-mode model takes no descriptors");
  const std::vector<std::string> ours = DescriptorConfig::names();
  const std::vector<std::string>& theirs = file.metadata.descriptor_layout;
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

void store_descriptor_config(const DescriptorConfig& config, ModelFile& file) {
  file.metadata.fps = config.fps;
  file.metadata.descriptor_layout = DescriptorConfig::names();
  file.metadata.provenance["descriptor_window_seconds"] = config.window_seconds;
  file.metadata.provenance["lowpass_hz"] = config.lowpass_hz;
}

}  // namespace groovenet::dance
