// `groovenet fit-motion-gain <tang-dir> -m <model.gnm> -o <out.gnm>`: fits the model's
// per-dimension motion gains (core/dance/motion_gain_fit.hpp) on the training takes, never the
// validation split: the model dances to each training take's song, and each dimension of what it
// shows (with the output smoothing it will be shown with, --output-smoothing) is set against the real
// dancer's on that song. A pattern model (train-patterns) instead holds each pattern's label, and
// gets one set of gains per pattern, each against the real part of its take. The output is the
// model with the gains and that smoothing in its playback section, which the Performer, generate,
// eval, eval-patterns and the page then apply. For songs it then dances them again with the gains
// and reports the jerk and speed they cost, against the real dancers' on the same songs: the
// figure by which to choose the smoothing that keeps the jerk within the evaluation's bound, on
// training songs.
#include "commands.hpp"
#include "console_progress.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/motion_gain_fit.hpp"
#include "dance/style_units.hpp"
#include "generation_options.hpp"
#include "metrics/motion_quality.hpp"
#include "model_io.hpp"
#include "motion_gain_fitting.hpp"
#include "pattern_take.hpp"
#include "tang_take_cache.hpp"
#include "tang_takes.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {

// A fit's gains and what the header says of how they were found.
struct FittedGains {
  dance::MotionGain gain;
  nlohmann::json provenance;
  std::string summary;  // for the console
  std::string cost;     // for the console: what the gains cost on the songs fitted (songs only)
  double jerk_ratio = 0;  // songs only: the gained dance's mean jerk over the real dancers'
};

// The jerk and speed of a set of clips, as the evaluation measures them: the mean over clips of
// each one's mean jerk, and the (upper) median joint speed over all their frames.
class MotionFigures {
 public:
  void add(const PositionClip& clip) {
    jerks_.push_back(metrics::mean_jerk(clip.view()));
    const std::vector<double> energy = metrics::motion_energy(clip.view());
    speeds_.insert(speeds_.end(), energy.begin(), energy.end());
  }
  double mean_jerk() const { return jerks_.empty() ? 0 : std::accumulate(jerks_.begin(), jerks_.end(), 0.0) / double(jerks_.size()); }
  double median_speed() const { return upper_median(speeds_, 0); }
  nlohmann::json json() const { return {{"mean_jerk_m_per_s3", mean_jerk()}, {"median_speed_m_per_s", median_speed()}}; }

 private:
  std::vector<double> jerks_, speeds_;
};

// A model with style units dances each take in the take's own style: its gains are fitted per
// style (motion_gain.hpp), each against the real dancers of that style. -1: one style for all.
int fitted_style(const dance::Performer& performer, const dance::DanceTake& take) {
  return performer.styles().empty() ? -1 : dance::required_style_of_take(take.name);
}

// The model dancing `frames` frames of a take's song from a fresh start (in the take's style, for
// a model with style units); after_step runs after each step (to read what the Performer shows).
template <class AfterStep>
PositionClip dance_song(dance::Performer& performer, const dance::DanceTake& take, std::size_t frames, AfterStep&& after_step) {
  const std::size_t dimension = performer.descriptor_dimension();
  PositionClip clip{{}, performer.joint_count(), performer.fps()};
  clip.xyz.reserve(frames * 3 * clip.joints);
  if (const int style = fitted_style(performer, take); style >= 0) {
    std::vector<float> one_hot(performer.styles().size(), 0.0f);
    one_hot[std::size_t(style)] = 1.0f;
    performer.set_style(one_hot.data(), one_hot.size());
  }
  performer.reset();
  for (std::size_t t = 0; t < frames; ++t) {
    const float* positions = performer.step(take.descriptors.data() + t * dimension);
    clip.xyz.insert(clip.xyz.end(), positions, positions + 3 * clip.joints);
    after_step();
  }
  return clip;
}

// The training takes whose songs a music model's gains are fitted on (never the validation split).
LoadedTakes load_training_songs(const FitMotionGainOptions& options, const ModelFile& file, const dance::Performer& performer) {
  if (performer.descriptor_dimension() != DescriptorConfig::size())
    throw Error(options.model + ": the model's descriptors are not the extractor's layout");
  LoadedTakes takes = load_tang_takes(options.data, dance::descriptor_config_for(file, options.model), options.only,
                                      console_progress("fit-motion-gain"), options.no_cache ? "" : options.cache);
  if (takes.train.empty()) throw Error(options.data + ": no training take to fit on");
  return takes;
}

// The model dances to each training take's song; one set of gains for every song.
FittedGains fit_on_songs(const FitMotionGainOptions& options, const LoadedTakes& takes, dance::Performer& performer) {
  const std::size_t dimension = DescriptorConfig::size();
  const double fps = performer.fps();
  const Progress progress = console_progress("fit-motion-gain");
  const motion::MotionRepresentation& representation = performer.motion_block().representation;
  const auto visible = Eigen::Index(representation.dimension());

  // One pair of statistics, or one per style.
  const std::size_t groups = std::max<std::size_t>(1, performer.styles().size());
  std::vector<dance::DeviationStatistics> reals(groups, dance::DeviationStatistics(visible, fps, options.mean_seconds)),
      generateds(groups, dance::DeviationStatistics(visible, fps, options.mean_seconds));
  const double units = performer.motion_block().units_per_metre;
  std::vector<std::size_t> frames_of;
  MotionFigures real_figures, ungained;
  std::vector<MotionFigures> real_by_group(groups), ungained_by_group(groups), gained_by_group(groups);
  std::size_t done = 0;
  for (const dance::DanceTake& take : takes.train) {
    if (take.motion.skeleton.joint_count() != performer.joint_count())
      throw Error(options.model + ": its skeleton has " + std::to_string(performer.joint_count()) + " joints, " + take.name + "'s " +
                  std::to_string(take.motion.skeleton.joint_count()) + "; was it trained on this data?");
    const motion::FeatureClip clip = representation.encode(take.motion);
    const auto frames = std::min<std::size_t>({std::size_t(clip.frames.rows()), take.descriptors.size() / dimension,
                                              std::size_t(std::lround(options.seconds * fps))});
    frames_of.push_back(frames);
    const std::size_t group = std::size_t(std::max(0, fitted_style(performer, take)));
    dance::DeviationStatistics &real = reals[group], &generated = generateds[group];
    real.restart();
    generated.restart();
    for (std::size_t t = 0; t < frames; ++t) real.add(clip.frames.row(Eigen::Index(t)).transpose());
    PositionClip real_positions = take_positions(take, units, fps);
    real_positions.xyz.resize(frames * 3 * real_positions.joints);
    real_figures.add(real_positions);
    real_by_group[group].add(real_positions);
    const PositionClip danced = dance_song(performer, take, frames, [&] { generated.add(performer.shown_features()); });
    ungained.add(danced);
    ungained_by_group[group].add(danced);
    progress("dancing the training songs", ++done, takes.train.size());
  }
  FittedGains fitted;
  fitted.gain.mean_seconds = options.mean_seconds;
  long generated_frames = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    if (generateds[g].frames() == 0) throw Error("fit-motion-gain: no training take of style " + performer.styles()[g] + " to fit its gains on");
    generated_frames += generateds[g].frames();
  }
  if (groups == 1) fitted.gain.per_dimension = dance::fit_motion_gains(reals.front(), generateds.front(), options.max_gain);
  else
    for (std::size_t g = 0; g < groups; ++g) fitted.gain.per_pattern.push_back(dance::fit_motion_gains(reals[g], generateds[g], options.max_gain));

  // What the gains cost: the same songs danced again with them, for the jerk and the speed that
  // the evaluation bounds and reports. These are training songs, so the smoothing that keeps
  // the jerk within its bound can be chosen here without looking at the unheard ones.
  performer.set_motion_gain(fitted.gain);
  MotionFigures gained;
  for (std::size_t i = 0; i < takes.train.size(); ++i) {
    const PositionClip danced = dance_song(performer, takes.train[i], frames_of[i], [] {});
    gained.add(danced);
    gained_by_group[std::size_t(std::max(0, fitted_style(performer, takes.train[i])))].add(danced);
    progress("dancing them with the gains", i + 1, takes.train.size());
  }
  fitted.provenance = {{"takes", takes.train.size()},
                       {"seconds_per_take", options.seconds},
                       {"frames", generated_frames},
                       {"max_gain", options.max_gain},
                       {"real", real_figures.json()},
                       {"without_gain", ungained.json()},
                       {"with_gain", gained.json()}};
  char figures[400];
  std::snprintf(figures, sizeof figures,
                "on those songs, jerk %.2fx the real dancers' without the gains, %.2fx with them; median joint speed %.3f -> %.3f m/s "
                "(real %.3f)",
                ungained.mean_jerk() / real_figures.mean_jerk(), gained.mean_jerk() / real_figures.mean_jerk(), ungained.median_speed(),
                gained.median_speed(), real_figures.median_speed());
  fitted.summary = std::to_string(generated_frames) + " frames of " + std::to_string(takes.train.size()) + " training takes" +
                   (groups > 1 ? ", one set of gains per style" : "");
  fitted.cost = figures;
  fitted.jerk_ratio = gained.mean_jerk() / real_figures.mean_jerk();
  if (groups > 1) {
    nlohmann::json by_style = nlohmann::json::object();
    for (std::size_t g = 0; g < groups; ++g) {
      by_style[performer.styles()[g]] = {{"real", real_by_group[g].json()}, {"without_gain", ungained_by_group[g].json()}, {"with_gain", gained_by_group[g].json()}};
      std::snprintf(figures, sizeof figures, "\n  %s: median joint speed %.3f -> %.3f m/s (real %.3f), jerk %.2fx its real dancers'",
                    performer.styles()[g].c_str(), ungained_by_group[g].median_speed(), gained_by_group[g].median_speed(),
                    real_by_group[g].median_speed(), gained_by_group[g].mean_jerk() / real_by_group[g].mean_jerk());
      fitted.cost += figures;
    }
    fitted.provenance["by_style"] = by_style;
  }
  return fitted;
}

// A pattern model: one gain per pattern, the same for every dimension. Matching each dimension's
// deviation, as for songs, sets nearly every gain of every part at the cap (R_7 in four parts:
// 2.85-3 on all 48 dimensions, the calm parts then danced at 1.3-2.4 times their real speed):
// this model's dance is smaller and quicker than the real one, so what it lacks is not one factor
// of its deviations. Two criteria instead, each on the dance holding the
// pattern's label from a fresh start for --seconds, leaving out the running mean's settling:
//   speed     (the default) the gain at which the median joint speed matches the real part's,
//             refined a few times (the speed is not linear in the gain: the mean and the floor
//             travel are not scaled);
//   features  the gain, on a grid, whose windows lie nearest, on average, to the real part's own
//             windows (the centroid of their z-scored pattern features, as eval-patterns builds
//             it). It moves the gains little (R_7, four parts: 1, 1, 2.25, 1), and eval-patterns
//             classifies by the same measure, so its held accuracy after this fit is not
//             independent of it.
struct PatternFit {
  dance::Performer& performer;
  FittedGains fitted;
  std::size_t settle = 0, hold = 0;

  // The dance holding pattern k, with the gains fitted so far, after the running mean settles.
  PositionClip dance(int k) {
    performer.set_motion_gain(fitted.gain);
    PositionClip clip{{}, performer.joint_count(), performer.fps()};
    performer.reset();
    for (std::size_t t = 0; t < hold; ++t) {
      const float* p = performer.step_label(k);
      if (t >= settle) clip.xyz.insert(clip.xyz.end(), p, p + 3 * clip.joints);
    }
    return clip;
  }
  void set_gain(int k, float gain) {
    std::vector<float>& gains = fitted.gain.per_pattern[std::size_t(k)];
    std::fill(gains.begin(), gains.end(), gain);
  }
};

FittedGains fit_on_patterns(const FitMotionGainOptions& options, dance::Performer& performer, const ModelFile& file) {
  if (!options.only.empty()) throw Error("fit-motion-gain: --only names training takes; a pattern model is fitted on its own take's parts");
  const PatternSpec spec = pattern_spec_from_model(file, options.model);
  const int patterns = performer.label_count();
  if (int(spec.segments.size()) != patterns)
    throw Error(options.model + ": " + std::to_string(spec.segments.size()) + " parts described, " + std::to_string(patterns) +
                " patterns in the model");
  const double fps = performer.fps();
  const PositionClip real = pattern_take_positions(options.data, spec, performer, options.no_cache ? "" : options.cache, options.model);
  const auto window = std::size_t(std::lround(kPatternWindowSeconds * fps)), hop = std::size_t(std::lround(kPatternHopSeconds * fps));
  const PatternReference reference(spec, real, window, hop, options.model);

  PatternFit fit{performer, {}, std::size_t(std::lround(double(options.mean_seconds) * fps)),
                 std::size_t(std::lround(options.seconds * fps))};
  if (fit.hold < fit.settle + window) throw Error("fit-motion-gain: --seconds must outlast the running mean (--mean-seconds) by a window");
  fit.fitted.gain.mean_seconds = options.mean_seconds;
  fit.fitted.gain.per_pattern.assign(std::size_t(patterns), std::vector<float>(std::size_t(file.model.dims.visible), 1.0f));
  const auto speed_of = [](const PositionClip& clip) { return median(metrics::motion_energy(clip.view())); };
  const auto distance_of = [&](const PositionClip& clip, int k) {
    const auto windows = metrics::sliding_windows(0, clip.frames(), window, hop);
    const Eigen::MatrixXd features = reference.normaliser.apply(metrics::window_pattern_features(clip.view(), windows));
    return (features.rowwise() - reference.classifier.centroids().row(k)).rowwise().norm().mean();
  };

  const std::vector<double> real_speed = part_median_speeds(real, spec);
  std::vector<double> speed_before, speed_after, distance_before, distance_after;
  for (int k = 0; k < patterns; ++k) {
    const PositionClip ungained = fit.dance(k);
    speed_before.push_back(speed_of(ungained));
    distance_before.push_back(distance_of(ungained, k));
  }
  if (options.pattern_match == "speed") {
    std::vector<double> speed = speed_before;
    constexpr int kRounds = 4;
    for (int round = 0; round < kRounds; ++round)
      for (int k = 0; k < patterns; ++k) {
        const float now = fit.fitted.gain.per_pattern[std::size_t(k)].front();
        const double ratio = speed[std::size_t(k)] > 1e-9 ? real_speed[std::size_t(k)] / speed[std::size_t(k)] : options.max_gain;
        fit.set_gain(k, float(std::clamp(double(now) * ratio, double(dance::MotionGain::kMinGain), double(options.max_gain))));
        speed[std::size_t(k)] = speed_of(fit.dance(k));
      }
  } else {
    // Gains from 0.5 to the cap in steps of 0.25.
    for (int k = 0; k < patterns; ++k) {
      float best_gain = 1;
      double best = std::numeric_limits<double>::infinity();
      for (float gain = 0.5f; gain <= options.max_gain + 1e-4f; gain += 0.25f) {
        fit.set_gain(k, gain);
        const double distance = distance_of(fit.dance(k), k);
        if (distance < best) best = distance, best_gain = gain;
      }
      fit.set_gain(k, best_gain);
    }
  }
  std::vector<float> gains;
  for (int k = 0; k < patterns; ++k) {
    gains.push_back(fit.fitted.gain.per_pattern[std::size_t(k)].front());
    const PositionClip gained = fit.dance(k);
    speed_after.push_back(speed_of(gained));
    distance_after.push_back(distance_of(gained, k));
  }
  FittedGains& fitted = fit.fitted;
  fitted.provenance = {{"take", spec.take}, {"patterns", patterns}, {"seconds_per_pattern", options.seconds}, {"max_gain", options.max_gain},
                       {"pattern_match", options.pattern_match}, {"gain_per_pattern", gains}, {"real_speed_m_per_s", real_speed},
                       {"speed_without_gain_m_per_s", speed_before}, {"speed_with_gain_m_per_s", speed_after},
                       {"distance_to_own_part_without_gain", distance_before}, {"distance_to_own_part_with_gain", distance_after}};
  fitted.summary = std::to_string(patterns) + " patterns of " + spec.take + ", matched by " + options.pattern_match + ":";
  for (int k = 0; k < patterns; ++k) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "\n  pattern %d: gain %.2f; median joint speed %.3f -> %.3f m/s (real %.3f); distance to its real part %.1f -> %.1f", k + 1,
                  double(gains[std::size_t(k)]), speed_before[std::size_t(k)], speed_after[std::size_t(k)], real_speed[std::size_t(k)],
                  distance_before[std::size_t(k)], distance_after[std::size_t(k)]);
    fitted.summary += line;
  }
  return fitted;
}

// --max-jerk: the gains raise the jerk, and the smoothing brings it down, but each smoothing needs
// its own gains (they are fitted on what it shows). So: fit at the given smoothing, and while the
// gained dance's jerk on the training songs is over the bound, raise the smoothing by a step and
// fit again, on the same takes. The lightest smoothing within the bound wins; every step tried
// is in the header.
FittedGains fit_within_jerk(const FitMotionGainOptions& options, const LoadedTakes& takes, dance::Performer& performer) {
  constexpr float kStep = 0.05f, kMaxAmount = 0.9f;
  const dance::OutputSmoothing start = performer.playback().output_smoothing;
  nlohmann::json steps = nlohmann::json::array();
  for (int k = 0;; ++k) {
    dance::OutputSmoothing smoothing = start;
    smoothing.amount = std::round((start.amount + float(k) * kStep) * 100.0f) / 100.0f;
    if (smoothing.amount > kMaxAmount + 1e-4f) {
      char why[600];
      std::snprintf(why, sizeof why,
                    "fit-motion-gain: %s: no smoothing from %.2f to %.2f in %d sections keeps the gained dance's jerk on the training "
                    "songs within %.2fx the real dancers'; nothing written",
                    options.model.c_str(), double(start.amount), double(kMaxAmount), start.order, options.max_jerk);
      throw Error(why);
    }
    performer.set_output_smoothing(smoothing);
    performer.set_motion_gain(dance::MotionGain{});  // each fit measures the model's own dance
    FittedGains fitted = fit_on_songs(options, takes, performer);
    steps.push_back({{"output_smoothing", smoothing.amount}, {"jerk_ratio", fitted.jerk_ratio}});
    std::fprintf(stderr, "fit-motion-gain: smoothing %.2f in %d sections: jerk %.2fx the real dancers' with the gains (bound %.2fx)\n",
                 double(smoothing.amount), smoothing.order, fitted.jerk_ratio, options.max_jerk);
    if (fitted.jerk_ratio <= options.max_jerk) {
      fitted.provenance["max_jerk_ratio"] = options.max_jerk;
      fitted.provenance["smoothing_search"] = steps;
      return fitted;
    }
  }
}

}  // namespace

void fit_motion_gain(ModelFile& file, const FitMotionGainOptions& options) {
  GenerationOptions generation = options.generation;
  generation.no_fitted_gains = true;  // the model's own dance, as the smoothing shows it
  generation.motion_gain = 1;
  const std::unique_ptr<dance::Performer> performer = make_performer(file, options.model, generation);
  const motion::MotionRepresentation& representation = performer->motion_block().representation;
  if (Eigen::Index(representation.dimension()) != file.model.dims.visible)
    throw Error(options.model + ": its representation and its FCRBM disagree on the dimensions");

  if (file.model.dims.labels > 0 && options.max_jerk > 0)
    throw Error("fit-motion-gain: --max-jerk bounds the jerk on the training songs; a pattern model is fitted on its take's parts");
  const auto fit_songs = [&] {
    const LoadedTakes takes = load_training_songs(options, file, *performer);
    return options.max_jerk > 0 ? fit_within_jerk(options, takes, *performer) : fit_on_songs(options, takes, *performer);
  };
  const FittedGains fitted = file.model.dims.labels > 0 ? fit_on_patterns(options, *performer, file) : fit_songs();
  // The gains hold for the smoothing they were fitted at: the model is stored with it.
  dance::PlaybackConfig playback = dance::playback_config_for(file, options.model);
  playback.motion_gain = fitted.gain;
  playback.output_smoothing = performer->playback().output_smoothing;
  dance::store_playback_config(playback, file);
  file.metadata.provenance["motion_gain_fit"] = fitted.provenance;

  // What was fitted: for songs the spread, and the dimensions changed most either way; for
  // patterns the summary already says each pattern's gain.
  for (std::size_t g = 0; g < std::max<std::size_t>(1, fitted.gain.per_pattern.size()); ++g) {
    if (file.model.dims.labels > 0) {
      std::fprintf(stderr, "fit-motion-gain: %s\n", fitted.summary.c_str());
      break;
    }
    const std::vector<float>& gains = fitted.gain.per_pattern.empty() ? fitted.gain.per_dimension : fitted.gain.per_pattern[g];
    const std::vector<std::string> names = representation.names();
    std::vector<std::size_t> order(names.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return gains[a] < gains[b]; });
    const std::string style = fitted.gain.per_pattern.empty() ? "" : " " + performer->styles()[g] + ":";
    std::fprintf(stderr, "fit-motion-gain: %s;%s gains %.2f (%s) to %.2f (%s), median %.2f\n", fitted.summary.c_str(), style.c_str(),
                 gains[order.front()], names[order.front()].c_str(), gains[order.back()], names[order.back()].c_str(),
                 gains[order[order.size() / 2]]);
  }
  if (!fitted.cost.empty()) std::fprintf(stderr, "fit-motion-gain: %s\n", fitted.cost.c_str());
}

namespace {
void run_fit_motion_gain(const FitMotionGainOptions& options) {
  ModelFile file = load_model_file(options.model);
  fit_motion_gain(file, options);
  save_model_file(options.output, file);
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
  command->add_option("--seconds", options->seconds, "seconds of each training take to dance and compare (a pattern model: each pattern held)")
      ->check(CLI::Range(5.0, 3600.0))
      ->capture_default_str();
  command->add_option("--mean-seconds", options->mean_seconds, "time constant of the running mean the deviations are measured from")
      ->check(CLI::Range(0.04, double(dance::MotionGain::kMaxMeanSeconds)))
      ->capture_default_str();
  command->add_option("--max-gain", options->max_gain, "largest gain a dimension may get")
      ->check(CLI::Range(1.0, double(dance::MotionGain::kMaxGain)))
      ->capture_default_str();
  command->add_option("--pattern-match", options->pattern_match,
                      "a pattern model's gain per pattern makes its dance: speed (as fast as the real part) or features "
                      "(nearest to the real part's windows)")
      ->check(CLI::IsMember({"speed", "features"}))
      ->capture_default_str();
  command->add_option("--gibbs", options->generation.gibbs, "Gibbs iterations per frame")->capture_default_str();
  // The smoothing to fit at and to store with the gains.
  add_output_smoothing_options(*command, options->generation);
  command->add_option("--max-jerk", options->max_jerk,
                      "raise the smoothing from --output-smoothing (or the model's) in steps of 0.05 until the gained dance's jerk on the "
                      "training songs is at most this many times the real dancers' (songs only)")
      ->check(CLI::Range(0.1, 10.0));
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit the takes again, and store nothing");
  command->callback([options] { run_fit_motion_gain(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_fit_motion_gain);

}  // namespace groovenet::cli
