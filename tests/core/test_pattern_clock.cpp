// The pattern clock: phase bins and the free-running phase that picks a pattern model's label.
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
