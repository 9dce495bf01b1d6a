#pragma once
// The tempo-following test of `groovenet eval`: the song played faster or slower, and whether the
// dance (and the music's own period, and the model's beat clock) moved with it. The rules that
// decide a follow and the counts of a test live here; the evaluation measures, the report prints.
#include "metrics/periodicity.hpp"

#include <cstddef>
#include <optional>

namespace groovenet::metrics {

// A follow is a period, or a fitted tempo ratio, within this fraction of what the change asks.
constexpr double kTempoFollowTolerance = 0.03;

// A period that follows a tempo change: changed_period * factor within the tolerance of the
// unchanged period. False when either period is missing (0: no peak) or the factor is not positive.
bool follows_tempo(double changed_period, double unchanged_period, double factor, double tolerance = kTempoFollowTolerance);
// A tempo ratio fitted over the whole autocorrelation (tempo_ratio) that follows a tempo change:
// within the tolerance of the factor, relative to it. False for a missing fit (ratio 0).
bool ratio_follows_tempo(double motion_ratio, double factor, double tolerance = kTempoFollowTolerance);

// The frames of the dance to a song played `factor` times faster: the span of music that the
// unchanged dance covered (unchanged_frames / factor), or the whole changed song when it is
// shorter. A fixed clip length would hear more of the song at 1.1x and less at 0.9x, so the test
// would also compare the dance to other parts of the music. Throws groovenet::Error for a factor
// that is not positive.
std::size_t changed_clip_frames(std::size_t unchanged_frames, std::size_t changed_song_frames, double factor);

// A change of `stretch` (factor 1 + stretch or 1 - stretch), up to the rounding of the factor.
bool is_change_of(double factor, double stretch);

// What the rules decide of one change, against the unchanged dance and song.
struct TempoVerdict {
  bool music_follows = false;          // the changed song's own period, by the peak rule
  bool peak_rule = false;              // the dance's dominant period
  bool whole_autocorrelation = false;  // the dance's fitted tempo ratio
  // The unchanged dance time-scaled by the factor (the positive control), by the peak rule;
  // none where there is no time-scaled dance (the song heard later).
  std::optional<bool> time_scaled;
  // The model's beat clock against the changed song's period (period_matches), and whether it
  // followed the change by the peak rule; none where the model has no clock, or for the clock's
  // following where the factor is 1.
  std::optional<bool> clock_matches_music, clock_follows;
};

// One dance to the song changed `factor` times as fast, as `eval` measured it.
struct TempoChange {
  double factor = 1;          // tempo factor of the song (1.1: 10% faster)
  double music_period_s = 0;  // of the changed song
  // Of the dance to it, as ClipMetrics::motion_period: its period, the height there, and the
  // runner-up peak (a runner-up nearly as high is a near-tie that a small change can flip).
  Periodicity motion_period;
  double clock_period_s = 0;  // median period of the model's beat clock (0: none)
  // How much faster the dance moved than to the unchanged song (tempo_ratio over its kinematic
  // envelope), and how well that fit.
  double motion_ratio = 0, motion_ratio_fit = 0;
  // The dominant period of the unchanged dance played `factor` times as fast (time_scaled_positions):
  // a dance that follows exactly. Where the peak rule misses it, the rule cannot tell on that
  // song whether the dance followed. NaN where there is none.
  double exact_motion_period_s = 0;
  TempoVerdict verdict;  // judge_tempo_change's
};

// The unchanged dance and song a change is judged against.
struct UnchangedTempo {
  double motion_period_s = 0;  // the dance's dominant period
  double music_period_s = 0;   // the song's
  double clock_period_s = 0;   // the model's beat clock (0: none)
};
TempoVerdict judge_tempo_change(const TempoChange& change, const UnchangedTempo& unchanged);

// How many changes of one test a set of dances follows.
struct TempoFollowing {
  int changes = 0, peak_rule = 0, whole_autocorrelation = 0;
  // Of the changes on songs whose unchanged dance takes the music's period (ClipMetrics::
  // tempo_match), how many by the peak rule: a dance with a period of its own has no stable
  // dominant peak to follow, and the peak rule's misses gather there.
  int matched_changes = 0, matched_peak_rule = 0;
  int time_scaled_peak_rule = 0;  // the positive control's follows (none for the song heard later)
  // The music's own period by the same rule: its onset envelope has near-equal peaks at the beat
  // and the bar too, so where even its period jumps, a dance that took it would jump with it.
  int music_peak_rule = 0;
  void add(const TempoVerdict& verdict, bool takes_music_period);
};

}  // namespace groovenet::metrics
