// The descriptor change between a song and the same song played otherwise: zero when nothing
// changed, near zero when the changed song is the same signals played faster and read at the same
// musical time, the exact share of the spread for a known difference, and refusals with reasons.
#include "metrics/descriptor_stability.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

namespace {
constexpr double kPi = 3.14159265358979323846;

// Two descriptors: a slow sine of amplitude 2 around 5, and a constant 3, both moved by `offset`;
// `frames` frames of the song played `factor` times as fast, at 25 frames per second.
std::vector<float> frames_of(std::size_t frames, double factor, double offset = 0) {
  std::vector<float> out;
  for (std::size_t t = 0; t < frames; ++t) {
    const double seconds = double(t) / 25.0 * factor;
    out.push_back(float(5 + 2 * std::sin(2 * kPi * 0.4 * seconds) + offset));
    out.push_back(float(3 + offset));
  }
  return out;
}
}  // namespace

TEST_CASE("descriptor change: zero for the same frames, near zero for the same song played faster") {
  const auto original = frames_of(1000, 1.0);
  const auto same = groovenet::metrics::descriptor_change(original, original, 2, 1.0);
  CHECK(same[0] == 0.0);
  CHECK(same[1] == 0.0);
  // Played 1.25 times as fast, the song lasts 800 frames; read at t / 1.25 it is the same music.
  const auto faster = groovenet::metrics::descriptor_change(original, frames_of(800, 1.25), 2, 1.25, 5);
  CHECK(faster[0] < 0.01);
  CHECK(faster[1] == 0.0);
  // Read without the time scaling, the same frames differ by most of their spread.
  CHECK(groovenet::metrics::descriptor_change(original, frames_of(800, 1.25), 2, 1.0)[0] > 0.5);
}

TEST_CASE("descriptor change: a known difference gives its share of the spread") {
  // An offset of 0.5 on a sine of amplitude 2 (standard deviation 2 / sqrt 2) over whole cycles.
  const auto change = groovenet::metrics::descriptor_change(frames_of(1000, 1.0), frames_of(1000, 1.0, 0.5), 2, 1.0);
  CHECK(change[0] == doctest::Approx(0.5 / std::sqrt(2.0)).epsilon(1e-3));
  // The constant descriptor moved too (by the same offset): no spread to measure it against.
  CHECK(change[1] == std::numeric_limits<double>::infinity());
}

TEST_CASE("descriptor change: bad input is refused with the reason") {
  using groovenet::Error;
  using groovenet::metrics::descriptor_change;
  const auto ten = frames_of(10, 1.0);
  CHECK_THROWS_WITH_AS(descriptor_change(ten, ten, 0, 1.0), "descriptor change: a dimension of 0", Error);
  CHECK_THROWS_WITH_AS(descriptor_change(ten, ten, 3, 1.0), "descriptor change: 20 and 20 values are not whole frames of 3", Error);
  CHECK_THROWS_WITH_AS(descriptor_change(ten, ten, 2, 20.0), "descriptor change: a tempo factor outside [1/16, 16]", Error);
  CHECK_THROWS_WITH_AS(descriptor_change(ten, ten, 2, 1.0, 5), "descriptor change: fewer than 2 frames to compare", Error);
}
