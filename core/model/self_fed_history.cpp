#include "model/self_fed_history.hpp"

#include "model/rng.hpp"
#include "util/error.hpp"

#include <string>

namespace groovenet {

void validate(const SelfFeeding& feeding) {
  if (feeding.self_fed < 0 || feeding.true_fed < 0 || feeding.gibbs_iterations < 0)
    throw Error("training: self-fed and true-fed spans and Gibbs iterations must be >= 0");
  if (!(feeding.pose_limit >= 0)) throw Error("training: the self-fed pose limit must be >= 0");
  if (feeding.self_fed > 0 && feeding.true_fed == 0)
    throw Error("training: self-feeding needs at least one real frame between the generated spans (true_fed >= 1)");
}

Eigen::MatrixXf self_fed_history(const Fcrbm& model, const TrainingSequence& sequence, const SelfFeeding& feeding,
                                 std::uint32_t seed) {
  validate(feeding);
  Eigen::MatrixXf history = sequence.motion;
  if (!feeding.enabled()) return history;
  const int order = model.dims.order, frames = int(history.cols());
  const int cycle = feeding.true_fed + feeding.self_fed;
  Rng rng(seed);
  const int offset = int(rng.below(std::uint32_t(cycle)));
  DancerOptions options;
  options.gibbs_iterations = feeding.gibbs_iterations;
  options.pose_limit = feeding.pose_limit;
  options.seed = derive_seed(seed, 1);
  Dancer dancer(model, options);
  const bool labels = model.dims.label_mode();
  for (int t = order; t < frames; ++t) {
    const int position = (t - order + offset) % cycle;
    if (position < feeding.true_fed) continue;
    if (position == feeding.true_fed || t == order) {
      // A new generated span starts from the history source's own last `order` frames; a fresh
      // draw per span keeps the spans' noise independent.
      dancer.seed_history(history.col(t - order).data(), order);
      dancer.reseed(derive_seed(seed, 2, std::uint64_t(t)));
    }
    // A column of the column-major context is its K contiguous values.
    const float* pose =
        labels ? dancer.step_label(sequence.labels[std::size_t(t)]) : dancer.step(sequence.context.col(t).data());
    history.col(t) = Eigen::Map<const Eigen::VectorXf>(pose, model.dims.visible);
  }
  return history;
}

}  // namespace groovenet
