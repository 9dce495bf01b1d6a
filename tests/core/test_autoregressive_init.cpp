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
