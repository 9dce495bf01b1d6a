// `groovenet decode <audio> -o out.wav [--seconds S --start T]`: the mono float samples the CLI
// computes descriptors from, as a 32-bit float WAV, so node tools (the essentia.js comparison,
// the WASM benchmark) use exactly the same samples as the native build.
#include "audio_file.hpp"
#include "commands.hpp"
#include "util/error.hpp"

#include <sndfile.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace groovenet::cli {
namespace {
struct DecodeOptions {
  std::string input;
  std::string output;
  double start = 0.0;
  double seconds = 0.0;  // 0: to the end
};

void run_decode(const DecodeOptions& o) {
  const MonoAudio audio = read_mono_audio(o.input);
  const auto first = std::min(audio.samples.size(), std::size_t(std::llround(o.start * audio.sample_rate)));
  std::size_t count = audio.samples.size() - first;
  if (o.seconds > 0) count = std::min(count, std::size_t(std::llround(o.seconds * audio.sample_rate)));
  if (count == 0) throw Error(o.input + ": no samples after " + std::to_string(o.start) + " s");

  SF_INFO info{};
  info.samplerate = int(audio.sample_rate);
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  const std::string temp = o.output + ".tmp";
  SNDFILE* file = sf_open(temp.c_str(), SFM_WRITE, &info);
  if (!file) throw Error(o.output + ": cannot open for writing: " + sf_strerror(nullptr));
  const sf_count_t written = sf_writef_float(file, audio.samples.data() + first, sf_count_t(count));
  sf_close(file);
  if (written != sf_count_t(count)) {
    std::remove(temp.c_str());
    throw Error(o.output + ": write failed");
  }
  std::error_code error;
  std::filesystem::rename(temp, o.output, error);
  if (error) throw Error(o.output + ": cannot move the written file into place: " + error.message());
}

void register_decode(CLI::App& app) {
  auto o = std::make_shared<DecodeOptions>();
  CLI::App* command = app.add_subcommand("decode", "write an audio file's mono samples as a float WAV");
  command->add_option("audio", o->input, "audio file (wav, flac, ogg, opus, mp3)")->required();
  command->add_option("-o,--output", o->output, "output .wav (mono, 32-bit float)")->required();
  command->add_option("--start", o->start, "start time in seconds")->check(CLI::NonNegativeNumber);
  command->add_option("--seconds", o->seconds, "length in seconds (default: to the end)")->check(CLI::NonNegativeNumber);
  command->callback([o] { run_decode(*o); });
}
}  // namespace

GROOVENET_COMMAND(register_decode);

}  // namespace groovenet::cli
