#include "model/cd_trainer.hpp"

#include "model/fcrbm_energy.hpp"
#include "model/rng.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>
#include <thread>
#include <utility>
#include <vector>

namespace groovenet {

struct CdTrainer::Shard {
  FcrbmParams gradient;
  FcrbmConditioning<float> conditioning;
  Eigen::MatrixXf v, past, context, x, s, h, v_neg;
  std::vector<int> labels;
  double squared_error = 0.0;
  int frames = 0;
};

CdTrainer::CdTrainer(Fcrbm& model, std::vector<TrainingSequence> sequences, TrainingOptions options)
    : model_(model), sequences_(std::move(sequences)), options_(options) {
  model_.validate("training model");
  validate_sequences(sequences_, model_.dims, "training");
  if (options_.cd_steps < 1) throw Error("training: cd_steps must be at least 1");
  if (options_.shards < 1 || options_.threads < 1) throw Error("training: shards and threads must be at least 1");
  validate(options_.self_feeding);
  validate(options_.lr_decay);
  batches_ = make_batches(sequences_, model_.dims, options_.batch_size);
  if (batches_.empty()) throw Error("training: no sequence is longer than the model order " + std::to_string(model_.dims.order));
  increments_ = FcrbmParams::zeros(model_.dims);
  for (int i = 0; i < options_.shards; ++i) shards_.push_back(new Shard);
}

CdTrainer::~CdTrainer() {
  for (Shard* shard : shards_) delete shard;
}

void CdTrainer::restore(int epochs_done, FcrbmParams increments) {
  Fcrbm check{model_.dims, std::move(increments)};
  check.validate("checkpoint increments");
  if (epochs_done < 0) throw Error("checkpoint: negative epoch count");
  increments_ = std::move(check.params);
  epoch_ = epochs_done;
}

void CdTrainer::run_shard(Shard& shard, const BatchRange& batch, int begin, int end, std::uint32_t seed) {
  const FcrbmDims& dims = model_.dims;
  const FcrbmParams& p = model_.params;
  shard.gradient = FcrbmParams::zeros(dims);
  shard.squared_error = 0.0;
  shard.frames = end - begin;
  if (begin >= end) return;
  Rng rng(seed);
  gather_batch(sequences_[batch.sequence], p, dims, batch.first + begin, end - begin, shard.v, shard.past,
               shard.context, shard.labels, histories_.empty() ? nullptr : &histories_[std::size_t(batch.sequence)]);
  for (Eigen::Index j = 0; j < shard.past.cols(); ++j)
    for (Eigen::Index i = 0; i < shard.past.rows(); ++i) shard.past(i, j) += options_.past_noise * rng.normal();
  const int* labels = dims.label_mode() ? shard.labels.data() : nullptr;

  condition(p, shard.past, shard.context, shard.conditioning);
  // Positive phase: hidden probabilities given the data.
  hidden_input(p, shard.conditioning, shard.v, shard.x);
  shard.s = shard.x;
  sigmoid_in_place(shard.s);
  accumulate_free_energy_gradient(p, shard.conditioning, shard.past, shard.context, shard.v, shard.s, labels, -1.0f,
                                  shard.gradient);
  // CD-k: sampled hidden states, mean visibles, probabilities at the last step.
  for (int k = 0; k < options_.cd_steps; ++k) {
    shard.h.resize(shard.s.rows(), shard.s.cols());
    for (Eigen::Index j = 0; j < shard.s.cols(); ++j)
      for (Eigen::Index i = 0; i < shard.s.rows(); ++i) shard.h(i, j) = rng.uniform() < shard.s(i, j) ? 1.0f : 0.0f;
    visible_mean(p, shard.conditioning, shard.h, shard.v_neg);
    hidden_input(p, shard.conditioning, shard.v_neg, shard.x);
    shard.s = shard.x;
    sigmoid_in_place(shard.s);
  }
  accumulate_free_energy_gradient(p, shard.conditioning, shard.past, shard.context, shard.v_neg, shard.s, labels, 1.0f,
                                  shard.gradient);
  shard.squared_error = double((shard.v - shard.v_neg).squaredNorm());
}

void CdTrainer::build_histories(int epoch) {
  // Each sequence's generation has its own seed, so the threads share nothing and the result does
  // not depend on how many there are.
  // An error in a worker is carried to the calling thread (an exception escaping a std::thread
  // would end the process).
  histories_.resize(sequences_.size());
  std::vector<std::exception_ptr> errors(std::size_t(options_.threads));
  auto build = [&](std::size_t first) {
    try {
      for (std::size_t i = first; i < sequences_.size(); i += std::size_t(options_.threads))
        histories_[i] = self_fed_history(model_, sequences_[i], options_.self_feeding,
                                         derive_seed(options_.seed, std::uint64_t(epoch), 0xFFFFFFFEull, i));
    } catch (...) {
      errors[first] = std::current_exception();
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < options_.threads; ++t) workers.emplace_back(build, std::size_t(t));
  build(0);
  for (std::thread& worker : workers) worker.join();
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
}

EpochReport CdTrainer::run_epoch() {
  const FcrbmDims& dims = model_.dims;
  const int epoch = epoch_;  // 0-based index of the epoch being run
  std::vector<int> order(batches_.size());
  std::iota(order.begin(), order.end(), 0);
  Rng shuffle(derive_seed(options_.seed, std::uint64_t(epoch), 0xFFFFFFFFull));
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[shuffle.below(std::uint32_t(i))]);

  if (options_.self_feeding.enabled()) build_histories(epoch);
  const float momentum = epoch < options_.momentum_delay_epochs ? 0.0f : options_.momentum;
  // The cap is scaled with the rates: under momentum the cap is what bounds most steps, so
  // decaying the rates alone would leave those steps as long as before.
  const float lr_scale = learning_rate_scale(options_.lr_decay, epoch + 1);
  const float update_ratio = options_.max_update_ratio * lr_scale;
  double squared_error = 0.0;
  long frames = 0;
  const int shard_count = options_.shards;
  for (int batch_index : order) {
    const BatchRange& batch = batches_[batch_index];
    auto shard_range = [&](int s) { return std::pair<int, int>(batch.count * s / shard_count, batch.count * (s + 1) / shard_count); };
    auto run = [&](int s) {
      const auto [begin, end] = shard_range(s);
      run_shard(*shards_[s], batch, begin, end, derive_seed(options_.seed, std::uint64_t(epoch), std::uint64_t(batch_index), std::uint64_t(s)));
    };
    // Shards run `threads` at a time; the calling thread takes the first of each group.
    for (int group = 0; group < shard_count; group += options_.threads) {
      const int group_end = std::min(shard_count, group + options_.threads);
      std::vector<std::thread> workers;
      for (int s = group + 1; s < group_end; ++s) workers.emplace_back(run, s);
      run(group);
      for (std::thread& worker : workers) worker.join();
    }
    // Sum in shard order (deterministic), then Taylor's update:
    //   inc = momentum * inc + lr * (grad / batch - decay * W);  W += inc
    FcrbmParams& total = shards_[0]->gradient;
    for (int s = 1; s < shard_count; ++s) {
      FcrbmParams& g = shards_[s]->gradient;
      std::vector<FcrbmParams::Matrix*> parts;
      g.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup, bool) { parts.push_back(&m); });
      std::size_t i = 0;
      total.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup, bool) { m += *parts[i++]; });
    }
    for (int s = 0; s < shard_count; ++s) {
      squared_error += shards_[s]->squared_error;
      frames += shards_[s]->frames;
    }
    std::vector<FcrbmParams::Matrix*> grads, incs;
    total.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup, bool) { grads.push_back(&m); });
    increments_.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup, bool) { incs.push_back(&m); });
    std::size_t i = 0;
    const float inv_batch = 1.0f / float(batch.count);
    model_.params.for_each([&](const char*, FcrbmParams::Matrix& w, TensorGroup group, bool) {
      float lr = options_.lr_factors;
      switch (group) {
        case TensorGroup::bias: lr = options_.lr_biases; break;
        case TensorGroup::factor: lr = options_.lr_factors; break;
        case TensorGroup::a_factor: lr = options_.lr_a_factors; break;
        case TensorGroup::b_factor: lr = options_.lr_b_factors; break;
        case TensorGroup::label: lr = options_.lr_labels; break;
      }
      const float decay = group == TensorGroup::bias ? 0.0f : options_.weight_decay;
      FcrbmParams::Matrix& inc = *incs[i];
      lr *= lr_scale;
      inc = momentum * inc + lr * (inv_batch * *grads[i] - decay * w);
      if (update_ratio > 0.0f) {
        // A floor keeps tensors that start at zero (the biases) from being frozen by the cap.
        const float limit = update_ratio * std::max(w.norm(), std::sqrt(float(w.size())) * 1e-2f);
        const float step = inc.norm();
        if (step > limit) inc *= limit / step;
      }
      w += inc;
      ++i;
    });
  }
  ++epoch_;
  if (!model_.params.Wh.allFinite()) throw Error("training diverged at epoch " + std::to_string(epoch_) + " (non-finite weights)");
  return {epoch_, frames > 0 ? squared_error / (double(frames) * dims.visible) : 0.0};
}

ValidationReport evaluate(const Fcrbm& model, const std::vector<TrainingSequence>& sequences, int iterations) {
  const FcrbmDims& dims = model.dims;
  validate_sequences(sequences, dims, "validation");
  const FcrbmParams& p = model.params;
  double squared_error = 0.0, energy = 0.0;
  long frames = 0;
  Eigen::MatrixXf v, past, context, x, prediction;
  std::vector<int> labels;
  FcrbmConditioning<float> c;
  for (const BatchRange& batch : make_batches(sequences, dims, 100)) {
    gather_batch(sequences[batch.sequence], p, dims, batch.first, batch.count, v, past, context, labels);
    condition(p, past, context, c);
    prediction = past.bottomRows(dims.visible);  // the previous frame
    for (int it = 0; it < iterations; ++it) {
      hidden_input(p, c, prediction, x);
      sigmoid_in_place(x);
      visible_mean(p, c, x, prediction);
    }
    squared_error += double((prediction - v).squaredNorm());
    energy += double(free_energy(p, c, v).sum());
    frames += batch.count;
  }
  if (frames == 0) throw Error("validation: no sequence is longer than the model order");
  return {squared_error / (double(frames) * dims.visible), energy / double(frames)};
}

ValidationReport validate(const Fcrbm& model, const std::vector<TrainingSequence>& training,
                          const std::vector<TrainingSequence>& validation, int iterations) {
  ValidationReport report = evaluate(model, validation, iterations);
  long budget = 0;
  for (const TrainingSequence& s : validation) budget += std::max<long>(0, long(s.motion.cols()) - model.dims.order);
  std::vector<TrainingSequence> subset;
  for (const TrainingSequence& s : training) {
    if (budget <= 0) break;
    const long usable = std::max<long>(0, long(s.motion.cols()) - model.dims.order);
    if (usable == 0) continue;
    const long take = std::min(usable, budget);
    const Eigen::Index frames = Eigen::Index(take + model.dims.order);
    TrainingSequence part;
    part.motion = s.motion.leftCols(frames);
    if (s.context.size() > 0) part.context = s.context.leftCols(frames);
    if (!s.labels.empty()) part.labels.assign(s.labels.begin(), s.labels.begin() + frames);
    subset.push_back(std::move(part));
    budget -= take;
  }
  report.free_energy_gap = report.mean_free_energy - evaluate(model, subset, 0).mean_free_energy;
  return report;
}

}  // namespace groovenet
