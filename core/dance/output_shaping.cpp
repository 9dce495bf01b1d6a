#include "dance/output_shaping.hpp"

#include "util/error.hpp"

namespace groovenet::dance {

OutputShaping::OutputShaping(Eigen::VectorXf motion_mean, Eigen::VectorXf motion_std, double fps)
    : mean_(std::move(motion_mean)), std_(std::move(motion_std)), fps_(fps) {
  if (mean_.size() != std_.size()) throw Error("output shaping: the motion mean and std differ in size");
  features_.resize(mean_.size());
  smoother_.resize(mean_.size());
  gain_.resize(mean_.size());
}

void OutputShaping::select_pattern(int pattern) {
  if (!gain_.settings().per_pattern.empty()) gain_.select_pattern(pattern);
}

void OutputShaping::blend_styles(const Eigen::VectorXf& probabilities) {
  if (!gain_.settings().per_pattern.empty()) gain_.blend_patterns(probabilities);
}

void OutputShaping::reset() {
  smoother_.reset();
  gain_.reset();
}

const Eigen::VectorXd& OutputShaping::shape(const float* pose) {
  for (Eigen::Index i = 0; i < features_.size(); ++i) features_[i] = double(pose[i]) * std_[i] + mean_[i];
  return gain_.apply(smoother_.filter(features_));
}

}  // namespace groovenet::dance
