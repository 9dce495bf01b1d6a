#pragma once
// What the context-projection tests share (descriptors left out): a model trained on a
// projected context and the same model unfolded onto the full one, danced side by side from the
// same history and sampling seed, the first on the projected frames and the second on the full
// ones; the largest difference between their poses.
#include "dance/context_projection.hpp"
#include "model/dancer.hpp"

#include <Eigen/Core>

#include <algorithm>

namespace groovenet::test {

inline float largest_unfolded_difference(const Fcrbm& reduced, const Fcrbm& full, const TrainingSequence& song,
                                         const dance::ContextProjection& projection, int frames) {
  DancerOptions options;
  options.seed = 4;
  Dancer a(reduced, options), b(full, options);
  const int visible = reduced.dims.visible, order = reduced.dims.order;
  const Eigen::MatrixXf history = Eigen::MatrixXf::Constant(visible, order, 0.1f);
  a.seed_history(history.data(), order);
  b.seed_history(history.data(), order);
  const auto projected = dance::project_contexts({song}, projection);
  float largest = 0;
  for (int t = 0; t < frames; ++t) {
    const Eigen::VectorXf y = song.context.col(t), r = projected[0].context.col(t);
    const Eigen::Map<const Eigen::VectorXf> pa(a.step(r.data()), visible), pb(b.step(y.data()), visible);
    largest = std::max(largest, (pa - pb).cwiseAbs().maxCoeff());
  }
  return largest;
}

}  // namespace groovenet::test
