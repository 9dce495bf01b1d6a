#pragma once
// A smaller context through PCA (GrooveNet's proposal for a model that generalises to unheard
// music): the first `reduced_rows` rows of every training context (the z-scored descriptors) are
// replaced by their leading principal components, whitened to unit variance like the other
// inputs; the rows after them (the beat clock, the constant unit) pass unchanged. The model
// trains on the reduced context r = Q y. Every context weight of an FCRBM acts linearly on the
// context (Wy'y, Ay'y, By'y), so a model trained on r is exactly a model on the full context
// with weights Q'W: `unfold_context` writes it that way, and the saved model takes the
// full context as every other model does (the Performer and the page need no change).
#include "model/fcrbm.hpp"
#include "model/training_data.hpp"

#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

struct ContextProjection {
  // K_reduced x K_full: `components` whitened principal directions of the first rows (their
  // mean taken off through the constant unit's column), then the identity on the rows kept.
  Eigen::MatrixXf q;
  int components = 0;
  int reduced_rows = 0;
  // Share of the reduced rows' variance that the kept components carry, in [0, 1].
  double explained_fraction = 0;
};

// Throws groovenet::Error when the sequences are empty, their contexts disagree in size, the last
// row is not the constant 1, or `components` is not in [0, reduced_rows].
ContextProjection fit_context_pca(const std::vector<TrainingSequence>& train, int reduced_rows, int components);

// The same sequences with each context replaced by Q y (motion and labels copied).
std::vector<TrainingSequence> project_contexts(const std::vector<TrainingSequence>& sequences, const ContextProjection& projection);

// Weights on the reduced context become the same weights on the full context: Wy, Ay, By <- Q'W
// (also momentum increments, which are weights' changes).
FcrbmParams unfold_context_weights(const FcrbmParams& reduced, const ContextProjection& projection);
// The inverse for weights made by unfold_context_weights, W <- (Q Q')^-1 Q W, so that a checkpoint
// (saved on the full context, as every model file is) resumes training on the reduced one.
FcrbmParams fold_context_weights(const FcrbmParams& full, const ContextProjection& projection);
// A model with K_reduced context units becomes the same model on K_full units.
Fcrbm unfold_context(const Fcrbm& reduced, const ContextProjection& projection);

}  // namespace groovenet::dance
