#include "audio_file.hpp"

#include "util/error.hpp"

#include <sndfile.h>

#include <cmath>
#include <memory>

namespace groovenet::cli {
namespace {
struct SndfileCloser {
  void operator()(SNDFILE* file) const { sf_close(file); }
};
}  // namespace

MonoAudio read_mono_audio(const std::string& path) {
  SF_INFO info{};
  std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &info));
  if (!file) throw Error(path + ": cannot read audio: " + sf_strerror(nullptr));
  if (info.channels <= 0 || info.samplerate <= 0) {
    throw Error(path + ": invalid audio header (" + std::to_string(info.channels) + " channels, " +
                std::to_string(info.samplerate) + " Hz)");
  }

  MonoAudio audio;
  audio.sample_rate = info.samplerate;
  audio.source_channels = info.channels;
  const std::size_t channels = static_cast<std::size_t>(info.channels);
  constexpr sf_count_t kBlockFrames = 1 << 14;
  std::vector<float> block(static_cast<std::size_t>(kBlockFrames) * channels);
  if (info.frames > 0 && info.frames < (sf_count_t(1) << 34)) audio.samples.reserve(std::size_t(info.frames));

  for (;;) {
    const sf_count_t got = sf_readf_float(file.get(), block.data(), kBlockFrames);
    if (got <= 0) break;
    for (sf_count_t i = 0; i < got; ++i) {
      double sum = 0;
      for (std::size_t c = 0; c < channels; ++c) sum += block[std::size_t(i) * channels + c];
      const float mono = static_cast<float>(sum / double(channels));
      if (!std::isfinite(mono)) {
        throw Error(path + ": sample " + std::to_string(audio.samples.size()) + " is not a finite number");
      }
      audio.samples.push_back(mono);
    }
  }
  if (sf_error(file.get()) != SF_ERR_NO_ERROR) {
    throw Error(path + ": error while decoding: " + sf_strerror(file.get()));
  }
  if (audio.samples.empty()) throw Error(path + ": the file holds no audio samples");
  return audio;
}

}  // namespace groovenet::cli
