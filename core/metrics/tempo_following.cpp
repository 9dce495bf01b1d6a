#include "metrics/tempo_following.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::metrics {

bool follows_tempo(double changed_period, double unchanged_period, double factor, double tolerance) {
  if (!(changed_period > 0) || !(unchanged_period > 0) || !(factor > 0)) return false;
  return std::abs(changed_period * factor / unchanged_period - 1.0) <= tolerance;
}

bool ratio_follows_tempo(double motion_ratio, double factor, double tolerance) {
  return motion_ratio > 0 && factor > 0 && std::abs(motion_ratio - factor) <= tolerance * factor;
}

std::size_t changed_clip_frames(std::size_t unchanged_frames, std::size_t changed_song_frames, double factor) {
  if (!(factor > 0)) throw Error("tempo change: factor " + std::to_string(factor) + " is not positive");
  return std::min(changed_song_frames, std::size_t(std::lround(double(unchanged_frames) / factor)));
}

bool is_change_of(double factor, double stretch) { return std::abs(std::abs(factor - 1.0) - stretch) < 1e-9; }

TempoVerdict judge_tempo_change(const TempoChange& change, const UnchangedTempo& unchanged) {
  TempoVerdict verdict;
  verdict.music_follows = follows_tempo(change.music_period_s, unchanged.music_period_s, change.factor);
  verdict.peak_rule = follows_tempo(change.motion_period.period_s, unchanged.motion_period_s, change.factor);
  verdict.whole_autocorrelation = ratio_follows_tempo(change.motion_ratio, change.factor);
  if (std::isfinite(change.exact_motion_period_s))
    verdict.time_scaled = follows_tempo(change.exact_motion_period_s, unchanged.motion_period_s, change.factor);
  if (unchanged.clock_period_s > 0) {
    verdict.clock_matches_music = period_matches(change.clock_period_s, change.music_period_s);
    // The clock held to the rule the motion is held to: where it slips an octave, a dance that
    // follows the clock cannot follow the song.
    if (change.factor != 1.0) verdict.clock_follows = follows_tempo(change.clock_period_s, unchanged.clock_period_s, change.factor);
  }
  return verdict;
}

void TempoFollowing::add(const TempoVerdict& verdict, bool takes_music_period) {
  ++changes;
  peak_rule += verdict.peak_rule ? 1 : 0;
  whole_autocorrelation += verdict.whole_autocorrelation ? 1 : 0;
  matched_changes += takes_music_period ? 1 : 0;
  matched_peak_rule += takes_music_period && verdict.peak_rule ? 1 : 0;
  time_scaled_peak_rule += verdict.time_scaled.value_or(false) ? 1 : 0;
  music_peak_rule += verdict.music_follows ? 1 : 0;
}

}  // namespace groovenet::metrics
