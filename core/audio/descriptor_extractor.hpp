#pragma once
// The audio descriptors of the paper, streaming: push blocks of mono samples of any size (128 in
// the AudioWorklet), get low-passed descriptor frames as they complete. Nothing is allocated
// after construction.
//
// Timing. The stream starts with half a window of zeros, so raw frame k is centred on sample
// k * hop (time k / fps), aligned with motion frame k. The low-pass filter is linear phase with
// group delay d = delay_frames(): streamed frame k comes out once raw frame k + d is complete,
// i.e. after sample (k + d) * hop + window / 2 has been pushed. finish() ends the stream: it pads
// half a window of zeros and flushes the filter, so the streamed frames are then exactly the
// offline ones (extract_descriptors), frame k for every k * hop <= samples pushed.
#include "audio/descriptor_config.hpp"
#include "audio/frame_analyzer.hpp"
#include "audio/framer.hpp"
#include "audio/lowpass_fir.hpp"

#include <cstddef>
#include <vector>

namespace groovenet {

// Input samples are made safe before analysis, so that every frame is finite whatever comes in:
// NaN becomes 0, values beyond +-kMaxSample (infinities included) are clipped to it, and values
// under kMinSample in magnitude (denormals) become 0.
constexpr float kMaxSample = 1000.0f;  // 60 dB over full scale
constexpr float kMinSample = 1e-30f;   // -600 dB

class DescriptorExtractor {
 public:
  // capacity: the most samples one push() may carry.
  DescriptorExtractor(const DescriptorConfig& config, std::size_t capacity);

  const DescriptorConfig& config() const { return config_; }
  std::size_t dimension() const { return DescriptorConfig::size(); }
  std::size_t delay_frames() const { return config_.delay_frames(); }
  // Seconds from a sample entering push() to the frame centred on it coming out (at most).
  double latency_seconds() const;

  float* input() { return input_.data(); }
  std::size_t capacity() const { return input_.size(); }

  // Consumes input()[0 .. n); returns the frames completed, in output() (frames × dimension()).
  std::size_t push(std::size_t n);
  // Same, from a caller's buffer of any length (native use); frames go to out, which receives
  // them in order (out.size() grows). Allocates only in the growing of out.
  void push(const float* samples, std::size_t n, std::vector<float>& out);
  // Ends the stream; returns the remaining frames in output().
  std::size_t finish();
  void finish(std::vector<float>& out);
  void reset();

  const float* output() const { return output_.data(); }
  std::size_t output_capacity_frames() const { return output_.size() / dimension(); }
  std::size_t frames_emitted() const { return frames_emitted_; }

 private:
  std::size_t consume(const float* samples, std::size_t n);

  DescriptorConfig config_;
  Framer framer_;
  FrameAnalyzer analyzer_;
  LowpassFir fir_;
  std::vector<float> input_;
  std::vector<float> raw_;
  std::vector<float> output_;
  std::vector<float> zeros_;
  std::size_t produced_ = 0;  // frames in output_ during one push
  std::size_t frames_emitted_ = 0;
  bool finished_ = false;
};

// Offline: descriptor frames of a whole signal, aligned (frame k centred on time k / fps), one
// per k with k * hop <= n, row-major frames × DescriptorConfig::size().
std::vector<float> extract_descriptors(const float* samples, std::size_t n, const DescriptorConfig& config);

}  // namespace groovenet
