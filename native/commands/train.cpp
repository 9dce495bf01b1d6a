// `groovenet train <tang-dir> -o <model.gnm>`: the whole pipeline from the dance data to a model
// the page can load: import and fit the motion, describe the songs, normalise, start the FCRBM
// from a linear predictor, train it with CD-k (training_session.hpp: checkpoints, resume, the
// curve), and with --fit-motion-gain fit its motion gains on the training songs
// (motion_gain_fitting.hpp). `--recipe FILE` reads the options from a file (the shipped models'
// recipes are in models/). The validation split (tang_takes.cpp) is never trained on.
#include "audio/descriptor_config.hpp"
#include "commands.hpp"
#include "dance/beat_clock.hpp"
#include "dance/context_projection.hpp"
#include "dance/context_selection.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/playback_config.hpp"
#include "dance/style_units.hpp"
#include "dance/training_set.hpp"
#include "model/autoregressive_init.hpp"
#include "model/cd_trainer.hpp"
#include "model/model_file.hpp"
#include "motion_gain_fitting.hpp"
#include "recipe_option.hpp"
#include "tang_take_cache.hpp"
#include "tang_takes.hpp"
#include "training_session.hpp"
#include "util/error.hpp"
#include "util/version.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

namespace groovenet::cli {
namespace {

struct TrainCommandOptions {
  std::string data;
  std::string output;
  std::string checkpoint;  // default: <output>.checkpoint
  std::vector<std::string> only;
  FcrbmDims dims{0, 200, 200, 200, 200, 12, 0, 0};
  TrainingOptions training;
  bool beat_clock = false;
  bool style_units = false;
  float style_smoothing = 0.1f;  // of the style units' one-hot (dance/style_units.hpp)
  bool init_autoregressive = false;
  AutoregressiveOptions autoregressive;
  dance::OutputSmoothing output_smoothing;
  double foot_cleanup_m = 0;  // the foot-contact clean-up's contact height (0: off)
  std::string cache = default_cache_folder();
  bool no_cache = false;
  float init_scale = 0.01f;
  std::vector<std::string> left_out_descriptors;  // descriptors kept out of the context (dance/context_selection.hpp)
  MotionGainFit gain_fit;
};

// One-step prediction passes of the curve's measures.
constexpr int kValidationIterations = 10;

void run_train(const TrainCommandOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  DescriptorConfig descriptors;
  descriptors.fps = 25.0;  // the data's own rate: the model runs at 25 fps and the page interpolates

  auto progress = [](const std::string& what, std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\rtrain: %-24s %zu/%zu", what.c_str(), done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  // The model's context: the descriptors, the beat clock's outputs, the style units and the constant unit.
  const std::size_t style_count = options.style_units ? dance::dance_styles().size() : 0;
  const int context_units = int(DescriptorConfig::size() + (options.beat_clock ? dance::BeatClock::kOutputs : 0) + style_count) + 1;
  // Descriptors to leave out are checked (unknown names, repeats) before the takes load. With the
  // beat clock its outputs follow the descriptors and may be named too.
  std::vector<std::string> context_names = DescriptorConfig::names();
  const std::vector<std::string> clock_names = dance::BeatClock::names();
  for (const std::string& name : options.left_out_descriptors)
    if (!options.beat_clock && std::find(clock_names.begin(), clock_names.end(), name) != clock_names.end())
      throw Error("train: --leave-out-descriptors " + name + ": that is a beat clock output, and the model has no clock (--beat-clock)");
  if (options.beat_clock) context_names.insert(context_names.end(), clock_names.begin(), clock_names.end());
  const dance::ContextProjection projection =
      dance::leave_out_context_rows(context_units, int(DescriptorConfig::size()), dance::descriptor_indices(options.left_out_descriptors, context_names),
                                    options.beat_clock ? int(dance::BeatClock::kOutputs) : 0);
  LoadedTakes takes = load_tang_takes(options.data, descriptors, options.only, progress, options.no_cache ? "" : options.cache);
  if (options.beat_clock) {
    // The clock runs over each take from its first frame, as the Performer runs it over a song.
    for (auto* list : {&takes.train, &takes.validation})
      for (dance::DanceTake& take : *list) {
        take.descriptors = dance::with_beat_clock(take.descriptors, take.descriptor_dimension, descriptors.fps);
        take.descriptor_dimension += dance::BeatClock::kOutputs;
      }
  }
  if (options.style_units) {
    // Each frame's style units: the take's own style, smoothed (after the clock's outputs).
    for (auto* list : {&takes.train, &takes.validation})
      for (dance::DanceTake& take : *list) {
        const std::vector<float> units = dance::smoothed_one_hot(dance::required_style_of_take(take.name), int(style_count), options.style_smoothing);
        const std::size_t frames = take.descriptors.size() / take.descriptor_dimension;
        std::vector<float> with_style;
        with_style.reserve(frames * (take.descriptor_dimension + style_count));
        for (std::size_t t = 0; t < frames; ++t) {
          const auto row = take.descriptors.begin() + std::ptrdiff_t(t * take.descriptor_dimension);
          with_style.insert(with_style.end(), row, row + std::ptrdiff_t(take.descriptor_dimension));
          with_style.insert(with_style.end(), units.begin(), units.end());
        }
        take.descriptors = std::move(with_style);
        take.descriptor_dimension += style_count;
      }
  }
  dance::TrainingSetOptions set_options;
  set_options.foot_joints = takes.foot_joints;
  set_options.raw_rows = style_count;
  const dance::TrainingSet set = dance::build_training_set(takes.train, takes.validation, options.dims.order, set_options);

  FcrbmDims dims = options.dims;
  dims.visible = int(set.motion_block.representation.dimension());
  dims.context = context_units;
  // With descriptors left out the FCRBM trains on the context rows kept, and is saved on the full
  // context with zero weights on the rest.
  const bool projected = !options.left_out_descriptors.empty();
  std::vector<TrainingSequence> train_sequences = set.train, validation_sequences = set.validation;
  if (projected) {
    train_sequences = dance::project_contexts(set.train, projection);
    validation_sequences = dance::project_contexts(set.validation, projection);
    dims.context = int(projection.q.rows());
    std::fprintf(stderr, "train: %zu of %zu context rows left out; the model trains on %d units and is saved on the full %d\n",
                 options.left_out_descriptors.size(), context_names.size(), dims.context, int(projection.q.cols()));
  }
  std::fprintf(stderr, "train: %zu training takes (%zu frames), %zu validation takes (%zu frames); D=%d K=%d H=%d F=%d N=%d\n",
               set.train.size(), set.train_frames, set.validation.size(), set.validation_frames, dims.visible, dims.context,
               dims.hidden, dims.factors, dims.order);

  ModelFile file;
  file.metadata.motion = set.motion;
  file.metadata.audio = set.audio;
  file.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  nlohmann::json takes_json = nlohmann::json::array(), validation_json = nlohmann::json::array();
  for (const auto& take : takes.train) takes_json.push_back(take.name);
  for (const auto& take : takes.validation) validation_json.push_back(take.name);
  file.metadata.provenance = {{"data", "Dance with Melody (Tang, Jia, Mao, ACM MM 2018)"},
                              {"training_takes", takes_json},
                              {"validation_takes", validation_json},
                              {"groovenet_version", version()},
                              {"init_scale", options.init_scale},
                              {"dims", {{"hidden", dims.hidden}, {"factors", dims.factors}, {"order", dims.order},
                                        {"visible", dims.visible}, {"context", context_units}}}};
  if (projected) file.metadata.provenance["context_left_out"] = options.left_out_descriptors;
  dance::store_descriptor_layout(descriptors.fps, file, options.beat_clock, options.style_units);
  if (options.style_units) {
    dance::store_style_section(dance::dance_styles(), file);
    file.metadata.provenance["style_smoothing"] = options.style_smoothing;
  }
  dance::PlaybackConfig playback;
  playback.analysis = dance::music_analysis_of(descriptors);
  playback.output_smoothing = options.output_smoothing;
  playback.foot_contact_height_m = options.foot_cleanup_m;
  dance::store_playback_config(playback, file);
  file.model = Fcrbm::initialised(dims, std::uint32_t(options.training.seed), options.init_scale);
  if (options.init_autoregressive) {
    const AutoregressiveOptions& ar = options.autoregressive;
    const AutoregressiveFit fit = initialise_autoregressive(file.model, train_sequences, dims.context - 1, ar);
    std::fprintf(stderr, "train: autoregressive start, rank %d (context %d), one-step MSE on the training frames %.4f\n", fit.rank,
                 fit.context_rank, fit.one_step_mse);
    file.metadata.provenance["autoregressive_init"] = {{"past_ridge", ar.past_ridge},   {"context_ridge", ar.context_ridge},
                                                       {"context_term", ar.context_term}, {"rank", fit.rank},
                                                       {"context_rank", fit.context_rank}, {"train_one_step_mse", fit.one_step_mse}};
  }

  TrainingSession session;
  session.command = "train";
  session.checkpoint_path = options.checkpoint.empty() ? options.output + ".checkpoint" : options.checkpoint;
  session.output_path = options.output;
  session.options = options.training;
  // The curve: CD's reconstruction, one-step prediction on a training take and on the validation
  // takes, and the free-energy gap between them (it grows as the model starts to overfit).
  session.measure = [&](const EpochReport& report, const Fcrbm& model) {
    const ValidationReport train_check = evaluate(model, {train_sequences.front()}, kValidationIterations);
    nlohmann::json row = {{"reconstruction_mse", report.reconstruction_mse}, {"train_one_step_mse", train_check.one_step_mse}};
    if (!validation_sequences.empty()) {  // none when --only names no validation take
      const ValidationReport validation = evaluate(model, validation_sequences, kValidationIterations);
      row["validation_one_step_mse"] = validation.one_step_mse;
      row["free_energy_gap"] = validation.mean_free_energy - train_check.mean_free_energy;
    }
    return row;
  };
  if (projected) {
    session.to_file = [&](const Fcrbm& model) { return dance::unfold_context(model, projection); };
    session.from_file = [&](const FcrbmParams& params) { return dance::fold_context_weights(params, projection); };
  }
  if (options.gain_fit.enabled) {
    session.finish = [&](ModelFile& trained) {
      FitMotionGainOptions fit = fit_options_for(options.gain_fit, options.data, options.output, options.cache, options.no_cache);
      fit.only = options.only;
      fit_motion_gain(trained, fit);
    };
  }
  run_training_session(session, file, train_sequences);
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60;
  std::fprintf(stderr, "train: wrote %s (%.1f min this run)\n", options.output.c_str(), minutes);
}

void register_train(CLI::App& app) {
  auto options = std::make_shared<TrainCommandOptions>();
  options->training.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  options->training.epochs = 30;
  CLI::App* command = app.add_subcommand("train", "Train a dancing FCRBM from the Tang dance data");
  add_recipe_option(*command);
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-o,--output", options->output, "model file to write (.gnm)")->required();
  command->add_option("--checkpoint", options->checkpoint, "checkpoint file, written every epoch and resumed from when it exists (default: <output>.checkpoint)");
  command->add_option("--only", options->only, "train on these takes only (folder names)");
  command->add_option("--hidden", options->dims.hidden, "hidden units")->capture_default_str();
  command->add_option("--factors", options->dims.factors, "factors of the visible-hidden interaction")->capture_default_str();
  command->add_option("--factors-a", options->dims.factors_a, "factors of the past-to-visible interaction")->capture_default_str();
  command->add_option("--factors-b", options->dims.factors_b, "factors of the past-to-hidden interaction")->capture_default_str();
  command->add_option("--order", options->dims.order, "frames of history")->capture_default_str();
  command->add_option("--epochs", options->training.epochs, "training epochs")->capture_default_str();
  command->add_option("--cd", options->training.cd_steps, "CD-k steps")->capture_default_str();
  command->add_option("--batch", options->training.batch_size, "mini-batch size in frames")->capture_default_str();
  command->add_option("--lr", options->training.lr_factors, "learning rate of the visible-hidden factors")->capture_default_str();
  command->add_option("--momentum", options->training.momentum, "momentum after the first 5 epochs")->capture_default_str();
  command->add_option("--max-update-ratio", options->training.max_update_ratio,
                      "cap on each tensor's update as a fraction of its norm (0 = none)")
      ->capture_default_str();
  command->add_option("--past-noise", options->training.past_noise, "std of the noise on the past inputs")->capture_default_str();
  command->add_option("--seed", options->training.seed, "random seed")->capture_default_str();
  command->add_option("--threads", options->training.threads, "training threads (the result does not depend on them)")->capture_default_str();
  command->add_option("--init-scale", options->init_scale,
                      "std of the initial weights (Taylor: 0.01; three-way products of such small factors learn slowly)")
      ->capture_default_str();
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes and descriptors")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit and describe every take again, and store nothing");
  command->add_option("--output-smoothing", options->output_smoothing.amount, "output smoothing the model is shown with, in [0, 1)")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  command
      ->add_option("--output-smoothing-order", options->output_smoothing.order,
                   "one-pole sections of that smoothing in cascade (dance/output_smoother.hpp)")
      ->check(CLI::Range(1, dance::OutputSmoothing::kMaxOrder))
      ->capture_default_str();
  command->add_option("--foot-cleanup", options->foot_cleanup_m,
                      "foot-contact clean-up the model is shown with: contact height in metres (dance/foot_contact.hpp; 0: off)")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  command->add_flag("--init-autoregressive", options->init_autoregressive,
                    "start the past-to-visible factors from the ridge-regression linear predictor (model/autoregressive_init.hpp)");
  command->add_option("--past-ridge", options->autoregressive.past_ridge,
                      "ridge on the past weights of that regression, per frame (like past noise of std sqrt(ridge))")
      ->capture_default_str();
  command->add_option("--context-ridge", options->autoregressive.context_ridge, "ridge on its context weights, per frame")->capture_default_str();
  command->add_flag("--init-context-term", options->autoregressive.context_term,
                    "also start a direct context-to-pose term (through an always-on hidden unit)");
  command->add_flag("--beat-clock", options->beat_clock,
                    "add the causal beat clock's onset strength, period and phase to the context (dance/beat_clock.hpp)");
  command->add_flag("--style-units", options->style_units,
                    "add one context unit per dance style, set in training to the take's own style (dance/style_units.hpp)");
  command->add_option("--style-smoothing", options->style_smoothing,
                      "with --style-units: the share of each take's style spread evenly over all styles")
      ->check(CLI::Range(0.0, 0.99))
      ->capture_default_str();
  command->add_option("--leave-out-descriptors", options->left_out_descriptors,
                      "keep these descriptors out of the context, e.g. tristimulus_1 dissonance (dance/context_selection.hpp; "
                      "names as `features` writes them; with --beat-clock also its outputs: onset_strength, beat_period, "
                      "beat_phase.sin, beat_phase.cos); the saved model takes the full context with zero weights on them");
  add_motion_gain_fit_options(*command, options->gain_fit);
  command->callback([options] { run_train(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_train);

}  // namespace groovenet::cli
