#include "model/learning_rate_decay.hpp"

#include "util/error.hpp"

#include <cmath>
#include <string>

namespace groovenet {

void validate(const LearningRateDecay& decay) {
  if (!(decay.per_epoch > 0.0f && decay.per_epoch <= 1.0f))
    throw Error("training: the learning-rate decay per epoch must be in (0, 1], not " + std::to_string(decay.per_epoch));
  if (decay.from_epoch < 0)
    throw Error("training: the learning-rate decay cannot start before epoch 0 (" + std::to_string(decay.from_epoch) + ")");
}

float learning_rate_scale(const LearningRateDecay& decay, int epoch) {
  const int decayed_epochs = epoch - decay.from_epoch;
  if (!decay.enabled() || decayed_epochs <= 0) return 1.0f;
  return std::pow(decay.per_epoch, float(decayed_epochs));
}

}  // namespace groovenet
