// `groovenet features <audio> -o out.csv|out.f32 [--plot out.svg|out.png]`: the descriptor frames of an
// audio file, computed by the same core code as the AudioWorklet, aligned with the audio (frame
// k centred on time k / fps; the low-pass filter's delay is compensated offline).
#include "commands.hpp"
#include "file_descriptors.hpp"
#include "png_plot.hpp"
#include "svg_plot.hpp"
#include "util/error.hpp"

#include <cstdio>
#include <memory>
#include <sstream>
#include <string>

namespace groovenet::cli {
namespace {
struct FeaturesOptions {
  std::string input;
  std::string output;
  std::string plot;
  std::string plot_descriptors = "rms,spectral_centroid,spectral_flux,pitch,mfcc_01";
  double fps = 60.0;
  double window_ms = 66.7;
  double lowpass_hz = 5.0;
  bool quiet = false;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

void run_features(const FeaturesOptions& o) {
  const bool csv = ends_with(o.output, ".csv");
  if (!csv && !ends_with(o.output, ".f32")) throw Error(o.output + ": output must end in .csv or .f32");
  const bool png = ends_with(o.plot, ".png");
  if (!o.plot.empty() && !png && !ends_with(o.plot, ".svg")) {
    throw Error(o.plot + ": --plot writes SVG or PNG (name it .svg or .png)");
  }
  const auto plot_names = split_names(o.plot_descriptors);

  DescriptorConfig config;
  config.fps = o.fps;
  config.window_seconds = o.window_ms * 1e-3;
  config.lowpass_hz = o.lowpass_hz;
  const DescriptorTable table = extract_file_descriptors(o.input, config, [&](double fraction) {
    if (!o.quiet) std::fprintf(stderr, "\r%s: %3.0f%%", o.input.c_str(), fraction * 100.0);
  });
  if (!o.quiet) std::fprintf(stderr, "\r%s: %zu frames of %zu descriptors\n", o.input.c_str(),
                             table.frame_count(), table.dimension());
  if (csv) {
    write_descriptor_csv(table, o.output);
  } else {
    write_descriptor_f32(table, o.output);
  }
  if (png) {
    write_descriptor_png(table, plot_names, o.plot);
  } else if (!o.plot.empty()) {
    write_descriptor_svg(table, plot_names, o.plot);
  }
}

void register_features(CLI::App& app) {
  auto o = std::make_shared<FeaturesOptions>();
  CLI::App* command = app.add_subcommand("features", "audio descriptors of a file, one row per frame");
  command->add_option("audio", o->input, "audio file (wav, flac, ogg, opus, mp3)")->required();
  command->add_option("-o,--output", o->output, "output: .csv (named columns) or .f32 (binary with a JSON header)")
      ->required();
  command->add_option("--fps", o->fps, "frames per second (hop = 1/fps)")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--window-ms", o->window_ms, "analysis window in milliseconds")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--lowpass-hz", o->lowpass_hz, "cut-off of the linear-phase low-pass FIR; 0 for raw frames")
      ->capture_default_str();
  command->add_option("--plot", o->plot, "also draw descriptors over time into this .svg or .png file");
  command->add_option("--plot-descriptors", o->plot_descriptors, "comma-separated names to plot")->capture_default_str();
  command->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  command->callback([o] { run_features(*o); });
}
}  // namespace

GROOVENET_COMMAND(register_features);

}  // namespace groovenet::cli
