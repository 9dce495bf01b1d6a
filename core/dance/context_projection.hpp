#pragma once
// A model trained on a smaller context r = Q y (dance/context_selection.hpp leaves descriptors
// out this way). Every context weight of an FCRBM acts linearly on the context (Wy'y, Ay'y, By'y),
// so a model trained on r is exactly a model on the full context with weights Q'W: the saved
// model takes the full context as every other model does, and the Performer needs no change.
#include "model/fcrbm.hpp"
#include "model/training_data.hpp"

#include <Eigen/Core>

#include <vector>

namespace groovenet::dance {

struct ContextProjection {
  Eigen::MatrixXf q;   // K_reduced x K_full, of full row rank
  int components = 0;  // descriptor rows kept
};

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
