// `generate` and `eval` share their generation options (native/generation_options.hpp): a
// foot-contact or smoothing setting given alone keeps the model's other one, and a turn setting
// for a model without a clean-up is refused with a message that says what to add.
#include "generation_options.hpp"
#include "model_io.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <string>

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
