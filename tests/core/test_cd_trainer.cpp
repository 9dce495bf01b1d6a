// CD-k training: it lowers the reconstruction error, it is deterministic for a seed whatever the
// thread count, and it resumes from (parameters, increments, epoch) with nothing lost.
#include "model/cd_trainer.hpp"
#include "model/checkpoint.hpp"
#include "model/synthetic_oscillators.hpp"
#include "training_helpers.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <thread>
#include <vector>

namespace {
using namespace groovenet;
using test::fast_training_options;
using test::same_params;
using test::small_dims;
}  // namespace

TEST_CASE("CD-1 lowers the reconstruction error and the one-step error on oscillators") {
  const auto data = synthetic::oscillator_sequences(false, 2, 6, 50);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
  const double before = evaluate(model, data, 5).one_step_mse;
  CdTrainer trainer(model, data, fast_training_options());
  const double first = trainer.run_epoch().reconstruction_mse;
  double last = first;
  for (int e = 0; e < 39; ++e) last = trainer.run_epoch().reconstruction_mse;
  MESSAGE("reconstruction mse epoch 1: " << first << ", epoch 40: " << last);
  CHECK(trainer.epoch() == 40);
  CHECK(last < 0.5 * first);
  const double after = evaluate(model, data, 5).one_step_mse;
  MESSAGE("one-step mse before: " << before << ", after: " << after);
  CHECK(after < 0.5 * before);
}

TEST_CASE("CD training is deterministic for a seed, the same with 1 or 2 threads, and differs for another seed") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  auto train = [&](int threads, std::uint64_t seed) {
    Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
    TrainingOptions o = fast_training_options();
    o.threads = threads;
    o.seed = seed;
    CdTrainer trainer(model, data, o);
    for (int e = 0; e < 3; ++e) trainer.run_epoch();
    return model;
  };
  const Fcrbm one = train(1, 11);
  CHECK(same_params(one.params, train(1, 11).params));
  CHECK_FALSE(same_params(one.params, train(1, 12).params));
  if (std::thread::hardware_concurrency() >= 2) {
    CHECK(same_params(one.params, train(2, 11).params));
  } else {
    MESSAGE("one hardware thread here: the 2-thread run is not checked");
  }
}

TEST_CASE("CD training resumed from its increments and epoch count equals an uninterrupted run") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  Fcrbm straight = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer full(straight, data, fast_training_options());
  for (int e = 0; e < 4; ++e) full.run_epoch();

  Fcrbm first_half = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer before_kill(first_half, data, fast_training_options());
  before_kill.run_epoch();
  before_kill.run_epoch();
  // A new process: a fresh model and trainer from the saved state.
  Fcrbm resumed{first_half.dims, first_half.params};
  CdTrainer after(resumed, data, fast_training_options());
  after.restore(before_kill.epoch(), before_kill.increments());
  after.run_epoch();
  after.run_epoch();
  CHECK(after.epoch() == 4);
  CHECK(same_params(resumed.params, straight.params));
}

TEST_CASE("validation: the free-energy gap is zero on the training data itself and positive on unseen dynamics") {
  const auto data = synthetic::oscillator_sequences(false, 2, 6, 50);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer trainer(model, data, fast_training_options());
  for (int e = 0; e < 20; ++e) trainer.run_epoch();
  const ValidationReport same = validate(model, data, data);
  CHECK(same.free_energy_gap == doctest::Approx(0.0).scale(1.0).epsilon(1e-9));
  // Unseen dynamics: a third, faster oscillator speed the model never saw.
  auto unseen = synthetic::oscillator_sequences(false, 1, 2, 50);
  for (Eigen::Index t = 0; t < unseen[0].motion.cols(); ++t) {
    unseen[0].motion(0, t) = float(1.4 * std::sin(1.9 * double(t)));
    unseen[0].motion(1, t) = float(1.4 * std::cos(1.9 * double(t)));
  }
  const ValidationReport other = validate(model, data, unseen);
  MESSAGE("free-energy gap on unseen dynamics: " << other.free_energy_gap << ", one-step mse " << other.one_step_mse);
  CHECK(other.free_energy_gap > 1.0);
  CHECK(other.one_step_mse > 10 * same.one_step_mse);
}

TEST_CASE("training rejects data that does not fit the model, naming the sequence") {
  auto data = synthetic::oscillator_sequences(false, 2, 2, 20);
  data[1].context.resize(3, data[1].context.cols());
  Fcrbm model = Fcrbm::initialised(small_dims(), 3);
  CHECK_THROWS_WITH_AS(CdTrainer(model, data, fast_training_options()),
                       "training sequence 1: context is 3 x 40, expected 2 x 40", Error);
}

TEST_CASE("a checkpoint resumes only the run that wrote it: other options are refused, each named with both values") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer first(model, data, fast_training_options());
  first.run_epoch();
  const ModelFile saved = make_checkpoint(model, first, ModelMetadata{});

  // More epochs and another thread count continue the same run.
  TrainingOptions longer = fast_training_options();
  longer.epochs += 10;
  longer.threads = 1;
  Fcrbm again{model.dims, model.params};
  CdTrainer resumed(again, data, longer);
  resume_from_checkpoint(saved, resumed, "run.gnm.checkpoint");
  CHECK(resumed.epoch() == 1);

  TrainingOptions changed = fast_training_options();
  changed.seed = 12;
  changed.lr_factors = 0.01f;
  changed.self_feeding.self_fed = 5;
  Fcrbm other{model.dims, model.params};
  CdTrainer refused(other, data, changed);
  try {
    resume_from_checkpoint(saved, refused, "run.gnm.checkpoint");
    FAIL("a checkpoint of other options was resumed");
  } catch (const Error& e) {
    const std::string message = e.what();
    CHECK(message.find("run.gnm.checkpoint: the checkpoint was trained with other options") == 0);
    CHECK(message.find("lr_factors 0.05 (this run: 0.01)") != std::string::npos);
    CHECK(message.find("seed \"11\" (this run: \"12\")") != std::string::npos);
    CHECK(message.find("self_fed 0 (this run: 5)") != std::string::npos);
    CHECK(message.find("epochs") == std::string::npos);
  }
  CHECK(refused.epoch() == 0);  // nothing was restored

  ModelFile finished = saved;
  finished.training.reset();
  CHECK_THROWS_WITH_AS(resume_from_checkpoint(finished, refused, "done.gnm"), doctest::Contains("done.gnm: holds no training state"), Error);
}
