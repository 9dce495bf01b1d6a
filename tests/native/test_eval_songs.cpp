// The song `groovenet eval` hears later for its second control (eval_songs.hpp): the same
// samples behind the given silence, described again on the model's settings, so that a whole
// hop of delay gives the unchanged descriptors one frame later, and half a hop other ones.
#include "eval_songs.hpp"

#include "util/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

using namespace groovenet;
using namespace groovenet::cli;

namespace {
constexpr double kRate = 22050;

// Noise bursts on a 0.5-s beat over a chord: music with onsets that the descriptors and the
// music's period both read.
std::vector<float> beat_song(double seconds) {
  std::vector<float> out(std::size_t(seconds * kRate));
  std::uint32_t state = 777;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double t = double(i) / kRate;
    state = state * 1664525u + 1013904223u;
    const double noise = double(state >> 8) / double(1u << 24) - 0.5;
    out[i] = float(0.2 * std::sin(2 * 3.14159265358979 * 220.0 * t) + noise * std::exp(-std::fmod(t, 0.5) / 0.04));
  }
  return out;
}

DescriptorConfig model_config() {
  DescriptorConfig config;
  config.fps = 25;  // the Tang models' rate: a hop of 882 samples at 22.05 kHz
  return config;
}

// The largest difference between frame t + shift of `later` and frame t of `song`, over frames
// past the first second (where the silence and the filter's start differ) and before the end.
double largest_difference(const Song& song, const Song& later, std::size_t shift) {
  const std::size_t k = DescriptorConfig::size();
  double worst = 0;
  for (std::size_t t = 25; t + 25 < song.frames; ++t)
    for (std::size_t i = 0; i < k; ++i)
      worst = std::max(worst, double(std::abs(later.descriptors[(t + shift) * k + i] - song.descriptors[t * k + i])));
  return worst;
}
}  // namespace

TEST_CASE("the song heard later is the same samples behind the silence, described again") {
  const Song song = make_song("beat", beat_song(8), kRate, model_config());
  const Song later = heard_later(song, 0.02, model_config());
  CHECK(later.name == "beat");
  CHECK(later.sample_rate == kRate);
  REQUIRE(later.audio.size() == song.audio.size() + 441);  // 20 ms at 22.05 kHz
  CHECK(std::all_of(later.audio.begin(), later.audio.begin() + 441, [](float x) { return x == 0.0f; }));
  CHECK(std::equal(song.audio.begin(), song.audio.end(), later.audio.begin() + 441));
  // The music is the same: its period is read from the same onsets.
  CHECK(song.music.period.period_s == doctest::Approx(0.5).epsilon(0.05));
  CHECK(later.music.period.period_s == doctest::Approx(song.music.period.period_s).epsilon(0.02));
  CHECK(later.frames >= song.frames);

  // A whole hop later, every frame is the unchanged one a frame later; half a hop later, the
  // windows straddle two of the unchanged ones and the descriptors differ.
  const Song hop_later = heard_later(song, 0.04, model_config());
  CHECK(largest_difference(song, hop_later, 1) < 1e-4);
  CHECK(largest_difference(song, later, 1) > 0.01);
  CHECK(largest_difference(song, later, 0) > 0.01);

  // No delay is the song itself.
  const Song same = heard_later(song, 0.0, model_config());
  CHECK(same.descriptors == song.descriptors);
}

TEST_CASE("a delay outside 0 to 10 seconds is refused by name") {
  const Song song = make_song("beat", beat_song(3), kRate, model_config());
  CHECK_THROWS_WITH_AS(heard_later(song, -0.02, model_config()), "beat: a delay of -0.02 s; it must be from 0 to 10 s", Error);
  CHECK_THROWS_WITH_AS(heard_later(song, 11, model_config()), "beat: a delay of 11 s; it must be from 0 to 10 s", Error);
  CHECK_THROWS_WITH_AS(heard_later(song, NAN, model_config()), "beat: a delay of nan s; it must be from 0 to 10 s", Error);
}

TEST_CASE("the bar line nearest a time: every beats-per-bar-th tracked beat from the first") {
  const std::vector<double> beats{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0};
  CHECK(bar_line_near(beats, 4, 3.4) == doctest::Approx(2.5));  // bars at 0.5 and 2.5 s
  CHECK(bar_line_near(beats, 3, 3.4) == doctest::Approx(3.5));  // bars at 0.5, 2.0 and 3.5 s
  CHECK(bar_line_near(beats, 4, 0.0) == doctest::Approx(0.5));
  CHECK_THROWS_WITH(bar_line_near({}, 4, 1.0), "bar line: the song has no tracked beats");
  CHECK_THROWS_WITH(bar_line_near(beats, 0, 1.0), "bar line: 0 beats per bar");
}

TEST_CASE("a medley joins the first song at its bar line to the second from its first beat") {
  const Song a = make_song("A", beat_song(12), kRate, model_config());
  const Song b = make_song("B", beat_song(12), kRate, model_config());
  REQUIRE(a.music.beats.beats_s.size() > 8);
  const Medley m = join_songs(a, 4, b, 3, 5.0, model_config());
  CHECK(m.join_s == doctest::Approx(bar_line_near(a.music.beats.beats_s, 4, 5.0)).epsilon(1e-4));
  CHECK(std::abs(m.join_s - 5.0) < 1.0);  // a 2-s bar
  const double start = bar_line_near(b.music.beats.beats_s, 3, 0.0);
  CHECK(m.song.audio.size() == std::size_t(std::round(m.join_s * kRate)) + std::size_t(std::round(5.0 * kRate)));
  CHECK(m.song.name == "A → B");
  // The second song's samples follow the join.
  const std::size_t join = std::size_t(std::round(m.join_s * kRate)), from = std::size_t(std::round(start * kRate));
  CHECK(m.song.audio[join + 100] == b.audio[from + 100]);
  CHECK(m.song.audio[join - 1] == a.audio[join - 1]);
}
