#include "dance/motion_gain.hpp"

#include "util/error.hpp"

#include <cmath>
#include <string>

namespace groovenet::dance {

void validate_motion_gain(const MotionGain& settings, const char* who) {
  if (!(settings.gain >= MotionGain::kMinGain && settings.gain <= MotionGain::kMaxGain))
    throw Error(std::string(who) + ": the motion gain must be in [" + std::to_string(MotionGain::kMinGain) + ", " +
                std::to_string(MotionGain::kMaxGain) + "], got " + std::to_string(settings.gain));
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
  validate_motion_gain(settings, "performer");
  if (!(fps > 0)) throw Error("performer: the motion gain needs a positive frame rate");
  settings_ = settings;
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
  out_ = mean_ + double(settings_.gain) * (frame - mean_);
  return out_;
}

}  // namespace groovenet::dance
