// `generate` and `eval` share their generation options (native/generation_options.hpp): a
// foot-contact or smoothing setting given alone keeps the model's other one, and a turn setting
// for a model without a clean-up is refused with a message that says what to add.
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
// The shipped model: its header has a 2.5 cm clean-up that does not hold turns, and output
// smoothing of two sections of 0.3.
ModelFile shipped() { return cli::load_model_file(std::string(GROOVENET_MODELS_DIR) + "/tang-beat-clock.gnm"); }
}  // namespace

TEST_CASE("generation options: each foot-contact setting alone keeps the model's other one") {
  const ModelFile file = shipped();
  cli::GenerationOptions options;
  const auto plain = cli::make_performer(file, "m.gnm", options);
  CHECK(plain->foot_cleanup().contact_height == doctest::Approx(0.025));
  CHECK(plain->foot_cleanup().turns == dance::TurnHold::none);

  options.foot_cleanup_turns = "two-feet";
  const auto turning = cli::make_performer(file, "m.gnm", options);
  CHECK(turning->foot_cleanup().contact_height == doctest::Approx(0.025));
  CHECK(turning->foot_cleanup().turns == dance::TurnHold::two_feet);

  options.foot_cleanup_turns.clear();
  options.foot_cleanup_m = 0.05;
  const auto higher = cli::make_performer(file, "m.gnm", options);
  CHECK(higher->foot_cleanup().contact_height == doctest::Approx(0.05));
  CHECK(higher->foot_cleanup().turns == dance::TurnHold::none);

  options.foot_cleanup_m = 0;  // off
  CHECK(cli::make_performer(file, "m.gnm", options)->foot_cleanup().contact_height == 0.0);
}

TEST_CASE("generation options: each smoothing setting alone keeps the model's other one") {
  const ModelFile file = shipped();
  cli::GenerationOptions options;
  const auto plain = cli::make_performer(file, "m.gnm", options);
  CHECK(plain->output_smoothing().amount == doctest::Approx(0.3));
  CHECK(plain->output_smoothing().order == 2);

  options.smoothing = 0.5f;
  const auto stronger = cli::make_performer(file, "m.gnm", options);
  CHECK(stronger->output_smoothing().amount == doctest::Approx(0.5));
  CHECK(stronger->output_smoothing().order == 2);

  options.smoothing = -1;
  options.smoothing_order = 1;
  const auto one = cli::make_performer(file, "m.gnm", options);
  CHECK(one->output_smoothing().amount == doctest::Approx(0.3));
  CHECK(one->output_smoothing().order == 1);

  CLI::App app;
  cli::GenerationOptions parsed;
  cli::add_generation_options(app, parsed);
  CHECK_THROWS_AS(app.parse(std::vector<std::string>{"5", "--smoothing-order"}), CLI::ValidationError);
}

TEST_CASE("generation options: turns for a model without a clean-up need a contact height") {
  ModelFile file = shipped();
  file.metadata.provenance.erase("foot_cleanup_height_m");
  file.metadata.provenance.erase("foot_cleanup_turns");
  cli::GenerationOptions options;
  options.foot_cleanup_turns = "always";
  CHECK_THROWS_WITH_AS(cli::make_performer(file, "m.gnm", options),
                       "--foot-cleanup-turns: the model has no foot-contact clean-up; give --foot-cleanup too", Error);
  options.foot_cleanup_m = 0.03;
  const auto performer = cli::make_performer(file, "m.gnm", options);
  CHECK(performer->foot_cleanup().contact_height == doctest::Approx(0.03));
  CHECK(performer->foot_cleanup().turns == dance::TurnHold::always);
}

TEST_CASE("generation options: the command line names the turn settings and refuses others") {
  CLI::App app;
  cli::GenerationOptions options;
  cli::add_generation_options(app, options);
  app.parse(std::vector<std::string>{"two-feet", "--foot-cleanup-turns"});  // CLI11 takes the arguments reversed
  CHECK(options.foot_cleanup_turns == "two-feet");
  cli::GenerationOptions bad;
  CLI::App strict;
  cli::add_generation_options(strict, bad);
  CHECK_THROWS_AS(strict.parse(std::vector<std::string>{"both", "--foot-cleanup-turns"}), CLI::ValidationError);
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
  CHECK_FALSE(plain->motion_gain().enabled());
  options.motion_gain = 2.0f;
  options.motion_gain_seconds = 1.5f;
  const auto amplified = cli::make_performer(file, "m.gnm", options);
  CHECK(amplified->motion_gain().gain == 2.0f);
  CHECK(amplified->motion_gain().mean_seconds == 1.5f);
  const double before = mean_joint_step(*plain), after = mean_joint_step(*amplified);
  MESSAGE("mean joint step: gain 1 " << before << " m, gain 2 " << after << " m");
  CHECK(before > 0);
  CHECK(after > 1.5 * before);
  CHECK(after < 2.5 * before);
}
