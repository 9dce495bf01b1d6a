#pragma once
// How raw descriptor frames become the FCRBM's context: z-scored by the training set's mean and
// std, and clipped (the constant unit that follows is music_context.hpp's).
#include <Eigen/Core>

namespace groovenet::dance {

// Context values are clipped to this many standard deviations: music unlike the training songs
// then bends the dance instead of blowing it up.
constexpr float kContextLimit = 5.0f;

class ContextNormaliser {
 public:
  // std must be positive.
  ContextNormaliser(Eigen::VectorXf mean, Eigen::VectorXf std);

  Eigen::Index dimension() const { return mean_.size(); }
  // z-scores one raw frame of dimension() values into out, each clipped to +-limit; a
  // non-finite value counts as the mean. Allocates nothing.
  void apply(const float* raw, float* out, float limit) const;

 private:
  Eigen::VectorXf mean_, std_;
};

}  // namespace groovenet::dance
