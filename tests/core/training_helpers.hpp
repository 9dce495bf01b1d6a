#pragma once
// What the trainer's tests share: the small oscillator models' size, quick training settings for
// them, and an exact comparison of two parameter sets.
#include "model/cd_trainer.hpp"
#include "model/fcrbm.hpp"

#include <vector>

namespace groovenet::test {

// 2 visible units (the oscillators), 16 hidden units and factors, order 3, 2 context units.
inline FcrbmDims small_dims(int labels = 0) { return FcrbmDims{2, 16, 16, 16, 16, 3, 2, labels}; }

// CD-1 with large learning rates: the small oscillator models learn in tens of epochs.
inline TrainingOptions fast_training_options() {
  TrainingOptions o;
  o.cd_steps = 1;
  o.batch_size = 50;
  o.seed = 11;
  o.lr_factors = o.lr_b_factors = o.lr_biases = o.lr_a_factors = 0.05f;
  o.momentum_delay_epochs = 1;
  o.past_noise = 0.1f;
  return o;
}

// Every tensor the same shape and bit for bit the same values.
inline bool same_params(const FcrbmParams& x, const FcrbmParams& y) {
  std::vector<const FcrbmParams::Matrix*> ys;
  y.for_each([&](const char*, const FcrbmParams::Matrix& m, TensorGroup, bool) { ys.push_back(&m); });
  bool equal = true;
  std::size_t i = 0;
  x.for_each([&](const char*, const FcrbmParams::Matrix& m, TensorGroup, bool) {
    equal = equal && i < ys.size() && m.rows() == ys[i]->rows() && m.cols() == ys[i]->cols() && m == *ys[i];
    ++i;
  });
  return equal && i == ys.size();
}

}  // namespace groovenet::test
