// The learning-rate decay: its factor per epoch, that a decayed epoch is an epoch at the scaled
// rates and cap, that the header keeps it, and that a checkpoint of another decay is refused.
#include "model/cd_trainer.hpp"
#include "model/checkpoint.hpp"
#include "model/learning_rate_decay.hpp"
#include "model/model_file.hpp"
#include "model/synthetic_oscillators.hpp"
#include "training_helpers.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

namespace {
using namespace groovenet;
using test::fast_training_options;
using test::same_params;
using test::small_dims;
}  // namespace

TEST_CASE("the decay keeps the full rate up to its epoch, then multiplies by gamma once per epoch") {
  const LearningRateDecay decay{2, 0.5f};
  CHECK(learning_rate_scale(decay, 1) == 1.0f);
  CHECK(learning_rate_scale(decay, 2) == 1.0f);
  CHECK(learning_rate_scale(decay, 3) == 0.5f);
  CHECK(learning_rate_scale(decay, 4) == 0.25f);
  CHECK(learning_rate_scale(decay, 12) == doctest::Approx(std::pow(0.5, 10)));
  CHECK(learning_rate_scale(LearningRateDecay{}, 100) == 1.0f);
  CHECK(learning_rate_scale(LearningRateDecay{0, 0.9f}, 1) == doctest::Approx(0.9));
}

TEST_CASE("a decay factor outside 0 < gamma <= 1, or a start before epoch 0, is refused") {
  CHECK_THROWS_WITH_AS(validate(LearningRateDecay{0, 0.0f}), doctest::Contains("must be in (0, 1]"), Error);
  CHECK_THROWS_WITH_AS(validate(LearningRateDecay{0, 1.5f}), doctest::Contains("must be in (0, 1]"), Error);
  CHECK_THROWS_AS(validate(LearningRateDecay{0, std::numeric_limits<float>::quiet_NaN()}), Error);
  CHECK_THROWS_WITH_AS(validate(LearningRateDecay{-1, 0.5f}), doctest::Contains("before epoch 0"), Error);
  const auto data = synthetic::oscillator_sequences(false, 2, 2, 20);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3);
  TrainingOptions o = fast_training_options();
  o.lr_decay.per_epoch = 2.0f;
  CHECK_THROWS_AS(CdTrainer(model, data, o), Error);
}

TEST_CASE("a decayed epoch is the same epoch run at the scaled learning rates and update cap") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  TrainingOptions decayed = fast_training_options();
  decayed.max_update_ratio = 0.01f;
  decayed.lr_decay = LearningRateDecay{0, 0.5f};  // epoch 1 already at half the rate
  TrainingOptions scaled = fast_training_options();
  scaled.lr_factors *= 0.5f;
  scaled.lr_b_factors *= 0.5f;
  scaled.lr_biases *= 0.5f;
  scaled.lr_a_factors *= 0.5f;
  scaled.lr_labels *= 0.5f;
  scaled.max_update_ratio = 0.01f * 0.5f;

  Fcrbm a = Fcrbm::initialised(small_dims(), 3, 0.1f), b = a, full = a;
  CdTrainer(a, data, decayed).run_epoch();
  CdTrainer(b, data, scaled).run_epoch();
  CHECK(same_params(a.params, b.params));

  TrainingOptions undecayed = decayed;
  undecayed.lr_decay = LearningRateDecay{};
  CdTrainer(full, data, undecayed).run_epoch();
  CHECK_FALSE(same_params(a.params, full.params));
}

TEST_CASE("the decay starts at its epoch: the epochs before it are those of a run without it") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  TrainingOptions late = fast_training_options();
  late.lr_decay = LearningRateDecay{1, 0.5f};
  Fcrbm a = Fcrbm::initialised(small_dims(), 3, 0.1f), b = a;
  CdTrainer with(a, data, late), without(b, data, fast_training_options());
  with.run_epoch();
  without.run_epoch();
  CHECK(same_params(a.params, b.params));
  with.run_epoch();
  without.run_epoch();
  CHECK_FALSE(same_params(a.params, b.params));
}

TEST_CASE("the header keeps the decay, reads its absence as none, and refuses a factor out of range") {
  TrainingOptions o = fast_training_options();
  o.lr_decay = LearningRateDecay{40, 0.95f};
  nlohmann::json j = training_options_to_json(o);
  const TrainingOptions back = training_options_from_json(j, "m.gnm");
  CHECK(back.lr_decay.from_epoch == 40);
  CHECK(back.lr_decay.per_epoch == 0.95f);

  j.erase("lr_decay");
  j.erase("lr_decay_from");
  CHECK_FALSE(training_options_from_json(j, "old.gnm").lr_decay.enabled());

  j["lr_decay"] = 0;
  CHECK_THROWS_WITH_AS(training_options_from_json(j, "bad.gnm"),
                       doctest::Contains("training.options.lr_decay"), Error);
}

TEST_CASE("a checkpoint of another decay is not resumed") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer first(model, data, fast_training_options());
  first.run_epoch();
  const ModelFile saved = make_checkpoint(model, first, ModelMetadata{});
  TrainingOptions decayed = fast_training_options();
  decayed.lr_decay = LearningRateDecay{30, 0.9f};
  Fcrbm other{model.dims, model.params};
  CdTrainer refused(other, data, decayed);
  CHECK_THROWS_WITH_AS(resume_from_checkpoint(saved, refused, "run.checkpoint"),
                       doctest::Contains("lr_decay 1 (this run: 0.9"), Error);
}

TEST_CASE("a decayed run resumed from its checkpoint ends with a straight run's weights") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  TrainingOptions o = fast_training_options();
  o.lr_decay = LearningRateDecay{1, 0.5f};
  Fcrbm straight = Fcrbm::initialised(small_dims(), 3, 0.1f), first = straight;
  CdTrainer whole(straight, data, o);
  for (int e = 0; e < 3; ++e) whole.run_epoch();

  CdTrainer part(first, data, o);
  part.run_epoch();
  const ModelFile saved = make_checkpoint(first, part, ModelMetadata{});
  Fcrbm resumed_model{first.dims, saved.model.params};
  CdTrainer resumed(resumed_model, data, o);
  resume_from_checkpoint(saved, resumed, "run.checkpoint");
  resumed.run_epoch();
  resumed.run_epoch();
  CHECK(resumed.epoch() == 3);
  CHECK(same_params(resumed_model.params, straight.params));
}
