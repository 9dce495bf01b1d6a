#include "model/autoregressive_init.hpp"
#include "model/fcrbm_energy.hpp"
#include "model/rng.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace groovenet;

TEST_CASE("the autoregressive start predicts a linear dynamical system as well as its own noise allows") {
  // Two damped oscillators (AR(2) each) and a third value copying the first with a lag, plus
  // innovation noise of std 0.1: the best one-step predictor's error is the noise, 0.01 per value.
  FcrbmDims dims{3, 8, 8, 8, 8, 4, 2, 0};
  Rng rng(7);
  std::vector<TrainingSequence> sequences(2);
  for (TrainingSequence& s : sequences) {
    const int frames = 3000;
    s.motion = Eigen::MatrixXf::Zero(3, frames);
    s.context = Eigen::MatrixXf::Ones(2, frames);
    s.context.row(0).setZero();
    for (int t = 2; t < frames; ++t) {
      s.motion(0, t) = float(1.8 * s.motion(0, t - 1) - 0.9 * s.motion(0, t - 2) + 0.1 * rng.normal());
      s.motion(1, t) = float(1.2 * s.motion(1, t - 1) - 0.5 * s.motion(1, t - 2) + 0.1 * rng.normal());
      s.motion(2, t) = float(0.5 * s.motion(0, t - 1) + 0.3 + 0.1 * rng.normal());
    }
  }
  Fcrbm model = Fcrbm::initialised(dims, 1, 0.0f);  // no other factors, so a_hat is the linear predictor alone
  const AutoregressiveFit fit = initialise_autoregressive(model, sequences, 1);
  CHECK(fit.rank == 3);
  CHECK(fit.one_step_mse == doctest::Approx(0.01).epsilon(0.1));

  // The FCRBM's dynamic visible bias is that predictor.
  const TrainingSequence& s = sequences[1];
  const int t = 1234;
  Eigen::MatrixXf past(dims.past(), 1);
  for (int n = 0; n < dims.order; ++n) past.block(n * 3, 0, 3, 1) = s.motion.col(t - dims.order + n);
  FcrbmConditioning<float> c;
  condition(model.params, past, s.context.col(t), c);
  CHECK(c.a_hat(0, 0) == doctest::Approx(1.8 * s.motion(0, t - 1) - 0.9 * s.motion(0, t - 2)).epsilon(0.02));
  CHECK(c.a_hat(2, 0) == doctest::Approx(0.5 * s.motion(0, t - 1) + 0.3).epsilon(0.02));
  // Only the constant unit gates the fitted factors.
  CHECK(model.params.Ay.row(0).head(3).isZero());
  CHECK_THROWS(initialise_autoregressive(model, sequences, 2));
}

TEST_CASE("the label autoregressive start gives each label its own linear dynamics and mean") {
  // Label 0: x_t = 0.9 x_{t-1} + 1 (mean 10); label 1: x_t = -0.5 x_{t-1} - 3 (mean -2).
  FcrbmDims dims{1, 4, 4, 4, 4, 1, 3, 2};
  Fcrbm model = Fcrbm::initialised(dims, 3, 0.0f);
  std::vector<TrainingSequence> sequences(2);
  Rng rng(11);
  for (int l = 0; l < 2; ++l) {
    TrainingSequence& s = sequences[std::size_t(l)];
    s.motion = Eigen::MatrixXf::Zero(1, 2000);
    s.labels.assign(2000, l);
    for (int t = 1; t < 2000; ++t)
      s.motion(0, t) = float((l == 0 ? 0.9 * s.motion(0, t - 1) + 1.0 : -0.5 * s.motion(0, t - 1) - 3.0) + 0.05 * rng.normal());
  }
  const AutoregressiveFit fit = initialise_label_autoregressive(model, sequences, 1e-7);  // the data is not z-scored: no shrinkage
  CHECK(fit.one_step_mse == doctest::Approx(0.0025).epsilon(0.15));
  for (int l = 0; l < 2; ++l) {
    const Eigen::MatrixXf context = model.params.L.row(l).transpose();
    Eigen::MatrixXf past(1, 1);
    past(0, 0) = 2.0f;
    FcrbmConditioning<float> c;
    condition(model.params, past, context, c);
    // The hidden unit 0 carries the label's intercept: E[v | h = e_0] = a_hat + Wv ((Wh' e_0) .* gy).
    Eigen::MatrixXf h = Eigen::MatrixXf::Zero(dims.hidden, 1);
    h(0, 0) = 1.0f;
    Eigen::MatrixXf v;
    visible_mean(model.params, c, h, v);
    CHECK(v(0, 0) == doctest::Approx(l == 0 ? 0.9 * 2 + 1 : -0.5 * 2 - 3).epsilon(0.02));
  }
  CHECK_THROWS(initialise_label_autoregressive(model, {}));
}
