#include "dance/model_timing.hpp"
#include "dance/tempo_lock.hpp"
#include "model/model_file.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace groovenet;

namespace {
constexpr double kPi = 3.14159265358979323846;

// A model frame of a dancer whose speed swells once per `period_s` of the model's own time: one
// coordinate advancing at 1 + 0.5 cos(2 pi t / period) units per second, two still. Its step
// length, the lock's envelope, then has exactly that period in model time.
std::vector<float> swelling_frame(double t, double period_s) {
  const double x = t + 0.5 * period_s / (2 * kPi) * std::sin(2 * kPi * t / period_s);
  return {float(x), 0.0f, 0.0f};
}

// The lock driving that dance for `seconds` against a beat clock's period, as the Performer
// does: each frame the lock's rate advances the model's time, and every model frame made is
// observed. Returns the last rate.
struct LockedDance {
  dance::TempoLock& lock;
  double dance_period_s;
  double model_time = 0, phase = 0;
  double run(double clock_period_s, double seconds) {
    const double fps = 25;
    double rate = 1;
    for (int f = 0; f < int(seconds * fps); ++f) {
      rate = lock.advance(clock_period_s);
      for (phase += rate; phase >= 1; phase -= 1) {
        model_time += 1 / fps;
        lock.observe(swelling_frame(model_time, dance_period_s).data());
      }
    }
    return rate;
  }
};
}  // namespace

TEST_CASE("the tempo lock's ratio is folded by octaves to at least 1/sqrt 2 and under sqrt 2") {
  CHECK(dance::folded_ratio(0.31, 0.349) == doctest::Approx(0.31 / 0.349));  // W_28: the dance 11% fast
  CHECK(dance::folded_ratio(1.12, 0.86) == doctest::Approx(1.12 / 0.86));    // R_1: 30% slow
  CHECK(dance::folded_ratio(1.12, 1.72) == doctest::Approx(2 * 1.12 / 1.72)); // the clock at the bar: same rate
  CHECK(dance::folded_ratio(0.5, 1.0) == doctest::Approx(1.0));               // half the beat: no change
  CHECK(dance::folded_ratio(0.75, 0.5) == doctest::Approx(0.75));             // 1.5 folds down an octave
  CHECK(dance::folded_ratio(std::sqrt(2.0), 1.0) == doctest::Approx(std::sqrt(0.5)));  // the top is open
  CHECK(dance::folded_ratio(0.5, 0.0) == 1.0);                                 // no clock yet
  CHECK(dance::folded_ratio(std::nan(""), 0.5) == 1.0);
}

TEST_CASE("the tempo lock measures the dance's own period and plays it at the clock's") {
  dance::TempoLockSettings instant;
  instant.smoothing_seconds = 0;
  dance::TempoLock lock(25, 3, instant);
  LockedDance dance{lock, 0.6};
  // Rate 1 until the history holds two of the longest periods (2 x 3 s).
  CHECK(dance.run(0.5, 5.0) == 1.0);
  CHECK_FALSE(lock.engaged());
  // Then the dance's 0.6 s against a 0.5 s beat: 1.2 model frames per frame; the dance's period
  // in model time stays 0.6 s while it is shown faster.
  CHECK(dance.run(0.5, 10.0) == doctest::Approx(1.2).epsilon(0.02));
  CHECK(lock.engaged());
  CHECK(lock.dance_period_seconds() == doctest::Approx(0.6).epsilon(0.02));
  CHECK(dance.run(0.5, 20.0) == doctest::Approx(1.2).epsilon(0.02));
  CHECK(lock.dance_period_seconds() == doctest::Approx(0.6).epsilon(0.02));
  // The same song 10% faster: the rate follows by 1.1, so the shown period follows too.
  CHECK(dance.run(0.5 / 1.1, 1.0) == doctest::Approx(1.32).epsilon(0.02));
  // A clock at the bar (twice the beat) asks for the same rate as the beat.
  CHECK(dance.run(1.0, 1.0) == doctest::Approx(1.2).epsilon(0.02));
  // reset() starts again at rate 1.
  lock.reset();
  CHECK(lock.rate() == 1.0);
  CHECK_FALSE(lock.engaged());
}

TEST_CASE("the tempo lock's rate changes gradually, by its smoothing time") {
  dance::TempoLock lock(25, 3, {});  // 2 s
  LockedDance dance{lock, 0.6};
  const double after_one_second = dance.run(0.5, 6.0 + 1.0);
  const double settled = dance.run(0.5, 20.0);
  CHECK(settled == doctest::Approx(1.2).epsilon(0.02));
  // About 1 - e^-0.5 of the way in log-rate after one second of measuring.
  CHECK(std::log(after_one_second) / std::log(settled) == doctest::Approx(1 - std::exp(-0.5)).epsilon(0.15));
}

TEST_CASE("a still dance or a non-finite frame leaves the tempo lock at its rate") {
  dance::TempoLock lock(25, 3, {});
  const std::vector<float> still = {1.0f, 2.0f, 3.0f};
  for (int f = 0; f < 400; ++f) {
    lock.observe(still.data());
    CHECK(lock.advance(0.5) == 1.0);
  }
  CHECK_FALSE(lock.engaged());
  const std::vector<float> bad = {std::nanf(""), 0.0f, 0.0f};
  lock.observe(bad.data());
  CHECK(std::isfinite(lock.advance(std::nan(""))));
  CHECK(lock.rate() == 1.0);
}

TEST_CASE("a tempo-locked model's settings round-trip through its header, and bad ones are refused") {
  ModelFile file;
  file.metadata.fps = 25;
  CHECK_FALSE(dance::tempo_lock_for(file).has_value());
  dance::TempoLockSettings settings;
  settings.window_seconds = 10;
  settings.smoothing_seconds = 1.5;
  dance::store_tempo_lock(settings, file);
  REQUIRE(dance::tempo_lock_for(file).has_value());
  CHECK(dance::tempo_lock_for(file)->window_seconds == 10.0);
  CHECK(dance::tempo_lock_for(file)->smoothing_seconds == 1.5);
  file.metadata.provenance["tempo_lock"]["window_seconds"] = 4.0;
  CHECK_THROWS_WITH(dance::tempo_lock_for(file), "model: provenance.tempo_lock: the window must be at least 6 s, twice the longest period");
  file.metadata.provenance["tempo_lock"]["window_seconds"] = "long";
  CHECK_THROWS_WITH(dance::tempo_lock_for(file), "model: provenance.tempo_lock.window_seconds must be a number");
  file.metadata.provenance["tempo_lock"] = 3;
  CHECK_THROWS_WITH(dance::tempo_lock_for(file), "model: provenance.tempo_lock must be an object");
  dance::store_tempo_lock(std::nullopt, file);
  CHECK_FALSE(dance::tempo_lock_for(file).has_value());
  settings.smoothing_seconds = -1;
  CHECK_THROWS_WITH(dance::store_tempo_lock(settings, file), "tempo lock: the smoothing time must be >= 0");
  CHECK_THROWS_WITH(dance::TempoLock(25, 0, {}), "tempo lock: a model frame has no values");
}
