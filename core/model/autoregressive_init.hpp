#pragma once
// Starts the FCRBM's past->visible interaction from the best linear autoregressive predictor of
// the training motion, instead of from small random factors.
//
// Why: the three-way factored interaction has to learn, from 0.01-0.03 scale random factors,
// even the plain linear dynamics that a least-squares fit gives at once. Trained that way for
// an hour, the model still predicted the next frame worse than copying the previous one
// (validation one-step MSE 0.17 against 0.040), and the generated dance was 4x as jerky as
// real dance. A ridge regression of each frame on its N-frame past, factored by SVD into
// Av * diag(Ay' 1) * Ap', is the same model family (the constant context unit gates it), so CD
// training starts from a model that already predicts well and learns what the music and the
// hidden units add.
#include "model/fcrbm.hpp"
#include "model/training_data.hpp"

#include <vector>

namespace groovenet {

struct AutoregressiveFit {
  double one_step_mse = 0;  // of the linear predictor on the training frames, per value
  int rank = 0;             // factors used (min(D, FA))
};

// Writes the ridge solution into model: the visible bias a, and factors 0..rank-1 of Av, Ap and
// Ay (gated by the context unit `constant_context`, which must be 1 in every frame; every other
// context row of those factors is zeroed). The other factors keep their initialisation.
// Throws groovenet::Error for label-mode models, empty data or a bad constant index.
AutoregressiveFit initialise_autoregressive(Fcrbm& model, const std::vector<TrainingSequence>& sequences,
                                            int constant_context, double ridge = 1e-3);

}  // namespace groovenet
