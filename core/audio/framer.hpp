#pragma once
// Cuts a stream of samples, pushed in blocks of any size, into overlapping analysis windows.
// Frame k covers samples [k·hop, k·hop + window). All memory is taken in the constructor, so
// push() never allocates: it runs inside the AudioWorklet's process(), 128 samples at a time.
#include <cstddef>
#include <vector>

namespace groovenet {

class Framer {
 public:
  Framer(std::size_t window, std::size_t hop);

  std::size_t window() const { return window_; }
  std::size_t hop() const { return hop_; }
  // Frames completed so far.
  std::size_t frames_emitted() const { return frames_emitted_; }

  // Feeds n samples; calls on_frame(const float* window_samples) once per completed frame, in
  // order. The pointer is valid only during the call.
  template <class OnFrame>
  void push(const float* samples, std::size_t n, OnFrame&& on_frame);

  void reset();

 private:
  std::size_t window_;
  std::size_t hop_;
  std::vector<float> buffer_;  // the current window, filled_ samples valid from the front
  std::size_t filled_ = 0;
  std::size_t skip_ = 0;       // samples to drop before filling resumes (hop > window)
  std::size_t frames_emitted_ = 0;
};

template <class OnFrame>
void Framer::push(const float* samples, std::size_t n, OnFrame&& on_frame) {
  while (n > 0) {
    if (skip_ > 0) {
      const std::size_t dropped = skip_ < n ? skip_ : n;
      skip_ -= dropped;
      samples += dropped;
      n -= dropped;
      continue;
    }
    const std::size_t wanted = window_ - filled_;
    const std::size_t taken = wanted < n ? wanted : n;
    for (std::size_t i = 0; i < taken; ++i) buffer_[filled_ + i] = samples[i];
    filled_ += taken;
    samples += taken;
    n -= taken;
    if (filled_ < window_) return;

    on_frame(static_cast<const float*>(buffer_.data()));
    ++frames_emitted_;
    if (hop_ >= window_) {
      filled_ = 0;
      skip_ = hop_ - window_;
    } else {
      // Keep the overlap: the last (window - hop) samples start the next window.
      for (std::size_t i = hop_; i < window_; ++i) buffer_[i - hop_] = buffer_[i];
      filled_ = window_ - hop_;
    }
  }
}

}  // namespace groovenet
