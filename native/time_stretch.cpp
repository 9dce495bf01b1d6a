#include "time_stretch.hpp"

#include "audio/rms.hpp"
#include "util/error.hpp"

#include <rubberband/RubberBandStretcher.h>
#include <samplerate.h>

#include <algorithm>
#include <string>

namespace groovenet::cli {

StretchEngine stretch_engine_named(const std::string& name, const std::string& what) {
  if (name == "finer") return StretchEngine::finer;
  if (name == "faster") return StretchEngine::faster;
  throw Error(what + ": unknown stretch engine '" + name + "' (finer or faster)");
}

const char* stretch_engine_name(StretchEngine engine) { return engine == StretchEngine::finer ? "finer" : "faster"; }

std::vector<std::string> stretch_engine_names() {
  return {stretch_engine_name(StretchEngine::finer), stretch_engine_name(StretchEngine::faster)};
}

std::vector<float> change_tempo(const std::vector<float>& mono, double sample_rate, double tempo_factor, StretchEngine engine) {
  if (!(tempo_factor > 0.25 && tempo_factor < 4.0)) throw Error("tempo change: factor " + std::to_string(tempo_factor) + " is outside (0.25, 4)");
  if (mono.empty()) return {};
  using RubberBand::RubberBandStretcher;
  const std::size_t block = 16384;
  const RubberBandStretcher::Options engine_options =
      engine == StretchEngine::finer ? RubberBandStretcher::OptionEngineFiner
                                     : RubberBandStretcher::OptionEngineFaster | RubberBandStretcher::OptionWindowShort;
  RubberBandStretcher stretcher(std::size_t(sample_rate), 1,
                                RubberBandStretcher::OptionProcessOffline | RubberBandStretcher::OptionThreadingNever | engine_options,
                                1.0 / tempo_factor, 1.0);
  stretcher.setExpectedInputDuration(mono.size());
  stretcher.setMaxProcessSize(block);
  for (std::size_t at = 0; at < mono.size(); at += block) {
    const float* in = mono.data() + at;
    stretcher.study(&in, std::min(block, mono.size() - at), at + block >= mono.size());
  }
  std::vector<float> out, chunk(block);
  out.reserve(std::size_t(double(mono.size()) / tempo_factor) + block);
  auto drain = [&] {
    for (int available; (available = stretcher.available()) > 0;) {
      float* buffer = chunk.data();
      const std::size_t got = stretcher.retrieve(&buffer, std::min<std::size_t>(std::size_t(available), block));
      out.insert(out.end(), chunk.begin(), chunk.begin() + std::ptrdiff_t(got));
    }
  };
  for (std::size_t at = 0; at < mono.size(); at += block) {
    const float* in = mono.data() + at;
    stretcher.process(&in, std::min(block, mono.size() - at), at + block >= mono.size());
    drain();
  }
  drain();
  // Rubber Band's phase vocoder loses level on dense music, more the larger the change.
  // The test asks about a tempo change alone, and a quieter song is a second change that the
  // model hears in its energy descriptors, so the output is given back the input's RMS.
  const float in = rms(mono.data(), mono.size()), got = rms(out.data(), out.size());
  if (got > 0 && in > 0) {
    const float gain = in / got;
    for (float& x : out) x *= gain;
  }
  return out;
}

std::vector<float> change_speed(const std::vector<float>& mono, double speed_factor) {
  if (!(speed_factor > 0.25 && speed_factor < 4.0)) throw Error("speed change: factor " + std::to_string(speed_factor) + " is outside (0.25, 4)");
  if (mono.empty()) return {};
  std::vector<float> out(std::size_t(double(mono.size()) / speed_factor) + 16);
  SRC_DATA data{};
  data.data_in = mono.data();
  data.input_frames = long(mono.size());
  data.data_out = out.data();
  data.output_frames = long(out.size());
  data.src_ratio = 1.0 / speed_factor;
  if (const int error = src_simple(&data, SRC_SINC_FASTEST, 1)) throw Error(std::string("speed change: ") + src_strerror(error));
  out.resize(std::size_t(data.output_frames_gen));
  return out;
}

}  // namespace groovenet::cli
