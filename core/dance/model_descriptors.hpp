#pragma once
// The descriptor layout of a model's context, and the extractor a model's music is analysed
// with: the model's frame rate and its playback section's analysis (playback_config.hpp), after
// a check that the model's descriptor layout is the one this build computes. `generate`, `eval`
// and the page all build their extractor from this.
#include "audio/descriptor_config.hpp"
#include "model/model_file.hpp"

#include <string>
#include <vector>

namespace groovenet::dance {

// The FCRBM's every gate is linear in its context, so with z-scored descriptors the average
// music frame would switch the whole model off (gates of zero: no dynamics at all). A dancing
// model's context is therefore the descriptors followed by one unit that is always 1.
constexpr const char* kConstantContextName = "constant_one";
// DescriptorConfig::names(), then BeatClock::names() for a model with the beat clock
// (beat_clock.hpp), then the style units for a model with them (style_units.hpp), then
// kConstantContextName.
std::vector<std::string> context_layout(bool beat_clock = false, bool style = false);

// sample_rate is left for the caller to set. Throws groovenet::Error naming `source` when the
// model's layout is not one of context_layout's, or its playback section is missing or wrong.
DescriptorConfig descriptor_config_for(const ModelFile& file, const std::string& source);
// The same settings without the layout check, for a label-mode model, which takes no descriptors
// but whose page still analyses the music as its training did.
DescriptorConfig recorded_descriptor_config(const ModelFile& file, const std::string& source);
// Whether the model's context holds the beat clock's values (its layout is context_layout(true, ...)).
bool uses_beat_clock(const ModelFile& file);
// Whether the model's context holds style units (its layout is context_layout(..., true)).
bool uses_style_units(const ModelFile& file);

// Sets the model's frame rate and descriptor layout (the analysis settings go in the playback
// section: store_playback_config).
void store_descriptor_layout(double fps, ModelFile& file, bool beat_clock = false, bool style = false);

}  // namespace groovenet::dance
