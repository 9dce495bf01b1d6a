#include "metrics/beat_tracker.hpp"
#include "metrics/dance_evaluation.hpp"
#include "test_signals.hpp"
#include "metrics/onset_envelope.hpp"
#include "metrics/periodicity.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace groovenet::metrics;


TEST_CASE("the onset envelope peaks at each click and its period is the clicks' period") {
  const double sr = 22050, period = 0.5, first = 0.25;
  const auto audio = groovenet::testing::click_train(sr, 12.0, period, first);
  const auto onset = onset_envelope(audio.data(), audio.size(), sr);
  REQUIRE(onset.size() == 1200);  // 100 frames per second
  for (double click = first + 1.0; click < 11.0; click += period) {
    const auto k = std::size_t(std::lround(click * 100));
    const auto peak = std::max_element(onset.begin() + std::ptrdiff_t(k) - 10, onset.begin() + std::ptrdiff_t(k) + 10) - onset.begin();
    CHECK(std::abs(double(peak) - double(k)) <= 2.0);  // within 20 ms (the window is 93 ms)
  }
  const Periodicity p = dominant_period(onset, 100, 0.25, 2.0);
  CHECK(p.period_s == doctest::Approx(period).epsilon(0.02));
  const BeatTrack track = track_beats(onset, 100);
  CHECK(track.bpm == doctest::Approx(120).epsilon(0.03));
}

TEST_CASE("the onset envelope of silence is zero and a NaN sample does not spread") {
  std::vector<float> silence(44100, 0.0f);
  for (double v : onset_envelope(silence.data(), silence.size(), 44100)) CHECK(v == 0.0);
  silence[1000] = std::nanf("");
  for (double v : onset_envelope(silence.data(), silence.size(), 44100)) CHECK(std::isfinite(v));
  CHECK(onset_envelope(nullptr, 0, 44100).empty());
}

TEST_CASE("a clip that swings with the music's beat matches its tempo, and one at another tempo does not") {
  const double sr = 22050, fps = 25, seconds = 20;
  const auto audio = groovenet::testing::click_train(sr, seconds, 0.5, 0.1);
  const MusicAnalysis music = analyse_music(audio.data(), audio.size(), sr);
  CHECK(music.period.period_s == doctest::Approx(0.5).epsilon(0.02));
  // Two joints: a root bobbing once per swing period, and a foot that stays on the floor.
  auto clip = [&](double period) {
    std::vector<float> xyz;
    for (std::size_t t = 0; t < std::size_t(seconds * fps); ++t) {
      const double phase = 2 * 3.14159265358979 * double(t) / fps / period;
      xyz.insert(xyz.end(), {float(0.2 * std::sin(phase)), float(1.0 + 0.05 * std::cos(phase)), 0.0f});
      xyz.insert(xyz.end(), {0.0f, 0.0f, 0.0f});
    }
    return xyz;
  };
  StabilityReference reference;
  reference.median_energy = 0.1;
  reference.min_relative[0] = reference.min_relative[1] = reference.min_relative[2] = -2;
  reference.max_relative[0] = reference.max_relative[1] = reference.max_relative[2] = 2;
  // The sideways swing's speed dips twice a cycle, so the envelope's period is half the swing's.
  const auto with_beat = clip(1.0), off_beat = clip(1.37);
  const ClipMetrics on = measure_clip({with_beat.data(), with_beat.size() / 6, 2, fps}, music, {1}, reference);
  const ClipMetrics off = measure_clip({off_beat.data(), off_beat.size() / 6, 2, fps}, music, {1}, reference);
  CHECK(on.motion_period.period_s == doctest::Approx(0.5).epsilon(0.03));
  CHECK(on.tempo_match);
  CHECK_FALSE(off.tempo_match);
  CHECK(on.beat_align > 0.0);
  CHECK(on.foot_skating == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(on.stability.stable());
  const Eigen::MatrixXd windows = windowed_kinetic_features({with_beat.data(), with_beat.size() / 6, 2, fps}, 5.0);
  CHECK(windows.rows() == 4);
  CHECK(windows.cols() == 6);
}
