// Parameter averaging over CD's updates: the mean is the arithmetic mean of the parameters after
// each averaged update, it starts at the epoch asked for, a checkpoint carries it so that a
// resumed run ends with the same mean, and a file with a malformed average is refused by name.
#include "model/cd_trainer.hpp"
#include "model/checkpoint.hpp"
#include "model/model_file.hpp"
#include "model/parameter_average.hpp"
#include "model/synthetic_oscillators.hpp"
#include "training_helpers.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

namespace {
using namespace groovenet;
using test::fast_training_options;
using test::same_params;
using test::small_dims;

FcrbmParams filled(float value) {
  FcrbmParams p = FcrbmParams::zeros(small_dims());
  p.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup, bool) { m.setConstant(value); });
  return p;
}

// A trained model's metadata as train writes it, enough for the file to encode.
ModelMetadata metadata_for(const FcrbmDims& dims) {
  ModelMetadata m;
  m.fps = 25;
  for (int k = 0; k < dims.context; ++k) m.descriptor_layout.push_back("d" + std::to_string(k));
  return m;
}
}  // namespace

TEST_CASE("the parameter average is the arithmetic mean of what was added") {
  ParameterAverage average;
  CHECK(average.empty());
  average.add(filled(1.0f));
  average.add(filled(2.0f));
  average.add(filled(6.0f));
  CHECK(average.updates == 3);
  average.mean.for_each([&](const char* name, const FcrbmParams::Matrix& m, TensorGroup, bool) {
    INFO(name);
    CHECK(m.minCoeff() == doctest::Approx(3.0f));
    CHECK(m.maxCoeff() == doctest::Approx(3.0f));
  });
}

TEST_CASE("training averages the updates from the epoch asked for, and a checkpoint resumes the same mean") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  TrainingOptions options = fast_training_options();
  options.average_from_epoch = 3;

  Fcrbm straight = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer full(straight, data, options);
  full.run_epoch();
  full.run_epoch();
  CHECK(full.average().empty());  // epochs 1 and 2 are not averaged
  CHECK(same_params(full.finished_params(), straight.params));
  full.run_epoch();
  const long per_epoch = full.average().updates;
  CHECK(per_epoch > 1);  // one per batch of the third epoch
  full.run_epoch();
  CHECK(full.average().updates == 2 * per_epoch);
  // The mean is not the last iterate.
  CHECK_FALSE(same_params(full.finished_params(), straight.params));

  // Killed after epoch 3, the checkpoint written and read back in a new process.
  Fcrbm first = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer before_kill(first, data, options);
  for (int e = 0; e < 3; ++e) before_kill.run_epoch();
  ModelMetadata metadata = metadata_for(first.dims);
  const std::vector<std::uint8_t> bytes = encode_model_file(make_checkpoint(first, before_kill, metadata));
  const ModelFile saved = decode_model_file(bytes.data(), bytes.size(), "run.gnm.checkpoint");
  REQUIRE(saved.training);
  CHECK(saved.training->average.updates == per_epoch);
  CHECK(same_params(saved.training->average.mean, before_kill.average().mean));

  Fcrbm resumed{saved.model.dims, saved.model.params};
  CdTrainer after(resumed, data, options);
  resume_from_checkpoint(saved, after, "run.gnm.checkpoint");
  after.run_epoch();
  CHECK(after.average().updates == 2 * per_epoch);
  CHECK(same_params(resumed.params, straight.params));
  CHECK(same_params(after.finished_params(), full.finished_params()));
}

TEST_CASE("the mean of a run without averaging is its last iterate, and its checkpoint holds no average") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer trainer(model, data, fast_training_options());
  trainer.run_epoch();
  CHECK(trainer.average().empty());
  CHECK(same_params(trainer.finished_params(), model.params));
  const std::vector<std::uint8_t> bytes = encode_model_file(make_checkpoint(model, trainer, metadata_for(model.dims)));
  const std::string text(bytes.begin(), bytes.end());
  CHECK(text.find("average.Wh") == std::string::npos);
  CHECK(text.find("averaged_updates") == std::string::npos);
}

TEST_CASE("a checkpoint whose count of averaged updates is not a positive integer is refused by name") {
  const auto data = synthetic::oscillator_sequences(false, 2, 4, 40);
  TrainingOptions options = fast_training_options();
  options.average_from_epoch = 1;
  Fcrbm model = Fcrbm::initialised(small_dims(), 3, 0.1f);
  CdTrainer trainer(model, data, options);
  trainer.run_epoch();
  std::vector<std::uint8_t> bytes = encode_model_file(make_checkpoint(model, trainer, metadata_for(model.dims)));
  // Overwrite the count's digits in place with a zero padded by spaces (the header keeps its length).
  std::string text(bytes.begin(), bytes.end());
  const std::string key = "\"averaged_updates\":";
  const std::size_t at = text.find(key);
  REQUIRE(at != std::string::npos);
  std::size_t digits = at + key.size();
  while (text[digits] >= '0' && text[digits] <= '9') bytes[digits++] = ' ';
  bytes[at + key.size()] = '0';
  CHECK_THROWS_WITH_AS(decode_model_file(bytes.data(), bytes.size(), "bad.gnm.checkpoint"),
                       "bad.gnm.checkpoint: header field 'training.averaged_updates' must be a positive integer, got 0", Error);
}
