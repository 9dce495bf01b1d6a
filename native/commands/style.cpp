// `groovenet style <song> (--style-model style.json | --model model.gnm)`: the dance style the
// classifier (dance/style_classifier.hpp) hears in a song, as it goes: the probabilities every
// --every seconds, then their mean after it settled.
#include "commands.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/style_classifier.hpp"
#include "file_descriptors.hpp"
#include "model_io.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace groovenet::cli {
namespace {
using dance::kStyleCount;
using dance::style_names;

struct StyleOptions {
  std::string song, style_model, model;
  double every_seconds = 1.0, window_ms = 66.7, lowpass_hz = 5.0;
};

void run_style(const StyleOptions& o) {
  if (o.style_model.empty() == o.model.empty()) throw Error("style: give either --style-model or --model");
  DescriptorConfig config;
  std::optional<dance::StyleModel> model;
  std::string source;
  if (!o.model.empty()) {
    source = o.model;
    const ModelFile file = load_model_file(o.model);
    model = dance::style_model_of(file, o.model);
    if (!model) throw Error(o.model + ": the model has no style section (train-style --add-to stores one)");
    config = dance::recorded_descriptor_config(file, o.model);
  } else {
    source = o.style_model;
    nlohmann::json json;
    try {
      json = nlohmann::json::parse(read_text_file(o.style_model));
    } catch (const nlohmann::json::exception& e) {
      throw Error(o.style_model + ": not JSON (" + e.what() + ")");
    }
    model = dance::style_model_from_json(json, o.style_model);
    config.fps = model->fps;
    config.window_seconds = o.window_ms * 1e-3;
    config.lowpass_hz = o.lowpass_hz;
  }
  dance::StyleClassifier classifier(*model, config.fps, source);
  const DescriptorTable table = extract_file_descriptors(o.song, config);
  const auto every = std::max<std::size_t>(1, std::size_t(std::lround(o.every_seconds * config.fps)));
  std::printf("time_s,%s,%s,%s,%s,most_likely,settled,evidence\n", style_names()[0].c_str(), style_names()[1].c_str(),
              style_names()[2].c_str(), style_names()[3].c_str());
  dance::StyleTally tally;
  for (std::size_t t = 0; t < table.frame_count(); ++t) {
    classifier.hear(table.frames.data() + t * table.dimension());
    tally.add(classifier);
    const float* p = classifier.probabilities();
    if ((t + 1) % every == 0)
      std::printf("%.2f,%.3f,%.3f,%.3f,%.3f,%s,%d,%.2f\n", double(t + 1) / config.fps, p[0], p[1], p[2], p[3],
                  style_names()[std::size_t(classifier.most_likely())].c_str(), int(classifier.settled()), classifier.evidence());
  }
  if (tally.settled_frames() > 0) {
    const std::array<double, kStyleCount> mean = tally.mean();
    std::fprintf(stderr, "%s: %s (mean after settling: cha-cha %.2f, rumba %.2f, tango %.2f, waltz %.2f)\n", o.song.c_str(),
                 style_names()[std::size_t(tally.most_likely())].c_str(), mean[0], mean[1], mean[2], mean[3]);
  } else {
    std::fprintf(stderr, "%s: too short for the classifier to settle\n", o.song.c_str());
  }
}

void register_style(CLI::App& app) {
  auto o = std::make_shared<StyleOptions>();
  CLI::App* command = app.add_subcommand("style", "the dance style heard in a song, over time (CSV on stdout, the verdict on stderr)");
  command->add_option("song", o->song, "audio file")->required()->check(CLI::ExistingFile);
  command->add_option("--style-model", o->style_model, "the classifier's weights (train-style's .json)")->check(CLI::ExistingFile);
  command->add_option("--model", o->model, "a model file with a style section (it also gives the analysis)")->check(CLI::ExistingFile);
  command->add_option("--every", o->every_seconds, "seconds between printed rows")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--window-ms", o->window_ms, "analysis window with --style-model")->capture_default_str();
  command->add_option("--lowpass-hz", o->lowpass_hz, "descriptor low-pass cut-off with --style-model")->capture_default_str();
  command->callback([o] { run_style(*o); });
}
}  // namespace

GROOVENET_COMMAND(register_style);

}  // namespace groovenet::cli
