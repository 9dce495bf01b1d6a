// `groovenet descriptor-stability <tang-dir>`: how much Rubber Band's tempo change (the
// evaluation's, `change_tempo`) moves each descriptor of the training songs, even at a change of
// tempo too small to matter (1.0001 by default). The descriptors it moves most are the ones a
// model should not lean on if its dance to a stretched song is to be its own dance played faster
// (a dance that leans on them is not its own dance played faster); the list above --threshold is printed in
// the form `train --leave-out-descriptors` takes. Only the training takes' songs are read: the
// validation split is never used to choose what a model hears.
#include "audio/descriptor_config.hpp"
#include "audio/descriptor_extractor.hpp"
#include "audio_file.hpp"
#include "commands.hpp"
#include "console_progress.hpp"
#include "metrics/descriptor_stability.hpp"
#include "tang_takes.hpp"
#include "text_files.hpp"
#include "time_stretch.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace groovenet::cli {
namespace {
namespace fs = std::filesystem;

struct StabilityOptions {
  std::string data;
  std::vector<std::string> only;
  std::vector<double> factors{1.0001};
  double threshold = 0.28;
  std::string json;
  int threads = 2;
  std::string engine = "finer";
};

// The descriptors' change on one song, per factor: its frames against its frames played that
// many times as fast.
std::vector<std::vector<double>> song_changes(const std::string& path, const DescriptorConfig& model_config,
                                              const std::vector<double>& factors, StretchEngine engine) {
  const MonoAudio audio = read_mono_audio(path);
  DescriptorConfig config = model_config;
  config.sample_rate = audio.sample_rate;
  config.validate();
  const std::vector<float> original = extract_descriptors(audio.samples.data(), audio.samples.size(), config);
  std::vector<std::vector<double>> changes;
  for (const double factor : factors) {
    const std::vector<float> stretched = change_tempo(audio.samples, audio.sample_rate, factor, engine);
    const std::vector<float> changed = extract_descriptors(stretched.data(), stretched.size(), config);
    changes.push_back(metrics::descriptor_change(original, changed, DescriptorConfig::size(), factor, config.delay_frames()));
  }
  return changes;
}

void run_stability(const StabilityOptions& options) {
  std::vector<std::string> songs;
  for (const std::string& name : list_tang_folders(options.data).with_motion) {
    if (is_validation_take(name)) continue;
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), name) == options.only.end()) continue;
    songs.push_back(name);
  }
  for (const std::string& name : options.only) {
    if (std::find(songs.begin(), songs.end(), name) == songs.end()) {
      throw Error(options.data + ": " + name + (is_validation_take(name) ? " is a validation take, never used here" : " is not a training take there"));
    }
  }
  if (songs.empty()) throw Error(options.data + ": no training takes");
  const StretchEngine engine = stretch_engine_named(options.engine, "descriptor-stability --stretch-engine");

  DescriptorConfig config;
  config.fps = 25.0;  // the models' rate (train)
  const std::vector<std::string> names = DescriptorConfig::names();
  std::vector<std::vector<std::vector<double>>> changes(songs.size());  // song, factor, descriptor
  std::vector<std::string> failures(songs.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress_lock;
  const Progress progress = console_progress("descriptor-stability");
  auto work = [&] {
    for (std::size_t s = next++; s < songs.size(); s = next++) {
      try {
        changes[s] = song_changes((fs::path(options.data) / songs[s] / "audio.mp3").string(), config, options.factors, engine);
      } catch (const std::exception& error) {
        failures[s] = error.what();
      }
      const std::lock_guard<std::mutex> lock(progress_lock);
      progress("stretching songs", ++done, songs.size());
    }
  };
  std::vector<std::thread> workers;
  for (int t = 0; t < std::max(1, options.threads); ++t) workers.emplace_back(work);
  for (std::thread& worker : workers) worker.join();
  for (std::size_t s = 0; s < songs.size(); ++s) {
    if (!failures[s].empty()) throw Error(songs[s] + ": " + failures[s]);
  }

  // Each descriptor's figure: its median change over the songs, averaged over the factors.
  struct Row {
    std::string name;
    double figure = 0;
    std::vector<double> medians;  // per factor
  };
  std::vector<Row> rows;
  for (std::size_t k = 0; k < names.size(); ++k) {
    Row row{names[k], 0, {}};
    for (std::size_t f = 0; f < options.factors.size(); ++f) {
      std::vector<double> values;
      for (const auto& song : changes) values.push_back(song[f][k]);
      row.medians.push_back(median(values));
      row.figure += row.medians.back() / double(options.factors.size());
    }
    rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.figure > b.figure; });

  std::printf("Descriptor change under Rubber Band's tempo change (%s engine), %zu training songs: RMS difference at the same musical time / "
              "the descriptor's standard deviation over the song (0 unchanged, about 1.4 unrelated); median over the songs, then "
              "the mean over the factors\n\n%-22s %8s",
              stretch_engine_name(engine), songs.size(), "descriptor", "mean");
  for (const double factor : options.factors) std::printf(" %9.6gx", factor);
  std::printf("\n");
  std::vector<std::string> above;
  for (const Row& row : rows) {
    std::printf("%-22s %8.3f", row.name.c_str(), row.figure);
    for (const double m : row.medians) std::printf(" %10.3f", m);
    std::printf("\n");
    if (row.figure > options.threshold) above.push_back(row.name);
  }
  // In the descriptors' own order, as train --leave-out-descriptors reads them back.
  std::vector<std::string> leave_out;
  for (const std::string& name : names)
    if (std::find(above.begin(), above.end(), name) != above.end()) leave_out.push_back(name);
  std::printf("\n%zu of %zu descriptors change by more than %.3g: --leave-out-descriptors", leave_out.size(), names.size(),
              options.threshold);
  for (const std::string& name : leave_out) std::printf(" %s", name.c_str());
  std::printf("\n");

  if (!options.json.empty()) {
    // "descriptors" gives the layout's order (the objects below are sorted by name).
    nlohmann::json out = {{"tempo_factors", options.factors}, {"songs", songs},           {"threshold", options.threshold},
                          {"descriptors", names},             {"leave_out", leave_out},
                          {"stretch_engine", stretch_engine_name(engine)}};
    nlohmann::json figure = nlohmann::json::object(), by_factor = nlohmann::json::array();
    for (const Row& row : rows) figure[row.name] = row.figure;
    for (std::size_t f = 0; f < options.factors.size(); ++f) {
      nlohmann::json per = nlohmann::json::object();
      for (std::size_t k = 0; k < names.size(); ++k) {
        nlohmann::json values = nlohmann::json::array();
        for (const auto& song : changes) values.push_back(song[f][k]);
        per[names[k]] = values;
      }
      by_factor.push_back({{"tempo_factor", options.factors[f]}, {"change_by_song", per}});
    }
    out["change"] = figure;
    out["by_factor"] = by_factor;
    write_file_atomically(options.json, out.dump(1) + "\n");
  }
}

void register_descriptor_stability(CLI::App& app) {
  auto options = std::make_shared<StabilityOptions>();
  CLI::App* command = app.add_subcommand(
      "descriptor-stability", "How much Rubber Band's tempo change moves each descriptor of the training songs (what to leave out of a context)");
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("--only", options->only, "these training takes' songs only (folder names; default: every training take's)");
  command
      ->add_option("--factor", options->factors,
                   "tempo factors, e.g. 0.9 1.1 as the evaluation's test (1.0001: the stretcher's texture alone)")
      ->check(CLI::Range(0.5, 2.0))
      ->capture_default_str();
  command->add_option("--threshold", options->threshold, "list the descriptors whose change (the mean over the factors) is above this")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--json", options->json, "also write every song's figures to this JSON file");
  command->add_option("--threads", options->threads, "songs stretched at once")->check(CLI::Range(1, 64))->capture_default_str();
  command->add_option("--stretch-engine", options->engine, "Rubber Band's engine: finer (R3) or faster (R2, short window; before)")
      ->check(CLI::IsMember(stretch_engine_names()))
      ->capture_default_str();
  command->callback([options] { run_stability(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_descriptor_stability);

}  // namespace groovenet::cli
