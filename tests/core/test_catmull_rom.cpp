#include "util/catmull_rom.hpp"

#include <doctest/doctest.h>

#include <initializer_list>

using groovenet::catmull_rom;

TEST_CASE("the Catmull-Rom cubic passes through its samples with a slope continuous across them") {
  // Samples of x^2 at -1, 0, 1, 2: the cubic reproduces a parabola exactly between 0 and 1.
  for (double w : {0.0, 0.25, 0.5, 0.8, 1.0}) CHECK(catmull_rom(1, 0, 1, 4, w) == doctest::Approx(w * w));
  // The slope at a sample is half the difference of its neighbours whichever side computes it, so
  // the speed of motion drawn through frames has no kink at a frame.
  const double h = 1e-6, samples[] = {0.3, -1.2, 0.7, 2.0, -0.4};
  const double slope_leaving = (catmull_rom(samples[0], samples[1], samples[2], samples[3], 1.0) -
                                catmull_rom(samples[0], samples[1], samples[2], samples[3], 1.0 - h)) / h;
  const double slope_entering = (catmull_rom(samples[1], samples[2], samples[3], samples[4], h) -
                                 catmull_rom(samples[1], samples[2], samples[3], samples[4], 0.0)) / h;
  CHECK(slope_leaving == doctest::Approx(0.5 * (samples[3] - samples[1])).epsilon(1e-4));
  CHECK(slope_entering == doctest::Approx(slope_leaving).epsilon(1e-4));
}
