#pragma once
// Output smoothing (output_shaping.hpp): a low-pass on the frames that are shown, made of
// `order` identical one-pole sections y += (1 - s) (x - y) in cascade. One section rolls off at
// 6 dB per octave, so the jerk of what is left (third differences, which weigh the highest
// frequencies most) is still dominated by frame-to-frame jitter; two sections roll off at 12 dB
// per octave and, for the same attenuation at the frame rate's Nyquist frequency, keep more of
// the dance's own motion with less delay. The delay is order * s / (1 - s) frames; DC passes
// unchanged.
// Allocates only in resize().
#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

struct OutputSmoothing {
  float amount = 0.0f;  // s in [0, 1); 0 is off
  int order = 1;        // sections in cascade, 1 to kMaxOrder
  static constexpr int kMaxOrder = 4;
};

// Throws groovenet::Error when s is outside [0, 1) or the order outside 1..kMaxOrder; `who` opens
// the message ("performer", "model").
void validate_output_smoothing(const OutputSmoothing& smoothing, const char* who);

class OutputSmoother {
 public:
  void resize(Eigen::Index dimension);
  void configure(const OutputSmoothing& smoothing);  // validated; takes effect from the next frame
  const OutputSmoothing& settings() const { return settings_; }
  // Forgets the past: the next frame is shown as it is.
  void reset() { primed_ = false; }
  // The smoothed frame for `frame` (dimension values), valid until the next call.
  const Eigen::VectorXd& filter(const Eigen::VectorXd& frame);
  // The last frame filter() returned (zeros before the first); until the next filter() after a
  // configure() that lowers the order, the new last section's state instead.
  const Eigen::VectorXd& output() const { return sections_[std::size_t(settings_.order - 1)]; }

 private:
  OutputSmoothing settings_;
  std::vector<Eigen::VectorXd> sections_;  // kMaxOrder states, the first `order` in use
  bool primed_ = false;
};

}  // namespace groovenet::dance
