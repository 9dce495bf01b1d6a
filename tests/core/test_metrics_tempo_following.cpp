// The rules of `groovenet eval`'s tempo-following test (metrics/tempo_following.hpp): a follow
// is a period within 3% of the unchanged one over the factor, an octave jump is a miss, and the
// counts of a test add up the verdicts.
#include "metrics/dance_evaluation.hpp"
#include "metrics/tempo_following.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace groovenet;
using namespace groovenet::metrics;

TEST_CASE("a period follows a tempo change within 3% of the unchanged period over the factor") {
  // The dance at 1.0 s, the song 10% faster: 0.909 s is the follow.
  CHECK(follows_tempo(1.0 / 1.1, 1.0, 1.1));
  CHECK(follows_tempo(1.0 / 1.1 * 1.029, 1.0, 1.1));
  CHECK(follows_tempo(1.0 / 1.1 * 0.971, 1.0, 1.1));
  CHECK_FALSE(follows_tempo(1.0 / 1.1 * 1.031, 1.0, 1.1));
  CHECK_FALSE(follows_tempo(1.0 / 1.1 * 0.969, 1.0, 1.1));
  // At the 3% boundary itself, from either side.
  CHECK(follows_tempo(1.0 / 0.9 * (1.03 - 1e-12), 1.0, 0.9));
  CHECK_FALSE(follows_tempo(1.0 / 0.9 * (1.03 + 1e-12), 1.0, 0.9));
  CHECK(follows_tempo(1.0 / 0.9 * (0.97 + 1e-12), 1.0, 0.9));
  CHECK_FALSE(follows_tempo(1.0 / 0.9 * (0.97 - 1e-12), 1.0, 0.9));
  // The boundary is inclusive: with a tolerance exact in binary, 1.25 times is in, and a hair more is out.
  CHECK(follows_tempo(1.25, 1.0, 1.0, 0.25));
  CHECK_FALSE(follows_tempo(1.25 + 1e-12, 1.0, 1.0, 0.25));
  // The unchanged period, unmoved by a 1.1x song, is 10% off: no follow.
  CHECK_FALSE(follows_tempo(1.0, 1.0, 1.1));
  // A 1% change stays within 3% even when the dance did not move at all: why it is a control.
  CHECK(follows_tempo(1.0, 1.0, 1.01));
  CHECK(follows_tempo(1.0, 1.0, 0.99));
}

TEST_CASE("a period that doubles or halves at the change is a miss, though it matches the music's tempo") {
  // At 0.9x the follow is 1.111 s; the peak jumping to the bar (2.222 s) or the half beat misses.
  CHECK(follows_tempo(1.0 / 0.9, 1.0, 0.9));
  CHECK_FALSE(follows_tempo(2.0 / 0.9, 1.0, 0.9));
  CHECK_FALSE(follows_tempo(0.5 / 0.9, 1.0, 0.9));
  CHECK_FALSE(follows_tempo(2.0, 1.0, 1.0));
  // The tempo match of one clip accepts half, one and two periods of the music, within 5%.
  CHECK(period_matches(2.0, 1.0));
  CHECK(period_matches(0.5, 1.0));
  CHECK(period_matches(1.04, 1.0));
  CHECK_FALSE(period_matches(1.06, 1.0));
  CHECK_FALSE(period_matches(1.5, 1.0));
  CHECK_FALSE(period_matches(4.0, 1.0));
}

TEST_CASE("no period or no fit is never a follow") {
  CHECK_FALSE(follows_tempo(0.0, 1.0, 1.1));  // no peak in the changed dance
  CHECK_FALSE(follows_tempo(1.0, 0.0, 1.0));  // none in the unchanged one
  CHECK_FALSE(follows_tempo(1.0, 1.0, 0.0));
  CHECK_FALSE(follows_tempo(NAN, 1.0, 1.0));
  CHECK(ratio_follows_tempo(1.1, 1.1));
  CHECK(ratio_follows_tempo(0.9 * 1.029, 0.9));
  CHECK_FALSE(ratio_follows_tempo(0.9 * 1.031, 0.9));
  CHECK_FALSE(ratio_follows_tempo(1.0, 1.1));
  CHECK_FALSE(ratio_follows_tempo(0.0, 1.0));  // no fit
}

TEST_CASE("the dance to a changed song covers the music that the unchanged dance covered") {
  CHECK(changed_clip_frames(3000, 4000, 1.1) == 2727);  // 120 s at 25 fps: 109.1 s at 1.1x
  CHECK(changed_clip_frames(3000, 4000, 0.9) == 3333);  // 133.3 s at 0.9x
  CHECK(changed_clip_frames(3000, 3100, 0.9) == 3100);  // a song shorter than that: all of it
  CHECK(changed_clip_frames(2075, 1886, 1.1) == 1886);  // a whole 83-s song, played faster
  CHECK_THROWS_WITH(changed_clip_frames(3000, 4000, 0.0), "tempo change: factor 0.000000 is not positive");
}

TEST_CASE("a change of a stretch is either sign of it, up to the factor's rounding") {
  CHECK(is_change_of(1.08, 0.08));
  CHECK(is_change_of(1.0 - 0.08, 0.08));
  CHECK(is_change_of(0.92, 0.08));
  CHECK_FALSE(is_change_of(1.1, 0.08));
  CHECK_FALSE(is_change_of(1.08, 0.12));
}

namespace {
TempoChange change(double factor, double motion_period_s, double motion_ratio, double exact_period_s, double music_period_s) {
  TempoChange c;
  c.factor = factor;
  c.music_period_s = music_period_s;
  c.motion_period.period_s = motion_period_s;
  c.motion_ratio = motion_ratio;
  c.exact_motion_period_s = exact_period_s;
  return c;
}
}  // namespace

TEST_CASE("a change is judged by every rule against the unchanged dance and song") {
  const UnchangedTempo unchanged{1.0, 0.5, 0.0};  // dance 1.0 s, music 0.5 s, no beat clock
  // Followed by the peak rule and the whole autocorrelation; the music's period followed too.
  TempoVerdict v = judge_tempo_change(change(1.1, 1.0 / 1.1, 1.1, 1.0 / 1.1, 0.5 / 1.1), unchanged);
  CHECK(v.music_follows);
  CHECK(v.peak_rule);
  CHECK(v.whole_autocorrelation);
  REQUIRE(v.time_scaled.has_value());
  CHECK(*v.time_scaled);
  CHECK_FALSE(v.clock_matches_music.has_value());
  CHECK_FALSE(v.clock_follows.has_value());
  // At 0.9 the peak jumps to the bar while the whole autocorrelation follows; the music's onset
  // envelope jumps to the bar as well (1.111 s against 0.556), and so does the time-scaled dance.
  v = judge_tempo_change(change(0.9, 2.2, 0.905, 2.2, 1.0 / 0.9), unchanged);
  CHECK_FALSE(v.music_follows);
  CHECK_FALSE(v.peak_rule);
  CHECK(v.whole_autocorrelation);
  CHECK_FALSE(*v.time_scaled);
  // The song heard later has no time-scaled dance (NaN): no verdict, not a miss.
  v = judge_tempo_change(change(1.0, 1.01, 1.0, NAN, 0.5), unchanged);
  CHECK(v.peak_rule);
  CHECK_FALSE(v.time_scaled.has_value());
}

TEST_CASE("a model's beat clock is judged against the changed song and its own unchanged period") {
  const UnchangedTempo unchanged{1.0, 0.5, 0.5};  // the clock at the music's 0.5 s
  TempoChange c = change(1.1, 1.0 / 1.1, 1.1, 1.0 / 1.1, 0.5 / 1.1);
  c.clock_period_s = 0.5 / 1.1;
  TempoVerdict v = judge_tempo_change(c, unchanged);
  CHECK(*v.clock_matches_music);
  CHECK(*v.clock_follows);
  // The clock slips an octave, to the bar: it still matches the music's tempo, but did not follow.
  c.clock_period_s = 1.0 / 1.1;
  v = judge_tempo_change(c, unchanged);
  CHECK(*v.clock_matches_music);
  CHECK_FALSE(*v.clock_follows);
  // The clock stuck at the unchanged period: a 10% miss, outside 5% of the music's too.
  c.clock_period_s = 0.5;
  v = judge_tempo_change(c, unchanged);
  CHECK_FALSE(*v.clock_matches_music);
  CHECK_FALSE(*v.clock_follows);
  // At factor 1 there is no change to follow.
  c = change(1.0, 1.0, 1.0, NAN, 0.5);
  c.clock_period_s = 0.5;
  v = judge_tempo_change(c, unchanged);
  CHECK(*v.clock_matches_music);
  CHECK_FALSE(v.clock_follows.has_value());
}

TEST_CASE("a test's counts add up the verdicts, the matched songs apart") {
  TempoFollowing counts;
  TempoVerdict followed;
  followed.music_follows = followed.peak_rule = followed.whole_autocorrelation = true;
  followed.time_scaled = true;
  TempoVerdict jumped;  // the peak rule's miss, with the whole autocorrelation following
  jumped.music_follows = true;
  jumped.whole_autocorrelation = true;
  jumped.time_scaled = false;
  TempoVerdict later;  // the song heard later: no time-scaled dance
  later.peak_rule = true;
  counts.add(followed, false);
  counts.add(jumped, true);
  counts.add(followed, true);
  counts.add(later, false);
  CHECK(counts.changes == 4);
  CHECK(counts.peak_rule == 3);
  CHECK(counts.whole_autocorrelation == 3);
  CHECK(counts.matched_changes == 2);
  CHECK(counts.matched_peak_rule == 1);
  CHECK(counts.time_scaled_peak_rule == 2);
  CHECK(counts.music_peak_rule == 3);
}

TEST_CASE("a changed dance's autocorrelation is drawn at its lags times the factor") {
  // A pulse every 10 frames at 25 fps (0.4 s), and the same played 1.25 times as fast: a pulse
  // every 8 frames (0.32 s). Drawn with lag scale 1.25, both peak at 0.4 s.
  std::vector<double> unchanged(400, 0.0), faster(400, 0.0);
  for (std::size_t i = 0; i < unchanged.size(); i += 10) unchanged[i] = 1.0;
  for (std::size_t i = 0; i < faster.size(); i += 8) faster[i] = 1.0;
  const LagCurve a = autocorrelation_curve(unchanged, 25.0);
  const LagCurve b = autocorrelation_curve(faster, 25.0, 1.25);
  REQUIRE(a.lag_s.size() == a.r.size());
  REQUIRE(b.lag_s.size() == b.r.size());
  // The curves start at the shortest period the rules read, 0.25 s.
  CHECK(a.lag_s.front() == doctest::Approx(0.28));  // lag 7
  CHECK(b.lag_s.front() == doctest::Approx(0.25));  // lag 5, times 1.25
  const auto at = [](const LagCurve& c, double lag_s) {
    for (std::size_t i = 0; i < c.lag_s.size(); ++i)
      if (std::abs(c.lag_s[i] - lag_s) < 1e-9) return c.r[i];
    FAIL("no lag " << lag_s);
    return 0.0;
  };
  CHECK(at(a, 0.4) > 0.9);
  CHECK(at(b, 0.4) > 0.9);
  CHECK(at(b, 0.6) < 0.0);  // b's lag 12, between two pulses
  // Both reach the same longest lag in seconds, kMaxPeriodS, however scaled.
  CHECK(a.lag_s.back() == doctest::Approx(kMaxPeriodS).epsilon(0.02));
  CHECK(b.lag_s.back() == doctest::Approx(kMaxPeriodS).epsilon(0.02));
  CHECK_THROWS_WITH(autocorrelation_curve(unchanged, 25.0, 0.0), doctest::Contains("lag scale must be positive"));
  CHECK_THROWS_WITH(autocorrelation_curve(unchanged, 0.0), doctest::Contains("the rate and the lag scale must be positive"));
}
