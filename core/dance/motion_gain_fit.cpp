#include "dance/motion_gain_fit.hpp"

#include "dance/motion_gain.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::dance {

DeviationStatistics::DeviationStatistics(Eigen::Index dimension, double fps, double mean_seconds)
    : settle_frames_(long(std::lround(fps * mean_seconds))), sum_squares_(Eigen::VectorXd::Zero(dimension)) {
  if (!(fps > 0) || !(mean_seconds > 0)) throw Error("motion gain fit: the frame rate and the mean's time constant must be positive");
  mean_.resize(dimension);
  mean_.set_time_constant(fps, mean_seconds);
}

void DeviationStatistics::restart() {
  mean_.restart();
  since_restart_ = 0;
}

void DeviationStatistics::add(const Eigen::VectorXd& frame) {
  if (frame.size() != mean_.dimension())
    throw Error("motion gain fit: a frame of " + std::to_string(frame.size()) + " values, expected " + std::to_string(mean_.dimension()));
  const Eigen::VectorXd& mean = mean_.add(frame);
  if (++since_restart_ > settle_frames_) {
    sum_squares_ += (frame - mean).cwiseAbs2();
    ++counted_;
  }
}

Eigen::VectorXd DeviationStatistics::deviation_rms() const {
  if (counted_ == 0) return Eigen::VectorXd::Zero(mean_.dimension());
  return (sum_squares_ / double(counted_)).cwiseSqrt();
}

std::vector<float> fit_motion_gains(const DeviationStatistics& real, const DeviationStatistics& generated, float max_gain) {
  if (!(max_gain >= 1.0f && max_gain <= MotionGain::kMaxGain))
    throw Error("motion gain fit: the largest gain must be in [1, " + std::to_string(MotionGain::kMaxGain) + "], got " +
                std::to_string(max_gain));
  if (real.frames() == 0 || generated.frames() == 0) throw Error("motion gain fit: no frame was counted (takes shorter than the mean?)");
  const Eigen::VectorXd a = real.deviation_rms(), b = generated.deviation_rms();
  if (a.size() != b.size()) throw Error("motion gain fit: the real and generated motion have other dimensions");
  std::vector<float> gains(std::size_t(a.size()));
  constexpr double kStill = 1e-12;
  for (Eigen::Index d = 0; d < a.size(); ++d) {
    double gain = 1.0;
    if (b[d] > kStill)
      gain = a[d] / b[d];
    else if (a[d] > kStill)
      gain = max_gain;
    gains[std::size_t(d)] = float(std::clamp(gain, double(MotionGain::kMinGain), double(max_gain)));
  }
  return gains;
}

}  // namespace groovenet::dance
