#include "dance/motion_gain.hpp"

#include "util/error.hpp"

#include <cmath>
#include <string>

namespace groovenet::dance {

namespace {
bool valid_gain(float gain) { return gain >= MotionGain::kMinGain && gain <= MotionGain::kMaxGain; }
std::string gain_range() { return "[" + std::to_string(MotionGain::kMinGain) + ", " + std::to_string(MotionGain::kMaxGain) + "]"; }
}  // namespace

void validate_motion_gain(const MotionGain& settings, const char* who, long dimension) {
  if (!valid_gain(settings.gain))
    throw Error(std::string(who) + ": the motion gain must be in " + gain_range() + ", got " + std::to_string(settings.gain));
  for (std::size_t d = 0; d < settings.per_dimension.size(); ++d)
    if (!valid_gain(settings.per_dimension[d]))
      throw Error(std::string(who) + ": the motion gain of dimension " + std::to_string(d) + " must be in " + gain_range() + ", got " +
                  std::to_string(settings.per_dimension[d]));
  if (dimension >= 0 && !settings.per_dimension.empty() && long(settings.per_dimension.size()) != dimension)
    throw Error(std::string(who) + ": " + std::to_string(settings.per_dimension.size()) + " per-dimension motion gains for " +
                std::to_string(dimension) + " dimensions");
  if (!settings.per_pattern.empty() && !settings.per_dimension.empty())
    throw Error(std::string(who) + ": motion gains per dimension and per pattern at once; a pattern's gains are its per-dimension gains");
  for (std::size_t p = 0; p < settings.per_pattern.size(); ++p) {
    const std::vector<float>& gains = settings.per_pattern[p];
    const std::size_t expected = dimension >= 0 ? std::size_t(dimension) : settings.per_pattern.front().size();
    if (gains.size() != expected || gains.empty())
      throw Error(std::string(who) + ": pattern " + std::to_string(p) + " has " + std::to_string(gains.size()) + " motion gains for " +
                  std::to_string(expected) + " dimensions");
    for (std::size_t d = 0; d < gains.size(); ++d)
      if (!valid_gain(gains[d]))
        throw Error(std::string(who) + ": the motion gain of pattern " + std::to_string(p) + ", dimension " + std::to_string(d) +
                    " must be in " + gain_range() + ", got " + std::to_string(gains[d]));
  }
  if (!(settings.mean_seconds > 0.0f && settings.mean_seconds <= MotionGain::kMaxMeanSeconds))
    throw Error(std::string(who) + ": the motion gain's mean must last (0, " + std::to_string(MotionGain::kMaxMeanSeconds) +
                "] s, got " + std::to_string(settings.mean_seconds));
}

void RunningMean::resize(Eigen::Index dimension) {
  mean_ = Eigen::VectorXd::Zero(dimension);
  primed_ = false;
}

void RunningMean::set_time_constant(double fps, double seconds) {
  if (!(fps > 0) || !(seconds > 0)) throw Error("running mean: the frame rate and the time constant must be positive");
  step_ = 1.0 - std::exp(-1.0 / (fps * seconds));
}

const Eigen::VectorXd& RunningMean::add(const Eigen::VectorXd& frame) {
  if (frame.size() != mean_.size())
    throw Error("running mean: a frame of " + std::to_string(frame.size()) + " values, expected " + std::to_string(mean_.size()));
  if (!primed_) {
    mean_ = frame;
    primed_ = true;
  } else {
    mean_ += step_ * (frame - mean_);
  }
  return mean_;
}

void MotionGainStage::resize(Eigen::Index dimension) {
  mean_.resize(dimension);
  out_ = Eigen::VectorXd::Zero(dimension);
}

void MotionGainStage::configure(const MotionGain& settings, double fps) {
  validate_motion_gain(settings, "performer", long(mean_.dimension()));
  if (!(fps > 0)) throw Error("performer: the motion gain needs a positive frame rate");
  mean_.set_time_constant(fps, double(settings.mean_seconds));
  glide_step_ = 1.0 - std::exp(-1.0 / (fps * double(MotionGain::kPatternGlideSeconds)));
  settings_ = settings;
  gains_ = gains_of(settings.per_pattern.empty() ? settings.per_dimension : settings.per_pattern.front());
  target_ = gains_;
  snap_to_pattern_ = true;
}

Eigen::VectorXd MotionGainStage::gains_of(const std::vector<float>& per_dimension) const {
  Eigen::VectorXd gains = Eigen::VectorXd::Constant(mean_.dimension(), double(settings_.gain));
  for (std::size_t d = 0; d < per_dimension.size(); ++d) gains[Eigen::Index(d)] *= double(per_dimension[d]);
  return gains;
}

void MotionGainStage::select_pattern(int pattern) {
  const std::size_t patterns = settings_.per_pattern.size();
  if (pattern < 0 || std::size_t(pattern) >= patterns)
    throw Error("performer: pattern " + std::to_string(pattern) + " has no motion gains (" + std::to_string(patterns) + " patterns have)");
  const std::vector<float>& gains = settings_.per_pattern[std::size_t(pattern)];
  for (std::size_t d = 0; d < gains.size(); ++d) target_[Eigen::Index(d)] = double(settings_.gain) * double(gains[d]);
  if (snap_to_pattern_) gains_ = target_;
  snap_to_pattern_ = false;
}

void MotionGainStage::blend_patterns(const Eigen::VectorXf& weights) {
  const std::size_t patterns = settings_.per_pattern.size();
  if (std::size_t(weights.size()) != patterns)
    throw Error("performer: " + std::to_string(weights.size()) + " weights for the motion gains of " + std::to_string(patterns) + " patterns");
  // Element by element, without a temporary: the music's style blends the gains every frame.
  target_.setZero();
  for (std::size_t p = 0; p < patterns; ++p) {
    const std::vector<float>& per_dimension = settings_.per_pattern[p];
    const double weight = double(weights[Eigen::Index(p)]) * double(settings_.gain);
    for (Eigen::Index d = 0; d < target_.size(); ++d)
      target_[d] += weight * (std::size_t(d) < per_dimension.size() ? double(per_dimension[std::size_t(d)]) : 1.0);
  }
  if (snap_to_pattern_) gains_ = target_;
  snap_to_pattern_ = false;
}

void MotionGainStage::reset() {
  mean_.restart();
  snap_to_pattern_ = true;
}

const Eigen::VectorXd& MotionGainStage::apply(const Eigen::VectorXd& frame) {
  const Eigen::VectorXd& mean = mean_.add(frame);
  // Off, the frame passes as it is (bit for bit); the mean is still kept, so that a gain set
  // later starts from the motion's own mean, without a jump.
  if (!settings_.enabled()) return frame;
  if (!settings_.per_pattern.empty()) gains_ += glide_step_ * (target_ - gains_);
  out_ = mean + gains_.cwiseProduct(frame - mean);
  return out_;
}

}  // namespace groovenet::dance
