#pragma once
// Motion gain (output_shaping.hpp): the shown frame's deviation from its own slow running
// mean, scaled by `gain`: y = m + gain (x - m), with m a one-pole mean over `mean_seconds`.
//
// Why: trained by CD on every take, the model's next frame is close to a conditional mean given
// the music and the past, and what each dancer adds beyond what those determine averages out: the
// model's joints move far less than the real dancers'. This is the remedy of speech synthesis for
// the same over-smoothing (the "global variance" of Toda and Tokuda, 2007, applied as a fixed
// gain): the moves the model makes are kept, only larger, and the slow part (where the dancer stands, the posture it drifts through) passes unchanged. Like the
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
  // Empty, or for a pattern model one set of per-dimension gains per pattern (each like
  // per_dimension, which must then be empty), used while that pattern's label is held
  // (MotionGainStage::select_pattern). The patterns of a dance move at different speeds, and the
  // model falls short of them by different factors: one set of gains for every pattern would move the calm ones too much or the energetic one too little.
  // For a music model with style units (style_units.hpp), one set per style instead, blended by
  // the style's probabilities (MotionGainStage::blend_patterns): the styles differ the same way.
  std::vector<std::vector<float>> per_pattern;
  static constexpr float kMinGain = 0.25f, kMaxGain = 4.0f, kMaxMeanSeconds = 60.0f;
  // A change of pattern glides the gains over this time constant: switched at once, every joint
  // would jump by the change of gain times its deviation.
  static constexpr float kPatternGlideSeconds = 0.5f;
  bool enabled() const { return gain != 1.0f || !per_dimension.empty() || !per_pattern.empty(); }
};

// Throws groovenet::Error when a gain or the time constant is out of range, or the per-dimension
// gains (or any pattern's) are not `dimension` many (dimension < 0: not checked), or both
// per_dimension and per_pattern are given; `who` opens the message ("performer", "model").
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
  // Validated; takes effect from the next frame, with the running mean kept. With per-pattern
  // gains, pattern 0's until select_pattern() says otherwise.
  void configure(const MotionGain& settings, double fps);
  const MotionGain& settings() const { return settings_; }
  // With per-pattern gains: the pattern now held. Its gains are glided into (kPatternGlideSeconds),
  // except for the first pattern selected after configure() or reset(), which takes effect at
  // once. Throws groovenet::Error when the settings have no such pattern.
  void select_pattern(int pattern);
  // With per-pattern gains: the patterns' gains weighted by `weights` (one per pattern, summing
  // to 1), glided into like a selected pattern's. Throws groovenet::Error for another count.
  void blend_patterns(const Eigen::VectorXf& weights);
  // Forgets the running mean: the next frame becomes it, and is shown as it is.
  void reset();
  // The frame with its deviation from the running mean scaled, valid until the next call; with
  // the gain off, `frame` itself.
  const Eigen::VectorXd& apply(const Eigen::VectorXd& frame);

 private:
  Eigen::VectorXd gains_of(const std::vector<float>& per_dimension) const;

  MotionGain settings_;
  RunningMean mean_;
  Eigen::VectorXd gains_;   // gain times the per-dimension gains (or 1 each), as applied now
  Eigen::VectorXd target_;  // what gains_ glides to (the selected pattern's)
  double glide_step_ = 1;
  bool snap_to_pattern_ = true;
  Eigen::VectorXd out_;
};

}  // namespace groovenet::dance
