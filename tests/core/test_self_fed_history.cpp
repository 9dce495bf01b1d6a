// Auto-conditioning: the history source keeps the real frames in the true-fed spans and holds the
// model's own generation in the self-fed spans; it is deterministic for a seed; and the trainer
// that uses it stays deterministic whatever the thread count, and resumes exactly.
#include "dance/performer.hpp"
#include "model/cd_trainer.hpp"
#include "model/self_fed_history.hpp"
#include "model/synthetic_oscillators.hpp"
#include "training_helpers.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <thread>
#include <vector>

namespace {
using namespace groovenet;
using test::same_params;
using test::small_dims;

// Every weight zero: the generated pose is the visible bias a, whatever the past and the noise.
Fcrbm bias_only_model(int labels = 0) {
  Fcrbm model{small_dims(labels), FcrbmParams::zeros(small_dims(labels))};
  model.params.a << 0.25f, -0.5f;
  return model;
}

bool is_bias(const Eigen::MatrixXf& history, Eigen::Index t) {
  return history(0, t) == 0.25f && history(1, t) == -0.5f;
}

TrainingOptions fast_options() {
  TrainingOptions o = test::fast_training_options();
  o.self_feeding.self_fed = 4;
  o.self_feeding.true_fed = 3;
  o.self_feeding.gibbs_iterations = 5;
  return o;
}
}  // namespace

TEST_CASE("self-feeding off gives the real motion as the history") {
  const auto data = synthetic::oscillator_sequences(false, 1, 2, 30);
  SelfFeeding off;
  CHECK(self_fed_history(bias_only_model(), data[0], off, 7) == data[0].motion);
}

TEST_CASE("the history alternates spans of 2 real frames and 3 generated ones, and the first order frames are real") {
  const auto data = synthetic::oscillator_sequences(false, 1, 2, 50);
  SelfFeeding feeding;
  feeding.self_fed = 3;
  feeding.true_fed = 2;
  const Eigen::MatrixXf history = self_fed_history(bias_only_model(), data[0], feeding, 7);
  const Eigen::Index frames = history.cols(), order = 3;
  for (Eigen::Index t = 0; t < order; ++t) CHECK(history.col(t) == data[0].motion.col(t));
  // Each frame is either the real one or the zero-weight model's pose, and the runs have the
  // lengths of the spans (the first and last may be cut short).
  std::vector<std::pair<bool, int>> runs;  // (generated, length)
  int generated = 0;
  for (Eigen::Index t = order; t < frames; ++t) {
    const bool mine = is_bias(history, t);
    if (!mine) CHECK(history.col(t) == data[0].motion.col(t));
    generated += mine;
    if (runs.empty() || runs.back().first != mine) runs.push_back({mine, 0});
    ++runs.back().second;
  }
  REQUIRE(runs.size() > 4);
  for (std::size_t i = 1; i + 1 < runs.size(); ++i) CHECK(runs[i].second == (runs[i].first ? 3 : 2));
  CHECK(runs.front().second <= (runs.front().first ? 3 : 2));
  CHECK(generated >= (frames - order) * 3 / 5 - 3);
  CHECK(generated <= (frames - order) * 3 / 5 + 3);
}

TEST_CASE("label-mode self-feeding generates from the sequence's labels") {
  const auto data = synthetic::oscillator_sequences(true, 1, 2, 40);
  SelfFeeding feeding;
  feeding.self_fed = 5;
  const Eigen::MatrixXf history = self_fed_history(bias_only_model(2), data[0], feeding, 3);
  int generated = 0;
  for (Eigen::Index t = 3; t < history.cols(); ++t) generated += is_bias(history, t);
  CHECK(generated >= 35);  // about half of the 77 frames after the first 3
  CHECK(generated <= 42);
}

TEST_CASE("with a pose limit, generated poses are clipped before they join the history") {
  const auto data = synthetic::oscillator_sequences(false, 1, 2, 30);
  Fcrbm wild = bias_only_model();
  wild.params.a << 100.0f, -100.0f;
  SelfFeeding feeding;
  feeding.self_fed = 3;
  CHECK(feeding.pose_limit == 0.0f);  // off by default
  CHECK(self_fed_history(wild, data[0], feeding, 7).cwiseAbs().maxCoeff() == 100.0f);
  feeding.pose_limit = dance::kPerformerLimit;
  const Eigen::MatrixXf history = self_fed_history(wild, data[0], feeding, 7);
  int clipped = 0;
  for (Eigen::Index t = 3; t < history.cols(); ++t) clipped += history(0, t) == 5.0f && history(1, t) == -5.0f;
  CHECK(clipped >= 20);  // 3 of every 8 of the 57 frames
  CHECK(history.cwiseAbs().maxCoeff() <= 5.0f);
  feeding.pose_limit = -1.0f;
  CHECK_THROWS_WITH_AS(self_fed_history(wild, data[0], feeding, 7), "training: the self-fed pose limit must be >= 0", Error);
}

TEST_CASE("the self-fed history is the same for a seed and differs for another") {
  const auto data = synthetic::oscillator_sequences(false, 1, 2, 40);
  const Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.3f);
  SelfFeeding feeding;
  feeding.self_fed = 4;
  const Eigen::MatrixXf one = self_fed_history(model, data[0], feeding, 5);
  CHECK(one == self_fed_history(model, data[0], feeding, 5));
  CHECK(one != self_fed_history(model, data[0], feeding, 6));
  CHECK(one != data[0].motion);
}

TEST_CASE("self-feeding refuses spans it cannot alternate") {
  const auto data = synthetic::oscillator_sequences(false, 1, 2, 20);
  SelfFeeding feeding;
  feeding.self_fed = 4;
  feeding.true_fed = 0;
  CHECK_THROWS_WITH_AS(self_fed_history(bias_only_model(), data[0], feeding, 1),
                       "training: self-feeding needs at least one real frame between the generated spans (true_fed >= 1)", Error);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3);
  TrainingOptions o = fast_options();
  o.self_feeding.self_fed = -1;
  CHECK_THROWS_AS(CdTrainer(model, data, o), Error);
}

TEST_CASE("self-fed training is the same with 1 or 2 threads and resumes exactly") {
  const auto data = synthetic::oscillator_sequences(false, 3, 4, 40);
  auto train = [&](int threads, int epochs) {
    Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
    TrainingOptions o = fast_options();
    o.threads = threads;
    CdTrainer trainer(model, data, o);
    for (int e = 0; e < epochs; ++e) trainer.run_epoch();
    return std::pair<Fcrbm, FcrbmParams>(model, trainer.increments());
  };
  const Fcrbm straight = train(1, 4).first;
  if (std::thread::hardware_concurrency() >= 2) {
    CHECK(same_params(straight.params, train(2, 4).first.params));
  } else {
    MESSAGE("one hardware thread here: the 2-thread run is not checked");
  }
  const auto [half, increments] = train(1, 2);
  Fcrbm resumed = half;
  CdTrainer after(resumed, data, fast_options());
  after.restore(2, increments);
  after.run_epoch();
  after.run_epoch();
  CHECK(same_params(resumed.params, straight.params));
  // And it is not the same training as without self-feeding.
  Fcrbm plain = Fcrbm::initialised(small_dims(), 3, 0.1f);
  TrainingOptions o = fast_options();
  o.self_feeding.self_fed = 0;
  CdTrainer plain_trainer(plain, data, o);
  for (int e = 0; e < 4; ++e) plain_trainer.run_epoch();
  CHECK_FALSE(same_params(plain.params, straight.params));
}
