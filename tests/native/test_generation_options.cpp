// `generate`, `eval`, `eval-patterns` and `fit-motion-gain` share their generation options
// (native/generation_options.hpp): each playback setting given overrides that field of the
// model's playback section and keeps the others.
#include "generation_options.hpp"
#include "model_io.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace groovenet;

namespace {
// The shipped default model: its playback section has a 2.5 cm foot-contact clean-up, output
// smoothing of two sections of 0.4 and per-dimension motion gains of 1 overall.
ModelFile shipped() { return cli::load_model_file(std::string(GROOVENET_MODELS_DIR) + "/tang-beat-timbre.gnm"); }
}  // namespace

TEST_CASE("generation options: the foot-contact height overrides the model's") {
  const ModelFile file = shipped();
  cli::GenerationOptions options;
  CHECK(cli::make_performer(file, "m.gnm", options)->playback().foot_contact_height_m == doctest::Approx(0.025));
  options.foot_cleanup_m = 0.05;
  CHECK(cli::make_performer(file, "m.gnm", options)->playback().foot_contact_height_m == doctest::Approx(0.05));
  options.foot_cleanup_m = 0;  // off
  CHECK(cli::make_performer(file, "m.gnm", options)->playback().foot_contact_height_m == 0.0);
}

TEST_CASE("generation options: each smoothing setting alone keeps the model's other one") {
  const ModelFile file = shipped();
  cli::GenerationOptions options;
  const auto plain = cli::make_performer(file, "m.gnm", options);
  CHECK(plain->playback().output_smoothing.amount == doctest::Approx(0.4));
  CHECK(plain->playback().output_smoothing.order == 2);

  options.output_smoothing = 0.5f;
  const auto stronger = cli::make_performer(file, "m.gnm", options);
  CHECK(stronger->playback().output_smoothing.amount == doctest::Approx(0.5));
  CHECK(stronger->playback().output_smoothing.order == 2);

  options.output_smoothing = -1;
  options.output_smoothing_order = 1;
  const auto one = cli::make_performer(file, "m.gnm", options);
  CHECK(one->playback().output_smoothing.amount == doctest::Approx(0.4));
  CHECK(one->playback().output_smoothing.order == 1);

  CLI::App app;
  cli::GenerationOptions parsed;
  cli::add_generation_options(app, parsed);
  CHECK_THROWS_AS(app.parse(std::vector<std::string>{"5", "--output-smoothing-order"}), CLI::ValidationError);
  app.parse(std::vector<std::string>{"2", "--output-smoothing-order", "0.3", "--output-smoothing"});  // CLI11 takes the arguments reversed
  CHECK(parsed.output_smoothing == 0.3f);
  CHECK(parsed.output_smoothing_order == 2);
}

TEST_CASE("generation options: the fitted gains can be left out, and a model without a playback section is refused") {
  ModelFile file = shipped();
  cli::GenerationOptions options;
  CHECK(cli::make_performer(file, "m.gnm", options)->playback().motion_gain.per_dimension.size() == 48);
  options.no_fitted_gains = true;
  CHECK(cli::make_performer(file, "m.gnm", options)->playback().motion_gain.per_dimension.empty());
  file.metadata.playback = nullptr;
  CHECK_THROWS_WITH_AS(cli::make_performer(file, "m.gnm", options), doctest::Contains("m.gnm: no playback section"), Error);
}

namespace {
// Mean joint speed (m per frame) over frames 100..399 of the shipped model dancing to a made-up
// song: every descriptor pulsing at 2 Hz, a different phase each, so that the beat clock locks.
double mean_joint_step(dance::Performer& performer) {
  const std::size_t dimension = performer.descriptor_dimension();
  std::vector<float> descriptors(dimension);
  std::vector<float> previous;
  double total = 0;
  long steps = 0;
  for (int t = 0; t < 400; ++t) {
    for (std::size_t k = 0; k < dimension; ++k)
      descriptors[k] = float(std::max(0.0, std::sin(2 * 3.14159265358979 * 2.0 * t / 25.0 + 0.1 * double(k))));
    const float* positions = performer.step(descriptors.data());
    std::vector<float> now(positions, positions + 3 * performer.joint_count());
    if (t >= 100 && !previous.empty()) {
      for (std::size_t j = 0; j + 2 < now.size(); j += 3)
        total += std::hypot(now[j] - previous[j], now[j + 1] - previous[j + 1], now[j + 2] - previous[j + 2]);
      steps += long(now.size() / 3);
    }
    previous = now;
  }
  return total / double(steps);
}
}  // namespace

TEST_CASE("generation options: the motion gain reaches the Performer, and a gain of 2 makes the dance move more") {
  const ModelFile file = shipped();
  cli::GenerationOptions options;
  const auto plain = cli::make_performer(file, "m.gnm", options);
  CHECK(plain->playback().motion_gain.gain == 1.0f);
  options.no_fitted_gains = true;  // one gain for every dimension: the dance scales with it
  const auto unfitted = cli::make_performer(file, "m.gnm", options);
  options.motion_gain = 2.0f;
  options.motion_gain_seconds = 1.5f;
  const auto amplified = cli::make_performer(file, "m.gnm", options);
  CHECK(amplified->playback().motion_gain.gain == 2.0f);
  CHECK(amplified->playback().motion_gain.mean_seconds == 1.5f);
  const double before = mean_joint_step(*unfitted), after = mean_joint_step(*amplified);
  MESSAGE("mean joint step: gain 1 " << before << " m, gain 2 " << after << " m");
  CHECK(before > 0);
  CHECK(after > 1.5 * before);
  CHECK(after < 2.5 * before);
}
