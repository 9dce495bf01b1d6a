#include "dance/output_smoother.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace groovenet;

namespace {
Eigen::VectorXd constant(double value) { return Eigen::VectorXd::Constant(2, value); }
}  // namespace

TEST_CASE("output smoother: the first frame passes as it is, then a step rises as the cascade's closed form says") {
  const float s = 0.4f;
  for (int order = 1; order <= 2; ++order) {
    CAPTURE(order);
    dance::OutputSmoother smoother;
    smoother.resize(2);
    smoother.configure({s, order});
    CHECK(smoother.filter(constant(0.0))[0] == 0.0);
    for (int t = 1; t <= 6; ++t) {
      const double y = smoother.filter(constant(1.0))[1];
      // One section: 1 - s^t. Two: 1 - s^t (1 + t (1 - s)).
      const double st = std::pow(double(s), t);
      const double expected = order == 1 ? 1 - st : 1 - st * (1 + t * (1 - double(s)));
      CHECK(y == doctest::Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("output smoother: a ramp is delayed by order * s / (1 - s) frames, and a constant passes unchanged") {
  for (int order = 1; order <= dance::OutputSmoothing::kMaxOrder; ++order) {
    CAPTURE(order);
    dance::OutputSmoother smoother;
    smoother.resize(2);
    smoother.configure({0.3f, order});
    double y = 0;
    for (int t = 0; t < 400; ++t) y = smoother.filter(constant(double(t)))[0];
    CHECK(399 - y == doctest::Approx(order * 0.3 / 0.7).epsilon(1e-6));
    smoother.reset();
    for (int t = 0; t < 5; ++t) CHECK(smoother.filter(constant(2.5))[0] == doctest::Approx(2.5).epsilon(1e-15));
  }
}

TEST_CASE("output smoother: off passes every frame, and a section added while running does not jump") {
  dance::OutputSmoother smoother;
  smoother.resize(2);
  for (int t = 0; t < 4; ++t) CHECK(smoother.filter(constant(t * t))[0] == t * t);  // default: off
  smoother.configure({0.5f, 1});
  const double before = smoother.filter(constant(10.0))[0];  // 9 + 0.5 (10 - 9)
  CHECK(before == doctest::Approx(9.5));
  smoother.configure({0.5f, 3});
  // The new sections start at the last output, so a held input of 9.5 stays at 9.5.
  CHECK(smoother.filter(constant(9.5))[0] == doctest::Approx(9.5));
}

TEST_CASE("output smoother: settings outside the range are refused with what was given") {
  dance::OutputSmoother smoother;
  smoother.resize(1);
  CHECK_THROWS_WITH_AS(smoother.configure({1.0f, 1}), doctest::Contains("[0, 1), got 1.0"), Error);
  CHECK_THROWS_WITH_AS(smoother.configure({-0.1f, 1}), doctest::Contains("[0, 1)"), Error);
  CHECK_THROWS_WITH_AS(smoother.configure({0.2f, 0}), doctest::Contains("order must be 1 to 4, got 0"), Error);
  CHECK_THROWS_WITH_AS(smoother.configure({0.2f, 5}), doctest::Contains("got 5"), Error);
  CHECK(smoother.settings().amount == 0.0f);
  CHECK(smoother.settings().order == 1);
}
