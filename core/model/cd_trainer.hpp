#pragma once
// Mini-batch CD-k training of the FCRBM with the defaults of Taylor's reference code
// (../shared/notes/references.md): k = 10, learning rate 1e-2 for the three-way and B factors
// and the biases, 1e-3 for the A factors and the label matrix, weight decay 2e-4 on weights,
// momentum 0 for 5 epochs then 0.9, Gaussian noise sigma = 1 on the past inputs, batches of 100.
//
// Determinism: each batch is cut into a fixed number of shards, and every shard draws from its
// own Rng seeded from (seed, epoch, batch, shard). Shards run on `threads` std::threads and
// their gradients are summed in shard order, so the result depends on the seed only, not on the
// thread count. Resuming after epoch e needs the parameters, the momentum increments and e: no
// generator state is carried between epochs.
#include "model/fcrbm.hpp"
#include "model/learning_rate_decay.hpp"
#include "model/self_fed_history.hpp"
#include "model/training_data.hpp"

#include <cstdint>
#include <vector>

namespace groovenet {

struct TrainingOptions {
  int cd_steps = 10;
  int batch_size = 100;
  int epochs = 200;
  float lr_factors = 1e-2f;    // Wv, Wh, Wy
  float lr_b_factors = 1e-2f;  // Bp, By, Bh
  float lr_biases = 1e-2f;     // a, b
  float lr_a_factors = 1e-3f;  // Ap, Ay, Av
  float lr_labels = 1e-3f;     // L
  float weight_decay = 2e-4f;  // on weights, not biases
  float momentum = 0.9f;
  int momentum_delay_epochs = 5;  // momentum is 0 for these first epochs
  float past_noise = 1.0f;        // std of the Gaussian noise added to the past inputs
  // Caps each tensor's update at this fraction of the tensor's norm (0 = no cap). Momentum 0.9
  // multiplies Taylor's step by ten; on the real data a few batches then blow the three-way
  // factors up within an epoch. The cap bounds the step without changing its direction.
  float max_update_ratio = 0.0f;
  // Scales the learning rates and the cap from a given epoch on (learning_rate_decay.hpp). Off by
  // default.
  LearningRateDecay lr_decay;
  // Auto-conditioning (self_fed_history.hpp): each epoch the pasts come partly from the model's
  // own generation, made with the parameters at the epoch's start. Off by default.
  SelfFeeding self_feeding;
  std::uint64_t seed = 1;
  int shards = 2;   // fixed split of each batch: part of the seed's meaning
  int threads = 1;  // how many of the shards run at once (1 = no threads, as in WASM)
};

struct EpochReport {
  int epoch = 0;                    // 1-based number of the epoch just finished
  double reconstruction_mse = 0.0;  // mean over frames and dims of (v - v_reconstructed)^2
};

struct ValidationReport {
  double one_step_mse = 0.0;      // mean-field one-step prediction from the true history
  double mean_free_energy = 0.0;  // mean F(v | p, y) over the frames
  // Mean F on the validation frames minus mean F on as many training frames (Hinton's
  // overfitting monitor: it grows when the model starts to prefer the training data).
  double free_energy_gap = 0.0;
};

class CdTrainer {
 public:
  CdTrainer(Fcrbm& model, std::vector<TrainingSequence> sequences, TrainingOptions options);

  // One pass over all batches in a shuffled order; epoch() increases by one.
  EpochReport run_epoch();

  int epoch() const { return epoch_; }
  const TrainingOptions& options() const { return options_; }
  const FcrbmParams& increments() const { return increments_; }
  // Restores a checkpoint's state (after `epochs_done` epochs); shapes are validated.
  void restore(int epochs_done, FcrbmParams increments);

 private:
  struct Shard;
  void run_shard(Shard& shard, const BatchRange& batch, int begin, int end, std::uint32_t seed);
  void build_histories(int epoch);

  Fcrbm& model_;
  std::vector<TrainingSequence> sequences_;
  TrainingOptions options_;
  std::vector<BatchRange> batches_;
  std::vector<Eigen::MatrixXf> histories_;  // per sequence, where the pasts come from this epoch
  FcrbmParams increments_;
  std::vector<Shard*> shards_;
  int epoch_ = 0;

 public:
  ~CdTrainer();
  CdTrainer(const CdTrainer&) = delete;
  CdTrainer& operator=(const CdTrainer&) = delete;
};

// One-step prediction error and mean free energy of `sequences` under `model` (no noise).
// The prediction starts from the previous frame and runs `iterations` mean-field passes.
ValidationReport evaluate(const Fcrbm& model, const std::vector<TrainingSequence>& sequences, int iterations = 10);

// evaluate() on the validation set, plus the free-energy gap against a training subset of the
// same number of frames (the first frames of the training sequences, in order).
ValidationReport validate(const Fcrbm& model, const std::vector<TrainingSequence>& training,
                          const std::vector<TrainingSequence>& validation, int iterations = 10);

}  // namespace groovenet
