#pragma once
// Motion gain (Performer::set_motion_gain): the shown frame's deviation from its own slow running
// mean, scaled by `gain`: y = m + gain (x - m), with m a one-pole mean over `mean_seconds`.
//
// Why: trained by CD on every take, the model's next frame is close to a conditional mean given
// the music and the past, and what each dancer adds beyond what those determine averages out. The
// shipped model's joints move at 0.14 m/s relative to its root, the real dancers' at 0.63. This is
// the remedy of speech synthesis for the same over-smoothing (the "global variance" of Toda and
// Tokuda, 2007, applied as a fixed gain): the moves the model makes are kept, only larger, and the
// slow part (where the dancer stands, the posture it drifts through) passes unchanged. Like the
// smoothing, it acts on what is shown only: the model's own history is unchanged, so its dynamics
// are too.
// Allocates only in resize().
#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

struct MotionGain {
  float gain = 1.0f;          // 1 is off; in [kMinGain, kMaxGain]
  float mean_seconds = 2.0f;  // time constant of the running mean, in (0, kMaxMeanSeconds]
  // Empty, or one gain per dimension of the representation (each in [kMinGain, kMaxGain]),
  // multiplied by `gain`: fitted so that each dimension deviates from its mean as much as the
  // real dancers' do (motion_gain_fit.hpp), since one gain for all moves some too much.
  std::vector<float> per_dimension;
  static constexpr float kMinGain = 0.25f, kMaxGain = 4.0f, kMaxMeanSeconds = 60.0f;
  bool enabled() const { return gain != 1.0f || !per_dimension.empty(); }
};

// Throws groovenet::Error when a gain or the time constant is out of range, or the per-dimension
// gains are not `dimension` many (dimension < 0: not checked); `who` opens the message
// ("performer", "model").
void validate_motion_gain(const MotionGain& settings, const char* who, long dimension = -1);

// The running mean that the stage and its fit (motion_gain_fit.hpp) measure deviations from: one
// pole, m += (1 - exp(-1 / (fps * seconds))) (x - m), started at the first frame after a restart.
// One piece for both, so that a fitted gain holds for the stage that applies it.
class RunningMean {
 public:
  void resize(Eigen::Index dimension);
  Eigen::Index dimension() const { return mean_.size(); }
  void set_time_constant(double fps, double seconds);
  // The next frame becomes the mean.
  void restart() { primed_ = false; }
  const Eigen::VectorXd& add(const Eigen::VectorXd& frame);

 private:
  double step_ = 0;
  Eigen::VectorXd mean_;
  bool primed_ = false;
};

class MotionGainStage {
 public:
  void resize(Eigen::Index dimension);
  // Validated; takes effect from the next frame, with the running mean kept.
  void configure(const MotionGain& settings, double fps);
  const MotionGain& settings() const { return settings_; }
  // Forgets the running mean: the next frame becomes it, and is shown as it is.
  void reset() { mean_.restart(); }
  // The frame with its deviation from the running mean scaled, valid until the next call; with
  // the gain off, `frame` itself.
  const Eigen::VectorXd& apply(const Eigen::VectorXd& frame);

 private:
  MotionGain settings_;
  RunningMean mean_;
  Eigen::VectorXd gains_;  // gain times the per-dimension gains (or 1 each)
  Eigen::VectorXd out_;
};

}  // namespace groovenet::dance
