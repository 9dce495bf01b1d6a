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

struct AutoregressiveOptions {
  // Ridge on the past weights, per frame. Large values make the fit lean on the music rather
  // than on the history, as noise on the past inputs does in CD training.
  double past_ridge = 1e-3;
  double context_ridge = 1e-3;
  // Also fit a direct linear term from the context (every unit but the constant one) to the
  // frame, carried by hidden unit 0 (always on) and factors 0..context_rank-1 of Wv, Wh, Wy.
  bool context_term = false;
};

// The bias that holds hidden unit 0 on (sigmoid(12) = 0.999994) when it carries the context term.
constexpr float kAlwaysOnBias = 12.0f;

struct AutoregressiveFit {
  double one_step_mse = 0;  // of the linear predictor on the training frames, per value
  int rank = 0;             // past factors used (min(D, FA))
  int context_rank = 0;     // context factors used (min(D, K - 1, F)), 0 without the context term
};

// Writes the ridge solution into model: the visible bias a, and factors 0..rank-1 of Av, Ap and
// Ay (gated by the context unit `constant_context`, which must be 1 in every frame; every other
// context row of those factors is zeroed). The other factors keep their initialisation.
// Throws groovenet::Error for label-mode models, empty data or a bad constant index.
AutoregressiveFit initialise_autoregressive(Fcrbm& model, const std::vector<TrainingSequence>& sequences,
                                            int constant_context, const AutoregressiveOptions& options = {});

}  // namespace groovenet
