// Motion gain: its step response and its gain at 2 Hz against the closed forms of a one-pole
// mean, that off passes every frame bit for bit, that a gain set while running does not jump,
// and the refusals.
#include "dance/motion_gain.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <limits>

using namespace groovenet;

namespace {
Eigen::VectorXd constant(double value) { return Eigen::VectorXd::Constant(3, value); }
constexpr double kPi = 3.14159265358979323846;
}  // namespace

TEST_CASE("motion gain: the first frame is the mean, then a step overshoots by the gain and settles back") {
  const double fps = 25, seconds = 0.5, gain = 2.5;
  dance::MotionGainStage stage;
  stage.resize(3);
  stage.configure({float(gain), float(seconds)}, fps);
  CHECK(stage.apply(constant(0.0))[0] == 0.0);
  const double a = 1 - std::exp(-1 / (fps * seconds));
  for (int t = 1; t <= 40; ++t) {
    // mean_t = 1 - (1 - a)^t; shown = mean + gain (1 - mean) = gain - (gain - 1) mean_t.
    const double mean = 1 - std::pow(1 - a, t);
    CHECK(stage.apply(constant(1.0))[2] == doctest::Approx(gain - (gain - 1) * mean).epsilon(1e-12));
  }
}

TEST_CASE("motion gain: a 2 Hz motion is scaled as the closed form says, and the slow mean passes") {
  const double fps = 25, seconds = 2, gain = 2, f = 2, offset = 5;
  dance::MotionGainStage stage;
  stage.resize(3);
  stage.configure({float(gain), float(seconds)}, fps);
  // Shown = gain x - (gain - 1) mean, mean = H x with H(z) = a / (1 - (1 - a) z^-1).
  const double a = 1 - std::exp(-1 / (fps * seconds)), w = 2 * kPi * f / fps;
  const std::complex<double> z = std::polar(1.0, -w);
  const std::complex<double> h = a / (1.0 - (1 - a) * z);
  const double expected = std::abs(gain - (gain - 1) * h);
  double low = 1e9, high = -1e9;
  const int settle = int(20 * fps * seconds);
  for (int t = 0; t < settle + 100; ++t) {
    const double shown = stage.apply(constant(offset + std::sin(w * t)))[1];
    if (t >= settle) {
      low = std::min(low, shown);
      high = std::max(high, shown);
    }
  }
  MESSAGE("amplitude " << (high - low) / 2 << ", closed form " << expected);
  CHECK((high - low) / 2 == doctest::Approx(expected).epsilon(0.01));  // the sampled peaks miss by < 1%
  CHECK((high + low) / 2 == doctest::Approx(offset).epsilon(0.01));   // the posture it swings about is kept
  CHECK(expected > 1.9);
}

TEST_CASE("motion gain: off passes every frame bit for bit, and a gain set later does not jump") {
  dance::MotionGainStage stage;
  stage.resize(3);
  stage.configure({}, 25);
  for (int t = 0; t < 100; ++t) {
    const Eigen::VectorXd frame = constant(0.1 * t + 1.0 / 3.0);
    CHECK(&stage.apply(frame) == &frame);
  }
  // The mean followed the motion while off, so a constant shown next stays where it is.
  for (int t = 0; t < 2000; ++t) stage.apply(constant(3.0));  // 40 time constants
  stage.configure({2.0f, 2.0f}, 25);
  CHECK(stage.apply(constant(3.0))[0] == doctest::Approx(3.0).epsilon(1e-9));

  stage.reset();
  CHECK(stage.apply(constant(-7.0))[0] == -7.0);  // a reset stage starts from the frame itself
}

TEST_CASE("motion gain: settings outside the range are refused with what was given") {
  dance::MotionGainStage stage;
  stage.resize(3);
  CHECK_THROWS_WITH_AS(stage.configure({0.0f, 2.0f}, 25), doctest::Contains("motion gain must be in [0.25"), Error);
  CHECK_THROWS_WITH_AS(stage.configure({5.0f, 2.0f}, 25), doctest::Contains("got 5.0"), Error);
  CHECK_THROWS_AS(stage.configure({std::numeric_limits<float>::quiet_NaN(), 2.0f}, 25), Error);
  CHECK_THROWS_WITH_AS(stage.configure({2.0f, 0.0f}, 25), doctest::Contains("mean must last"), Error);
  CHECK_THROWS_WITH_AS(stage.configure({2.0f, 100.0f}, 25), doctest::Contains("got 100"), Error);
  CHECK_THROWS_AS(stage.configure({2.0f, 2.0f}, 0), Error);
  CHECK(stage.settings().gain == 1.0f);  // a refused setting changes nothing
}
