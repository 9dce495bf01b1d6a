// `groovenet model-info <file.gnm>...`: loads each model or checkpoint file with the full
// checks of the loader and prints its sizes, frame rate, (for a checkpoint) the epochs done, and
// the playback settings, checked as the Performer checks them.
// Exit status 1 with the loader's message (file name and problem) for the first bad file.
#include "commands.hpp"
#include "dance/playback_config.hpp"
#include "model_io.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {
void run_model_info(const std::vector<std::string>& paths) {
  for (const std::string& path : paths) {
    const ModelFile file = load_model_file(path);
    const FcrbmDims& d = file.model.dims;
    std::printf("%s: FCRBM D=%d H=%d F=%d FA=%d FB=%d N=%d K=%d labels=%d, %g fps", path.c_str(), d.visible, d.hidden, d.factors,
                d.factors_a, d.factors_b, d.order, d.context, d.labels, file.metadata.fps);
    if (file.training) std::printf(", checkpoint after %d epochs", file.training->epochs_done);
    std::printf("\n");
    if (!file.metadata.playback.is_null()) {
      const dance::PlaybackConfig playback = dance::playback_config_for(file, path);
      std::printf("%s: playback: output smoothing %g in %d sections, motion gain %g%s, foot contact %g m%s\n", path.c_str(),
                  double(playback.output_smoothing.amount), playback.output_smoothing.order, double(playback.motion_gain.gain),
                  playback.motion_gain.per_dimension.empty() && playback.motion_gain.per_pattern.empty() ? "" : " with fitted gains",
                  playback.foot_contact_height_m,
                  playback.pattern_clock ? (", pattern clock of " + std::to_string(playback.pattern_clock->bins) + " bins").c_str() : "");
    }
  }
}

void register_model_info(CLI::App& app) {
  auto paths = std::make_shared<std::vector<std::string>>();
  CLI::App* command = app.add_subcommand("model-info", "check and describe model or checkpoint files (.gnm)");
  command->add_option("files", *paths, "model files")->required();
  command->callback([paths] { run_model_info(*paths); });
}
}  // namespace

GROOVENET_COMMAND(register_model_info);

}  // namespace groovenet::cli
