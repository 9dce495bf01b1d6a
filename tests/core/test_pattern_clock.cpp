// The pattern clock: phase bins, the free-running phase that picks a pattern model's label, and
// the header entry that carries it.
#include "dance/pattern_clock.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace groovenet;

TEST_CASE("pattern clock: a phase falls in its bin, wrapped into one beat") {
  CHECK(dance::phase_bin(0.0, 8) == 0);
  CHECK(dance::phase_bin(0.5, 4) == 2);
  CHECK(dance::phase_bin(0.999, 8) == 7);
  CHECK(dance::phase_bin(1.0, 8) == 0);
  CHECK(dance::phase_bin(-0.1, 8) == 7);
  CHECK(dance::phase_bin(2.35, 10) == 3);
  CHECK(dance::phase_bin(0.7, 1) == 0);
}

TEST_CASE("pattern clock: the phase runs one period per period and gives pattern times bins plus bin") {
  // 8 frames a beat (1 s at 8 fps) and 4 bins: two frames per bin.
  dance::PatternPhase phase({4, 1.0}, 8.0);
  std::vector<int> labels;
  for (int t = 0; t < 16; ++t) labels.push_back(phase.step(t < 8 ? 1 : 2));
  CHECK(labels == std::vector<int>{4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11});
  phase.step(0);
  phase.reset();
  CHECK(phase.step(0) == 0);
  CHECK(phase.step(0) == 0);
  CHECK(phase.step(0) == 1);
  CHECK_THROWS_AS(dance::PatternPhase({4, 1.0}, 0.0), Error);
}

TEST_CASE("pattern clock: stored in the model's provenance and read back, bad entries refused") {
  ModelFile file;
  file.model.dims.labels = 12;
  CHECK_FALSE(dance::pattern_clock_for(file, "m.gnm").has_value());
  dance::store_pattern_clock({4, 0.5}, file);
  const auto clock = dance::pattern_clock_for(file, "m.gnm");
  REQUIRE(clock.has_value());
  CHECK(clock->bins == 4);
  CHECK(clock->period_s == 0.5);

  file.model.dims.labels = 10;
  CHECK_THROWS_WITH_AS(dance::pattern_clock_for(file, "m.gnm"),
                       "m.gnm: provenance.pattern_clock: the model's 10 labels are not patterns times 4 phase bins", Error);
  file.model.dims.labels = 12;
  dance::store_pattern_clock({0, 0.5}, file);
  CHECK_THROWS_WITH_AS(dance::pattern_clock_for(file, "m.gnm"), "m.gnm: provenance.pattern_clock.bins must be in [1, 64]", Error);
  dance::store_pattern_clock({4, -1}, file);
  CHECK_THROWS_WITH_AS(dance::pattern_clock_for(file, "m.gnm"), "m.gnm: provenance.pattern_clock.period_s must be in (0, 60) seconds", Error);
  file.metadata.provenance["pattern_clock"] = {{"bins", "4"}, {"period_s", 0.5}};
  CHECK_THROWS_WITH_AS(dance::pattern_clock_for(file, "m.gnm"),
                       "m.gnm: provenance.pattern_clock must hold an integer 'bins' and a number 'period_s'", Error);
}
