#include "time_stretch.hpp"

#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <algorithm>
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

TEST_CASE("a tempo change keeps the song's length in proportion and its level, with either engine") {
  using groovenet::cli::StretchEngine;
  const std::vector<float> song = dense_mix(6.0);
  for (const StretchEngine engine : {StretchEngine::finer, StretchEngine::faster})
    for (double factor : {1.1, 0.9, 1.01}) {
      CAPTURE(groovenet::cli::stretch_engine_name(engine));
      CAPTURE(factor);
      const std::vector<float> changed = groovenet::cli::change_tempo(song, kRate, factor, engine);
      CHECK(double(changed.size()) == doctest::Approx(double(song.size()) / factor).epsilon(0.01));
      CHECK(rms(changed) == doctest::Approx(rms(song)).epsilon(1e-4));
    }
  CHECK(groovenet::cli::change_tempo({}, kRate, 1.1).empty());
  CHECK_THROWS_WITH(groovenet::cli::change_tempo(song, kRate, 5.0), "tempo change: factor 5.000000 is outside (0.25, 4)");
}

TEST_CASE("the two engines are different stretchers, named by the words the options take") {
  using groovenet::cli::StretchEngine;
  CHECK(groovenet::cli::stretch_engine_named("finer", "eval --stretch-engine") == StretchEngine::finer);
  CHECK(groovenet::cli::stretch_engine_named("faster", "eval --stretch-engine") == StretchEngine::faster);
  CHECK(std::string(groovenet::cli::stretch_engine_name(StretchEngine::finer)) == "finer");
  CHECK(std::string(groovenet::cli::stretch_engine_name(StretchEngine::faster)) == "faster");
  CHECK_THROWS_WITH(groovenet::cli::stretch_engine_named("R3", "eval --stretch-engine"),
                    "eval --stretch-engine: unknown stretch engine 'R3' (finer or faster)");
  // The same song through each: not the same samples (the default is not silently the old engine).
  const std::vector<float> song = dense_mix(3.0);
  const std::vector<float> finer = groovenet::cli::change_tempo(song, kRate, 1.1);
  const std::vector<float> faster = groovenet::cli::change_tempo(song, kRate, 1.1, StretchEngine::faster);
  const std::size_t n = std::min(finer.size(), faster.size());
  double difference = 0;
  for (std::size_t i = 0; i < n; ++i) difference += std::abs(double(finer[i]) - double(faster[i]));
  CHECK(difference / double(n) > 0.01 * rms(song));
}
