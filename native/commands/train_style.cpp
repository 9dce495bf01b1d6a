// `groovenet train-style <tang-data> -o style.json`: fits the style classifier
// (dance/style_classifier.hpp) on the whole songs of the training takes, and measures it: each
// training song left out in turn, then the validation takes and the songs without motion (never
// trained on), the time it takes to settle after a song starts and after the music changes
// style, and optionally songs outside the four styles. `--add-to MODEL` also stores the weights
// as the model file's "style" section.
#include "commands.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/style_classifier.hpp"
#include "dance/style_training.hpp"
#include "model_io.hpp"
#include "song_descriptor_cache.hpp"
#include "tang_take_cache.hpp"
#include "tang_takes.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {
namespace fs = std::filesystem;
using dance::kStyleCount;
using dance::StyleModel;
using dance::style_names;

struct TrainStyleOptions {
  std::string data, output, analysis_from, add_to, cache = default_cache_folder();
  std::vector<std::string> outside;
  bool no_cache = false;
  double fps = 25.0, window_ms = 66.7, lowpass_hz = 5.0;
  dance::StyleTrainingSettings training;
  double segment_seconds = 60.0;  // the span a settle time is measured over
};

struct Song {
  std::string name;
  int style = -1;
  std::vector<float> descriptors;
};

std::size_t frames_of(const std::vector<float>& descriptors) { return descriptors.size() / DescriptorConfig::size(); }

int argmax(const float* p) { return int(std::max_element(p, p + kStyleCount) - p); }

// What the classifier said over a song: the mean probabilities after it settled, the fraction of
// those frames whose argmax is `style`, and the seconds from `from` until the argmax became
// `style` for good (within `until`; negative: never).
struct Verdict {
  std::array<double, kStyleCount> mean{};
  double right = 0, settle_seconds = -1;
  bool finite = true;
};

Verdict judge(const std::vector<float>& p, std::size_t from, std::size_t until, std::size_t settled_from, int style, double fps) {
  Verdict v;
  const std::size_t frames = p.size() / kStyleCount;
  until = std::min(until, frames);
  std::size_t counted = 0;
  for (std::size_t t = std::max(from, settled_from); t < frames; ++t) {
    const float* q = p.data() + t * kStyleCount;
    for (std::size_t s = 0; s < kStyleCount; ++s) {
      v.mean[s] += q[s];
      v.finite = v.finite && std::isfinite(q[s]);
    }
    v.right += argmax(q) == style;
    ++counted;
  }
  if (counted) {
    for (double& m : v.mean) m /= double(counted);
    v.right /= double(counted);
  }
  if (style >= 0 && until > from) {
    std::size_t t = until;
    while (t > from && argmax(p.data() + (t - 1) * kStyleCount) == style) --t;
    if (t < until) v.settle_seconds = double(t - from) / fps;
  }
  return v;
}

int verdict_style(const Verdict& v) { return int(std::max_element(v.mean.begin(), v.mean.end()) - v.mean.begin()); }

std::string probabilities_text(const std::array<double, kStyleCount>& p) {
  std::string text;
  for (std::size_t s = 0; s < kStyleCount; ++s) {
    char part[48];
    std::snprintf(part, sizeof part, "%s%s %.2f", s ? ", " : "", style_names()[s].c_str(), p[s]);
    text += part;
  }
  return text;
}

std::string seconds_text(double s) {
  if (s < 0) return "never";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

void run_train_style(const TrainStyleOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  DescriptorConfig config;
  config.fps = o.fps;
  config.window_seconds = o.window_ms * 1e-3;
  config.lowpass_hz = o.lowpass_hz;
  if (!o.analysis_from.empty()) config = dance::descriptor_config_for(load_model_file(o.analysis_from), o.analysis_from);
  dance::StyleTrainingSettings settings = o.training;
  settings.fps = config.fps;
  const std::string cache = o.no_cache ? "" : o.cache;

  const TangFolders folders = list_tang_folders(o.data);
  std::vector<Song> train, unheard, outside;
  auto load = [&](const std::string& path, const std::string& name, int style) {
    std::fprintf(stderr, "\rdescribing %-40s", name.c_str());
    return Song{name, style, song_descriptors(path, config, cache)};
  };
  for (const std::string& name : folders.with_motion)
    (is_validation_take(name) ? unheard : train).push_back(load((fs::path(o.data) / name / "audio.mp3").string(), name, dance::style_of_take(name)));
  for (const std::string& name : folders.songs_only)
    unheard.push_back(load((fs::path(o.data) / name / "audio.mp3").string(), name, dance::style_of_take(name)));
  for (const std::string& path : o.outside) outside.push_back(load(path, fs::path(path).filename().string(), -1));
  std::fprintf(stderr, "\r%-60s\r", "");
  for (const Song& song : train)
    if (song.style < 0) throw Error(o.data + ": " + song.name + " has no style in its name");
  if (train.empty()) throw Error(o.data + ": no training takes");
  const double described = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  std::vector<Eigen::MatrixXf> rows;
  std::vector<int> styles;
  for (const Song& song : train) {
    rows.push_back(dance::style_feature_rows(song.descriptors, settings));
    styles.push_back(song.style);
  }
  const auto settle = std::size_t(std::ceil(settings.settle_seconds * settings.fps));
  const auto segment = std::size_t(std::lround(o.segment_seconds * settings.fps));

  // Each training song left out in turn.
  std::printf("leave one song out (%zu training songs):\n", train.size());
  std::array<int, kStyleCount> songs{}, songs_right{};
  std::array<double, kStyleCount> frames_right{};
  for (std::size_t i = 0; i < train.size(); ++i) {
    std::vector<Eigen::MatrixXf> others;
    std::vector<int> other_styles;
    for (std::size_t j = 0; j < train.size(); ++j)
      if (j != i) {
        others.push_back(rows[j]);
        other_styles.push_back(styles[j]);
      }
    const StyleModel model = dance::fit_style_model(others, other_styles, settings);
    const Verdict v = judge(dance::style_probabilities_over(model, settings.fps, train[i].descriptors), 0, 0, settle, train[i].style, settings.fps);
    const auto s = std::size_t(train[i].style);
    ++songs[s];
    songs_right[s] += verdict_style(v) == train[i].style;
    frames_right[s] += v.right;
    std::printf("  %-11s %-8s -> %-8s %3.0f%% of frames right\n", train[i].name.c_str(), style_names()[s].c_str(),
                style_names()[std::size_t(verdict_style(v))].c_str(), 100 * v.right);
  }
  for (std::size_t s = 0; s < kStyleCount; ++s)
    if (songs[s])
      std::printf("  %-8s %d of %d songs right, %3.0f%% of frames right\n", style_names()[s].c_str(), songs_right[s], songs[s],
                  100 * frames_right[s] / songs[s]);

  const StyleModel model = dance::fit_style_model(rows, styles, settings);

  std::printf("unheard songs (validation takes and songs without motion):\n");
  std::vector<std::vector<float>> unheard_probabilities;
  for (const Song& song : unheard) {
    unheard_probabilities.push_back(dance::style_probabilities_over(model, settings.fps, song.descriptors));
    const Verdict v = judge(unheard_probabilities.back(), 0, segment, settle, song.style, settings.fps);
    const std::string truth = song.style >= 0 ? style_names()[std::size_t(song.style)] : "?";
    std::printf("  %-11s %-8s -> %-8s %3.0f%% of frames right, right for good %s after the start; %s\n", song.name.c_str(), truth.c_str(),
                style_names()[std::size_t(verdict_style(v))].c_str(), 100 * v.right, seconds_text(v.settle_seconds).c_str(),
                probabilities_text(v.mean).c_str());
  }

  // The music changes style: the middle minute of one unheard song, then of another of a
  // different style; how long until the argmax names the second and keeps it.
  std::printf("style changes (a minute of each song, from its 30th second):\n");
  std::vector<double> change_times;
  const auto skip = std::size_t(std::lround(30 * settings.fps));
  const std::size_t d = DescriptorConfig::size();
  for (const Song& a : unheard)
    for (const Song& b : unheard) {
      if (a.style == b.style || a.style < 0 || b.style < 0) continue;
      if (frames_of(a.descriptors) < skip + segment || frames_of(b.descriptors) < skip + segment) continue;
      std::vector<float> joined(a.descriptors.begin() + std::ptrdiff_t(skip * d), a.descriptors.begin() + std::ptrdiff_t((skip + segment) * d));
      joined.insert(joined.end(), b.descriptors.begin() + std::ptrdiff_t(skip * d), b.descriptors.begin() + std::ptrdiff_t((skip + segment) * d));
      const Verdict v = judge(dance::style_probabilities_over(model, settings.fps, joined), segment, 2 * segment, 0, b.style, settings.fps);
      std::printf("  %-11s -> %-11s the argmax is %s for good %s after the change\n", a.name.c_str(), b.name.c_str(),
                  style_names()[std::size_t(b.style)].c_str(), seconds_text(v.settle_seconds).c_str());
      if (v.settle_seconds >= 0) change_times.push_back(v.settle_seconds);
    }
  if (!change_times.empty()) {
    std::sort(change_times.begin(), change_times.end());
    std::printf("  median %.1f s over the %zu changes it followed\n", change_times[change_times.size() / 2], change_times.size());
  }

  if (!outside.empty()) std::printf("songs outside the four styles:\n");
  for (const Song& song : outside) {
    const std::vector<float> p = dance::style_probabilities_over(model, settings.fps, song.descriptors);
    const Verdict v = judge(p, 0, 0, settle, -1, settings.fps);
    std::array<double, kStyleCount> share{};
    double confidence = 0;
    std::size_t counted = 0;
    for (std::size_t t = settle; t < frames_of(song.descriptors); ++t, ++counted) {
      share[std::size_t(argmax(p.data() + t * kStyleCount))] += 1;
      confidence += *std::max_element(p.data() + t * kStyleCount, p.data() + (t + 1) * kStyleCount);
    }
    for (double& x : share) x /= std::max<std::size_t>(counted, 1);
    std::printf("  %-24s %s mean %s; argmax shares %s; mean top probability %.2f\n", song.name.c_str(), v.finite ? "finite," : "NOT FINITE,",
                probabilities_text(v.mean).c_str(), probabilities_text(share).c_str(), confidence / std::max<std::size_t>(counted, 1));
  }

  const std::string json = dance::style_model_to_json(model).dump();
  write_file_atomically(o.output, json);
  if (!o.add_to.empty()) {
    ModelFile file = load_model_file(o.add_to);
    dance::StyleClassifier(model, file.metadata.fps, o.add_to);  // refuses a model of another frame rate
    dance::store_style_model(model, file);
    save_model_file(o.add_to, file);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("wrote %s (%zu bytes) in %.1f s (%.1f s of them describing the songs)%s\n", o.output.c_str(), json.size(), total, described,
              o.add_to.empty() ? "" : (", and its style section into " + o.add_to).c_str());
}

void register_train_style(CLI::App& app) {
  auto o = std::make_shared<TrainStyleOptions>();
  CLI::App* command = app.add_subcommand("train-style", "fit and measure the classifier of the dance style heard in the music");
  command->add_option("data", o->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-o,--output", o->output, "the classifier's weights to write (.json)")->required();
  command->add_option("--analysis-from", o->analysis_from, "analyse the music as this model does (its fps, window and low-pass)");
  command->add_option("--fps", o->fps, "descriptor frames per second, without --analysis-from")->capture_default_str();
  command->add_option("--window-ms", o->window_ms, "analysis window in milliseconds, without --analysis-from")->capture_default_str();
  command->add_option("--lowpass-hz", o->lowpass_hz, "descriptor low-pass cut-off, without --analysis-from")->capture_default_str();
  command->add_option("--window-seconds", o->training.window_seconds, "time constant of the running statistics")
      ->check(CLI::Range(0.1, 60.0))->capture_default_str();
  command->add_option("--settle-seconds", o->training.settle_seconds, "music heard before the verdict counts fully")
      ->check(CLI::Range(0.0, 120.0))->capture_default_str();
  command->add_option("--ridge", o->training.ridge, "L2 penalty on the weights")->check(CLI::NonNegativeNumber)->capture_default_str();
  command->add_option("--outside", o->outside, "audio files of music outside the four styles, to report what it says")
      ->check(CLI::ExistingFile);
  command->add_option("--add-to", o->add_to, "also store the weights as this model file's style section")->check(CLI::ExistingFile);
  command->add_option("--cache", o->cache, "folder of the cache of song descriptors")->capture_default_str();
  command->add_flag("--no-cache", o->no_cache, "describe every song again, and store nothing");
  command->callback([o] { run_train_style(*o); });
}
}  // namespace

GROOVENET_COMMAND(register_train_style);

}  // namespace groovenet::cli
