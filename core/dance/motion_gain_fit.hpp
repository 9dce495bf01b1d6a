#pragma once
// Fitting the per-dimension motion gains (motion_gain.hpp): for each dimension of the motion
// representation, the real dancers' deviation from their running mean over the model's own
// deviation from its running mean, on the same training songs. The mean is the gain stage's own
// (RunningMean over mean_seconds), so a fitted gain makes the shown dance deviate as the real one
// does. One gain for every dimension moves some dimensions far more than real dancers do.
#include "dance/motion_gain.hpp"

#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

// The root mean square of each dimension's deviation from its running mean, over takes.
class DeviationStatistics {
 public:
  DeviationStatistics(Eigen::Index dimension, double fps, double mean_seconds);
  // A new take: the running mean starts again from its next frame, and that take's first
  // mean_seconds are left out while the mean settles.
  void restart();
  void add(const Eigen::VectorXd& frame);
  long frames() const { return counted_; }
  Eigen::VectorXd deviation_rms() const;  // zeros before any frame is counted

 private:
  RunningMean mean_;
  long settle_frames_;
  Eigen::VectorXd sum_squares_;
  long since_restart_ = 0, counted_ = 0;
};

// real / generated per dimension, clamped into [MotionGain::kMinGain, max_gain]. A dimension that
// neither moves gets 1; one that only the real dancers move gets max_gain. Throws Error when the
// two have other dimensions or either counted no frame, or max_gain is outside [1, kMaxGain].
std::vector<float> fit_motion_gains(const DeviationStatistics& real, const DeviationStatistics& generated, float max_gain);

}  // namespace groovenet::dance
