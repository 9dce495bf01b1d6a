#include "audio/descriptor_config.hpp"
#include "dance/beat_clock.hpp"

#include "allocation_counter.hpp"
#include "click_descriptors.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using groovenet::DescriptorConfig;
using groovenet::dance::BeatClock;
namespace layout = groovenet::descriptor_index;

using groovenet::testing::click_descriptors;

namespace {
constexpr double kFps = 25.0;
}  // namespace

TEST_CASE("the beat clock finds a click track's period and is at phase 0 on its beats") {
  const std::size_t dimension = DescriptorConfig::size();
  for (double period_s : {0.48, 0.6, 0.8}) {
    CAPTURE(period_s);
    const double period_frames = period_s * kFps;
    const std::vector<float> descriptors = click_descriptors(750, period_frames, 3.0);
    BeatClock clock(kFps, dimension);
    float out[BeatClock::kOutputs];
    std::vector<double> phase_errors;
    for (std::size_t t = 0; t < 750; ++t) {
      clock.step(descriptors.data() + t * dimension, out);
      if (t < 400) continue;  // locked by now
      // The phase a perfect clock would show at frame t.
      const double beats = (double(t) - 3.0) / period_frames;
      const double expected = beats - std::floor(beats);
      double error = double(clock.phase()) - expected;
      error -= std::floor(error + 0.5);
      phase_errors.push_back(std::abs(error));
    }
    CHECK(out[1] == doctest::Approx(period_s).epsilon(0.03));
    double worst = 0;
    for (double e : phase_errors) worst = std::max(worst, e);
    // Beats are rounded to whole frames, so the click itself wanders by up to half a frame.
    CHECK(worst < 0.5 / period_frames + 0.06);
    CHECK(out[2] * out[2] + out[3] * out[3] == doctest::Approx(1.0f));
  }
}

TEST_CASE("the beat clock follows a tempo change") {
  const std::size_t dimension = DescriptorConfig::size();
  std::vector<float> slow = click_descriptors(500, 15.0, 0.0), fast = click_descriptors(500, 12.0, 0.0);
  BeatClock clock(kFps, dimension);
  float out[BeatClock::kOutputs];
  for (std::size_t t = 0; t < 500; ++t) clock.step(slow.data() + t * dimension, out);
  CHECK(clock.period_seconds() == doctest::Approx(0.6).epsilon(0.03));
  for (std::size_t t = 0; t < 500; ++t) clock.step(fast.data() + t * dimension, out);
  CHECK(clock.period_seconds() == doctest::Approx(0.48).epsilon(0.03));
  clock.reset();
  CHECK(clock.period_seconds() == doctest::Approx(0.5));
  CHECK(clock.phase() == 0.0);
}

TEST_CASE("with an octave floor the beat clock keeps one octave: a beat and its double give one period") {
  CHECK(groovenet::dance::fold_into_octave(0.3, 0.4) == doctest::Approx(0.6));
  CHECK(groovenet::dance::fold_into_octave(2.4, 0.4) == doctest::Approx(0.6));
  CHECK(groovenet::dance::fold_into_octave(0.4, 0.4) == doctest::Approx(0.4));
  CHECK(groovenet::dance::fold_into_octave(0.8, 0.4) == doctest::Approx(0.4));
  CHECK(groovenet::dance::fold_into_octave(0.7, 0.0) == 0.7);  // off
  const std::size_t dimension = DescriptorConfig::size();
  groovenet::dance::BeatClockSettings folded;
  folded.octave_floor_seconds = 0.55;  // [0.55, 1.1) s
  for (double period_s : {0.32, 0.64}) {
    CAPTURE(period_s);
    const std::vector<float> descriptors = click_descriptors(500, period_s * kFps, 0.0);
    BeatClock plain(kFps, dimension), octave(kFps, dimension, folded);
    float out[BeatClock::kOutputs];
    for (std::size_t t = 0; t < 500; ++t) {
      plain.step(descriptors.data() + t * dimension, out);
      octave.step(descriptors.data() + t * dimension, out);
    }
    CHECK(plain.period_seconds() == doctest::Approx(period_s).epsilon(0.03));
    CHECK(octave.period_seconds() == doctest::Approx(0.64).epsilon(0.03));
    CHECK(out[BeatClock::kPeriodOutput] == doctest::Approx(octave.period_seconds()));
  }
  folded.octave_floor_seconds = 0.1;
  CHECK_THROWS_WITH(BeatClock(kFps, dimension, folded), "beat clock: the octave floor must be 0 or in [0.25, 1.5] s, got 0.1");
}

TEST_CASE("the beat clock is causal, survives non-finite bands and allocates nothing per frame") {
  const std::size_t dimension = DescriptorConfig::size();
  std::vector<float> descriptors = click_descriptors(300, 14.0, 2.0);
  const std::vector<float> whole = groovenet::dance::with_beat_clock(descriptors, dimension, kFps);
  REQUIRE(whole.size() == 300 * (dimension + BeatClock::kOutputs));
  // The first 200 frames' clock values do not depend on what comes after them.
  std::vector<float> changed = descriptors;
  for (std::size_t t = 200; t < 300; ++t) changed[t * dimension + layout::kBark] = 50.0f;
  const std::vector<float> other = groovenet::dance::with_beat_clock(changed, dimension, kFps);
  for (std::size_t i = 0; i < 200 * (dimension + BeatClock::kOutputs); ++i) REQUIRE(whole[i] == other[i]);

  BeatClock clock(kFps, dimension);
  descriptors[100 * dimension + layout::kBark] = std::nanf("");
  descriptors[101 * dimension + layout::kBark + 1] = INFINITY;
  float out[BeatClock::kOutputs];
  const std::size_t before = groovenet::testing::allocation_count();
  for (std::size_t t = 0; t < 300; ++t) {
    clock.step(descriptors.data() + t * dimension, out);
    for (float v : out) REQUIRE(std::isfinite(v));
  }
  CHECK(groovenet::testing::allocation_count() == before);
  CHECK_THROWS(BeatClock(kFps, 10));
}

TEST_CASE("with a period memory the beat clock holds a song's period through a passage that suggests another") {
  const std::size_t dimension = DescriptorConfig::size();
  const std::vector<float> song = click_descriptors(1500, 15.0, 0.0), passage = click_descriptors(300, 13.0, 0.0);
  groovenet::dance::BeatClockSettings whole_song, short_memory;
  whole_song.period_memory_seconds = 1e6;
  short_memory.period_memory_seconds = 3.0;
  BeatClock window(kFps, dimension), remembers(kFps, dimension, whole_song), forgets(kFps, dimension, short_memory);
  float out[BeatClock::kOutputs];
  for (std::size_t t = 0; t < 1500; ++t) {
    window.step(song.data() + t * dimension, out);
    remembers.step(song.data() + t * dimension, out);
    forgets.step(song.data() + t * dimension, out);
  }
  CHECK(window.period_seconds() == doctest::Approx(0.6).epsilon(0.03));
  CHECK(remembers.period_seconds() == doctest::Approx(0.6).epsilon(0.03));
  CHECK(forgets.period_seconds() == doctest::Approx(0.6).epsilon(0.03));
  const std::size_t before = groovenet::testing::allocation_count();
  for (std::size_t t = 0; t < 300; ++t) {
    window.step(passage.data() + t * dimension, out);
    remembers.step(passage.data() + t * dimension, out);
    forgets.step(passage.data() + t * dimension, out);
  }
  CHECK(groovenet::testing::allocation_count() == before);
  // 12 s of 0.52-s beats fill the 12-s window, and outweigh a memory of 3 s, but not 60 s of 0.6.
  CHECK(window.period_seconds() == doctest::Approx(0.52).epsilon(0.03));
  CHECK(forgets.period_seconds() == doctest::Approx(0.52).epsilon(0.03));
  CHECK(remembers.period_seconds() == doctest::Approx(0.6).epsilon(0.03));
  remembers.reset();  // a new song forgets the old one
  for (std::size_t t = 0; t < 300; ++t) remembers.step(passage.data() + t * dimension, out);
  CHECK(remembers.period_seconds() == doctest::Approx(0.52).epsilon(0.03));
  CHECK(out[BeatClock::kPeriodOutput] == doctest::Approx(remembers.period_seconds()));

  whole_song.period_memory_seconds = -1;
  CHECK_THROWS_WITH(BeatClock(kFps, dimension, whole_song),
                    "beat clock: the period memory must be 0 or a positive number of seconds, got -1");
}

TEST_CASE("a beat clock with a period memory reads a song played 10% faster at its period / 1.1") {
  const std::size_t dimension = DescriptorConfig::size();
  groovenet::dance::BeatClockSettings whole_song;
  whole_song.period_memory_seconds = 1e6;
  // Beats fall on whole frames, so both periods are whole frames: 0.44 / 0.4 s and 0.88 / 0.8 s.
  for (double period_frames : {11.0, 22.0}) {
    CAPTURE(period_frames);
    const std::vector<float> original = click_descriptors(1500, period_frames, 0.0),
                             faster = click_descriptors(1500, period_frames / 1.1, 0.0);
    BeatClock a(kFps, dimension, whole_song), b(kFps, dimension, whole_song);
    float out[BeatClock::kOutputs];
    for (std::size_t t = 0; t < 1500; ++t) {
      a.step(original.data() + t * dimension, out);
      b.step(faster.data() + t * dimension, out);
    }
    CHECK(a.period_seconds() == doctest::Approx(period_frames / kFps).epsilon(0.02));
    CHECK(a.period_seconds() / b.period_seconds() == doctest::Approx(1.1).epsilon(0.02));
  }
}
