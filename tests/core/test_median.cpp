// The two medians of core/util/median.hpp: the mean of the middle pair, and the upper middle value
// that the skeleton fit, the stability reference, the evaluation and the bench report.
#include "util/median.hpp"

#include <doctest/doctest.h>

#include <cmath>

using groovenet::median;
using groovenet::upper_median;

TEST_CASE("median averages the middle pair of an even count and takes the middle of an odd one") {
  CHECK(median({3.0, 1.0, 2.0}) == 2.0);
  CHECK(median({4.0, 1.0, 3.0, 2.0}) == 2.5);
  CHECK(std::isnan(median({})));
}

TEST_CASE("upper_median takes the value at half the count in sorted order") {
  CHECK(upper_median({3.0, 1.0, 2.0}) == 2.0);
  CHECK(upper_median({4.0, 1.0, 3.0, 2.0}) == 3.0);  // the upper of 2 and 3
  CHECK(upper_median({5.0}) == 5.0);
  CHECK(upper_median({2.0, 2.0, 1.0, 9.0, 9.0, 9.0}) == 9.0);
  CHECK(std::isnan(upper_median({})));
  CHECK(upper_median({}, 0.0) == 0.0);
}
