#include "audio/lowpass_fir.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet {

LowpassFir::LowpassFir(std::size_t dimension, std::size_t delay, double cutoff_hz, double frame_rate_hz)
    : dimension_(dimension), delay_(delay), taps_(2 * delay + 1), history_((2 * delay + 1) * dimension) {
  if (dimension == 0) throw Error("low-pass filter: dimension must be positive");
  if (delay > 0 && !(cutoff_hz > 0.0 && cutoff_hz < frame_rate_hz / 2.0)) {
    throw Error("low-pass filter: cut-off must lie between 0 and half the frame rate");
  }
  if (delay == 0) {
    taps_[0] = 1.0f;
    return;
  }
  constexpr double kPi = 3.14159265358979323846;
  const double fc = cutoff_hz / frame_rate_hz;  // cycles per frame
  const double length = double(taps_.size());
  double sum = 0.0;
  std::vector<double> h(taps_.size());
  for (std::size_t i = 0; i < taps_.size(); ++i) {
    const double n = double(i) - double(delay);
    const double sinc = n == 0.0 ? 2.0 * fc : std::sin(2.0 * kPi * fc * n) / (kPi * n);
    const double hamming = 0.54 - 0.46 * std::cos(2.0 * kPi * double(i) / (length - 1.0));
    h[i] = sinc * hamming;
    sum += h[i];
  }
  for (std::size_t i = 0; i < taps_.size(); ++i) taps_[i] = float(h[i] / sum);
}

void LowpassFir::reset() {
  inputs_ = 0;
  real_inputs_ = 0;
  outputs_ = 0;
}

// Output frame m = inputs_ - 1 - d uses the ring's 2d + 1 frames m - d .. m + d.
void LowpassFir::emit(float* out) const {
  const std::size_t n = taps_.size();
  std::fill(out, out + dimension_, 0.0f);
  // The newest frame is input index inputs_ - 1; the oldest needed is inputs_ - n (may be a
  // pre-filled edge copy, stored at the same ring positions).
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t index = (inputs_ + delay_ + j) % n;  // ring slot of input inputs_ - n + j
    const float* frame = history_.data() + index * dimension_;
    const float w = taps_[j];
    for (std::size_t i = 0; i < dimension_; ++i) out[i] += w * frame[i];
  }
}

bool LowpassFir::push(const float* frame, float* out) {
  const std::size_t n = taps_.size();
  if (inputs_ == 0) {
    // The first frame also stands for frames -d .. -1 (edge repeated): ring slots of inputs
    // -d .. -1 are (n - d .. n - 1) shifted by the +d offset used in emit().
    for (std::size_t s = 0; s < n; ++s) std::copy(frame, frame + dimension_, history_.data() + s * dimension_);
  }
  // Input k lives at slot (k + d) mod n, so that inputs -d .. -1 occupy slots 0 .. d-1.
  std::copy(frame, frame + dimension_, history_.data() + ((inputs_ + delay_) % n) * dimension_);
  ++inputs_;
  real_inputs_ = inputs_;
  if (inputs_ < delay_ + 1) return false;
  emit(out);
  ++outputs_;
  return true;
}

bool LowpassFir::finish(float* out) {
  if (outputs_ >= real_inputs_ || inputs_ == 0) return false;
  const std::size_t n = taps_.size();
  // Repeat the last input frame (into the oldest slot, no longer needed) until the next output
  // frame has all of its 2d + 1 inputs; a stream shorter than d frames needs several repeats.
  do {
    const float* last = history_.data() + ((inputs_ - 1 + delay_) % n) * dimension_;
    float* slot = history_.data() + ((inputs_ + delay_) % n) * dimension_;
    std::copy(last, last + dimension_, slot);
    ++inputs_;
  } while (inputs_ < delay_ + 1 + outputs_);
  emit(out);
  ++outputs_;
  return true;
}

}  // namespace groovenet
