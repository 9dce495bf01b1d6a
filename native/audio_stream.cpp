#include "audio_stream.hpp"

#include "util/error.hpp"

#include <sndfile.h>

#include <cmath>

namespace groovenet::cli {

struct MonoAudioStream::Impl {
  SNDFILE* file = nullptr;
  ~Impl() {
    if (file) sf_close(file);
  }
};

MonoAudioStream::MonoAudioStream(const std::string& path) : path_(path), impl_(std::make_unique<Impl>()) {
  SF_INFO info{};
  impl_->file = sf_open(path.c_str(), SFM_READ, &info);
  if (!impl_->file) throw Error(path + ": cannot read audio: " + sf_strerror(nullptr));
  if (info.channels <= 0 || info.samplerate <= 0) {
    throw Error(path + ": invalid audio header (" + std::to_string(info.channels) + " channels, " +
                std::to_string(info.samplerate) + " Hz)");
  }
  sample_rate_ = info.samplerate;
  channels_ = info.channels;
  announced_frames_ = info.frames;
}

MonoAudioStream::~MonoAudioStream() = default;

std::size_t MonoAudioStream::read(float* out, std::size_t capacity) {
  const auto channels = std::size_t(channels_);
  if (interleaved_.size() < capacity * channels) interleaved_.resize(capacity * channels);
  const sf_count_t got = sf_readf_float(impl_->file, interleaved_.data(), sf_count_t(capacity));
  if (got <= 0) {
    if (sf_error(impl_->file) != SF_ERR_NO_ERROR) {
      throw Error(path_ + ": error while decoding: " + sf_strerror(impl_->file));
    }
    return 0;
  }
  for (sf_count_t i = 0; i < got; ++i) {
    double sum = 0;
    for (std::size_t c = 0; c < channels; ++c) sum += interleaved_[std::size_t(i) * channels + c];
    const float mono = float(sum / double(channels));
    if (!std::isfinite(mono)) {
      throw Error(path_ + ": sample " + std::to_string(samples_read_ + std::size_t(i)) + " is not a finite number");
    }
    out[i] = mono;
  }
  samples_read_ += std::size_t(got);
  return std::size_t(got);
}

}  // namespace groovenet::cli
