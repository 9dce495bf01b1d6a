#include "dance/model_descriptors.hpp"

#include "dance/beat_clock.hpp"
#include "dance/playback_config.hpp"
#include "dance/style_units.hpp"
#include "util/error.hpp"

#include <algorithm>

namespace groovenet::dance {

std::vector<std::string> context_layout(bool beat_clock, bool style) {
  std::vector<std::string> layout = DescriptorConfig::names();
  if (beat_clock)
    for (const std::string& name : BeatClock::names()) layout.push_back(name);
  if (style)
    for (const std::string& name : dance_styles()) layout.push_back(style_unit_name(name));
  layout.push_back(kConstantContextName);
  return layout;
}

namespace {
bool has_name(const ModelFile& file, const std::string& name) {
  const std::vector<std::string>& layout = file.metadata.descriptor_layout;
  return std::find(layout.begin(), layout.end(), name) != layout.end();
}
// The layout of the kind the model's seems to be, for the check and its message.
std::vector<std::string> layout_of_kind(const ModelFile& file) {
  return context_layout(has_name(file, BeatClock::names().front()), has_name(file, style_unit_name(dance_styles().front())));
}
}  // namespace

bool uses_beat_clock(const ModelFile& file) {
  return file.metadata.descriptor_layout == context_layout(true, false) || file.metadata.descriptor_layout == context_layout(true, true);
}

bool uses_style_units(const ModelFile& file) {
  return file.metadata.descriptor_layout == context_layout(false, true) || file.metadata.descriptor_layout == context_layout(true, true);
}

DescriptorConfig descriptor_config_for(const ModelFile& file, const std::string& source) {
  if (file.model.dims.label_mode()) throw Error(source + ": a label-mode model takes no descriptors");
  const std::vector<std::string>& theirs = file.metadata.descriptor_layout;
  // The error compares with the layout of the same kind (with or without the beat clock, the style units).
  const std::vector<std::string> ours = layout_of_kind(file);
  if (theirs != ours) {
    std::size_t i = 0;
    while (i < theirs.size() && i < ours.size() && theirs[i] == ours[i]) ++i;
    throw Error(source + ": the model's descriptor layout differs from this build's at value " + std::to_string(i) + " ('" +
                (i < theirs.size() ? theirs[i] : "end") + "' in the model, '" + (i < ours.size() ? ours[i] : "end") + "' here)");
  }
  return recorded_descriptor_config(file, source);
}

DescriptorConfig recorded_descriptor_config(const ModelFile& file, const std::string& source) {
  return descriptor_config_of(playback_config_for(file, source), file.metadata.fps);
}

void store_descriptor_layout(double fps, ModelFile& file, bool beat_clock, bool style) {
  file.metadata.fps = fps;
  file.metadata.descriptor_layout = context_layout(beat_clock, style);
}

}  // namespace groovenet::dance
