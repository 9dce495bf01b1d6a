#pragma once
// How raw descriptor frames become the FCRBM's context: z-scored, clipped, and followed by the
// constant unit (model_descriptors.hpp). Two kinds of statistics:
//  - fixed: the training set's mean and std (the paper);
//  - running: per-song normalisation made causal. Mean and variance are exponentially weighted
//    over the song heard so far (time constant tau frames), starting from the training
//    statistics. A song that is louder, brighter or busier than the training songs then looks
//    like them after a few seconds, and the model hears its changes rather than its level.
//    The page cannot know a whole song's statistics before playing it, so training runs this
//    same filter over every take, frame by frame, and the model learns what it will be fed.
#include <Eigen/Core>

namespace groovenet::dance {

// Context values are clipped to this many standard deviations: music unlike the training songs
// then bends the dance instead of blowing it up.
constexpr float kContextLimit = 5.0f;

class ContextNormaliser {
 public:
  // time_constant_frames <= 0: fixed statistics. std must be positive.
  ContextNormaliser(Eigen::VectorXf mean, Eigen::VectorXf std, double time_constant_frames);

  Eigen::Index dimension() const { return mean_.size(); }
  bool running() const { return rate_ > 0; }
  // Back to the training statistics (a new song).
  void reset();
  // z-scores one raw frame of dimension() values into out, each clipped to +-limit; a
  // non-finite value counts as the current mean. Allocates nothing.
  void apply(const float* raw, float* out, float limit);

 private:
  Eigen::VectorXf mean_, std_, running_mean_, running_variance_;
  float rate_ = 0;
};

}  // namespace groovenet::dance
