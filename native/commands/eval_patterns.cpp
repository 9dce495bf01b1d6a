// `groovenet eval-patterns <tang-dir> -m <pattern-model.gnm>`: does a pattern model (made by
// `train-patterns`) hold each pattern while its label is held, and switch when it changes?
//
// The real parts of the take (the model header says where they lie) are cut into windows of
// --window seconds every --hop seconds; each window's pattern features (metrics/patterns.hpp)
// are z-scored by the real windows' statistics, and a nearest-centroid classifier is built from
// them. The ceiling is that classifier on the real windows, each scored against centroids that
// leave out every window overlapping it. Then the model dances label schedules, each label held
// for --seconds-per-label seconds, in three orders (forward, reverse, and an order that makes
// every ordered change once); every window of the generated dance is classified. Reported: the
// confusion matrix and accuracy of the windows that lie wholly inside one held label, the
// switch latency (from a change to the end of the first window classified as the new label that
// stays so for --confirm seconds), and chance (1 / labels). Beside them, each part's motion
// energy (median joint speed) in the real take and in the generated dance while its label is
// held, which tells a model that freezes from one that dances the wrong pattern.
#include "commands.hpp"
#include "dance/performer.hpp"
#include "generation_options.hpp"
#include "metrics/kinetic_features.hpp"
#include "metrics/motion_quality.hpp"
#include "metrics/patterns.hpp"
#include "model_io.hpp"
#include "pattern_take.hpp"
#include "tang_take_cache.hpp"
#include "text_files.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace groovenet::cli {
namespace {
using nlohmann::json;

struct EvalPatternsOptions {
  std::string data, model, json_output;
  double seconds_per_label = 10, window_s = kPatternWindowSeconds, hop_s = kPatternHopSeconds, confirm_s = 1;
  GenerationOptions generation;  // only the Gibbs iterations, the seed and --no-fitted-motion-gain are options here
  std::string cache = default_cache_folder();
  bool no_cache = false;
};

// What the report says of the motion gains the dance was shown with.
std::string motion_gain_text(const dance::MotionGain& gain) {
  if (!gain.enabled()) return "no motion gain";
  if (!gain.per_pattern.empty()) return "motion gains fitted per pattern (fit-motion-gain)";
  if (!gain.per_dimension.empty()) return "motion gains fitted per dimension";
  char text[32];
  std::snprintf(text, sizeof text, "motion gain %.2f", double(gain.gain));
  return text;
}

struct Run {
  std::string order_name;
  std::vector<int> order;
  std::vector<int> truth, predicted;  // windows wholly inside a hold
  metrics::SwitchLatency latency;
  double mean_distance = 0;           // to the nearest centroid, z-scored units
};

std::string matrix_text(const Eigen::MatrixXi& m, const std::vector<std::string>& names) {
  std::string out = "        true \\ classified:";
  for (std::size_t c = 0; c < names.size(); ++c) out += "  " + std::to_string(c + 1);
  out += "   accuracy\n";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    char line[64];
    std::snprintf(line, sizeof line, "        %-20s", names[std::size_t(r)].substr(0, 20).c_str());
    out += line;
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      std::snprintf(line, sizeof line, " %3d", m(r, c));
      out += line;
    }
    const int total = m.row(r).sum();
    std::snprintf(line, sizeof line, "   %5.1f%%\n", total ? 100.0 * m(r, r) / total : 0.0);
    out += line;
  }
  return out;
}

json matrix_json(const Eigen::MatrixXi& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

// The classifier on the real windows, each scored against centroids that leave out every
// window overlapping it: what the generated dance's accuracy is read against.
struct Ceiling {
  Eigen::MatrixXi confusion;
  double mean_distance = 0;  // of the real windows to their nearest centroid, z-scored units
};

Ceiling classify_real_windows(const PatternReference& reference, int labels) {
  const std::vector<int> predicted = metrics::classify_leaving_overlaps_out(reference.features, reference.labels, labels, reference.windows);
  std::vector<int> truth, kept;
  for (std::size_t i = 0; i < predicted.size(); ++i)
    if (predicted[i] >= 0) {
      truth.push_back(reference.labels[i]);
      kept.push_back(predicted[i]);
    }
  Ceiling ceiling{metrics::confusion_matrix(truth, kept, labels), 0};
  for (Eigen::Index i = 0; i < reference.features.rows(); ++i)
    ceiling.mean_distance += (reference.classifier.centroids().rowwise() - reference.features.row(i)).rowwise().norm().minCoeff();
  ceiling.mean_distance /= double(reference.features.rows());
  return ceiling;
}

// The model dancing one order of labels, each held `hold` frames: its windows classified, those
// wholly inside one held label kept, the switch latency, and the motion energy of each frame
// whose label is held to the next (metrics::motion_energy: frame t to t + 1) gathered per label.
Run dance_order(dance::Performer& performer, const std::string& name, const std::vector<int>& order, std::size_t hold,
                const PatternReference& reference, std::size_t window, std::size_t hop, std::size_t confirm,
                std::vector<std::vector<double>>& energy_of, const std::string& model) {
  Run run{name, order, {}, {}, {}, 0};
  const std::vector<int> schedule = metrics::label_schedule(order, hold);
  PositionClip clip{{}, performer.joint_count(), performer.fps()};
  performer.reset();
  for (int label : schedule) {
    const float* p = performer.step_label(label);
    clip.xyz.insert(clip.xyz.end(), p, p + 3 * clip.joints);
  }
  for (float x : clip.xyz)
    if (!std::isfinite(x)) throw Error(model + ": the generated dance has non-finite joint positions (order " + name + ")");
  const std::vector<double> energy = metrics::motion_energy(clip.view());
  for (std::size_t t = 0; t + 1 < schedule.size(); ++t)
    if (schedule[t + 1] == schedule[t]) energy_of[std::size_t(schedule[t])].push_back(energy[t]);
  const std::vector<metrics::FrameWindow> windows = metrics::sliding_windows(0, schedule.size(), window, hop);
  const Eigen::MatrixXd features = reference.normaliser.apply(metrics::window_pattern_features(clip.view(), windows));
  const std::vector<int> predicted = reference.classifier.classify_rows(features);
  for (std::size_t i = 0; i < windows.size(); ++i) {
    run.mean_distance += (reference.classifier.centroids().rowwise() - features.row(Eigen::Index(i))).rowwise().norm().minCoeff();
    const int label = metrics::held_label(schedule, windows[i]);
    if (label < 0) continue;
    run.truth.push_back(label);
    run.predicted.push_back(predicted[i]);
  }
  run.mean_distance /= double(windows.size());
  run.latency = metrics::switch_latency(schedule, windows, predicted, performer.fps(), confirm);
  return run;
}

void run_eval_patterns(const EvalPatternsOptions& options) {
  if (!(options.seconds_per_label > 0) || !(options.window_s > 0) || !(options.hop_s > 0) || options.confirm_s < 0) {
    throw Error("eval-patterns: --seconds-per-label, --window and --hop must be positive, --confirm not negative");
  }
  if (options.window_s > options.seconds_per_label) {
    throw Error("eval-patterns: a window of " + std::to_string(options.window_s) + " s never fits inside a hold of " +
                std::to_string(options.seconds_per_label) + " s");
  }
  const ModelFile file = load_model_file(options.model);
  const PatternSpec spec = pattern_spec_from_model(file, options.model);
  const std::unique_ptr<dance::Performer> made = make_performer(file, options.model, options.generation);
  dance::Performer& performer = *made;
  const int labels = performer.label_count();
  const double fps = performer.fps();
  std::vector<std::string> names;
  for (const PatternSegment& s : spec.segments) names.push_back(s.name);

  // The real parts, windowed, and the classifier built on them.
  const PositionClip real = pattern_take_positions(options.data, spec, performer, options.no_cache ? "" : options.cache, options.model);
  const auto window = std::size_t(std::lround(options.window_s * fps)), hop = std::max<std::size_t>(1, std::size_t(std::lround(options.hop_s * fps)));
  const auto confirm = std::size_t(std::lround(options.confirm_s * fps));
  const PatternReference reference(spec, real, window, hop, options.model);
  const Ceiling ceiling_run = classify_real_windows(reference, labels);
  const Eigen::MatrixXi& ceiling = ceiling_run.confusion;
  const double real_distance = ceiling_run.mean_distance;
  const std::vector<double> real_energy_median = part_median_speeds(real, spec);

  // The model dances the orders: forward, reverse, and every ordered change once.
  std::vector<int> forward(static_cast<std::size_t>(labels)), reverse;
  std::iota(forward.begin(), forward.end(), 0);
  reverse.assign(forward.rbegin(), forward.rend());
  const auto hold = std::size_t(std::lround(options.seconds_per_label * fps));
  std::vector<std::vector<double>> generated_energy_of(static_cast<std::size_t>(labels));
  std::vector<Run> runs;
  for (const auto& [name, order] : std::vector<std::pair<std::string, std::vector<int>>>{
           {"forward", forward}, {"reverse", reverse}, {"all changes", metrics::all_changes_order(labels)}})
    runs.push_back(dance_order(performer, name, order, hold, reference, window, hop, confirm, generated_energy_of, options.model));
  std::vector<int> all_truth, all_predicted;
  std::vector<double> all_latency;
  int all_changes = 0, all_never = 0;
  for (const Run& run : runs) {
    all_truth.insert(all_truth.end(), run.truth.begin(), run.truth.end());
    all_predicted.insert(all_predicted.end(), run.predicted.begin(), run.predicted.end());
    all_latency.insert(all_latency.end(), run.latency.seconds.begin(), run.latency.seconds.end());
    all_changes += run.latency.changes;
    all_never += run.latency.never;
  }
  const Eigen::MatrixXi confusion = metrics::confusion_matrix(all_truth, all_predicted, labels);

  // The report.
  std::printf("eval-patterns: %s, %d patterns of %s; windows of %.1f s every %.2f s; %.1f s per label; %d Gibbs iterations; %s\n",
              options.model.c_str(), labels, spec.take.c_str(), options.window_s, options.hop_s, options.seconds_per_label,
              options.generation.gibbs, motion_gain_text(performer.playback().motion_gain).c_str());
  std::printf("  chance: %.1f%%\n", 100.0 / labels);
  std::printf("  ceiling (real parts, each window against centroids without the windows it overlaps): %.1f%% of %d windows\n%s",
              100 * metrics::accuracy(ceiling), ceiling.sum(), matrix_text(ceiling, names).c_str());
  std::printf("  generated, windows wholly inside a held label: %.1f%% of %d windows\n%s", 100 * metrics::accuracy(confusion), confusion.sum(),
              matrix_text(confusion, names).c_str());
  json runs_json = json::array();
  for (const Run& run : runs) {
    const Eigen::MatrixXi m = metrics::confusion_matrix(run.truth, run.predicted, labels);
    std::string order;
    for (int label : run.order) order += std::to_string(label + 1);
    std::printf("  order %-11s (%s): held accuracy %5.1f%%; switches %d, confirmed %zu, median latency %.2f s; distance to nearest centroid %.2f\n",
                run.order_name.c_str(), order.c_str(), 100 * metrics::accuracy(m), run.latency.changes, run.latency.seconds.size(),
                median(run.latency.seconds), run.mean_distance);
    runs_json.push_back({{"order", run.order_name},
                         {"labels", run.order},
                         {"held_accuracy", metrics::accuracy(m)},
                         {"confusion", matrix_json(m)},
                         {"changes", run.latency.changes},
                         {"never_confirmed", run.latency.never},
                         {"latency_seconds", run.latency.seconds},
                         {"mean_distance_to_nearest_centroid", run.mean_distance}});
  }
  const double mean_latency = all_latency.empty() ? std::nan("")
                                                  : std::accumulate(all_latency.begin(), all_latency.end(), 0.0) / double(all_latency.size());
  std::printf("  switch latency over all orders: %d changes, %zu confirmed, %d never; median %.2f s, mean %.2f s (window %.1f s, confirm %.1f s)\n",
              all_changes, all_latency.size(), all_never, median(all_latency), mean_latency, options.window_s, options.confirm_s);
  std::printf("  distance to the nearest centroid (z-scored features): real windows %.2f\n", real_distance);
  std::vector<double> generated_energy_median;
  std::printf("  motion energy, median joint speed (m/s), real part / generated while its label is held:");
  for (int k = 0; k < labels; ++k) {
    generated_energy_median.push_back(median(generated_energy_of[std::size_t(k)]));
    std::printf("%s %d: %.3f / %.3f", k ? "," : "", k + 1, real_energy_median[std::size_t(k)], generated_energy_median.back());
  }
  std::printf("\n");

  if (!options.json_output.empty()) {
    const json report = {{"model", options.model},
                         {"take", spec.take},
                         {"labels", names},
                         {"window_seconds", options.window_s},
                         {"hop_seconds", options.hop_s},
                         {"seconds_per_label", options.seconds_per_label},
                         {"confirm_seconds", options.confirm_s},
                         {"gibbs", options.generation.gibbs},
                         {"seed", options.generation.seed},
                         {"motion_gain", motion_gain_text(performer.playback().motion_gain)},
                         {"motion_gain_per_pattern", performer.playback().motion_gain.per_pattern},
                         {"chance", 1.0 / labels},
                         {"ceiling_accuracy", metrics::accuracy(ceiling)},
                         {"ceiling_confusion", matrix_json(ceiling)},
                         {"held_accuracy", metrics::accuracy(confusion)},
                         {"held_confusion", matrix_json(confusion)},
                         {"changes", all_changes},
                         {"never_confirmed", all_never},
                         {"median_latency_seconds", median(all_latency)},
                         {"mean_latency_seconds", mean_latency},
                         {"real_mean_distance_to_nearest_centroid", real_distance},
                         {"real_median_energy_m_per_s", real_energy_median},
                         {"generated_median_energy_m_per_s", generated_energy_median},
                         {"runs", runs_json}};
    write_file_atomically(options.json_output, report.dump(1) + "\n");
  }
}

void register_eval_patterns(CLI::App& app) {
  auto options = std::make_shared<EvalPatternsOptions>();
  CLI::App* command = app.add_subcommand("eval-patterns", "Measure how a pattern model holds and switches its patterns");
  command->add_option("data", options->data, "the Tang data folder (the model's take is read from it)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-m,--model", options->model, "pattern model (.gnm, from train-patterns)")->required();
  command->add_option("--seconds-per-label", options->seconds_per_label, "how long each label is held")->capture_default_str();
  command->add_option("--window", options->window_s, "classified window, seconds")->capture_default_str();
  command->add_option("--hop", options->hop_s, "hop between windows, seconds")->capture_default_str();
  command->add_option("--confirm", options->confirm_s, "a switch counts once the new label holds this long")->capture_default_str();
  command->add_option("--gibbs", options->generation.gibbs, "Gibbs iterations per frame")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--seed", options->generation.seed, "random seed")->capture_default_str();
  command->add_flag("--no-fitted-motion-gain", options->generation.no_fitted_gains,
                    "leave out the model's motion gains fitted per pattern (fit-motion-gain)");
  command->add_option("--json", options->json_output, "also write the figures as JSON");
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit the take again, and store nothing");
  command->callback([options] { run_eval_patterns(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_eval_patterns);

}  // namespace groovenet::cli
