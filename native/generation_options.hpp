#pragma once
// The generation settings that `generate`, `eval`, `eval-patterns`, `soak` and `fit-motion-gain`
// share: one set of options, one way to build the Performer from them. Each playback setting
// given overrides that field of the model's playback section (dance/playback_config.hpp) and
// keeps the others; the names are train's, which writes them.
#include "dance/performer.hpp"
#include "model/model_file.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace groovenet::cli {

struct GenerationOptions {
  int gibbs = 30;
  std::uint32_t seed = 1;
  float init_noise = DancerOptions{}.init_noise;
  float output_smoothing = -1;      // < 0: the model's own
  int output_smoothing_order = 0;   // 0: the model's own
  float motion_gain = -1;           // < 0: the model's own (dance/motion_gain.hpp)
  float motion_gain_seconds = -1;   // < 0: the model's own
  bool no_fitted_gains = false;     // drop the model's per-dimension (or per-pattern) gains
  double foot_cleanup_m = -1;       // < 0: the model's own
  std::string style;                // a model with style units: dance this style (empty: every style alike)
};

void add_generation_options(CLI::App& command, GenerationOptions& options);
// Only the output smoothing's two options (fit-motion-gain, which fits the rest itself).
void add_output_smoothing_options(CLI::App& command, GenerationOptions& options);

// The model's playback section with the options' overrides; `source` names the model in errors.
dance::PlaybackConfig playback_config(const ModelFile& file, const std::string& source, const GenerationOptions& options);
// A Performer for the model with these settings (and --style's, if given).
std::unique_ptr<dance::Performer> make_performer(const ModelFile& file, const std::string& source, const GenerationOptions& options);
// Sets the performer's style to `style` alone (one of performer.styles()); throws groovenet::Error
// naming `source` for a model without style units or another name.
void set_fixed_style(dance::Performer& performer, const std::string& style, const std::string& source);

}  // namespace groovenet::cli
