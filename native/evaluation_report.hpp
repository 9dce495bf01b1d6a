#pragma once
// The figures `groovenet eval` measured and judged (the rules are core/metrics'), and how they
// are written: report.md (tables a person reads), report.json (every figure, for scripts) and
// report.html (the tables and the plots). Nothing here decides a figure: it only formats.
#include "dance/motion_gain.hpp"
#include "dance/output_smoother.hpp"
#include "line_chart_svg.hpp"
#include "metrics/dance_evaluation.hpp"
#include "metrics/style_judge.hpp"
#include "metrics/tempo_following.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace groovenet::cli {

// The style judge's verdict on one dance (metrics/style_judge.hpp): the style most of its windows
// were judged, the share of windows judged so, and its mean joint speed.
struct StyleJudgement {
  std::string style;
  double agreement = 0;
  int windows = 0;
  double body_speed = 0;  // m/s, the mean over its windows
};

struct SongReport {
  std::string name;
  // A song given with `eval --song`, from outside the data: no real motion of its own, and not
  // among the data's unheard songs that the targets are stated on. The report counts the data's
  // songs and the given ones apart as well as together, so adding songs of one's own does not
  // change the figures read against those targets.
  bool given = false;
  double seconds = 0, music_period_s = 0, music_bpm = 0;
  std::map<std::string, metrics::ClipMetrics> conditions;  // by condition name
  metrics::StabilityReport long_run;
  double long_run_energy_median = 0;
  double clock_period_s = 0;  // median period of the model's beat clock on the song (0: none)
  std::optional<bool> clock_matches_music;  // metrics::period_matches; none without a clock
  // Each change judged against the unchanged dance and song (metrics::judge_tempo_change).
  std::vector<metrics::TempoChange> tempo_changes;
  // The same test with a change too small to move a dance that follows (EvaluationReport::
  // control_stretch): a miss there is the dominant peak jumping, not the dance.
  std::vector<metrics::TempoChange> control_changes;
  // The song heard EvaluationReport::delay_control_ms later (factor 1; no time-scaled dance, its
  // exact_motion_period_s is NaN): the same music on another descriptor grid.
  std::vector<metrics::TempoChange> delay_changes;
  // The test at each of EvaluationReport::extra_stretches, faster then slower, stretch after
  // stretch.
  std::vector<metrics::TempoChange> extra_changes;
  std::vector<ChartSeries> autocorrelations;
  // The song's style from its take's name ("" for a song given with --song), and the judge's
  // verdict on each condition's dance, by condition name.
  std::string style;
  std::map<std::string, StyleJudgement> styles;
};

// How the style judge was built and how well it recognises real motion it was not built on.
struct StyleJudgeReport {
  double window_s = 0, hop_s = 0;
  int k = 0;
  int reference_clips = 0, reference_takes = 0;  // the training takes' clips, what eval's judge votes with
  metrics::StyleCrossValidation leave_one_take_out;  // all the takes with motion
  metrics::StyleCrossValidation validation;          // the validation takes against the training takes
  std::map<std::string, double> real_body_speed;     // per style, the mean over every take's windows (m/s)
  double real_body_speed_all = 0;                    // the same over every window of every style
};

// Two unheard songs joined at a bar line and danced: the judge on sliding windows (each labelled
// at its end), and when it turns to the second song's style and stays.
struct MedleyReport {
  std::string first, second, first_style, second_style;
  double join_s = 0, seconds = 0;
  std::string before_join;  // the style most windows that end before the join were judged
  std::optional<double> switch_s;  // after the join; none: never
  std::optional<double> real_switch_s;  // the same on the two takes' real motion joined (where both have motion)
  bool real = false;                    // whether real_switch_s was measured
  std::vector<double> window_end_s;
  std::vector<std::string> labels;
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
  // The control of the tempo-following test (0: none). A dance to a song 1% faster is within
  // the rule's tolerance of the unchanged period even if it did not follow at all, so the peak
  // rule can miss there only where near-equal peaks trade places: a miss here says the dance has
  // no stable dominant period, not that it ignored the change.
  double control_stretch = 0;
  // The second control (0: none): the song with this many milliseconds of silence in front
  // (eval_songs.hpp, heard_later). Nothing in the music changes, so a dance that keeps its
  // period passes; a miss says that where the descriptor frames fall moves the dance.
  double delay_control_ms = 0;
  // More tempo changes for the same test (`eval --extra-stretch`; none: not run), counted apart
  // from `stretch`'s, which the target is stated on. The peak rule is decided by which of
  // near-equal peaks wins, so a count at one change can be a good or a bad draw: what a dance
  // reaches at the changes beside it too is its own.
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
  StyleJudgeReport style_judge;
  double medley_seconds = 0;  // of each song (0: no medleys)
  std::vector<MedleyReport> medleys;
};

// The condition names, in table order.
const std::vector<std::string>& evaluation_conditions();

// Which of the report's tempo tests: the change (SongReport::tempo_changes), its control at
// +-1% (control_changes), the song heard later (delay_changes) or the more changes
// (extra_changes).
enum class TempoTest { change, control, delay, extra };
// Which songs to count: all, the data's unheard songs, or those given with --song (SongReport::given).
enum class SongSet { all, data, given };
// The verdicts of one test summed over a set of songs (metrics::TempoFollowing::add); with
// `stretch` > 0, only the changes of that size (factors 1 +- stretch).
metrics::TempoFollowing tempo_following(const EvaluationReport& report, TempoTest test = TempoTest::change, SongSet songs = SongSet::all,
                                        double stretch = 0);

std::string evaluation_summary_markdown(const EvaluationReport& report);
// Writes report.md, report.json and report.html under folder (created), each atomically.
void write_evaluation_report(const std::string& folder, const EvaluationReport& report);

}  // namespace groovenet::cli
