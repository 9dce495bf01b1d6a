#pragma once
// The figures `groovenet eval` measures, and how they are written: report.md (tables a person
// reads), report.json (every figure, for scripts) and report.html (the tables and the plots).
#include "dance/motion_gain.hpp"
#include "dance/output_smoother.hpp"
#include "line_chart_svg.hpp"
#include "metrics/dance_evaluation.hpp"

#include <map>
#include <string>
#include <vector>

namespace groovenet::cli {

struct TempoChange {
  double factor = 1;            // tempo factor of the song (1.1: 10% faster)
  double music_period_s = 0;    // of the changed song
  // Of the dance to it, as ClipMetrics::motion_period: its period, the height there, and the
  // runner-up peak (a runner-up nearly as high is a near-tie that a small change can flip).
  metrics::Periodicity motion_period;
  double clock_period_s = 0;    // median period of the model's beat clock (0: none)
  // How much faster the dance moved than to the unchanged song, from the whole autocorrelation
  // of its kinematic envelope (metrics::tempo_ratio), and how well that fit.
  double motion_ratio = 0, motion_ratio_fit = 0;
  // The dominant period of the unchanged dance played `factor` times as fast (metrics::
  // time_scaled_positions): a dance that follows exactly, the test's positive control. Where
  // the peak rule misses it, the rule cannot tell on that song whether the dance followed.
  double exact_motion_period_s = 0;
};

struct SongReport {
  std::string name;
  // A song given with `eval --song`, from outside the data: no real motion of its own, and not
  // among the unheard songs of the data that the targets are stated on. The report
  // counts the data's songs and the given ones apart as well as together, so adding songs of
  // one's own does not change the figures read against those targets.
  bool given = false;
  double seconds = 0, music_period_s = 0, music_bpm = 0;
  std::map<std::string, metrics::ClipMetrics> conditions;  // by condition name
  metrics::StabilityReport long_run;
  double long_run_energy_median = 0;
  double clock_period_s = 0;  // median period of the model's beat clock on the song (0: none)
  std::vector<TempoChange> tempo_changes;
  // The same test with a change too small to move a dance that follows (EvaluationReport::
  // control_stretch): a miss there is the dominant peak jumping, not the dance.
  std::vector<TempoChange> control_changes;
  // The song heard EvaluationReport::delay_control_ms later (factor 1; no time-scaled dance, its
  // exact_motion_period_s is NaN): the same music on another descriptor grid.
  std::vector<TempoChange> delay_changes;
  // The test at each of EvaluationReport::extra_stretches, faster then slower, stretch after
  // stretch.
  std::vector<TempoChange> extra_changes;
  std::vector<ChartSeries> autocorrelations;
};

struct DistributionRow {
  std::string name;
  double fid = 0, diversity = 0;
  std::size_t windows = 0;
};

// Real motion on every take, against its own song and against the next take's song.
struct TempoCalibration {
  int takes = 0, own_matches = 0, other_matches = 0;
  double own_beat_align = 0, other_beat_align = 0;
};

// `eval --stretch-engine exact`: the tempo changes without a stretcher (eval.cpp).
inline constexpr const char* kExactStretch = "exact";

struct EvaluationReport {
  std::string model;
  double fps = 0, seconds = 0, long_seconds = 0, stretch = 0;
  // The control of the tempo-following test (0: none). A dance to a song 1% faster is nearly
  // the same dance, and within 3% of the unchanged period even if it did not follow at all, so
  // the peak rule can miss there only where the motion's autocorrelation has near-equal peaks
  // and a small change of the input moves the highest to another one. Where it misses here,
  // a miss at +-10% says that the dance has no stable dominant period, not that it ignored
  // the change.
  double control_stretch = 0;
  // The second control (0: none): the song with this many milliseconds of silence in front
  // (eval_songs.hpp, heard_later). Nothing in the music changes, so a dance that keeps its
  // period passes; a miss says that where the descriptor frames fall moves the dance.
  double delay_control_ms = 0;
  // More tempo changes for the same test (`eval --extra-stretch`; none: not run), counted apart
  // from `stretch`'s, which the target is stated on. On these songs the peak rule is
  // decided by which of near-equal peaks wins, so a count at one change can be a good or a bad
  // draw: what a dance reaches at +-8% and +-12% too is its own, and what it reaches at +-10%
  // only is the test's.
  std::vector<double> extra_stretches;
  // Rubber Band's engine for both (time_stretch.hpp), or kExactStretch: no stretcher.
  std::string stretch_engine = "finer";
  int gibbs = 0;
  dance::OutputSmoothing smoothing;
  dance::MotionGain motion_gain;
  double foot_contact_height_m = 0;  // the foot-contact clean-up's (0: off)
  std::vector<SongReport> songs;
  std::vector<DistributionRow> distributions;
  double real_diversity = 0, real_foot_skating = 0, real_jerk = 0, real_median_energy = 0;
  std::size_t real_windows = 0;
  TempoCalibration calibration;
};

// The autocorrelation of `signal` (sampled at `rate` per second) over the lags the periodicity
// rules read, metrics::kMinPeriodS to kMaxPeriodS, for the report's plots, with the lags in
// seconds times lag_scale: the dance to a song played f times as fast, drawn with lag_scale f,
// peaks where the unchanged dance does if it followed.
ChartSeries autocorrelation_series(const std::string& name, const std::vector<double>& signal, double rate, double lag_scale = 1.0);

// The condition names, in table order.
const std::vector<std::string>& evaluation_conditions();
// The frames of the dance to a song played `factor` times faster: the span of music that the
// unchanged dance covered (unchanged_frames / factor), or the whole changed song when it is
// shorter. A fixed clip length would hear 10% more of a song at 1.1x and 10% less at 0.9x, so
// the test would also compare the dance to other parts of the music.
std::size_t changed_clip_frames(std::size_t unchanged_frames, std::size_t changed_song_frames, double factor);
// A period that follows a tempo change: within 3% of the unchanged period / factor.
bool follows_tempo(double changed_period, double unchanged_period, double factor, double tolerance = 0.03);
// A tempo ratio fitted over the whole autocorrelation (metrics::tempo_ratio) that follows a
// tempo change: within 3% of the factor.
bool ratio_follows_tempo(double motion_ratio, double factor, double tolerance = 0.03);

// How many of the report's tempo changes of one test the dance follows; and
// of those on songs whose unchanged dance takes the music's period (ClipMetrics::tempo_match),
// how many by the peak rule. A dance with a period of its own has no stable dominant peak to
// follow, and the peak rule's misses gather there.
struct TempoFollowing {
  int changes = 0, peak_rule = 0, whole_autocorrelation = 0;
  int matched_changes = 0, matched_peak_rule = 0;
  int exact_peak_rule = 0;  // of the dance that follows exactly (TempoChange::exact_motion_period_s); 0 for the delay
  // The music's own dominant period (its onset envelope's, TempoChange::music_period_s) by the
  // same rule: the test's calibration on the music. Its onset envelope has near-equal peaks at
  // the beat and the bar too, so where even its period jumps to another of them, a dance that
  // took the music's periodicity would jump with it.
  int music_peak_rule = 0;
};
// Which of the report's tempo tests: the change (SongReport::tempo_changes), its control at
// +-1% (control_changes), the song heard later (delay_changes) or the more changes
// (extra_changes).
enum class TempoTest { change, control, delay, extra };
// Which songs to count: all, the data's unheard songs, or those given with --song (SongReport::given).
enum class SongSet { all, data, given };
// With `stretch` > 0, only the changes of that size (factors 1 +- stretch) are counted.
TempoFollowing tempo_following(const EvaluationReport& report, TempoTest test = TempoTest::change, SongSet songs = SongSet::all,
                               double stretch = 0);

std::string evaluation_summary_markdown(const EvaluationReport& report);
// Writes report.md, report.json and report.html under folder (created), each atomically.
void write_evaluation_report(const std::string& folder, const EvaluationReport& report);

}  // namespace groovenet::cli
