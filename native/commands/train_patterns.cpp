// `groovenet train-patterns <tang-dir> --take DANCE_X -o <model.gnm>`: GrooveNet's pattern
// experiment. One training take is cut into --segments contiguous parts, each part gets a label,
// and a label-mode FCRBM learns to dance each part's pattern while its label is given.
//
// The parts: the take's motion is cut into blocks of --block-seconds, each block described by
// pattern features that do not depend on the dancer's place or heading (kinetic energies and
// root-relative pose statistics, metrics/patterns.hpp), z-scored over the take and averaged
// over --smooth-seconds; the parts are
// the split of that block sequence into K contiguous runs of at least --min-segment-seconds
// that leaves the least within-part sum of squares (exact, by dynamic programming). Each part
// trains as its own sequence (batches never straddle two parts), so a label always sees the
// history of its own pattern. The model's header names the parts (label_names) and records
// where they lie in the take (provenance "patterns"), for the page and for `eval-patterns`.
// With --phase-bins, each part's label is split by the beat phase of the take's own song
// (dance/pattern_clock.hpp), so that a held pattern has a beat to dance to.
#include "commands.hpp"
#include "model/autoregressive_init.hpp"
#include "dance/beat_clock.hpp"
#include "dance/pattern_clock.hpp"
#include "dance/playback_config.hpp"
#include "dance/training_set.hpp"
#include "metrics/kinetic_features.hpp"
#include "metrics/patterns.hpp"
#include "model/cd_trainer.hpp"
#include "model/checkpoint.hpp"
#include "model/model_file.hpp"
#include "model_io.hpp"
#include "pattern_take.hpp"
#include "learning_rate_decay_options.hpp"
#include "self_feeding_options.hpp"
#include "tang_take_cache.hpp"
#include "text_files.hpp"
#include "util/error.hpp"
#include "util/median.hpp"
#include "util/version.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

namespace groovenet::cli {
namespace {

struct TrainPatternsOptions {
  std::string data, take, output;
  std::string checkpoint;  // default: <output>.checkpoint
  int segments = 4;
  double block_seconds = 1.0, min_segment_seconds = 15.0, smooth_seconds = 5.0;
  FcrbmDims dims{0, 150, 400, 200, 200, 6, 32, 0};  // the paper's label model: 150 hidden, 400 factors, order 6
  TrainingOptions training;
  float init_scale = 0.03f;
  float label_init_scale = 1.0f;
  bool init_autoregressive = false;
  int phase_bins = 0;  // 0: no pattern clock (dance/pattern_clock.hpp)
  double past_ridge = 1e-3;
  std::string cache = default_cache_folder();
  bool no_cache = false;
};

// Whether a checkpoint's header describes this run before training: the same take, parts, beat
// and start (what the provenance holds then), whatever the build or the curve so far.
bool same_pattern_run(nlohmann::json saved, nlohmann::json now) {
  for (const char* key : {"curve", "groovenet_version"}) {
    saved.erase(key);
    now.erase(key);
  }
  return saved == now;
}

std::string clock_time(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%d:%02d", int(seconds) / 60, int(seconds) % 60);
  return text;
}

void run_train_patterns(const TrainPatternsOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (options.dims.context < 2) throw Error("train-patterns: --label-features must be at least 2 (the last is a constant 1)");
  if (options.segments < 2) throw Error("train-patterns: --segments must be at least 2 (got " + std::to_string(options.segments) + ")");
  if (!(options.block_seconds > 0) || !(options.min_segment_seconds >= options.block_seconds)) {
    throw Error("train-patterns: --block-seconds must be positive and --min-segment-seconds at least one block");
  }
  const LoadedTakes loaded = load_pattern_take(options.data, options.take, options.no_cache ? "" : options.cache);
  const dance::DanceTake& take = loaded.train.front();
  const double fps = 1.0 / take.motion.frame_time;
  const std::size_t frames = std::size_t(take.motion.frames.rows());

  // The parts.
  dance::TrainingSetOptions set_options;
  set_options.foot_joints = loaded.foot_joints;
  const PositionClip positions = take_positions(take, set_options.units_per_metre, fps);
  const auto block = std::size_t(std::lround(options.block_seconds * fps));
  const std::vector<metrics::FrameWindow> blocks = metrics::sliding_windows(0, frames, block, block);
  const Eigen::MatrixXd raw = metrics::window_pattern_features(positions.view(), blocks);
  const Eigen::MatrixXd z = metrics::FeatureNormaliser(raw).apply(raw);
  // A moving average over --smooth-seconds: a pattern is what stays over several bars, not the
  // step-to-step changes within one.
  const int reach = int(std::lround(0.5 * options.smooth_seconds / options.block_seconds));
  Eigen::MatrixXd features(z.rows(), z.cols());
  for (Eigen::Index i = 0; i < z.rows(); ++i) {
    const Eigen::Index a = std::max<Eigen::Index>(0, i - reach), b = std::min<Eigen::Index>(z.rows() - 1, i + reach);
    features.row(i) = z.middleRows(a, b - a + 1).colwise().mean();
  }
  const int min_blocks = int(std::lround(options.min_segment_seconds / options.block_seconds));
  if (int(blocks.size()) < options.segments * min_blocks) {
    throw Error(options.take + ": " + std::to_string(double(frames) / fps) + " s cannot make " + std::to_string(options.segments) +
                " parts of at least " + std::to_string(options.min_segment_seconds) + " s");
  }
  double cost = 0, whole = 0;
  const std::vector<std::size_t> bounds = metrics::optimal_segmentation(features, options.segments, min_blocks, &cost);
  metrics::optimal_segmentation(features, 1, 1, &whole);

  PatternSpec spec;
  spec.take = take.name;
  spec.fps = fps;
  for (int k = 0; k < options.segments; ++k) {
    const std::size_t first = bounds[std::size_t(k)] * block;
    const std::size_t end = k + 1 == options.segments ? frames : bounds[std::size_t(k) + 1] * block;  // the last part takes the tail
    char name[64];
    std::snprintf(name, sizeof name, "part %d (%s-%s)", k + 1, clock_time(double(first) / fps).c_str(), clock_time(double(end) / fps).c_str());
    spec.segments.push_back({name, first, end - first});
  }
  spec.segmentation = {{"method", "least within-part sum of squares of z-scored pattern features of blocks (dynamic programming)"},
                        {"block_seconds", options.block_seconds},
                        {"min_segment_seconds", options.min_segment_seconds},
                        {"smooth_seconds", options.smooth_seconds},
                        {"blocks", blocks.size()},
                        {"features", features.cols()},
                        {"within_part_fraction", whole > 0 ? cost / whole : 0.0}};
  std::fprintf(stderr, "train-patterns: %s, %zu frames (%.1f s); parts (within-part share of the variance %.2f):\n", take.name.c_str(), frames,
               double(frames) / fps, whole > 0 ? cost / whole : 0.0);
  for (const PatternSegment& s : spec.segments) std::fprintf(stderr, "  %s: frames %zu..%zu\n", s.name.c_str(), s.first, s.first + s.frames);

  // The beat of the take's song, for a pattern clock: the beat clock's phase at every frame, as
  // the music model's training computes it, and its median period for the free-running phase.
  std::vector<int> bins(frames, 0);
  dance::PatternClock pattern_clock{options.phase_bins, 0};
  if (options.phase_bins > 0) {
    if (take.descriptor_dimension == 0 || take.descriptors.size() / take.descriptor_dimension < frames)
      throw Error(take.name + ": the take has no descriptors for every frame, so no beat for --phase-bins");
    dance::BeatClock clock(fps, take.descriptor_dimension);
    float out[dance::BeatClock::kOutputs];
    std::vector<double> periods;
    for (std::size_t t = 0; t < frames; ++t) {
      clock.step(take.descriptors.data() + t * take.descriptor_dimension, out);
      periods.push_back(clock.period_seconds());
      bins[t] = dance::phase_bin(clock.phase(), options.phase_bins);
    }
    pattern_clock.period_s = upper_median(std::move(periods));
    std::fprintf(stderr, "train-patterns: pattern clock, %d phase bins of a %.3f s beat (the median of the song's beat clock)\n",
                 options.phase_bins, pattern_clock.period_s);
  }

  // The training sequences: one per part, labelled (by part, and by phase bin with a clock).
  FcrbmDims dims = options.dims;
  dims.labels = options.segments * std::max(1, options.phase_bins);
  const dance::TrainingSet set = dance::build_training_set(loaded.train, {}, dims.order, set_options);
  dims.visible = int(set.motion_block.representation.dimension());
  std::vector<TrainingSequence> sequences;
  const TrainingSequence& whole_take = set.train.front();
  for (int k = 0; k < options.segments; ++k) {
    const PatternSegment& s = spec.segments[std::size_t(k)];
    const std::size_t end = std::min<std::size_t>(s.first + s.frames, std::size_t(whole_take.motion.cols()));
    TrainingSequence sequence;
    sequence.motion = whole_take.motion.middleCols(Eigen::Index(s.first), Eigen::Index(end - s.first));
    for (std::size_t t = s.first; t < end; ++t) sequence.labels.push_back(k * std::max(1, options.phase_bins) + bins[t]);
    sequences.push_back(std::move(sequence));
  }
  validate_sequences(sequences, dims, take.name);

  ModelFile file;
  file.metadata.fps = fps;
  file.metadata.motion = set.motion;
  file.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  for (const PatternSegment& s : spec.segments) file.metadata.label_names.push_back(s.name);
  file.metadata.provenance = {{"data", "Dance with Melody (Tang, Jia, Mao, ACM MM 2018)"},
                              {"training_takes", {take.name}},
                              {"patterns", pattern_spec_to_json(spec)},
                              {"groovenet_version", version()}};
  file.model = Fcrbm::initialised(dims, std::uint32_t(options.training.seed), options.init_scale);
  dance::PlaybackConfig playback;
  if (options.phase_bins > 0) playback.pattern_clock = pattern_clock;
  dance::store_playback_config(playback, file);
  // Every gate of the FCRBM is linear in the label's features: with Taylor's small initial L
  // the gates start near zero and the three-way products barely learn (a saddle at zero). The
  // label features start instead as a music model's context does: N(0, 1) values, like z-scored
  // descriptors, and a last feature that is always 1 (model_descriptors.hpp says why).
  file.model.params.L *= options.label_init_scale / options.init_scale;
  file.model.params.L.col(dims.context - 1).setOnes();
  if (options.init_autoregressive) {
    const AutoregressiveFit fit = initialise_label_autoregressive(file.model, sequences, options.past_ridge);
    std::fprintf(stderr, "train-patterns: one linear predictor per part, %d past factors, one-step MSE %.4f\n", fit.rank, fit.one_step_mse);
    file.metadata.provenance["autoregressive_init"] = {{"past_ridge", options.past_ridge}, {"rank", fit.rank}, {"train_one_step_mse", fit.one_step_mse}};
  }
  std::fprintf(stderr, "train-patterns: D=%d labels=%d K=%d H=%d F=%d FA=%d FB=%d N=%d, %zu parameters\n", dims.visible, dims.labels,
               dims.context, dims.hidden, dims.factors, dims.factors_a, dims.factors_b, dims.order, file.model.params.parameter_count());

  file.metadata.provenance["init_scale"] = options.init_scale;
  file.metadata.provenance["label_init_scale"] = options.label_init_scale;

  nlohmann::json curve = nlohmann::json::array();
  CdTrainer trainer(file.model, sequences, options.training);
  const std::string checkpoint = options.checkpoint.empty() ? options.output + ".checkpoint" : options.checkpoint;
  remove_stale_temporaries(checkpoint);
  remove_stale_temporaries(options.output);
  if (std::filesystem::exists(checkpoint)) {
    const ModelFile saved = load_model_file(checkpoint);
    if (!(saved.model.dims == file.model.dims) || !same_pattern_run(saved.metadata.provenance, file.metadata.provenance))
      throw Error(checkpoint + ": a checkpoint of another take, segmentation, beat or model size; delete it to start again");
    file.model.params = saved.model.params;
    resume_from_checkpoint(saved, trainer, checkpoint);  // refuses a finished model or other training options
    if (saved.metadata.provenance.contains("curve")) curve = saved.metadata.provenance["curve"];
    std::fprintf(stderr, "train-patterns: resuming %s after epoch %d\n", checkpoint.c_str(), trainer.epoch());
  }
  while (trainer.epoch() < options.training.epochs) {
    const EpochReport report = trainer.run_epoch();
    const bool last = trainer.epoch() == options.training.epochs;
    // A diverged epoch is never checkpointed: the checkpoint keeps the last good one.
    const auto diverged = [&] {
      return Error("train-patterns: training diverged at epoch " + std::to_string(report.epoch) + " (try a smaller --lr or --max-update-ratio)");
    };
    if (!std::isfinite(report.reconstruction_mse)) throw diverged();
    if (report.epoch % 10 == 0 || report.epoch == 1 || last) {
      const ValidationReport check = evaluate(file.model, sequences, 10);
      if (!std::isfinite(check.one_step_mse)) throw diverged();
      curve.push_back({{"epoch", report.epoch}, {"reconstruction_mse", report.reconstruction_mse}, {"one_step_mse", check.one_step_mse}});
      std::fprintf(stderr, "train-patterns: epoch %3d/%d recon %.4f one-step %.4f (%.0f s)\n", report.epoch, options.training.epochs,
                   report.reconstruction_mse, check.one_step_mse,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }
    // Every epoch is checkpointed, so a kill loses at most the epoch in progress.
    ModelMetadata metadata = file.metadata;
    metadata.provenance["curve"] = curve;
    save_model_file(checkpoint, make_checkpoint(file.model, trainer, metadata));
  }
  file.metadata.provenance["curve"] = curve;
  file.metadata.provenance["epochs"] = options.training.epochs;
  file.metadata.provenance["training"] = training_options_to_json(options.training);
  if (!trainer.average().empty()) file.model.params = trainer.average().mean;
  save_model_file(options.output, file);
  std::fprintf(stderr, "train-patterns: wrote %s (%.1f min)\n", options.output.c_str(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60);
}

void register_train_patterns(CLI::App& app) {
  auto options = std::make_shared<TrainPatternsOptions>();
  options->training.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  options->training.epochs = 100;
  options->training.max_update_ratio = 0.01f;
  CLI::App* command = app.add_subcommand("train-patterns", "Train a label-mode FCRBM on the parts of one dance (the paper's pattern experiment)");
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("--take", options->take, "the training take to cut into parts (folder name, e.g. DANCE_R_4)")->required();
  command->add_option("-o,--output", options->output, "model file to write (.gnm)")->required();
  command->add_option("--checkpoint", options->checkpoint,
                      "checkpoint file, written every epoch and resumed from when it exists (default: <output>.checkpoint)");
  command->add_option("--segments", options->segments, "parts, one label each")->capture_default_str();
  command->add_option("--block-seconds", options->block_seconds, "length of the blocks the segmentation works on")->capture_default_str();
  command->add_option("--smooth-seconds", options->smooth_seconds, "moving average of the block features before the split")->capture_default_str();
  command->add_option("--min-segment-seconds", options->min_segment_seconds, "shortest part")->capture_default_str();
  command->add_option("--hidden", options->dims.hidden, "hidden units")->capture_default_str();
  command->add_option("--factors", options->dims.factors, "factors of the visible-hidden interaction")->capture_default_str();
  command->add_option("--factors-a", options->dims.factors_a, "factors of the past-to-visible interaction")->capture_default_str();
  command->add_option("--factors-b", options->dims.factors_b, "factors of the past-to-hidden interaction")->capture_default_str();
  command->add_option("--order", options->dims.order, "frames of history")->capture_default_str();
  command->add_option("--label-features", options->dims.context, "features each label maps to (the learned label matrix)")->capture_default_str();
  command->add_option("--epochs", options->training.epochs, "training epochs")->capture_default_str();
  command->add_option("--cd", options->training.cd_steps, "CD-k steps")->capture_default_str();
  command->add_option("--batch", options->training.batch_size, "mini-batch size in frames")->capture_default_str();
  command->add_option("--lr", options->training.lr_factors, "learning rate of the visible-hidden factors")->capture_default_str();
  command->add_flag("--init-autoregressive", options->init_autoregressive,
                    "start from one ridge-regression linear predictor per part (model/autoregressive_init.hpp)");
  command->add_option("--phase-bins", options->phase_bins,
                      "split each part's label into this many beat-phase bins of the take's song (dance/pattern_clock.hpp; 0: off)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  command->add_option("--past-ridge", options->past_ridge, "ridge on the past weights of those regressions, per frame")->capture_default_str();
  command->add_option("--lr-labels", options->training.lr_labels, "learning rate of the label matrix")->capture_default_str();
  command->add_option("--momentum", options->training.momentum, "momentum after the first --momentum-delay epochs")->capture_default_str();
  command->add_option("--max-update-ratio", options->training.max_update_ratio, "cap on each tensor's update as a fraction of its norm (0 = none)")
      ->capture_default_str();
  command->add_option("--past-noise", options->training.past_noise, "std of the noise on the past inputs")->capture_default_str();
  command->add_option("--init-scale", options->init_scale, "std of the initial weights")->capture_default_str();
  command->add_option("--label-init-scale", options->label_init_scale, "std of the initial label features (the last is 1)")->capture_default_str();
  command->add_option("--seed", options->training.seed, "random seed")->capture_default_str();
  add_self_feeding_options(*command, options->training.self_feeding);
  add_learning_rate_decay_options(*command, options->training.lr_decay);
  command->add_option("--threads", options->training.threads, "training threads")->capture_default_str();
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit the take again, and store nothing");
  command->callback([options] { run_train_patterns(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_train_patterns);

}  // namespace groovenet::cli
