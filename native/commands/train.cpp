// `groovenet train <tang-dir> -o <model.gnm>`: the whole pipeline from the dance data to a model
// the page can load: import and fit the motion, describe the songs, normalise, train the FCRBM
// with CD-k (both cores), measure the validation takes every epoch, checkpoint every epoch
// (a killed run resumes where it stopped with nothing lost), and write the training curve.
// The validation split (tang_takes.cpp) is never trained on.
#include "audio/descriptor_config.hpp"
#include "commands.hpp"
#include "dance/beat_clock.hpp"
#include "dance/context_pca.hpp"
#include "dance/context_selection.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/playback_config.hpp"
#include "dance/training_set.hpp"
#include "line_chart_svg.hpp"
#include "model/autoregressive_init.hpp"
#include "model/cd_trainer.hpp"
#include "model/checkpoint.hpp"
#include "model/model_file.hpp"
#include "model_io.hpp"
#include "learning_rate_decay_options.hpp"
#include "self_feeding_options.hpp"
#include "tang_take_cache.hpp"
#include "tang_takes.hpp"
#include "text_files.hpp"
#include "util/error.hpp"
#include "util/version.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

namespace groovenet::cli {
namespace {
namespace fs = std::filesystem;

struct TrainCommandOptions {
  std::string data;
  std::string output;
  std::string checkpoint;  // default: <output>.checkpoint
  std::vector<std::string> only;
  FcrbmDims dims{0, 200, 200, 200, 200, 12, 0, 0};
  TrainingOptions training;
  bool beat_clock = false;
  bool init_autoregressive = false;
  AutoregressiveOptions autoregressive;
  dance::OutputSmoothing output_smoothing;
  double foot_cleanup_m = 0;  // the foot-contact clean-up's contact height (0: off)
  std::vector<double> tempo_factors, speed_factors;
  std::string cache = default_cache_folder();
  bool no_cache = false;
  int validation_iterations = 10;
  float init_scale = 0.01f;
  int context_pca = -1;  // principal components the descriptors are reduced to (-1: all descriptors)
  std::vector<std::string> left_out_descriptors;  // descriptors kept out of the context (dance/context_selection.hpp)
};

std::string bar(int done, int total) {
  const int width = 24, filled = total ? done * width / total : width;
  return "[" + std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.') + "]";
}

void run_train(const TrainCommandOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const std::string checkpoint = options.checkpoint.empty() ? options.output + ".checkpoint" : options.checkpoint;
  DescriptorConfig descriptors;
  descriptors.fps = 25.0;  // the data's own rate: the model runs at 25 fps and the page interpolates

  auto progress = [](const std::string& what, std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\rtrain: %-24s %s %zu/%zu", what.c_str(), bar(int(done), int(total)).c_str(), done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
  // Options that contradict each other are refused before minutes of loading.
  if (options.training.average_from_epoch > options.training.epochs)
    throw Error("train: --average-from " + std::to_string(options.training.average_from_epoch) + " is after the last epoch (" +
                std::to_string(options.training.epochs) + "): no update would be averaged");
  // The model's context: the descriptors, the beat clock's outputs and the constant unit.
  const int context_units = int(DescriptorConfig::size() + (options.beat_clock ? dance::BeatClock::kOutputs : 0)) + 1;
  // Descriptors to leave out are checked (unknown names, repeats) before the takes load. With the
  // beat clock its outputs follow the descriptors and may be named too.
  std::vector<std::string> context_names = DescriptorConfig::names();
  const std::vector<std::string> clock_names = dance::BeatClock::names();
  for (const std::string& name : options.left_out_descriptors)
    if (!options.beat_clock && std::find(clock_names.begin(), clock_names.end(), name) != clock_names.end())
      throw Error("train: --leave-out-descriptors " + name + ": that is a beat clock output, and the model has no clock (--beat-clock)");
  if (options.beat_clock) context_names.insert(context_names.end(), clock_names.begin(), clock_names.end());
  const dance::ContextProjection left_out =
      dance::leave_out_context_rows(context_units, int(DescriptorConfig::size()), dance::descriptor_indices(options.left_out_descriptors, context_names),
                                    options.beat_clock ? int(dance::BeatClock::kOutputs) : 0);
  LoadedTakes takes = load_tang_takes(options.data, descriptors, options.only, progress, options.no_cache ? "" : options.cache,
                                      options.speed_factors.empty() ? options.tempo_factors : options.speed_factors,
                                      options.speed_factors.empty());
  if (options.beat_clock) {
    // The clock runs over each take from its first frame, as the Performer runs it over a song.
    for (auto* list : {&takes.train, &takes.validation})
      for (dance::DanceTake& take : *list) {
        take.descriptors = dance::with_beat_clock(take.descriptors, take.descriptor_dimension, descriptors.fps);
        take.descriptor_dimension += dance::BeatClock::kOutputs;
      }
  }
  dance::TrainingSetOptions set_options;
  set_options.foot_joints = takes.foot_joints;
  const dance::TrainingSet set = dance::build_training_set(takes.train, takes.validation, options.dims.order, set_options);

  FcrbmDims dims = options.dims;
  dims.visible = int(set.motion_block.representation.dimension());
  dims.context = context_units;
  // The sequences the FCRBM trains on: the training set's, or with the descriptors reduced to
  // their principal components or some of them left out (either way the model is unfolded onto
  // the full context when it is saved).
  const bool projected = options.context_pca >= 0 || !options.left_out_descriptors.empty();
  dance::ContextProjection projection;
  std::vector<TrainingSequence> projected_train, projected_validation;
  if (options.context_pca >= 0) {
    projection = dance::fit_context_pca(set.train, int(DescriptorConfig::size()), options.context_pca);
    std::fprintf(stderr, "train: context PCA, %d of %zu descriptors' components carry %.1f%% of their variance\n",
                 options.context_pca, DescriptorConfig::size(), 100 * projection.explained_fraction);
  } else if (projected) {
    projection = left_out;
    std::fprintf(stderr, "train: %zu of %zu context rows left out (descriptors and clock outputs)\n", options.left_out_descriptors.size(),
                 context_names.size());
  }
  if (projected) {
    projected_train = dance::project_contexts(set.train, projection);
    projected_validation = dance::project_contexts(set.validation, projection);
    dims.context = int(projection.q.rows());
    std::fprintf(stderr, "train: the model trains on a context of %d units and is saved on the full %d\n", dims.context,
                 int(projection.q.cols()));
  }
  const std::vector<TrainingSequence>& train_sequences = projected ? projected_train : set.train;
  const std::vector<TrainingSequence>& validation_sequences = projected ? projected_validation : set.validation;
  TrainingOptions training = options.training;
  training.context_noise_dims = dims.context - 1;  // never the constant unit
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
                              {"tempo_augmentation", options.tempo_factors},
                              {"speed_augmentation", options.speed_factors},
                              {"groovenet_version", version()}};
  if (options.context_pca >= 0) {
    file.metadata.provenance["context_pca"] = {{"components", options.context_pca}, {"explained_fraction", projection.explained_fraction}};
  }
  if (!options.left_out_descriptors.empty()) file.metadata.provenance["context_left_out"] = options.left_out_descriptors;
  dance::store_descriptor_layout(descriptors.fps, file, options.beat_clock);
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

  FcrbmDims file_dims = dims;  // what model files hold: the full context
  if (projected) file_dims.context = int(projection.q.cols());
  nlohmann::json curve = nlohmann::json::array();
  CdTrainer trainer(file.model, train_sequences, training);
  if (fs::exists(checkpoint)) {
    ModelFile saved = load_model_file(checkpoint);
    const nlohmann::json& provenance = saved.metadata.provenance;
    const bool same_pca = provenance.contains("context_pca") == (options.context_pca >= 0) &&
                          (options.context_pca < 0 || provenance["context_pca"]["components"] == options.context_pca);
    const nlohmann::json saved_left_out = provenance.contains("context_left_out") ? provenance["context_left_out"] : nlohmann::json::array();
    const bool same_left_out = saved_left_out == nlohmann::json(options.left_out_descriptors);
    if (!(saved.model.dims == file_dims) || !saved.training || !same_pca || !same_left_out) {
      throw Error(checkpoint + ": a checkpoint of a different model or options; delete it to start again");
    }
    require_same_run(saved.training->options, training, checkpoint);
    // Checkpoints hold the model on the full context, as every model file does.
    ParameterAverage average = saved.training->average;
    if (projected) {
      file.model.params = dance::fold_context_weights(saved.model.params, projection);
      if (!average.empty()) average.mean = dance::fold_context_weights(average.mean, projection);
      trainer.restore(saved.training->epochs_done, dance::fold_context_weights(saved.training->increments, projection), average);
    } else {
      file.model.params = saved.model.params;
      trainer.restore(saved.training->epochs_done, saved.training->increments, average);
    }
    if (saved.metadata.provenance.contains("curve")) curve = saved.metadata.provenance["curve"];
    std::fprintf(stderr, "train: resuming %s after epoch %d\n", checkpoint.c_str(), saved.training->epochs_done);
  }

  const int epochs = training.epochs;
  while (trainer.epoch() < epochs) {
    const auto epoch_started = std::chrono::steady_clock::now();
    const EpochReport report = trainer.run_epoch();
    const ValidationReport train_check = evaluate(file.model, {train_sequences.front()}, options.validation_iterations);
    const ValidationReport validation =
        validation_sequences.empty() ? ValidationReport{} : evaluate(file.model, validation_sequences, options.validation_iterations);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_started).count();
    curve.push_back({{"epoch", report.epoch},
                     {"reconstruction_mse", report.reconstruction_mse},
                     {"train_one_step_mse", train_check.one_step_mse},
                     {"validation_one_step_mse", validation.one_step_mse},
                     {"free_energy_gap", validation.mean_free_energy - train_check.mean_free_energy},
                     {"seconds", seconds}});
    std::fprintf(stderr, "train: epoch %3d/%d %s recon %.4f | one-step train %.4f val %.4f | free-energy gap %+.3f | %.1f s\n",
                 report.epoch, epochs, bar(report.epoch, epochs).c_str(), report.reconstruction_mse, train_check.one_step_mse,
                 validation.one_step_mse, validation.mean_free_energy - train_check.mean_free_energy, seconds);

    ModelFile state = make_checkpoint(file.model, trainer, file.metadata);
    if (projected) {
      state.model = dance::unfold_context(file.model, projection);
      state.training->increments = dance::unfold_context_weights(trainer.increments(), projection);
      if (!trainer.average().empty()) state.training->average.mean = dance::unfold_context_weights(trainer.average().mean, projection);
    }
    state.metadata.provenance["curve"] = curve;
    save_model_file(checkpoint, state);
  }

  if (!trainer.average().empty()) {
    // The model handed on is the mean of the parameters over the averaged epochs' updates; its
    // own validation figure goes beside the last iterate's in the curve.
    file.model.params = trainer.average().mean;
    const ValidationReport averaged =
        validation_sequences.empty() ? ValidationReport{} : evaluate(file.model, validation_sequences, options.validation_iterations);
    file.metadata.provenance["parameter_average"] = {{"from_epoch", training.average_from_epoch},
                                                     {"updates", trainer.average().updates},
                                                     {"validation_one_step_mse", averaged.one_step_mse}};
    std::fprintf(stderr, "train: the mean of the parameters over %ld updates from epoch %d: one-step val %.4f\n",
                 trainer.average().updates, training.average_from_epoch, averaged.one_step_mse);
  }
  file.metadata.provenance["curve"] = curve;
  file.metadata.provenance["epochs"] = epochs;
  file.metadata.provenance["training"] = training_options_to_json(training);
  file.metadata.provenance["init_scale"] = options.init_scale;
  file.metadata.provenance["dims"] = {{"hidden", dims.hidden}, {"factors", dims.factors}, {"order", dims.order}, {"visible", dims.visible}, {"context", file_dims.context}};
  if (projected) file.model = dance::unfold_context(file.model, projection);
  save_model_file(options.output, file);

  std::vector<ChartSeries> series(4);
  series[0].name = "reconstruction MSE (CD)";
  series[1].name = "one-step prediction MSE, a training take";
  series[2].name = "one-step prediction MSE, validation takes";
  series[3].name = "free-energy gap (validation - training)";
  for (const auto& row : curve) {
    const double epoch = row["epoch"].get<double>();
    const char* keys[] = {"reconstruction_mse", "train_one_step_mse", "validation_one_step_mse", "free_energy_gap"};
    for (int s = 0; s < 4; ++s) {
      series[std::size_t(s)].x.push_back(epoch);
      series[std::size_t(s)].y.push_back(row[keys[s]].get<double>());
    }
  }
  write_file_atomically(options.output + ".curve.svg", line_chart_svg("Training curve: " + fs::path(options.output).filename().string(), "epoch", series));
  write_file_atomically(options.output + ".curve.json", curve.dump(1) + "\n");
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60;
  std::fprintf(stderr, "train: wrote %s (%.1f min this run), %s.curve.svg\n", options.output.c_str(), minutes, options.output.c_str());
}

void register_train(CLI::App& app) {
  auto options = std::make_shared<TrainCommandOptions>();
  options->training.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  options->training.epochs = 30;
  CLI::App* command = app.add_subcommand("train", "Train a dancing FCRBM from the Tang dance data");
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-o,--output", options->output, "model file to write (.gnm)")->required();
  command->add_option("--checkpoint", options->checkpoint, "checkpoint file (default: <output>.checkpoint)");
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
  command->add_option("--lr-a", options->training.lr_a_factors, "learning rate of the autoregressive A factors")->capture_default_str();
  command->add_option("--momentum", options->training.momentum, "momentum after the first --momentum-delay epochs")->capture_default_str();
  command->add_option("--momentum-delay", options->training.momentum_delay_epochs, "epochs trained without momentum")->capture_default_str();
  command->add_option("--max-update-ratio", options->training.max_update_ratio,
                      "cap on each tensor's update as a fraction of its norm (0 = none)")
      ->capture_default_str();
  command->add_option("--past-noise", options->training.past_noise, "std of the noise on the past inputs")->capture_default_str();
  command->add_option("--context-noise", options->training.context_noise, "std of the noise on the descriptors (not the constant unit)")
      ->capture_default_str();
  command->add_option("--seed", options->training.seed, "random seed")->capture_default_str();
  add_self_feeding_options(*command, options->training.self_feeding);
  add_learning_rate_decay_options(*command, options->training.lr_decay);
  command->add_option("--average-from", options->training.average_from_epoch,
                      "hand on the mean of the parameters over every update from this epoch on, not the last update's "
                      "(Polyak averaging, model/parameter_average.hpp; 0: off)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--threads", options->training.threads, "training threads")->capture_default_str();
  command->add_option("--init-scale", options->init_scale,
                      "std of the initial weights (Taylor: 0.01; three-way products of such small factors learn slowly)")
      ->capture_default_str();
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes and descriptors")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit and describe every take again, and store nothing");
  command->add_option("--augment-tempo", options->tempo_factors,
                      "also train on every training take with its song this much faster, e.g. 0.9 1.1 (pitch kept; motion resampled); "
                      "each epoch passes over the changed takes too, so n factors make (n + 1)x the CD updates of one epoch")
      ->check(CLI::Range(0.5, 2.0));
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
  command->add_option("--augment-speed", options->speed_factors,
                      "also train on every training take with its song this much faster like a record (tempo and pitch; fast); "
                      "like --augment-tempo, n factors make (n + 1)x the CD updates of one epoch")
      ->check(CLI::Range(0.5, 2.0))
      ->excludes("--augment-tempo");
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
  command->add_option("--context-pca", options->context_pca,
                      "reduce the descriptors to this many whitened principal components (dance/context_pca.hpp; -1: all)")
      ->check(CLI::Range(-1, int(DescriptorConfig::size())))
      ->capture_default_str();
  command
      ->add_option("--leave-out-descriptors", options->left_out_descriptors,
                   "keep these descriptors out of the context, e.g. tristimulus_1 dissonance (dance/context_selection.hpp; "
                   "names as `features` writes them; with --beat-clock also its outputs: onset_strength, beat_period, "
                   "beat_phase.sin, beat_phase.cos); the saved model takes the full context with zero weights on them")
      ->excludes("--context-pca");
  command->callback([options] { run_train(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_train);

}  // namespace groovenet::cli
