#pragma once
// The Performer's stage between the FCRBM and the pose: the model's z-scored frame back in the
// representation's units, low-passed (output_smoother.hpp), and its deviations from a slow mean
// scaled (motion_gain.hpp). It changes what is shown only; the model's own history is untouched,
// so its dynamics are too. Allocates only in the constructor.
#include "dance/motion_gain.hpp"
#include "dance/output_smoother.hpp"

#include <Eigen/Core>

namespace groovenet::dance {

class OutputShaping {
 public:
  // The motion normaliser's statistics (std positive); fps for the motion gain's time constants.
  OutputShaping(Eigen::VectorXf motion_mean, Eigen::VectorXf motion_std, double fps);

  // Each validated (throws groovenet::Error); they take effect from the next frame.
  void set_smoothing(const OutputSmoothing& smoothing) { smoother_.configure(smoothing); }
  void set_motion_gain(const MotionGain& gain) { gain_.configure(gain, fps_); }
  const OutputSmoothing& smoothing() const { return smoother_.settings(); }
  const MotionGain& motion_gain() const { return gain_.settings(); }
  // The pattern now held, for per-pattern gains (MotionGainStage::select_pattern); a no-op
  // without them.
  void select_pattern(int pattern);
  // The style now danced, for per-style gains (MotionGainStage::blend_patterns); a no-op without them.
  void blend_styles(const Eigen::VectorXf& probabilities);
  void reset();

  // The frame to show for the model's z-scored `pose`, valid until the next call.
  const Eigen::VectorXd& shape(const float* pose);
  // The last frame smoothed, before the motion gain (what motion_gain_fit.hpp compares with the
  // real dancers'); zeros before the first.
  const Eigen::VectorXd& smoothed() const { return smoother_.output(); }

 private:
  Eigen::VectorXf mean_, std_;
  double fps_;
  Eigen::VectorXd features_;
  OutputSmoother smoother_;
  MotionGainStage gain_;
};

}  // namespace groovenet::dance
