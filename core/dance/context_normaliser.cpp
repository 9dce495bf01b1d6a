#include "dance/context_normaliser.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {
namespace {
// The running deviation never falls below this fraction of the training one: in a silent
// passage the variance decays towards zero, and the first sound after it must not read as a
// hundred standard deviations.
constexpr float kDeviationFloor = 0.25f;
}  // namespace

ContextNormaliser::ContextNormaliser(Eigen::VectorXf mean, Eigen::VectorXf std, double time_constant_frames)
    : mean_(std::move(mean)), std_(std::move(std)) {
  if (mean_.size() != std_.size()) throw Error("context normaliser: mean and std differ in size");
  if ((std_.array() <= 0).any()) throw Error("context normaliser: a std is not positive");
  rate_ = time_constant_frames > 0 ? float(1.0 / std::max(1.0, time_constant_frames)) : 0.0f;
  running_mean_.resize(mean_.size());
  running_variance_.resize(mean_.size());
  reset();
}

void ContextNormaliser::reset() {
  running_mean_ = mean_;
  running_variance_ = std_.array().square().matrix();
}

void ContextNormaliser::apply(const float* raw, float* out, float limit) {
  for (Eigen::Index k = 0; k < mean_.size(); ++k) {
    float& m = running_mean_[k];
    const float x = std::isfinite(raw[k]) ? raw[k] : m;
    float deviation = std_[k];
    if (rate_ > 0) {
      const float d = x - m;
      m += rate_ * d;
      float& v = running_variance_[k];
      v = (1.0f - rate_) * (v + rate_ * d * d);
      deviation = std::max(std::sqrt(v), kDeviationFloor * std_[k]);
    }
    out[k] = std::clamp((x - m) / deviation, -limit, limit);
  }
}

}  // namespace groovenet::dance
