#include "audio/descriptor_config.hpp"
#include "dance/beat_clock.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/model_timing.hpp"
#include "dance/performer.hpp"
#include "dance/tempo_warp.hpp"
#include "dance/warped_take.hpp"
#include "metrics/periodicity.hpp"
#include "model/model_file.hpp"
#include "util/error.hpp"

#include "allocation_counter.hpp"
#include "click_descriptors.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace groovenet;
using groovenet::testing::click_descriptors;

namespace {
constexpr double kFps = 25.0;
constexpr double kPi = 3.14159265358979323846;

// An autocorrelation with peaks of the given heights at the given lags (a smooth bump each).
std::vector<double> bumps(std::size_t max_lag, const std::vector<std::pair<double, double>>& peaks) {
  std::vector<double> r(max_lag + 2, 0.0);
  for (std::size_t lag = 0; lag < r.size(); ++lag)
    for (const auto& [at, height] : peaks) r[lag] += height * std::exp(-0.5 * std::pow((double(lag) - at) / 1.5, 2));
  return r;
}

double median_clock_period(const std::vector<float>& descriptors, const dance::BeatClockSettings& settings) {
  const std::size_t dimension = DescriptorConfig::size(), frames = descriptors.size() / dimension;
  dance::BeatClock clock(kFps, dimension, settings);
  float out[dance::BeatClock::kOutputs];
  std::vector<double> periods;
  for (std::size_t t = 0; t < frames; ++t) {
    clock.step(descriptors.data() + t * dimension, out);
    if (t > frames / 2) periods.push_back(clock.period_seconds());
  }
  std::nth_element(periods.begin(), periods.begin() + std::ptrdiff_t(periods.size() / 2), periods.end());
  return periods[periods.size() / 2];
}
}  // namespace

TEST_CASE("a tempo prior prefers the peak near its period where the near-tie rule takes the shortest") {
  // A beat at 14 frames (0.56 s) and its double at 28, the double slightly higher.
  const std::vector<double> r = bumps(75, {{7.0, 0.62}, {14.0, 0.6}, {28.0, 0.64}});
  CHECK(metrics::dominant_peak(r.data(), 6, 75, kFps).period_s == doctest::Approx(7.0 / kFps).epsilon(0.01));
  const metrics::Periodicity preferred = metrics::preferred_peak(r.data(), 6, 75, kFps, 0.55, 0.5);
  CHECK(preferred.period_s == doctest::Approx(14.0 / kFps).epsilon(0.01));
  CHECK(preferred.strength == doctest::Approx(0.6).epsilon(0.02));
  // Eighteen times as high an octave away beats the prior's e^-2 weight: the data can still win.
  const std::vector<double> strong = bumps(75, {{14.0, 0.05}, {28.0, 0.9}});
  CHECK(metrics::preferred_peak(strong.data(), 6, 75, kFps, 0.55, 0.5).period_s == doctest::Approx(28.0 / kFps).epsilon(0.01));
  // No positive peak, no period.
  const std::vector<double> none = bumps(75, {{14.0, -0.3}});
  CHECK(metrics::preferred_peak(none.data(), 6, 75, kFps, 0.55, 0.5).period_s == 0.0);
  CHECK_THROWS_AS(metrics::preferred_peak(r.data(), 6, 75, kFps, 0.0, 0.5), Error);
}

TEST_CASE("with a tempo prior the beat clock holds one metrical level when the tempo changes by 10%") {
  // Clicks every 0.32 s: the near-tie rule reads 0.32 s, the prior at 0.55 s reads two clicks.
  dance::BeatClockSettings prior;
  prior.tempo_prior_seconds = 0.55;
  const double base = 0.32 * kFps;
  CHECK(median_clock_period(click_descriptors(750, base, 2.0), {}) == doctest::Approx(0.32).epsilon(0.03));
  const double slow = median_clock_period(click_descriptors(750, base, 2.0), prior),
               faster = median_clock_period(click_descriptors(750, base / 1.1, 2.0), prior),
               slower = median_clock_period(click_descriptors(750, base / 0.9, 2.0), prior);
  CHECK(slow == doctest::Approx(0.64).epsilon(0.03));
  CHECK(slow / faster == doctest::Approx(1.1).epsilon(0.03));
  CHECK(slow / slower == doctest::Approx(0.9).epsilon(0.03));
}

TEST_CASE("the tempo warp's rate is the reference period over the clock's, smoothed and clamped") {
  dance::TempoWarpSettings settings;
  settings.reference_period_s = 0.5;
  dance::TempoWarp warp(kFps, settings);
  CHECK(warp.advance(0.4) == doctest::Approx(1.25));  // the first period read is taken as it is
  // One time constant (1 s) later the log-rate has gone 1 - 1/e of the way to the new target.
  double rate = 0;
  for (int t = 0; t < 25; ++t) rate = warp.advance(0.625);
  const double expected = std::exp(std::log(1.25) + (1 - std::exp(-1.0)) * (std::log(0.8) - std::log(1.25)));
  CHECK(rate == doctest::Approx(expected).epsilon(0.01));
  for (int t = 0; t < 500; ++t) rate = warp.advance(0.1);  // far too fast a beat: clamped
  CHECK(rate == doctest::Approx(2.0).epsilon(1e-6));
  for (int t = 0; t < 500; ++t) rate = warp.advance(0.0);  // no period: the reference tempo
  CHECK(rate == doctest::Approx(1.0).epsilon(1e-6));
  warp.reset();
  CHECK(warp.advance(5.0) == doctest::Approx(0.5));
  settings.max_rate = 3;
  CHECK_THROWS_AS(dance::TempoWarp(kFps, settings), Error);
}

TEST_CASE("warped frames: one per output frame at the reference tempo, rate per frame otherwise") {
  dance::TempoWarpSettings settings;
  settings.reference_period_s = 0.5;
  const std::vector<float> same(100, 0.5f), faster(100, 0.4f);
  const dance::WarpedFrames identity = dance::warp_frames(same.data(), 1, same.size(), kFps, settings);
  REQUIRE(identity.positions.size() == 100);
  for (std::size_t k = 0; k < 100; ++k) {
    CHECK(identity.positions[k] == doctest::Approx(double(k)));
    CHECK(identity.made_at[k] == k);
    CHECK(identity.rates[k] == doctest::Approx(1.0));
  }
  const dance::WarpedFrames quick = dance::warp_frames(faster.data(), 1, faster.size(), kFps, settings);
  CHECK(quick.positions.size() == 1 + std::size_t(std::floor(99 * 1.25 + 1e-9)));  // 1.25 model frames per frame
  for (std::size_t k = 1; k < quick.positions.size(); ++k) {
    CHECK(quick.positions[k] - quick.positions[k - 1] == doctest::Approx(0.8));
    CHECK(double(quick.made_at[k]) >= quick.positions[k] - 1e-9);  // made once its time has come,
    CHECK(double(quick.made_at[k]) < quick.positions[k] + 1);       // and no later than the next frame
  }
}

TEST_CASE("a tempo-warped model's settings round-trip through its header, and bad ones are refused") {
  ModelFile file;
  file.metadata.fps = 25;
  CHECK_FALSE(dance::tempo_warp_for(file).has_value());
  CHECK(dance::beat_clock_settings_for(file).tempo_prior_seconds == 0.0);
  dance::TempoWarpSettings warp;
  warp.reference_period_s = 0.6;
  warp.cubic_display = true;
  dance::store_tempo_warp(warp, file);
  dance::BeatClockSettings clock;
  clock.tempo_prior_seconds = 0.55;
  clock.octave_floor_seconds = 0.4;
  clock.period_memory_seconds = 60;
  dance::store_beat_clock_settings(clock, file);
  REQUIRE(dance::tempo_warp_for(file).has_value());
  CHECK(dance::tempo_warp_for(file)->reference_period_s == 0.6);
  CHECK(dance::tempo_warp_for(file)->cubic_display);
  CHECK_FALSE(dance::tempo_warp_for(file)->context_between_frames);
  file.metadata.provenance["tempo_warp"].erase("cubic_display");  // a model from before the setting
  CHECK_FALSE(dance::tempo_warp_for(file)->cubic_display);
  file.metadata.provenance["tempo_warp"]["context_between_frames"] = 1;
  CHECK_THROWS_WITH(dance::tempo_warp_for(file), "model: provenance.tempo_warp.context_between_frames must be true or false");
  file.metadata.provenance["tempo_warp"]["context_between_frames"] = true;
  CHECK(dance::tempo_warp_for(file)->context_between_frames);
  CHECK(dance::beat_clock_settings_for(file).tempo_prior_seconds == 0.55);
  CHECK(dance::beat_clock_settings_for(file).octave_floor_seconds == 0.4);
  CHECK(dance::beat_clock_settings_for(file).period_memory_seconds == 60);
  file.metadata.provenance["beat_clock"].erase("period_memory_seconds");  // a model from before the memory
  CHECK(dance::beat_clock_settings_for(file).period_memory_seconds == 0.0);
  file.metadata.provenance["beat_clock"]["period_memory_seconds"] = -3.0;
  CHECK_THROWS_WITH(dance::beat_clock_settings_for(file),
                    "model: provenance.beat_clock: the period memory must be 0 or a positive number of seconds, got -3");
  file.metadata.provenance["beat_clock"]["period_memory_seconds"] = 60;
  file.metadata.provenance["beat_clock"].erase("octave_floor_seconds");  // a model from before the octave floor
  CHECK(dance::beat_clock_settings_for(file).octave_floor_seconds == 0.0);
  file.metadata.provenance["beat_clock"]["octave_floor_seconds"] = 2.0;  // [2, 4) s leaves the clock's range
  CHECK_THROWS_WITH(dance::beat_clock_settings_for(file), "model: provenance.beat_clock: the octave floor must be 0 or in [0.25, 1.5] s, got 2");
  file.metadata.provenance["beat_clock"]["octave_floor_seconds"] = 0.4;
  file.metadata.provenance["beat_clock"]["tempo_prior_octaves"] = 0.0;
  CHECK_THROWS_WITH(dance::beat_clock_settings_for(file),
                    "model: provenance.beat_clock: the tempo prior's period must be >= 0 and its width positive, got 0.55 s and 0 octaves");
  file.metadata.provenance["beat_clock"]["tempo_prior_octaves"] = 0.5;
  file.metadata.provenance["beat_clock"]["octave_floor_seconds"] = 0.4;
  file.metadata.provenance["tempo_warp"]["max_rate"] = 5.0;
  CHECK_THROWS_WITH(dance::tempo_warp_for(file), doctest::Contains("provenance.tempo_warp"));
  file.metadata.provenance["beat_clock"]["tempo_prior_seconds"] = "fast";
  CHECK_THROWS_WITH(dance::beat_clock_settings_for(file), doctest::Contains("provenance.beat_clock.tempo_prior_seconds"));
}
