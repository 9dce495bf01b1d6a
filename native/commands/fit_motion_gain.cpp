// `groovenet fit-motion-gain <tang-dir> -m <model.gnm> -o <out.gnm>`: fits the model's
// per-dimension motion gains (core/dance/motion_gain_fit.hpp) on the training takes, never the
// validation split: the model dances to each training take's song, and each dimension of what it
// shows (with the output smoothing it will be shown with, --smoothing) is set against the real
// dancer's on that song. The output is the model with the gains and that smoothing in its header,
// which the Performer, generate, eval and the page then apply.
#include "commands.hpp"
#include "console_progress.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/motion_gain_fit.hpp"
#include "generation_options.hpp"
#include "model_io.hpp"
#include "tang_take_cache.hpp"
#include "tang_takes.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {

struct FitMotionGainOptions {
  std::string data, model, output;
  std::vector<std::string> only;  // restrict to these take folders (the validation ones are never used)
  double seconds = 30;
  float mean_seconds = dance::MotionGain{}.mean_seconds;
  float max_gain = 3;
  GenerationOptions generation;
  std::string cache = default_cache_folder();
  bool no_cache = false;
};

void run_fit_motion_gain(const FitMotionGainOptions& options) {
  ModelFile file = load_model_file(options.model);
  if (file.model.dims.labels > 0) throw Error(options.model + ": a pattern model dances to labels, not songs; there is nothing to fit it on");
  GenerationOptions generation = options.generation;
  generation.no_fitted_gains = true;  // the model's own dance, as the smoothing shows it
  generation.motion_gain = 1;
  const std::unique_ptr<dance::Performer> performer = make_performer(file, options.model, generation);
  const std::size_t dimension = DescriptorConfig::size();
  if (performer->descriptor_dimension() != dimension) throw Error(options.model + ": the model's descriptors are not the extractor's layout");
  const double fps = performer->fps();

  const Progress progress = console_progress("fit-motion-gain");
  const LoadedTakes takes = load_tang_takes(options.data, dance::descriptor_config_for(file, options.model), options.only, progress,
                                            options.no_cache ? "" : options.cache);
  if (takes.train.empty()) throw Error(options.data + ": no training take to fit on");
  const motion::MotionRepresentation& representation = performer->motion_block().representation;
  const auto visible = Eigen::Index(representation.dimension());
  if (visible != file.model.dims.visible) throw Error(options.model + ": its representation and its FCRBM disagree on the dimensions");

  dance::DeviationStatistics real(visible, fps, options.mean_seconds), generated(visible, fps, options.mean_seconds);
  std::size_t done = 0;
  for (const dance::DanceTake& take : takes.train) {
    if (take.motion.skeleton.joint_count() != performer->joint_count())
      throw Error(options.model + ": its skeleton has " + std::to_string(performer->joint_count()) + " joints, " + take.name + "'s " +
                  std::to_string(take.motion.skeleton.joint_count()) + "; was it trained on this data?");
    const motion::FeatureClip clip = representation.encode(take.motion);
    const auto frames = std::min<std::size_t>({std::size_t(clip.frames.rows()), take.descriptors.size() / dimension,
                                              std::size_t(std::lround(options.seconds * fps))});
    real.restart();
    generated.restart();
    performer->reset();
    for (std::size_t t = 0; t < frames; ++t) {
      real.add(clip.frames.row(Eigen::Index(t)).transpose());
      performer->step(take.descriptors.data() + t * dimension);
      generated.add(performer->shown_features());
    }
    progress("dancing the training songs", ++done, takes.train.size());
  }

  dance::MotionGain fitted;
  fitted.mean_seconds = options.mean_seconds;
  fitted.per_dimension = dance::fit_motion_gains(real, generated, options.max_gain);
  dance::store_motion_gain(fitted, file);
  // The gains hold for the smoothing they were fitted at: the model is stored with it.
  dance::store_output_smoothing(performer->output_smoothing(), file);
  file.metadata.provenance["motion_gain_fit"] = {{"takes", takes.train.size()}, {"seconds_per_take", options.seconds},
                                                 {"frames", generated.frames()}, {"max_gain", options.max_gain}};
  save_model_file(options.output, file);

  // What was fitted: the spread, and the dimensions changed most either way.
  const std::vector<std::string> names = representation.names();
  std::vector<std::size_t> order(names.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitted.per_dimension[a] < fitted.per_dimension[b]; });
  std::fprintf(stderr, "fit-motion-gain: %ld frames of %zu training takes; gains %.2f (%s) to %.2f (%s), median %.2f\n",
               generated.frames(), takes.train.size(), fitted.per_dimension[order.front()], names[order.front()].c_str(),
               fitted.per_dimension[order.back()], names[order.back()].c_str(), fitted.per_dimension[order[order.size() / 2]]);
  std::fprintf(stderr, "fit-motion-gain: wrote %s\n", options.output.c_str());
}

void register_fit_motion_gain(CLI::App& app) {
  auto options = std::make_shared<FitMotionGainOptions>();
  CLI::App* command = app.add_subcommand(
      "fit-motion-gain", "Fit a model's per-dimension motion gains on the training takes, so its moves are as large as the real dancers'");
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-m,--model", options->model, "model file (.gnm)")->required();
  command->add_option("-o,--output", options->output, "model file to write, with the gains (.gnm)")->required();
  command->add_option("--only", options->only, "fit on these training takes only (folder names)");
  command->add_option("--seconds", options->seconds, "seconds of each training take to dance and compare")
      ->check(CLI::Range(5.0, 3600.0))
      ->capture_default_str();
  command->add_option("--mean-seconds", options->mean_seconds, "time constant of the running mean the deviations are measured from")
      ->check(CLI::Range(0.04, double(dance::MotionGain::kMaxMeanSeconds)))
      ->capture_default_str();
  command->add_option("--max-gain", options->max_gain, "largest gain a dimension may get")
      ->check(CLI::Range(1.0, double(dance::MotionGain::kMaxGain)))
      ->capture_default_str();
  command->add_option("--gibbs", options->generation.gibbs, "Gibbs iterations per frame")->capture_default_str();
  command->add_option("--smoothing", options->generation.smoothing,
                      "output smoothing to fit at and to store with the gains, in [0, 1) (default: the model's)");
  command->add_option("--smoothing-order", options->generation.smoothing_order,
                      "its one-pole sections in cascade (default: the model's)")
      ->check(CLI::Range(1, dance::OutputSmoothing::kMaxOrder));
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit the takes again, and store nothing");
  command->callback([options] { run_fit_motion_gain(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_fit_motion_gain);

}  // namespace groovenet::cli
