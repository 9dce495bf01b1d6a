#include "time_stretch.hpp"

#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace {
constexpr double kRate = 22050;

// Dense music stands in: many partials plus noise bursts on a beat, where a phase vocoder loses
// level (Rubber Band takes 13-24% off the RMS of the evaluation's songs at +-10%).
std::vector<float> dense_mix(double seconds) {
  std::vector<float> out(std::size_t(seconds * kRate));
  std::uint32_t state = 12345;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double t = double(i) / kRate;
    double x = 0;
    for (int k = 1; k <= 24; ++k) x += std::sin(2 * 3.14159265358979 * (110.0 * k * (1 + 0.013 * k)) * t + k) / (8 + k);
    state = state * 1664525u + 1013904223u;
    const double noise = double(state >> 8) / double(1u << 24) - 0.5;
    const double beat = std::fmod(t, 0.5);
    x += noise * std::exp(-beat / 0.05);
    out[i] = float(x);
  }
  return out;
}

double rms(const std::vector<float>& v) {
  double sum = 0;
  for (float x : v) sum += double(x) * double(x);
  return std::sqrt(sum / double(v.size()));
}
}  // namespace

TEST_CASE("a tempo change keeps the song's length in proportion and its level") {
  const std::vector<float> song = dense_mix(6.0);
  for (double factor : {1.1, 0.9, 1.01}) {
    CAPTURE(factor);
    const std::vector<float> changed = groovenet::cli::change_tempo(song, kRate, factor);
    CHECK(double(changed.size()) == doctest::Approx(double(song.size()) / factor).epsilon(0.01));
    CHECK(rms(changed) == doctest::Approx(rms(song)).epsilon(1e-4));
  }
  CHECK(groovenet::cli::change_tempo({}, kRate, 1.1).empty());
  CHECK_THROWS_WITH(groovenet::cli::change_tempo(song, kRate, 5.0), "tempo change: factor 5.000000 is outside (0.25, 4)");
}
