#include "dance/context_normaliser.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {

ContextNormaliser::ContextNormaliser(Eigen::VectorXf mean, Eigen::VectorXf std) : mean_(std::move(mean)), std_(std::move(std)) {
  if (mean_.size() != std_.size()) throw Error("context normaliser: mean and std differ in size");
  if ((std_.array() <= 0).any()) throw Error("context normaliser: a std is not positive");
}

void ContextNormaliser::apply(const float* raw, float* out, float limit) const {
  for (Eigen::Index k = 0; k < mean_.size(); ++k) {
    const float x = std::isfinite(raw[k]) ? raw[k] : mean_[k];
    out[k] = std::clamp((x - mean_[k]) / std_[k], -limit, limit);
  }
}

}  // namespace groovenet::dance
