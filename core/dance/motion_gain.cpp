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
  if (!(settings.mean_seconds > 0.0f && settings.mean_seconds <= MotionGain::kMaxMeanSeconds))
    throw Error(std::string(who) + ": the motion gain's mean must last (0, " + std::to_string(MotionGain::kMaxMeanSeconds) +
                "] s, got " + std::to_string(settings.mean_seconds));
}

void MotionGainStage::resize(Eigen::Index dimension) {
  mean_ = Eigen::VectorXd::Zero(dimension);
  out_ = Eigen::VectorXd::Zero(dimension);
  primed_ = false;
}

void MotionGainStage::configure(const MotionGain& settings, double fps) {
  validate_motion_gain(settings, "performer", long(mean_.size()));
  if (!(fps > 0)) throw Error("performer: the motion gain needs a positive frame rate");
  settings_ = settings;
  gains_ = Eigen::VectorXd::Constant(mean_.size(), double(settings.gain));
  for (std::size_t d = 0; d < settings.per_dimension.size(); ++d) gains_[Eigen::Index(d)] *= double(settings.per_dimension[d]);
  mean_step_ = 1.0 - std::exp(-1.0 / (fps * double(settings.mean_seconds)));
}

const Eigen::VectorXd& MotionGainStage::apply(const Eigen::VectorXd& frame) {
  if (!primed_) {
    mean_ = frame;
    primed_ = true;
  } else {
    mean_ += mean_step_ * (frame - mean_);
  }
  // Off, the frame passes as it is (bit for bit); the mean is still kept, so that a gain set
  // later starts from the motion's own mean, without a jump.
  if (!settings_.enabled()) return frame;
  out_ = mean_ + gains_.cwiseProduct(frame - mean_);
  return out_;
}

}  // namespace groovenet::dance
