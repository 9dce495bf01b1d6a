#pragma once
// How a model is meant to be shown: every setting the Performer applies around the FCRBM, kept in
// one versioned section of the model file's header,
//   "playback": {"version": 1, "analysis": {...}, "output_smoothing": {...}, "motion_gain": {...},
//                "foot_contact_height_m": h, and for a pattern model with one, "pattern_clock": {...}}
// read and checked here and nowhere else. Training writes it; fit-motion-gain rewrites it; the
// CLI's generation options override fields of it before the Performer is built. The provenance
// records how the model was trained and is never read for playback.
#include "audio/descriptor_config.hpp"
#include "dance/motion_gain.hpp"
#include "dance/output_smoother.hpp"
#include "dance/pattern_clock.hpp"
#include "model/model_file.hpp"

#include <optional>
#include <string>

namespace groovenet::dance {

// How the music is analysed into descriptor frames for the model (DescriptorConfig's window and
// low-pass; the frame rate is the model's fps). A pattern model takes no descriptors, but the
// page still analyses the music with these settings for its frame clock.
struct MusicAnalysis {
  double window_seconds = DescriptorConfig{}.window_seconds;
  double lowpass_hz = DescriptorConfig{}.lowpass_hz;
};

struct PlaybackConfig {
  static constexpr int kVersion = 1;
  MusicAnalysis analysis;
  // A pattern model whose labels are patterns times beat-phase bins (pattern_clock.hpp).
  std::optional<PatternClock> pattern_clock;
  OutputSmoothing output_smoothing;
  MotionGain motion_gain;
  double foot_contact_height_m = 0;  // foot-contact clean-up (foot_contact.hpp); 0: off
};

// The model's playback section, checked against the model (the pattern clock and per-pattern
// gains against its labels, per-dimension gains against its visible units). Throws groovenet::Error naming `source` and the field
// ("model.gnm: playback.output_smoothing.order must be an integer 1..4").
PlaybackConfig playback_config_for(const ModelFile& file, const std::string& source);
// The same checks on a config about to be used or stored for `file`.
void validate_playback_config(const PlaybackConfig& config, const ModelFile& file, const std::string& source);
// The patterns a model dances: its labels, or with a pattern clock its labels over the clock's
// phase bins; 0 for a music model. For a config that passed validate_playback_config.
int pattern_count(const FcrbmDims& dims, const PlaybackConfig& config);
// Writes the section (after validate_playback_config), replacing any earlier one.
void store_playback_config(const PlaybackConfig& config, ModelFile& file);

// The part of a descriptor configuration that the playback section keeps.
MusicAnalysis music_analysis_of(const DescriptorConfig& config);
// The extractor settings for the model: its fps and the section's analysis (sample_rate is left
// for the caller to set).
DescriptorConfig descriptor_config_of(const PlaybackConfig& config, double fps);

}  // namespace groovenet::dance
