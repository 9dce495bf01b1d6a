// Motion gain: its step response and its gain at 2 Hz against the closed forms of a one-pole
// mean, that off passes every frame bit for bit, that a gain set while running does not jump,
// and the refusals.
#include "dance/motion_gain.hpp"
#include "dance/motion_gain_fit.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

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

TEST_CASE("motion gain fit: each dimension gets the real deviation over the generated one, clamped, the mean's settling left out") {
  const double fps = 25, seconds = 1;
  dance::DeviationStatistics real(3, fps, seconds), generated(3, fps, seconds);
  // Dimension 0: real swings 3 times as far as generated; 1: 0.1 times (clamped to the minimum);
  // 2: only the real one moves (the largest gain). Each take starts far from 0, so frames counted
  // before the mean settles would show.
  for (int take = 0; take < 2; ++take) {
    real.restart();
    generated.restart();
    for (int t = 0; t < 500; ++t) {
      const double wave = std::sin(2 * kPi * 2.0 * t / fps);
      Eigen::VectorXd r(3), g(3);
      r << 100 + 3 * wave, 100 + 0.1 * wave, 50 + wave;
      g << -40 + wave, -40 + wave, 7;
      real.add(r);
      generated.add(g);
    }
  }
  CHECK(real.frames() == 2 * (500 - 25));
  const std::vector<float> gains = dance::fit_motion_gains(real, generated, 3.5f);
  REQUIRE(gains.size() == 3);
  CHECK(gains[0] == doctest::Approx(3.0).epsilon(0.01));
  CHECK(gains[1] == dance::MotionGain::kMinGain);
  CHECK(gains[2] == 3.5f);
  CHECK(dance::fit_motion_gains(real, generated, 2.0f)[0] == 2.0f);

  CHECK_THROWS_WITH_AS(dance::fit_motion_gains(real, generated, 5.0f), doctest::Contains("largest gain must be in [1, 4"), Error);
  dance::DeviationStatistics empty(3, fps, seconds), other(4, fps, seconds);
  CHECK_THROWS_WITH_AS(dance::fit_motion_gains(real, empty, 3.0f), doctest::Contains("no frame was counted"), Error);
  CHECK_THROWS_WITH_AS(other.add(Eigen::VectorXd::Zero(3)), doctest::Contains("a frame of 3 values, expected 4"), Error);
}

TEST_CASE("motion gain: per-dimension gains scale each dimension, and must be one per dimension") {
  dance::MotionGainStage stage;
  stage.resize(2);
  dance::MotionGain settings;
  settings.gain = 2.0f;
  settings.mean_seconds = 1.0f;
  settings.per_dimension = {1.0f, 1.5f};
  stage.configure(settings, 25);
  Eigen::VectorXd frame(2);
  frame << 0, 0;
  stage.apply(frame);
  frame << 1, 1;
  const double a = 1 - std::exp(-1 / 25.0), mean = a;
  const Eigen::VectorXd shown = stage.apply(frame);
  CHECK(shown[0] == doctest::Approx(mean + 2.0 * (1 - mean)));
  CHECK(shown[1] == doctest::Approx(mean + 3.0 * (1 - mean)));

  settings.per_dimension = {1.0f, 1.0f, 1.0f};
  CHECK_THROWS_WITH_AS(stage.configure(settings, 25), doctest::Contains("3 per-dimension motion gains for 2 dimensions"), Error);
  settings.per_dimension = {1.0f, 9.0f};
  CHECK_THROWS_WITH_AS(stage.configure(settings, 25), doctest::Contains("dimension 1 must be in"), Error);
}

TEST_CASE("motion gain: per-pattern gains take the first pattern at once, then glide to the next over half a second") {
  const double fps = 25;
  dance::MotionGainStage stage;
  stage.resize(2);
  dance::MotionGain settings;
  settings.mean_seconds = 2.0f;
  settings.per_pattern = {{1.0f, 2.0f}, {3.0f, 0.5f}};
  stage.configure(settings, fps);
  // A still frame, then a step to 1 held: the mean after k frames of 1 is 1 - (1 - a)^k, and
  // each dimension shows mean + gain (1 - mean).
  const double a = 1 - std::exp(-1 / (fps * 2.0)), step = 1 - std::exp(-1 / (fps * dance::MotionGain::kPatternGlideSeconds));
  const auto mean_after = [&](int k) { return 1 - std::pow(1 - a, k); };
  const Eigen::VectorXd still = Eigen::VectorXd::Zero(2), one = Eigen::VectorXd::Ones(2);
  stage.select_pattern(1);  // the first selection after configure: at once
  stage.apply(still);
  Eigen::VectorXd shown = stage.apply(one);
  CHECK(shown[0] == doctest::Approx(mean_after(1) + 3.0 * (1 - mean_after(1))).epsilon(1e-12));
  CHECK(shown[1] == doctest::Approx(mean_after(1) + 0.5 * (1 - mean_after(1))).epsilon(1e-12));

  // Pattern 0 from now: each frame the gains move a glide step towards (1, 2), so the body does
  // not jump by the whole change (2 times the deviation on dimension 0).
  stage.select_pattern(0);
  for (int n = 1; n <= 75; ++n) {
    shown = stage.apply(one);
    const double decay = std::pow(1 - step, n), m = mean_after(1 + n);
    CHECK(shown[0] == doctest::Approx(m + (1.0 + (3.0 - 1.0) * decay) * (1 - m)).epsilon(1e-9));
    CHECK(shown[1] == doctest::Approx(m + (2.0 + (0.5 - 2.0) * decay) * (1 - m)).epsilon(1e-9));
  }
  CHECK(std::pow(1 - step, 75) < 0.005);  // after 3 s, within 0.5% of the change

  // After a reset the next selection is at once again.
  stage.reset();
  stage.select_pattern(1);
  stage.apply(still);
  shown = stage.apply(one);
  CHECK(shown[0] == doctest::Approx(mean_after(1) + 3.0 * (1 - mean_after(1))).epsilon(1e-12));
  CHECK_THROWS_WITH_AS(stage.select_pattern(2), doctest::Contains("pattern 2 has no motion gains (2 patterns have)"), Error);
}

TEST_CASE("motion gain: per-pattern gains are refused with the wrong count, out of range, or beside per-dimension gains") {
  dance::MotionGainStage stage;
  stage.resize(2);
  dance::MotionGain settings;
  settings.per_pattern = {{1.0f, 2.0f}, {1.0f}};
  CHECK_THROWS_WITH_AS(stage.configure(settings, 25), doctest::Contains("pattern 1 has 1 motion gains for 2 dimensions"), Error);
  settings.per_pattern = {{1.0f, 2.0f}, {1.0f, 0.1f}};
  CHECK_THROWS_WITH_AS(stage.configure(settings, 25), doctest::Contains("the motion gain of pattern 1, dimension 1 must be in"), Error);
  settings.per_pattern = {{1.0f, 2.0f}};
  settings.per_dimension = {1.0f, 2.0f};
  CHECK_THROWS_WITH_AS(stage.configure(settings, 25), doctest::Contains("per dimension and per pattern at once"), Error);
}
