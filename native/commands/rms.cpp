// `groovenet rms <audio>`: RMS per analysis frame, the first descriptor, computed by the same
// core code as the AudioWorklet. Prints one value per line or a JSON object.
#include "audio/rms_meter.hpp"
#include "audio_file.hpp"
#include "commands.hpp"
#include "util/error.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace groovenet::cli {
namespace {
struct RmsOptions {
  std::string input;
  double window_ms = 66.7;
  double fps = 60.0;
  bool json = false;
};

void run_rms(const RmsOptions& options) {
  const MonoAudio audio = read_mono_audio(options.input);
  const auto window = static_cast<std::size_t>(std::lround(options.window_ms * 1e-3 * audio.sample_rate));
  const auto hop = static_cast<std::size_t>(std::lround(audio.sample_rate / options.fps));
  if (window == 0 || hop == 0) throw Error(options.input + ": window or hop rounds to zero samples");

  constexpr std::size_t kBlock = 4096;
  RmsMeter meter(window, hop, kBlock);
  std::printf(options.json ? "{\"sample_rate\":%.17g,\"window\":%zu,\"hop\":%zu,\"rms\":[" : "", audio.sample_rate, window, hop);
  std::size_t printed = 0;
  for (std::size_t start = 0; start < audio.samples.size(); start += kBlock) {
    const std::size_t n = std::min(kBlock, audio.samples.size() - start);
    std::copy_n(audio.samples.data() + start, n, meter.input());
    const std::size_t produced = meter.push(n);
    for (std::size_t k = 0; k < produced; ++k, ++printed) {
      if (options.json) {
        std::printf("%s%.9g", printed ? "," : "", meter.output()[k]);
      } else {
        std::printf("%.9g\n", meter.output()[k]);
      }
    }
  }
  if (options.json) std::printf("]}\n");
}
void register_rms(CLI::App& app) {
  auto options = std::make_shared<RmsOptions>();
  CLI::App* command = app.add_subcommand("rms", "RMS of an audio file per analysis frame");
  command->add_option("audio", options->input, "audio file (wav, flac, ogg, opus, mp3)")->required();
  command->add_option("--window-ms", options->window_ms, "analysis window in milliseconds")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--fps", options->fps, "frames per second (hop = 1/fps)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  command->add_flag("--json", options->json, "print a JSON object instead of one value per line");
  command->callback([options] { run_rms(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_rms);

}  // namespace groovenet::cli
