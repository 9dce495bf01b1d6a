#include "audio/descriptor_extractor.hpp"

#include "util/error.hpp"
#include "util/lane4.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet {
namespace {
// Frames one push of `samples` can complete, plus what finish() adds.
std::size_t output_frames_needed(const DescriptorConfig& c, std::size_t capacity) {
  const std::size_t hop = c.hop_samples();
  const std::size_t per_push = capacity / hop + 2;
  const std::size_t at_finish = c.window_samples() / hop + 2 + c.delay_frames();
  return std::max(per_push, at_finish);
}

// Whatever the caller hands in, the analysis sees finite samples of sane size: NaN becomes
// silence, infinities and huge values are clipped to +-kMaxSample, and values too small to hear
// (denormals included) become 0. Real audio (|x| <= 1, a little over in float files) is untouched.
void sanitize_samples(float* samples, std::size_t n) {
  // Four at a time as selects (the branches below cost a few percent of the whole extractor);
  // the same value for every input, NaN included (it fails a >= kMinSample).
  const Lane4 zero = splat4(0.0f), low = splat4(kMinSample), high = splat4(kMaxSample);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const Lane4 x = load4(samples + i);
    const Lane4 a = x < zero ? -x : x;
    const Lane4 kept = a >= low ? x : zero;
    const Lane4 clipped = x > zero ? high : -high;
    store4(samples + i, a > high ? clipped : kept);
  }
  for (; i < n; ++i) {
    const float x = samples[i];
    if (std::isnan(x) || std::fabs(x) < kMinSample) {
      samples[i] = 0.0f;
    } else if (std::fabs(x) > kMaxSample) {
      samples[i] = x > 0 ? kMaxSample : -kMaxSample;
    }
  }
}

DescriptorConfig validated(const DescriptorConfig& config) {
  config.validate();
  return config;
}
}  // namespace

DescriptorExtractor::DescriptorExtractor(const DescriptorConfig& config, std::size_t capacity)
    : config_(validated(config)),
      framer_(config.window_samples(), config.hop_samples()),
      analyzer_(config),
      fir_(DescriptorConfig::size(), config.delay_frames(), config.lowpass_hz, config.fps),
      input_(capacity),
      raw_(DescriptorConfig::size()),
      output_(output_frames_needed(config, capacity) * DescriptorConfig::size()),
      zeros_(config.window_samples(), 0.0f) {
  if (capacity == 0) throw Error("descriptor extractor: capacity must be positive");
  reset();
}

double DescriptorExtractor::latency_seconds() const {
  const double half_window = double(config_.window_samples() - config_.window_samples() / 2);
  return (half_window + double(config_.delay_frames() * config_.hop_samples())) / config_.sample_rate;
}

void DescriptorExtractor::reset() {
  framer_.reset();
  analyzer_.reset();
  fir_.reset();
  frames_emitted_ = 0;
  finished_ = false;
  produced_ = 0;
  // Half a window of zeros first: frame k is then centred on sample k * hop.
  std::size_t ignored = consume(zeros_.data(), config_.window_samples() / 2);
  (void)ignored;
}

std::size_t DescriptorExtractor::consume(const float* samples, std::size_t n) {
  const std::size_t dim = dimension();
  framer_.push(samples, n, [&](const float* window) {
    analyzer_.analyze(window, raw_.data());
    if (fir_.push(raw_.data(), output_.data() + produced_ * dim)) ++produced_;
  });
  return produced_;
}

std::size_t DescriptorExtractor::push(std::size_t n) {
  if (n > input_.size()) {
    throw Error("descriptor extractor: push of " + std::to_string(n) + " samples exceeds the capacity of " +
                std::to_string(input_.size()));
  }
  if (finished_) throw Error("descriptor extractor: push after finish (call reset first)");
  produced_ = 0;
  sanitize_samples(input_.data(), n);
  consume(input_.data(), n);
  frames_emitted_ += produced_;
  return produced_;
}

void DescriptorExtractor::push(const float* samples, std::size_t n, std::vector<float>& out) {
  for (std::size_t start = 0; start < n; start += input_.size()) {
    const std::size_t count = std::min(input_.size(), n - start);
    std::copy_n(samples + start, count, input_.data());
    const std::size_t frames = push(count);
    out.insert(out.end(), output_.begin(), output_.begin() + long(frames * dimension()));
  }
}

std::size_t DescriptorExtractor::finish() {
  if (finished_) return 0;
  finished_ = true;
  produced_ = 0;
  // The other half window of zeros completes every frame k with k * hop <= samples pushed.
  consume(zeros_.data(), config_.window_samples() - config_.window_samples() / 2);
  const std::size_t dim = dimension();
  while (fir_.finish(output_.data() + produced_ * dim)) ++produced_;
  frames_emitted_ += produced_;
  return produced_;
}

void DescriptorExtractor::finish(std::vector<float>& out) {
  const std::size_t frames = finish();
  out.insert(out.end(), output_.begin(), output_.begin() + long(frames * dimension()));
}

std::vector<float> extract_descriptors(const float* samples, std::size_t n, const DescriptorConfig& config) {
  DescriptorExtractor extractor(config, 1 << 16);
  std::vector<float> frames;
  frames.reserve((n / config.hop_samples() + 2) * DescriptorConfig::size());
  extractor.push(samples, n, frames);
  extractor.finish(frames);
  return frames;
}

}  // namespace groovenet
