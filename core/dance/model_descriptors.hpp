#pragma once
// The descriptor extractor settings a model was trained with, from its header: the same frame
// rate, window, low-pass and oversampling, and a check that the model's descriptor layout is the
// one this build computes. Training, `generate` and the page all build their extractor from this.
#include "audio/descriptor_config.hpp"
#include "dance/foot_contact.hpp"
#include "dance/motion_gain.hpp"
#include "dance/output_smoother.hpp"
#include "model/model_file.hpp"

#include <string>

namespace groovenet::dance {

// The FCRBM's every gate is linear in its context, so with z-scored descriptors the average
// music frame would switch the whole model off (gates of zero: no dynamics at all). A dancing
// model's context is therefore the descriptors followed by one unit that is always 1.
constexpr const char* kConstantContextName = "constant_one";
// DescriptorConfig::names(), then BeatClock::names() for a model with the beat clock
// (beat_clock.hpp), then kConstantContextName.
std::vector<std::string> context_layout(bool beat_clock = false);

// sample_rate is left for the caller to set. Throws groovenet::Error naming `source` when the
// model's layout is neither context_layout(false) nor context_layout(true).
DescriptorConfig descriptor_config_for(const ModelFile& file, const std::string& source);
// The same settings without the layout check, for a label-mode model, which takes no descriptors
// but whose page still analyses the music as its training did. Oversampling 1 when the header
// has none (files written before it existed); throws naming `source` for a value outside 1..16.
DescriptorConfig recorded_descriptor_config(const ModelFile& file, const std::string& source);
// Whether the model's context holds the beat clock's values (its layout is context_layout(true)).
bool uses_beat_clock(const ModelFile& file);

// Stores the settings in the provenance header entry (the inverse of the above).
void store_descriptor_config(const DescriptorConfig& config, ModelFile& file, bool beat_clock = false);

// The time constant of the running (per-song) context normalisation, seconds; 0 when the model
// uses the training set's fixed statistics (context_normaliser.hpp).
double context_running_seconds(const ModelFile& file);
void store_context_running_seconds(double seconds, ModelFile& file);

// The output smoothing a model is meant to be shown with (Performer::set_output_smoothing): the
// header's output_smoothing (0, off, when absent) and output_smoothing_order (1 when absent, as
// in the files written before it existed).
OutputSmoothing output_smoothing_for(const ModelFile& file);
void store_output_smoothing(const OutputSmoothing& smoothing, ModelFile& file);

// The motion gain a model is meant to be shown with (Performer::set_motion_gain): the header's
// motion_gain entry ({"gain", "mean_seconds", "per_dimension"}, and for a pattern model
// "per_pattern", an array of per-dimension arrays), off when absent. `dimension` is the model's
// visible count, which per_dimension and every pattern's gains must match.
MotionGain motion_gain_for(const ModelFile& file, long dimension);
void store_motion_gain(const MotionGain& settings, ModelFile& file);

// The foot-contact clean-up a model is meant to be shown with (foot_contact.hpp), its contact
// height in metres; height 0 when it has none.
FootCleanupSettings foot_cleanup_for(const ModelFile& file);
void store_foot_cleanup(const FootCleanupSettings& settings_m, ModelFile& file);

}  // namespace groovenet::dance
