// Generation: the Dancer's folded algebra gives the reference (factored) step's frames, step()
// allocates nothing, a seed fixes the output, and a model trained on oscillators follows the
// context it is given (real-valued context and label mode).
#include "allocation_counter.hpp"
#include "model/cd_trainer.hpp"
#include "model/dancer.hpp"
#include "synthetic_oscillators.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>

namespace {
using namespace groovenet;

Eigen::MatrixXf history_from(const TrainingSequence& s, int order, int end) { return s.motion.middleCols(end - order, order); }

Fcrbm random_model(const FcrbmDims& dims, std::uint32_t seed) {
  Fcrbm model = Fcrbm::initialised(dims, seed, 0.1f);
  Rng rng(seed + 1);
  for (int i = 0; i < dims.visible; ++i) model.params.a(i, 0) = 0.2f * rng.normal();
  for (int j = 0; j < dims.hidden; ++j) model.params.b(j, 0) = 0.2f * rng.normal();
  return model;
}

Fcrbm trained_oscillator_model(bool labels, int epochs) {
  const FcrbmDims dims{2, 32, 32, 32, 32, 4, labels ? 4 : 2, labels ? 2 : 0};
  Fcrbm model = Fcrbm::initialised(dims, 5, 0.1f);
  TrainingOptions o;
  o.cd_steps = 1;
  o.batch_size = 50;
  o.seed = 21;
  o.lr_factors = o.lr_b_factors = o.lr_biases = o.lr_a_factors = o.lr_labels = 0.05f;
  o.momentum_delay_epochs = 1;
  o.past_noise = 0.1f;
  CdTrainer trainer(model, testing::oscillator_sequences(labels, 2, 8, 60), o);
  for (int e = 0; e < epochs; ++e) trainer.run_epoch();
  return model;
}

// Generates `frames` frames for a fixed context (or label) from a clean history.
Eigen::MatrixXf generate(const Fcrbm& model, int which, int frames, std::uint32_t seed) {
  const auto data = testing::oscillator_sequences(model.dims.label_mode(), 1, 2, 60);
  const Eigen::MatrixXf history = history_from(data[0], model.dims.order, 60);
  DancerOptions options;
  options.seed = seed;
  Dancer dancer(model, options);
  dancer.seed_history(history.data(), model.dims.order);
  Eigen::MatrixXf out(model.dims.visible, frames);
  const float context[2] = {which == 0 ? -1.0f : 1.0f, 1.0f};
  for (int t = 0; t < frames; ++t) {
    const float* pose = model.dims.label_mode() ? dancer.step_label(which) : dancer.step(context);
    out.col(t) = Eigen::Map<const Eigen::VectorXf>(pose, model.dims.visible);
  }
  return out;
}
}  // namespace

TEST_CASE("Dancer frames equal the reference factored step's, for the same seed") {
  for (int labels : {0, 3}) {
    const FcrbmDims dims{5, 40, 30, 20, 25, 3, 4, labels};
    const Fcrbm model = random_model(dims, 9);
    Eigen::MatrixXf history(5, 3);
    Rng rng(4);
    for (Eigen::Index i = 0; i < history.size(); ++i) history.data()[i] = rng.normal();
    DancerOptions options;
    options.gibbs_iterations = 30;
    options.seed = 77;
    Dancer fast(model, options);
    ReferenceDancer reference(model, options);
    fast.seed_history(history.data(), 3);
    reference.seed_history(history.data(), 3);
    double worst = 0;
    for (int t = 0; t < 20; ++t) {
      Eigen::VectorXf context(4);
      for (int k = 0; k < 4; ++k) context[k] = std::sin(0.3f * t + k);
      const float* a = labels ? fast.step_label(t % 3) : fast.step(context.data());
      const float* b = labels ? reference.step_label(t % 3) : reference.step(context.data());
      for (int i = 0; i < 5; ++i) worst = std::max(worst, double(std::abs(a[i] - b[i])));
    }
    INFO("labels " << labels);
    CHECK(worst < 1e-4);
  }
}

TEST_CASE("Dancer::step allocates nothing and is deterministic for a seed") {
  const FcrbmDims dims{6, 50, 40, 30, 30, 4, 5, 0};
  const Fcrbm model = random_model(dims, 3);
  const Eigen::MatrixXf history = Eigen::MatrixXf::Constant(6, 4, 0.25f);
  Eigen::VectorXf context = Eigen::VectorXf::LinSpaced(5, -1.0f, 1.0f);
  std::size_t step_allocations = 0;
  auto run = [&](std::uint32_t seed, bool count) {
    DancerOptions options;
    options.seed = seed;
    Dancer dancer(model, options);
    dancer.seed_history(history.data(), 4);
    Eigen::MatrixXf out(6, 10);
    const std::size_t before = testing::allocation_count();
    for (int t = 0; t < 10; ++t) {
      context[0] = 0.1f * t;  // a changing context takes the full path every frame
      const float* pose = dancer.step(context.data());
      std::copy(pose, pose + 6, out.col(t).data());
    }
    if (count) step_allocations = testing::allocation_count() - before;
    return out;
  };
  const Eigen::MatrixXf first = run(5, true);
  if (testing::allocations_counted_fully()) {
    CHECK(step_allocations == 0);
    // The counter itself works: constructing a Dancer allocates.
    const std::size_t before = testing::allocation_count();
    { Dancer probe(model); }
    CHECK(testing::allocation_count() > before);
  } else {
    MESSAGE("counting malloc needs glibc without ASan: not checked in this build");
  }
  CHECK(first == run(5, false));
  CHECK(first != run(6, false));
  CHECK(first.allFinite());
}

TEST_CASE("Dancer::step in the paper's configuration allocates nothing (D=52 H=500 F=500 N=30 K=84)") {
  if (!testing::allocations_counted_fully()) {
    MESSAGE("counting malloc needs glibc without ASan: not checked in this build");
    return;
  }
  const FcrbmDims dims{52, 500, 500, 500, 500, 30, 84, 0};
  const Fcrbm model = random_model(dims, 8);
  Dancer dancer(model);
  const Eigen::MatrixXf history = Eigen::MatrixXf::Zero(52, 30);
  dancer.seed_history(history.data(), 30);
  Eigen::VectorXf context = Eigen::VectorXf::Zero(84);
  const std::size_t before = testing::allocation_count();
  for (int t = 0; t < 3; ++t) {
    context[t] = 1.0f;
    dancer.step(context.data());
  }
  CHECK(testing::allocation_count() == before);
}

TEST_CASE("Dancer rejects a wrong history, label or mode with a clear message") {
  const Fcrbm model = random_model(FcrbmDims{2, 4, 4, 4, 4, 3, 1, 0}, 1);
  Dancer dancer(model);
  const float frames[6] = {};
  CHECK_THROWS_WITH_AS(dancer.seed_history(frames, 2), "dancer: history has 2 frames, the model's order is 3", Error);
  CHECK_THROWS_WITH_AS(dancer.step_label(0), "dancer: the model has a real-valued context, not labels", Error);
  const Fcrbm labelled = random_model(FcrbmDims{2, 4, 4, 4, 4, 3, 2, 2}, 1);
  Dancer label_dancer(labelled);
  CHECK_THROWS_WITH_AS(label_dancer.step_label(2), "dancer: label 2 is outside [0, 2)", Error);
}

TEST_CASE("a model trained on context-driven oscillators follows the context when generating") {
  const Fcrbm model = trained_oscillator_model(false, 60);
  const double fast = testing::mean_phase_step(generate(model, 0, 120, 1));
  const double slow = testing::mean_phase_step(generate(model, 1, 120, 1));
  MESSAGE("phase step per frame: context -1 -> " << fast << " (data " << testing::oscillator_speed(0)
          << "), context +1 -> " << slow << " (data " << testing::oscillator_speed(1) << ")");
  CHECK(std::abs(fast) == doctest::Approx(testing::oscillator_speed(0)).epsilon(0.15));
  CHECK(std::abs(slow) == doctest::Approx(testing::oscillator_speed(1)).epsilon(0.15));
}

TEST_CASE("label mode: changing the label changes the generated pattern") {
  const Fcrbm model = trained_oscillator_model(true, 60);
  const double fast = testing::mean_phase_step(generate(model, 0, 120, 1));
  const double slow = testing::mean_phase_step(generate(model, 1, 120, 1));
  MESSAGE("phase step per frame: label 0 -> " << fast << " (data " << testing::oscillator_speed(0) << "), label 1 -> "
          << slow << " (data " << testing::oscillator_speed(1) << ")");
  CHECK(std::abs(fast) == doctest::Approx(testing::oscillator_speed(0)).epsilon(0.15));
  CHECK(std::abs(slow) == doctest::Approx(testing::oscillator_speed(1)).epsilon(0.15));
}
