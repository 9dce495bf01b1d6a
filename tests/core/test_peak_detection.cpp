// Peak detection: the branch-free pass over strict local maxima gives exactly the peaks of
// Essentia's walk (which it replaces where the span has no plateau and no NaN), for noisy arrays,
// both orders, thresholds, position limits and peak caps; plateaus still take the walk.
#include "audio/peak_detection.hpp"
#include "model/rng.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

namespace {
using namespace groovenet;

std::vector<Peak> detect(PeakDetection::Settings s, const std::vector<float>& x, bool walk) {
  s.always_walk = walk;
  PeakDetection detector(s, x.size());
  const std::size_t n = detector.detect(x.data(), x.size());
  return std::vector<Peak>(detector.peaks(), detector.peaks() + n);
}

void check_same(const PeakDetection::Settings& s, const std::vector<float>& x) {
  const auto fast = detect(s, x, false);
  const auto walked = detect(s, x, true);
  REQUIRE(fast.size() == walked.size());
  for (std::size_t i = 0; i < fast.size(); ++i) {
    CHECK(fast[i].position == walked[i].position);  // bit for bit: the same arithmetic
    CHECK(fast[i].value == walked[i].value);
  }
}
}  // namespace

TEST_CASE("peak detection: hand-made peaks are found and interpolated (the parabola's vertex)") {
  // 0, 1, 0, 0.5, 3, 0.5, ...: peaks at 1 (value 1, symmetric) and at 4 (value 3, symmetric);
  // 7 with neighbours 1 and 2 has its vertex at 7 + 0.1 with value 4.025.
  const std::vector<float> x{0, 1, 0, 0.5f, 3, 0.5f, 1, 4, 2, 0.25f, 0};
  PeakDetection::Settings s;
  s.range = double(x.size() - 1);  // positions in samples
  s.max_position = 10;
  const auto peaks = detect(s, x, false);
  REQUIRE(peaks.size() == 3);
  CHECK(peaks[0].position == doctest::Approx(1.0));
  CHECK(peaks[0].value == doctest::Approx(1.0));
  CHECK(peaks[1].position == doctest::Approx(4.0));
  CHECK(peaks[2].position == doctest::Approx(7.1));
  CHECK(peaks[2].value == doctest::Approx(4.025));
  s.order = PeakDetection::Order::kByValue;
  s.max_peaks = 1;
  const auto best = detect(s, x, false);
  REQUIRE(best.size() == 1);
  CHECK(best[0].position == doctest::Approx(7.1));
}

TEST_CASE("peak detection: the branch-free pass equals Essentia's walk on noisy arrays") {
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t size = 4 + std::size_t(rng.uniform() * 500.0f);
    std::vector<float> x(size);
    for (float& v : x) v = rng.uniform() + (trial % 3 == 0 ? 0.0f : 0.5f * std::sin(0.05f * float(&v - x.data())));
    PeakDetection::Settings s;
    s.range = trial % 2 ? 1.0 : 22050.0;
    s.min_position = s.range * 0.3 * rng.uniform();
    s.max_position = s.range * (0.5 + 0.6 * rng.uniform());  // sometimes past the end
    s.threshold = trial % 4 == 0 ? -1e6 : 0.6 * rng.uniform();
    s.max_peaks = trial % 5 == 0 ? 1 : 100;
    s.order = trial % 2 ? PeakDetection::Order::kByValue : PeakDetection::Order::kByPosition;
    INFO("trial " << trial << ", size " << size);
    check_same(s, x);
    // Ending on a rise, and the last interval inside the limits.
    x.back() = 2.0f;
    s.max_position = s.range * (1.0 - 0.5 / double(size - 1));
    check_same(s, x);
  }
}

TEST_CASE("peak detection: plateaus take the walk (a peak at the plateau's middle)") {
  const std::vector<float> x{0, 1, 2, 2, 2, 1, 0, 3, 0, 0};
  PeakDetection::Settings s;
  s.range = double(x.size() - 1);
  s.max_position = 9;
  const auto peaks = detect(s, x, false);
  REQUIRE(peaks.size() == 2);
  CHECK(peaks[0].position == doctest::Approx(3.0));
  CHECK(peaks[0].value == 2.0f);
  CHECK(peaks[1].position == doctest::Approx(7.0));
  check_same(s, x);
}
