#pragma once
// Auto-conditioning (Zhou et al., "Auto-Conditioned Recurrent Networks for Extended Complex Human
// Motion Synthesis", ICLR 2018) for the FCRBM: the past that a training frame is conditioned on
// is, in alternating spans, the real motion and the model's own generated motion.
//
// Why: CD trains the model to predict a frame from the *real* past. Dancing, it conditions on its
// own past, which drifts a little from anything in the data every frame; the one-step predictions
// are conditional means, so the drift is toward the mean pose and the dance runs down (the
// pattern models moved at a fifth to a half of the real speed). Trained on its own past with the
// real frame as the target, the model learns to come back to the data from where it actually is.
// Measured: on the pattern experiment it brought the seeds whose dance collapses into one part
// from 5 of 8 to 1 of 8; on the music model it made the dance more diverse, not livelier; on the
// synthetic oscillator (a scratch run) it did not help. The cards of models/ have the figures.
//
// The history source has the real frames in `true_fed` spans and, in the `self_fed` spans
// between them, the frames a Dancer (the page's generation, same Gibbs settings) makes from the
// history source's previous `order` frames and the sequence's context or labels. The cycle
// starts at a random offset so that no frame is always real. The first `order` frames are real.
#include "model/dancer.hpp"
#include "model/fcrbm.hpp"
#include "model/training_data.hpp"

#include <Eigen/Core>

#include <cstdint>

namespace groovenet {

struct SelfFeeding {
  int self_fed = 0;   // frames of each span the model generates (0 = off: the real past only)
  int true_fed = 5;   // real frames between those spans (acLSTM's 5 and 5)
  int gibbs_iterations = DancerOptions{}.gibbs_iterations;
  // When > 0, generated values are clipped to this many standard deviations before they join the
  // history, as the page's Performer clips them (dance::kPerformerLimit = 5). Off by default: on
  // the pattern experiment the clip at 5 made 5 of 8 training seeds dance wildly (windows 10-29
  // times as far from the real parts as real windows), against 1 of 8 unclipped
  // (models/tang-patterns-R_7.md).
  float pose_limit = 0.0f;
  bool enabled() const { return self_fed > 0; }
};

// Throws groovenet::Error when a span length or the pose limit is negative, or true_fed is 0 while
// self_fed is not.
void validate(const SelfFeeding& feeding);

// D x T: the history source for `sequence` (validated against `model` by the caller).
Eigen::MatrixXf self_fed_history(const Fcrbm& model, const TrainingSequence& sequence, const SelfFeeding& feeding,
                                 std::uint32_t seed);

}  // namespace groovenet
