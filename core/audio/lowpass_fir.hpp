#pragma once
// The paper's 5 Hz low-pass over descriptor frames, as a linear-phase FIR: a Hamming-windowed
// sinc of 2d + 1 taps, symmetric, unit gain at DC, so its group delay is exactly d frames.
// Streaming: push() takes input frame k and emits output frame k - d once it exists. The edges
// repeat the first and last frames, so the streamed frames equal the offline (aligned) ones:
// finish() emits the last d frames by repeating the last input frame. No allocation after
// construction.
#include <cstddef>
#include <vector>

namespace groovenet {

class LowpassFir {
 public:
  // delay d = 0 makes a pass-through filter. cutoff_hz / frame_rate_hz < 0.5.
  LowpassFir(std::size_t dimension, std::size_t delay, double cutoff_hz, double frame_rate_hz);

  std::size_t delay() const { return delay_; }
  std::size_t dimension() const { return dimension_; }
  const std::vector<float>& taps() const { return taps_; }

  // Feeds one input frame; returns true and writes `out` when an output frame is ready.
  bool push(const float* frame, float* out);
  // After the last push(): writes the next of the delayed frames; false once none remain.
  bool finish(float* out);
  void reset();

 private:
  void emit(float* out) const;

  std::size_t dimension_;
  std::size_t delay_;
  std::vector<float> taps_;     // 2d + 1
  std::vector<float> history_;  // ring of 2d + 1 frames
  std::size_t inputs_ = 0;      // frames pushed (including edge repeats in finish())
  std::size_t real_inputs_ = 0; // frames pushed by the caller
  std::size_t outputs_ = 0;
};

}  // namespace groovenet
