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
// (dance/pattern_clock.hpp), so that a held pattern has a beat to dance to. Training runs through
// training_session.hpp (checkpoints, resume, the curve); with --fit-motion-gain the gains of each
// pattern are fitted after it (motion_gain_fitting.hpp). `--recipe FILE` reads the options from a
// file (models/tang-patterns-R_7.recipe is the shipped model's).
#include "commands.hpp"
#include "dance/beat_clock.hpp"
#include "dance/pattern_clock.hpp"
#include "dance/playback_config.hpp"
#include "dance/training_set.hpp"
#include "metrics/kinetic_features.hpp"
#include "metrics/patterns.hpp"
#include "model/cd_trainer.hpp"
#include "model/model_file.hpp"
#include "motion_gain_fitting.hpp"
#include "pattern_take.hpp"
#include "recipe_option.hpp"
#include "tang_take_cache.hpp"
#include "training_session.hpp"
#include "util/error.hpp"
#include "util/median.hpp"
#include "util/version.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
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
  int phase_bins = 0;  // 0: no pattern clock (dance/pattern_clock.hpp)
  std::string cache = default_cache_folder();
  bool no_cache = false;
  MotionGainFit gain_fit;
};

// The initial weights' std, and the label features' (see below).
constexpr float kInitScale = 0.03f, kLabelInitScale = 1.0f;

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
  file.model = Fcrbm::initialised(dims, std::uint32_t(options.training.seed), kInitScale);
  dance::PlaybackConfig playback;
  if (options.phase_bins > 0) playback.pattern_clock = pattern_clock;
  dance::store_playback_config(playback, file);
  // Every gate of the FCRBM is linear in the label's features: with Taylor's small initial L
  // the gates start near zero and the three-way products barely learn (a saddle at zero). The
  // label features start instead as a music model's context does: N(0, 1) values, like z-scored
  // descriptors, and a last feature that is always 1 (model_descriptors.hpp says why).
  file.model.params.L *= kLabelInitScale / kInitScale;
  file.model.params.L.col(dims.context - 1).setOnes();
  std::fprintf(stderr, "train-patterns: D=%d labels=%d K=%d H=%d F=%d FA=%d FB=%d N=%d, %zu parameters\n", dims.visible, dims.labels,
               dims.context, dims.hidden, dims.factors, dims.factors_a, dims.factors_b, dims.order, file.model.params.parameter_count());

  file.metadata.provenance["init_scale"] = kInitScale;
  file.metadata.provenance["label_init_scale"] = kLabelInitScale;

  TrainingSession session;
  session.command = "train-patterns";
  session.checkpoint_path = options.checkpoint.empty() ? options.output + ".checkpoint" : options.checkpoint;
  session.output_path = options.output;
  session.options = options.training;
  // The curve: one-step prediction on the parts themselves, at the first epoch, every tenth and
  // the last.
  session.measure = [&](const EpochReport& report, const Fcrbm& model) {
    if (!(report.epoch % 10 == 0 || report.epoch == 1 || report.epoch == options.training.epochs)) return nlohmann::json();
    return nlohmann::json{{"reconstruction_mse", report.reconstruction_mse}, {"one_step_mse", evaluate(model, sequences, 10).one_step_mse}};
  };
  if (options.gain_fit.enabled) {
    session.finish = [&](ModelFile& trained) {
      fit_motion_gain(trained, fit_options_for(options.gain_fit, options.data, options.output, options.cache, options.no_cache));
    };
  }
  run_training_session(session, file, sequences);
  std::fprintf(stderr, "train-patterns: wrote %s (%.1f min)\n", options.output.c_str(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60);
}

void register_train_patterns(CLI::App& app) {
  auto options = std::make_shared<TrainPatternsOptions>();
  options->training.threads = int(std::max(1u, std::thread::hardware_concurrency()));
  options->training.epochs = 100;
  options->training.max_update_ratio = 0.01f;
  CLI::App* command = app.add_subcommand("train-patterns", "Train a label-mode FCRBM on the parts of one dance (the paper's pattern experiment)");
  add_recipe_option(*command);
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
  command->add_option("--phase-bins", options->phase_bins,
                      "split each part's label into this many beat-phase bins of the take's song (dance/pattern_clock.hpp; 0: off)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  command->add_option("--seed", options->training.seed, "random seed")->capture_default_str();
  command
      ->add_option("--self-fed", options->training.self_feeding.self_fed,
                   "auto-conditioning: frames of each span of the past that the model generates itself "
                   "(model/self_fed_history.hpp; 0: the real past only)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  command->add_option("--true-fed", options->training.self_feeding.true_fed, "with --self-fed: real frames between the generated spans")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command
      ->add_option("--lr-decay", options->training.lr_decay.per_epoch,
                   "factor applied to every learning rate and the update cap once per epoch after --lr-decay-from "
                   "(model/learning_rate_decay.hpp; 1: none)")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  command->add_option("--lr-decay-from", options->training.lr_decay.from_epoch, "the last epoch run at the full learning rate")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  command->add_option("--threads", options->training.threads, "training threads (the result does not depend on them)")->capture_default_str();
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit the take again, and store nothing");
  add_motion_gain_fit_options(*command, options->gain_fit);
  command->callback([options] { run_train_patterns(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_train_patterns);

}  // namespace groovenet::cli
