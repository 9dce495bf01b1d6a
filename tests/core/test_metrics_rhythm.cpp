#include "metrics/beat_alignment.hpp"
#include "metrics/beat_tracker.hpp"
#include "metrics/periodicity.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace groovenet::metrics;

namespace {
constexpr double kPi = 3.14159265358979323846;

// One joint swinging along x: x = 0.3 sin(2 pi f t + 0.3). Its speed is lowest at the turning
// points, twice per period, so the motion beats fall every 1 / (2 f) seconds. (The phase keeps
// the turning points off the frame grid, where two envelope samples would tie.)
std::vector<float> swinging_joint(double f, double fps, std::size_t frames) {
  std::vector<float> xyz(3 * frames, 0.0f);
  for (std::size_t t = 0; t < frames; ++t) xyz[3 * t] = float(0.3 * std::sin(2 * kPi * f * double(t) / fps + 0.3));
  return xyz;
}
}  // namespace

TEST_CASE("local minima follow scipy's argrelextrema(np.less, order, mode='clip')") {
  const std::vector<double> v = {3, 1, 2, 5, 4, 0, 4, 4, 4, 1};
  CHECK(local_minima(v, 1) == std::vector<std::size_t>{1, 5});
  CHECK(local_minima(v, 3) == std::vector<std::size_t>{1, 5});
  CHECK(local_minima(v, 4) == std::vector<std::size_t>{5});  // index 1 now sees the 0 at index 5
  // A plateau is not a strict minimum; the last index is compared with itself when clipped.
  CHECK(local_minima({2, 1, 1, 2}, 1).empty());
}

TEST_CASE("motion beats of a swinging joint fall at its turning points") {
  const double fps = 60, f = 1.0;  // turning points every 0.5 s
  const auto xyz = swinging_joint(f, fps, 600);
  const JointPositions positions{xyz.data(), 600, 1, fps};
  const auto beats = motion_beats(positions);
  REQUIRE(beats.size() >= 18);
  for (std::size_t i = 1; i < beats.size(); ++i) CHECK(std::abs(beats[i] - beats[i - 1] - 0.5) <= 1.0 / fps);
  // The first turning point is at (pi/2 - 0.3) / (2 pi) = 0.2023 s; envelope sample t spans
  // frames t..t+1, so the beat lands within a frame and a half of it.
  CHECK(std::abs(beats[0] - 0.2023) <= 1.5 / fps);
}

TEST_CASE("beat align score: 1 on the beat, exp(-1/2) one sigma away, 0 without beats") {
  const std::vector<double> music = {0.5, 1.0, 1.5, 2.0};
  CHECK(beat_align_score({0.5, 1.5}, music) == doctest::Approx(1.0));
  CHECK(beat_align_score({0.55, 1.45}, music) == doctest::Approx(std::exp(-0.5)));
  CHECK(beat_align_score({0.75}, music) == doctest::Approx(std::exp(-0.25 * 0.25 / (2 * 0.05 * 0.05))));
  CHECK(beat_align_score({}, music) == 0.0);
  CHECK(beat_align_score({1.0}, {}) == 0.0);
}

TEST_CASE("dominant period of a periodic envelope, and matching up to a factor of two") {
  const double fps = 25;
  std::vector<double> signal(1000);
  for (std::size_t t = 0; t < signal.size(); ++t) signal[t] = std::sin(2 * kPi * double(t) / (0.62 * fps));
  const Periodicity p = dominant_period(signal, fps, 0.25, 2.5);
  CHECK(p.period_s == doctest::Approx(0.62).epsilon(0.01));
  CHECK(p.strength > 0.95);
  // Its multiples are peaks too, each a little lower (the biased estimate divides every lag by n):
  // the runner-up is the next, at twice the period.
  CHECK(p.runner_up_period_s == doctest::Approx(1.24).epsilon(0.01));
  CHECK(p.runner_up_strength < p.strength);
  CHECK(p.runner_up_strength > 0.9);
  // A range that holds one peak only has no runner-up.
  const Periodicity alone = dominant_period(signal, fps, 0.25, 0.9);
  CHECK(alone.period_s == doctest::Approx(0.62).epsilon(0.01));
  CHECK(alone.runner_up_period_s == 0.0);
  CHECK(alone.runner_up_strength == 0.0);
  CHECK(period_matches(1.24, 0.62));
  CHECK(period_matches(0.31, 0.62));
  CHECK(period_matches(0.64, 0.62));      // 3.2% off
  CHECK_FALSE(period_matches(0.66, 0.62));  // 6.5% off
  CHECK_FALSE(period_matches(0.93, 0.62));  // 1.5x is not a match
  CHECK(dominant_period(std::vector<double>(1000, 1.0), fps, 0.25, 2.5).period_s == 0.0);
}

TEST_CASE("beat tracker finds 120 BPM pulses in a noisy onset envelope") {
  const double fps = 60;
  std::vector<double> onset(60 * 20, 0.0);
  std::uint32_t state = 12345;
  for (double& x : onset) {
    state = state * 1664525u + 1013904223u;
    x = 0.2 * double(state >> 8) / double(1 << 24);
  }
  for (std::size_t t = 15; t < onset.size(); t += 30) onset[t] += 1.0;  // a beat every 0.5 s from 0.25 s
  const BeatTrack track = track_beats(onset, fps);
  CHECK(track.bpm == doctest::Approx(120).epsilon(0.02));
  REQUIRE(track.beats_s.size() >= 36);
  for (double beat : track.beats_s) {
    const double phase = std::fmod(beat - 0.25 + 0.25, 0.5) - 0.25;  // distance to the nearest pulse
    CHECK(std::abs(phase) < 1.5 / fps);
  }
}

TEST_CASE("tempo ratio: the same weakly periodic signal played 10% faster reads 1.1, itself 1.0") {
  // 120 s at 25 fps of smoothed pseudo-random motion energy with a faint 0.9 s pulse: its
  // dominant peak is weak, but the whole autocorrelation scales with the tempo.
  const double fps = 25;
  std::uint32_t state = 12345;
  auto noise = [&] {
    state = state * 1664525u + 1013904223u;
    return double(state >> 8) / double(1u << 24) - 0.5;
  };
  std::vector<double> base(3600), smooth = {0.0};
  for (std::size_t t = 0; t < base.size(); ++t) {
    smooth[0] += 0.3 * (noise() - smooth[0]);
    base[t] = smooth[0] + 0.05 * std::sin(2 * 3.14159265358979 * double(t) / (0.9 * fps));
  }
  auto played = [&](double factor) {  // the signal `factor` times as fast: x(factor * t)
    std::vector<double> out(std::size_t(double(base.size() - 1) / factor));
    for (std::size_t t = 0; t < out.size(); ++t) {
      const double at = double(t) * factor;
      const auto i = std::size_t(at);
      out[t] = base[i] + (at - double(i)) * (base[std::min(i + 1, base.size() - 1)] - base[i]);
    }
    return out;
  };
  const TempoRatio same = tempo_ratio(base, base, fps, 0.25, 3.0);
  CHECK(same.ratio == doctest::Approx(1.0).epsilon(0.002));
  CHECK(same.correlation == doctest::Approx(1.0).epsilon(1e-6));
  CHECK(tempo_ratio(base, played(1.1), fps, 0.25, 3.0).ratio == doctest::Approx(1.1).epsilon(0.01));
  CHECK(tempo_ratio(base, played(0.9), fps, 0.25, 3.0).ratio == doctest::Approx(0.9).epsilon(0.01));
  CHECK(tempo_ratio(base, std::vector<double>(10, 1.0), fps, 0.25, 3.0).ratio == 0.0);  // too short
  CHECK_THROWS(tempo_ratio(base, base, fps, 0.25, 3.0, 1.2, 1.1));
}
