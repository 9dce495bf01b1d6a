#pragma once
// A learning rate that settles: from a given epoch on, every learning rate and the update cap are
// multiplied by gamma once per epoch. Without it, CD with momentum keeps moving the model as far
// in the last epoch as in the tenth, and a label model's held accuracy swings by 20 points from
// one 10-epoch stage to the next (models/tang-patterns-R_7.md, "Across epochs"). The factor
// depends on the epoch number only, so a run resumed from a checkpoint, or continued for more
// epochs, follows the schedule of a straight run.
namespace groovenet {

struct LearningRateDecay {
  int from_epoch = 0;    // the last epoch (1-based) run at the full rate
  float per_epoch = 1;   // gamma in (0, 1]; 1 = no decay
  bool enabled() const { return per_epoch < 1.0f; }
};

// Throws Error when gamma is outside (0, 1] or the epoch is negative.
void validate(const LearningRateDecay& decay);

// The factor for epoch `epoch` (1-based): gamma^max(0, epoch - from_epoch).
float learning_rate_scale(const LearningRateDecay& decay, int epoch);

}  // namespace groovenet
