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
