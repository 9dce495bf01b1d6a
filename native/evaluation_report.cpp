#include "evaluation_report.hpp"

#include "text_files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace groovenet::cli {
namespace {
using json = nlohmann::json;

struct Table {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "—";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

// "1.920 (0.96)": the runner-up peak's period and its height over the chosen peak's; "—" when
// there is none, or the chosen peak's height is not positive (no ratio to read).
std::string runner_up(const metrics::Periodicity& p) {
  if (!(p.runner_up_period_s > 0) || !(p.strength > 0)) return "—";
  return fixed(p.runner_up_period_s, 3) + " (" + fixed(p.runner_up_strength / p.strength, 2) + ")";
}

std::string yes_no(bool value) { return value ? "yes" : "no"; }
// A verdict that may not have been made: "—", not a "no".
std::string yes_no(std::optional<bool> value) { return value ? yes_no(*value) : "—"; }

// Whole numbers as they are (10), others to a tenth (0.5).
std::string whole_or_tenth(double value) { return fixed(value, std::abs(value - std::round(value)) < 1e-9 ? 0 : 1); }
// A tempo change in percent.
std::string percent(double fraction) { return whole_or_tenth(100 * fraction); }

std::string markdown(const Table& table) {
  std::string out = "### " + table.title + "\n\n|";
  for (const auto& h : table.header) out += " " + h + " |";
  out += "\n|";
  for (std::size_t i = 0; i < table.header.size(); ++i) out += i == 0 ? "---|" : "---:|";
  out += "\n";
  for (const auto& row : table.rows) {
    out += "|";
    for (const auto& cell : row) out += " " + cell + " |";
    out += "\n";
  }
  return out + "\n";
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string html(const Table& table) {
  std::string out = "<h3>" + escape_html(table.title) + "</h3>\n<table><tr>";
  for (const auto& h : table.header) out += "<th>" + escape_html(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : table.rows) {
    out += "<tr>";
    for (const auto& cell : row) out += "<td>" + escape_html(cell) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

double ratio(double value, double reference) { return reference > 0 ? value / reference : NAN; }

const std::vector<metrics::TempoChange>& changes_of(const SongReport& song, TempoTest test) {
  switch (test) {
    case TempoTest::control: return song.control_changes;
    case TempoTest::delay: return song.delay_changes;
    case TempoTest::extra: return song.extra_changes;
    case TempoTest::change: break;
  }
  return song.tempo_changes;
}

bool in_set(const SongReport& song, SongSet set) {
  switch (set) {
    case SongSet::data: return !song.given;
    case SongSet::given: return song.given;
    case SongSet::all: break;
  }
  return true;
}

bool has_given_songs(const EvaluationReport& report) {
  for (const SongReport& song : report.songs)
    if (song.given) return true;
  return false;
}

// "±8% and ±12%": tempo changes as the report's titles name them.
std::string plus_minus_percents(const std::vector<double>& stretches) {
  std::string out;
  for (std::size_t i = 0; i < stretches.size(); ++i)
    out += (i == 0 ? "" : i + 1 == stretches.size() ? " and " : ", ") + std::string("±") + percent(stretches[i]) + "%";
  return out;
}

// " (control ±1%; the song heard 20 ms later)": the header's note of the controls that were run.
std::string controls(const EvaluationReport& report) {
  std::vector<std::string> parts;
  if (report.control_stretch > 0) parts.push_back("control ±" + percent(report.control_stretch) + "%");
  if (report.delay_control_ms > 0) parts.push_back("the song heard " + whole_or_tenth(report.delay_control_ms) + " ms later");
  if (parts.empty()) return "";
  std::string out = " (" + parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) out += "; " + parts[i];
  return out + ")";
}

std::string count_of(int part, int whole) { return std::to_string(part) + " / " + std::to_string(whole); }

// "never" for a switch that did not happen, else seconds to a tenth.
std::string seconds_or_never(std::optional<double> s) { return s ? fixed(*s, 1) : "never"; }
std::string with_seconds(std::optional<double> s) { return s ? fixed(*s, 1) + " s" : "never"; }

// The median switch time, a "never" counting as later than any time.
std::optional<double> median_switch(const std::vector<MedleyReport>& medleys, bool real) {
  std::vector<double> times;
  for (const MedleyReport& m : medleys)
    if (!real || m.real) times.push_back((real ? m.real_switch_s : m.switch_s).value_or(INFINITY));
  if (times.empty()) return std::nullopt;
  std::sort(times.begin(), times.end());
  const std::size_t n = times.size();
  const double median = n % 2 ? times[n / 2] : 0.5 * (times[n / 2 - 1] + times[n / 2]);
  if (!std::isfinite(median)) return std::nullopt;
  return median;
}

void style_tables(const EvaluationReport& report, std::vector<Table>& out) {
  const StyleJudgeReport& j = report.style_judge;
  if (j.k == 0) return;
  const metrics::StyleCrossValidation& cv = j.leave_one_take_out;
  const metrics::StyleCrossValidation& val = j.validation;
  Table judge{"Style judge (the " + std::to_string(j.k) + " nearest of the " + std::to_string(j.reference_clips) + " clips of " + fixed(j.window_s, 0) +
                  " s every " + fixed(j.hop_s, 0) + " s of the " + std::to_string(j.reference_takes) +
                  " training takes' real motion vote, each style's clips weighing as much in all): cross-validated on real motion, leave "
                  "one take out over all " + std::to_string(cv.takes) + " takes: clips " + count_of(cv.clips_correct, cv.clips) + ", takes " +
                  count_of(cv.takes_correct, cv.takes) + " (by their clips' majority); the validation takes against the training takes: clips " +
                  count_of(val.clips_correct, val.clips) + ", takes " + count_of(val.takes_correct, val.takes),
              {"style", "leave one take out: clips recognised", "takes recognised"},
              {}};
  for (const std::string& s : cv.styles) judge.header.push_back("clips judged " + s);
  judge.header.insert(judge.header.end(), {"validation takes: clips recognised", "takes recognised"});
  for (const metrics::StyleAccuracy& a : cv.per_style) {
    std::vector<std::string> row{a.style, count_of(a.clips_correct, a.clips), count_of(a.takes_correct, a.takes)};
    for (int n : a.judged_as) row.push_back(std::to_string(n));
    const auto v = std::find_if(val.per_style.begin(), val.per_style.end(), [&](const metrics::StyleAccuracy& b) { return b.style == a.style; });
    if (v != val.per_style.end() && v->takes > 0) {
      row.push_back(count_of(v->clips_correct, v->clips));
      row.push_back(count_of(v->takes_correct, v->takes));
    } else {
      row.insert(row.end(), {"—", "—"});
    }
    judge.rows.push_back(row);
  }
  if (!cv.takes_without_reference.empty()) {
    judge.title += "; held out, these takes leave no reference of their style, so they cannot be recognised:";
    for (const std::string& take : cv.takes_without_reference) judge.title += " " + take;
  }
  out.push_back(judge);

  // The songs whose style is known (the data's), condition by condition.
  Table summary{"Style of the dances on the unheard songs of the data (each dance judged by the style most of its windows are; speed: the "
                "mean joint speed, against the real dancers of the song's style)",
                {"condition", "songs", "style recognised", "mean joint speed (m/s)", "× real dancers of the style"},
                {}};
  for (const std::string& condition : evaluation_conditions()) {
    int songs = 0, recognised = 0;
    double speed = 0, ratio_sum = 0;
    for (const SongReport& song : report.songs) {
      const auto it = song.styles.find(condition);
      if (song.style.empty() || it == song.styles.end() || it->second.windows == 0) continue;
      ++songs;
      recognised += it->second.style == song.style ? 1 : 0;
      speed += it->second.body_speed;
      const auto real = report.style_judge.real_body_speed.find(song.style);
      ratio_sum += real == report.style_judge.real_body_speed.end() ? NAN : it->second.body_speed / real->second;
    }
    if (songs == 0) continue;
    summary.rows.push_back({condition, std::to_string(songs), count_of(recognised, songs), fixed(speed / songs, 3), fixed(ratio_sum / songs, 2)});
  }
  out.push_back(summary);

  Table per_song{"Style judged per song and condition (the share of its windows judged so)", {"song", "style"}, {}};
  for (const std::string& condition : evaluation_conditions()) per_song.header.push_back(condition);
  per_song.header.insert(per_song.header.end(), {"model: mean joint speed (m/s)", "real dancers of the style (m/s)"});
  for (const SongReport& song : report.songs) {
    std::vector<std::string> row{song.name, song.style.empty() ? "—" : song.style};
    for (const std::string& condition : evaluation_conditions()) {
      const auto it = song.styles.find(condition);
      row.push_back(it == song.styles.end() || it->second.windows == 0 ? "—"
                                                                       : it->second.style + " (" + fixed(it->second.agreement, 2) + ")");
    }
    const auto model = song.styles.find("model");
    const auto real = report.style_judge.real_body_speed.find(song.style);
    row.push_back(model == song.styles.end() ? "—" : fixed(model->second.body_speed, 3));
    row.push_back(real == report.style_judge.real_body_speed.end() ? "—" : fixed(real->second, 3));
    per_song.rows.push_back(row);
  }
  out.push_back(per_song);

  Table speed{"Mean joint speed per style: the model's dances against the real dancers of that style (every take's windows)",
              {"style", "songs", "model (m/s)", "real dancers (m/s)", "model / real"},
              {}};
  for (const auto& [style, real] : report.style_judge.real_body_speed) {
    int songs = 0;
    double sum = 0;
    for (const SongReport& song : report.songs) {
      const auto it = song.styles.find("model");
      if (song.style != style || it == song.styles.end() || it->second.windows == 0) continue;
      ++songs;
      sum += it->second.body_speed;
    }
    speed.rows.push_back({style, std::to_string(songs), songs ? fixed(sum / songs, 3) : "—", fixed(real, 3), songs ? fixed(sum / songs / real, 2) : "—"});
  }
  int songs = 0;
  double sum = 0;
  for (const SongReport& song : report.songs) {
    const auto it = song.styles.find("model");
    if (song.style.empty() || it == song.styles.end() || it->second.windows == 0) continue;
    ++songs;
    sum += it->second.body_speed;
  }
  if (songs)
    speed.rows.push_back({"all (every real window)", std::to_string(songs), fixed(sum / songs, 3), fixed(report.style_judge.real_body_speed_all, 3),
                          fixed(sum / songs / report.style_judge.real_body_speed_all, 2)});
  out.push_back(speed);

  if (report.medley_seconds > 0) {
    Table medley{"Medleys: two unheard songs of different styles joined at a bar line, about " + fixed(report.medley_seconds, 0) +
                     " s of each, danced; the judge on " + fixed(j.window_s, 0) +
                     "-s windows labelled at their end; switch: seconds after the join from which the second song's style holds "
                     "most windows at every later point (never where it was judged before the join already). Median: model " +
                     with_seconds(median_switch(report.medleys, false)) + ", real motion joined " + with_seconds(median_switch(report.medleys, true)),
                 {"medley", "styles", "join (s)", "judged before the join", "model: switch (s)", "real motion joined: switch (s)"},
                 {}};
    for (const MedleyReport& m : report.medleys)
      medley.rows.push_back({m.first + " → " + m.second, m.first_style + " → " + m.second_style, fixed(m.join_s, 1),
                             m.before_join.empty() ? "—" : m.before_join,
                             !m.switch_s && m.before_join == m.second_style ? "never (" + m.second_style + " before the join already)"
                                                                             : seconds_or_never(m.switch_s),
                             m.real ? seconds_or_never(m.real_switch_s) : "—"});
    out.push_back(medley);
  }
}

json cross_validation_json(const metrics::StyleCrossValidation& cv) {
  json j = {{"styles", cv.styles}, {"clips", cv.clips}, {"clips_correct", cv.clips_correct}, {"takes", cv.takes},
            {"takes_correct", cv.takes_correct}, {"takes_without_reference", cv.takes_without_reference}, {"per_style", json::array()}};
  for (const metrics::StyleAccuracy& a : cv.per_style)
    j["per_style"].push_back({{"style", a.style}, {"clips", a.clips}, {"clips_correct", a.clips_correct}, {"takes", a.takes},
                              {"takes_correct", a.takes_correct}, {"judged_as", a.judged_as}});
  return j;
}

json optional_seconds(std::optional<double> s) { return s ? json(*s) : json(nullptr); }

json style_json(const EvaluationReport& report) {
  const StyleJudgeReport& r = report.style_judge;
  json j = {{"window_s", r.window_s}, {"hop_s", r.hop_s}, {"k", r.k}, {"reference_clips", r.reference_clips},
            {"reference_takes", r.reference_takes}, {"leave_one_take_out", cross_validation_json(r.leave_one_take_out)},
            {"validation", cross_validation_json(r.validation)}, {"real_body_speed_m_per_s", r.real_body_speed}, {"real_body_speed_all_m_per_s", r.real_body_speed_all},
            {"medley_seconds", report.medley_seconds}, {"medleys", json::array()},
            {"median_switch_s", optional_seconds(median_switch(report.medleys, false))},
            {"real_median_switch_s", optional_seconds(median_switch(report.medleys, true))}};
  for (const MedleyReport& m : report.medleys)
    j["medleys"].push_back({{"first", m.first}, {"second", m.second}, {"first_style", m.first_style}, {"second_style", m.second_style},
                            {"join_s", m.join_s}, {"seconds", m.seconds}, {"judged_before_join", m.before_join},
                            {"switch_s", optional_seconds(m.switch_s)}, {"real_switch_s", m.real ? optional_seconds(m.real_switch_s) : json(nullptr)},
                            {"window_end_s", m.window_end_s}, {"labels", m.labels}});
  return j;
}

std::vector<Table> tables(const EvaluationReport& report) {
  std::vector<Table> out;
  const bool given = has_given_songs(report);
  // With songs given, the data's unheard songs (the set the targets are stated on) and
  // the given ones are summed apart, so the first table reads as it would without them.
  const auto summary_table = [&](const std::string& title, SongSet set) {
    Table summary{title,
                  {"condition", "songs", "tempo matches", "Beat Align Score", "foot skating (m/s)", "× real data", "jerk (m/s³)", "× real data"},
                  {}};
    for (const std::string& condition : evaluation_conditions()) {
      int songs = 0, matches = 0;
      double bas = 0, skating = 0, jerk = 0;
      for (const SongReport& song : report.songs) {
        if (!in_set(song, set)) continue;
        const auto it = song.conditions.find(condition);
        if (it == song.conditions.end()) continue;
        ++songs;
        matches += it->second.tempo_match ? 1 : 0;
        bas += it->second.beat_align;
        skating += it->second.foot_skating;
        jerk += it->second.jerk;
      }
      if (songs == 0) continue;
      summary.rows.push_back({condition, std::to_string(songs), std::to_string(matches) + " / " + std::to_string(songs), fixed(bas / songs, 3),
                              fixed(skating / songs, 3), fixed(ratio(skating / songs, report.real_foot_skating), 2), fixed(jerk / songs, 1),
                              fixed(ratio(jerk / songs, report.real_jerk), 2)});
    }
    summary.rows.push_back({"real data, all " + std::to_string(report.calibration.takes) + " takes (reference)", "—", "—", "—", fixed(report.real_foot_skating, 3), "1.00",
                            fixed(report.real_jerk, 1), "1.00"});
    out.push_back(summary);
  };
  if (given) {
    summary_table("Summary over the unheard songs of the data", SongSet::data);
    summary_table("Summary over the songs given with --song (outside the data: no real motion of their own)", SongSet::given);
  } else {
    summary_table("Summary over the unheard songs", SongSet::all);
  }
  style_tables(report, out);

  const TempoCalibration& c = report.calibration;
  out.push_back(Table{"Calibration on all " + std::to_string(c.takes) + " takes: real motion against its own song and against another take's song",
                      {"motion", "tempo matches", "Beat Align Score"},
                      {{"real motion, its own song", std::to_string(c.own_matches) + " / " + std::to_string(c.takes), fixed(c.own_beat_align, 3)},
                       {"real motion, another take's song", std::to_string(c.other_matches) + " / " + std::to_string(c.takes), fixed(c.other_beat_align, 3)}}});

  const auto tempo_table = [&](const std::string& title, TempoTest test) {
    Table tempo{title, {"song", "tempo factor", "music period (s)", "changed", "the music follows (peak rule)", "motion period (s)", "changed",
                        "expected", "follows (peak rule)",
                        "motion tempo ratio (fit r)", "follows (whole autocorrelation)", "the unchanged dance takes the music's period",
                        "the unchanged dance time-scaled: period (s)", "time-scaled: follows (peak rule)",
                        "next peak, unchanged / changed: period (s), height over the chosen's"},
                {}};
    for (const SongReport& song : report.songs) {
      const metrics::ClipMetrics& model = song.conditions.at("model");
      const double motion = model.motion_period.period_s;
      for (const metrics::TempoChange& c : changes_of(song, test)) {
        tempo.rows.push_back({song.name, fixed(c.factor, 2), fixed(song.music_period_s, 3), fixed(c.music_period_s, 3),
                              yes_no(c.verdict.music_follows), fixed(motion, 3), fixed(c.motion_period.period_s, 3),
                              fixed(motion / c.factor, 3), yes_no(c.verdict.peak_rule),
                              fixed(c.motion_ratio, 3) + " (" + fixed(c.motion_ratio_fit, 2) + ")",
                              yes_no(c.verdict.whole_autocorrelation), yes_no(model.tempo_match), fixed(c.exact_motion_period_s, 3),
                              yes_no(c.verdict.time_scaled),
                              runner_up(model.motion_period) + " / " + runner_up(c.motion_period)});
      }
    }
    const metrics::TempoFollowing counts = tempo_following(report, test);
    tempo.title += ": peak rule " + std::to_string(counts.peak_rule) + " of " + std::to_string(counts.changes) + ", whole autocorrelation " +
                   std::to_string(counts.whole_autocorrelation) + " of " + std::to_string(counts.changes) +
                   "; on the songs whose unchanged dance takes the music's period, peak rule " + std::to_string(counts.matched_peak_rule) +
                   " of " + std::to_string(counts.matched_changes);
    if (test != TempoTest::delay)
      tempo.title += "; the unchanged dance time-scaled by the factor (a dance that follows exactly), peak rule " +
                     std::to_string(counts.time_scaled_peak_rule) + " of " + std::to_string(counts.changes);
    tempo.title += "; the music's own period (its onset envelope's) by the peak rule " + std::to_string(counts.music_peak_rule) + " of " +
                   std::to_string(counts.changes);
    if (given) {
      const auto apart = [&](SongSet set) {
        const metrics::TempoFollowing c = tempo_following(report, test, set);
        return "peak rule " + std::to_string(c.peak_rule) + " of " + std::to_string(c.changes) + ", whole autocorrelation " +
               std::to_string(c.whole_autocorrelation) + " of " + std::to_string(c.changes) + ", the music's own " +
               std::to_string(c.music_peak_rule) + " of " + std::to_string(c.changes);
      };
      tempo.title += "; apart, the data's unheard songs: " + apart(SongSet::data) + "; the songs given with --song: " + apart(SongSet::given);
    }
    out.push_back(tempo);
  };
  tempo_table("Tempo following when the song is played faster or slower (peak rule: the motion's dominant period within 3% of the "
              "unchanged one / factor; whole autocorrelation: the motion's fitted tempo ratio within 3% of the factor)",
              TempoTest::change);
  if (!report.extra_stretches.empty()) {
    // Each change's own count, so that a model that follows at ±10% only shows as such.
    const auto each = [&](SongSet set) {
      std::string out;
      for (const double stretch : report.extra_stretches) {
        const metrics::TempoFollowing c = tempo_following(report, TempoTest::extra, set, stretch);
        out += std::string(out.empty() ? "" : ", ") + "at ±" + percent(stretch) + "%: peak rule " + std::to_string(c.peak_rule) + " of " +
               std::to_string(c.changes) + " (the music's own " + std::to_string(c.music_peak_rule) + ")";
      }
      return out;
    };
    std::string title = "Tempo following at more tempo changes, counted apart" +
                        (report.stretch > 0 ? " from the ±" + percent(report.stretch) + "% test" : std::string()) +
                        " (the same rules; on these songs near-equal peaks decide the peak rule, so one change's count can be "
                        "its draw, and what holds at the changes beside it too is the dance's)" +
                        (given ? ": the data's unheard songs " + each(SongSet::data) + "; the songs given with --song " + each(SongSet::given)
                               : ": " + each(SongSet::all)) +
                        "; all of them";
    tempo_table(title, TempoTest::extra);
  }
  if (report.control_stretch > 0)
    tempo_table("Control of that test: the same with the song ±" + percent(report.control_stretch) +
                    "% faster or slower, nearly the same dance and within 3% even unchanged, so a miss here is the dominant peak "
                    "jumping between near-equal peaks, not the dance failing to follow",
                TempoTest::control);
  if (report.delay_control_ms > 0)
    tempo_table("Second control: the song heard " + whole_or_tenth(report.delay_control_ms) +
                    " ms later (silence in front), the same music with every descriptor window that much later, so a dance "
                    "that keeps its period passes and a miss is the dance moved by where the descriptor frames fall",
                TempoTest::delay);

  // The beat clock's own tempo, for a model that has one: whether a miss is the clock's or the dance's.
  Table clock{"Beat clock of the model's context: its median period against the music's (match: within 5% of 1/2, 1 or 2 times)",
              {"song", "tempo factor", "music period (s)", "clock period (s)", "clock matches the music", "clock follows the change",
               "motion period (s)"},
              {}};
  int clock_matches = 0, clock_rows = 0, clock_follows = 0, clock_changes = 0;
  for (const SongReport& song : report.songs) {
    if (!song.clock_matches_music) continue;
    const auto add = [&](double factor, double music, double clock_period, bool matches, std::optional<bool> follows, double motion) {
      clock_matches += matches ? 1 : 0;
      ++clock_rows;
      if (follows) {
        clock_follows += *follows ? 1 : 0;
        ++clock_changes;
      }
      clock.rows.push_back({song.name, fixed(factor, 2), fixed(music, 3), fixed(clock_period, 3), yes_no(matches), yes_no(follows), fixed(motion, 3)});
    };
    add(1.0, song.music_period_s, song.clock_period_s, *song.clock_matches_music, std::nullopt, song.conditions.at("model").motion_period.period_s);
    for (const metrics::TempoChange& c : song.tempo_changes)
      add(c.factor, c.music_period_s, c.clock_period_s, c.verdict.clock_matches_music.value_or(false), c.verdict.clock_follows,
          c.motion_period.period_s);
  }
  if (clock_rows) {
    clock.title += ": " + std::to_string(clock_matches) + " of " + std::to_string(clock_rows);
    if (clock_changes) clock.title += "; the clock follows the tempo change within 3%: " + std::to_string(clock_follows) + " of " + std::to_string(clock_changes);
    out.push_back(clock);
  }

  // Without long runs (--long-seconds 0) there is no stability to report: a table of songs that
  // "stayed stable" over no generation at all would pass a test that was never run.
  if (report.long_seconds > 0) {
    Table stability{"Stability over " + fixed(report.long_seconds / 60, 0) +
                        " minutes of generation per song (freezing: energy under 10% of the real median for over 2 s)",
                    {"song", "finite", "joint-frames out of the real range", "longest freeze (s)", "median energy (m/s)", "stable"},
                    {}};
    for (const SongReport& song : report.songs) {
      stability.rows.push_back({song.name, song.long_run.finite ? "yes" : "NO", fixed(100 * song.long_run.out_of_range_fraction, 2) + "%",
                                fixed(song.long_run.longest_freeze_s, 2), fixed(song.long_run_energy_median, 3),
                                song.long_run.stable() ? "yes" : "NO"});
    }
    out.push_back(stability);
  }

  Table distribution{"FID_k and Div_k of kinetic features (" + std::to_string(report.real_windows) + " windows of the real data; Div_k of the real data " +
                         fixed(report.real_diversity, 2) + ")",
                     {"set against the real data", "windows", "FID_k", "Div_k"},
                     {}};
  for (const DistributionRow& row : report.distributions)
    distribution.rows.push_back({row.name, std::to_string(row.windows), fixed(row.fid, 2), fixed(row.diversity, 2)});
  out.push_back(distribution);

  Table songs{"Per song and condition", {"song", "music period (s)", "music BPM", "condition", "motion period (s)", "tempo match", "BAS", "foot skating", "jerk"}, {}};
  for (const SongReport& song : report.songs) {
    for (const std::string& condition : evaluation_conditions()) {
      const auto it = song.conditions.find(condition);
      if (it == song.conditions.end()) continue;
      const metrics::ClipMetrics& m = it->second;
      songs.rows.push_back({song.name, fixed(song.music_period_s, 3), fixed(song.music_bpm, 1), condition, fixed(m.motion_period.period_s, 3),
                            m.tempo_match ? "yes" : "no", fixed(m.beat_align, 3), fixed(m.foot_skating, 3), fixed(m.jerk, 1)});
    }
  }
  out.push_back(songs);
  return out;
}

json clip_json(const metrics::ClipMetrics& m) {
  return {{"seconds", m.seconds}, {"beat_align_score", m.beat_align}, {"motion_period_s", m.motion_period.period_s},
          {"motion_period_strength", m.motion_period.strength}, {"motion_runner_up_period_s", m.motion_period.runner_up_period_s},
          {"motion_runner_up_strength", m.motion_period.runner_up_strength}, {"tempo_match", m.tempo_match}, {"foot_skating_m_per_s", m.foot_skating},
          {"jerk_m_per_s3", m.jerk}, {"finite", m.stability.finite}, {"out_of_range_fraction", m.stability.out_of_range_fraction},
          {"longest_freeze_s", m.stability.longest_freeze_s}};
}

std::string header(const EvaluationReport& report) {
  return "Model `" + report.model + "`, " + fixed(report.fps, 0) + " fps, " + std::to_string(report.gibbs) + " Gibbs iterations per frame, output smoothing " + fixed(report.smoothing.amount, 2) +
         (report.smoothing.order > 1 ? " in " + std::to_string(report.smoothing.order) + " sections" : std::string()) +
         (report.motion_gain.enabled()
              ? ", motion gain " + fixed(report.motion_gain.gain, 2) +
                    (report.motion_gain.per_dimension.empty() ? std::string() : " times gains fitted per dimension") + " about a " +
                    fixed(report.motion_gain.mean_seconds, 1) + "-s mean"
              : std::string()) +
         (report.foot_contact_height_m > 0 ? ", foot-contact clean-up below " + fixed(100 * report.foot_contact_height_m, 1) + " cm"
                                           : std::string()) +
         "; clips of up to " +
         fixed(report.seconds, 0) + " s per song and condition; tempo changes of ±" + percent(report.stretch) + "%" +
         (report.extra_stretches.empty() ? std::string() : " and, counted apart, " + plus_minus_percents(report.extra_stretches)) +
         controls(report) +
         (report.stretch_engine == kExactStretch ? std::string(" without a stretcher (the unchanged song's descriptors read at the changed times)")
                                           : " by Rubber Band's " + report.stretch_engine + " engine") +
         ", each danced over the span of music that the unchanged clip covers.\n\n";
}
}  // namespace

const std::vector<std::string>& evaluation_conditions() {
  static const std::vector<std::string> names = {"real motion", "real motion of another take", "model", "model, another song's descriptors",
                                                 "model, context zeroed"};
  return names;
}

metrics::TempoFollowing tempo_following(const EvaluationReport& report, TempoTest test, SongSet set, double stretch) {
  metrics::TempoFollowing counts;
  for (const SongReport& song : report.songs) {
    if (!in_set(song, set)) continue;
    const auto model = song.conditions.find("model");
    const bool matched = model != song.conditions.end() && model->second.tempo_match;
    for (const metrics::TempoChange& c : changes_of(song, test))
      if (!(stretch > 0) || metrics::is_change_of(c.factor, stretch)) counts.add(c.verdict, matched);
  }
  return counts;
}

std::string evaluation_summary_markdown(const EvaluationReport& report) {
  std::string out = "# Evaluation\n\n" + header(report);
  for (const Table& table : tables(report)) out += markdown(table);
  return out;
}

void write_evaluation_report(const std::string& folder, const EvaluationReport& report) {
  namespace fs = std::filesystem;
  fs::create_directories(folder);
  write_file_atomically((fs::path(folder) / "report.md").string(), evaluation_summary_markdown(report));

  json j = {{"model", report.model}, {"fps", report.fps}, {"gibbs", report.gibbs}, {"output_smoothing", report.smoothing.amount}, {"output_smoothing_order", report.smoothing.order},
            {"motion_gain", report.motion_gain.gain}, {"motion_gain_seconds", report.motion_gain.mean_seconds},
            {"motion_gain_per_dimension", report.motion_gain.per_dimension},
            {"foot_cleanup", {{"contact_height_m", report.foot_contact_height_m}}}, {"seconds", report.seconds},
            {"long_seconds", report.long_seconds}, {"stretch", report.stretch}, {"control_stretch", report.control_stretch}, {"delay_control_ms", report.delay_control_ms}, {"extra_stretches", report.extra_stretches}, {"stretch_engine", report.stretch_engine}, {"real_foot_skating_m_per_s", report.real_foot_skating},
            {"real_jerk_m_per_s3", report.real_jerk}, {"real_median_energy_m_per_s", report.real_median_energy},
            {"real_diversity", report.real_diversity},
            {"calibration", {{"takes", report.calibration.takes}, {"own_song_tempo_matches", report.calibration.own_matches},
                             {"other_song_tempo_matches", report.calibration.other_matches},
                             {"own_song_beat_align", report.calibration.own_beat_align},
                             {"other_song_beat_align", report.calibration.other_beat_align}}}, {"real_windows", report.real_windows}, {"songs", json::array()}, {"distributions", json::array()}};
  for (const SongReport& song : report.songs) {
    json s = {{"name", song.name}, {"given", song.given}, {"seconds", song.seconds}, {"music_period_s", song.music_period_s}, {"music_bpm", song.music_bpm},
              {"clock_period_s", song.clock_period_s}, {"conditions", json::object()}, {"tempo_changes", json::array()}};
    // null when no long run was made (--long-seconds 0), as the Markdown leaves out its table.
    s["long_run"] = nullptr;
    if (report.long_seconds > 0)
      s["long_run"] = {{"finite", song.long_run.finite}, {"out_of_range_fraction", song.long_run.out_of_range_fraction},
                       {"longest_freeze_s", song.long_run.longest_freeze_s}, {"median_energy_m_per_s", song.long_run_energy_median},
                       {"stable", song.long_run.stable()}};
    for (const auto& [name, m] : song.conditions) s["conditions"][name] = clip_json(m);
    const auto changes_json = [](const std::vector<metrics::TempoChange>& changes) {
      json out = json::array();
      for (const metrics::TempoChange& c : changes)
        out.push_back({{"factor", c.factor}, {"music_period_s", c.music_period_s}, {"motion_period_s", c.motion_period.period_s},
                       {"motion_tempo_ratio", c.motion_ratio}, {"motion_tempo_ratio_fit", c.motion_ratio_fit},
                       {"clock_period_s", c.clock_period_s}, {"exact_motion_period_s", c.exact_motion_period_s},
                       {"motion_period_strength", c.motion_period.strength}, {"motion_runner_up_period_s", c.motion_period.runner_up_period_s},
                       {"motion_runner_up_strength", c.motion_period.runner_up_strength}});
      return out;
    };
    s["tempo_changes"] = changes_json(song.tempo_changes);
    s["control_tempo_changes"] = changes_json(song.control_changes);
    s["delay_changes"] = changes_json(song.delay_changes);
    s["extra_tempo_changes"] = changes_json(song.extra_changes);
    s["style"] = song.style;
    s["styles"] = json::object();
    for (const auto& [name, v] : song.styles)
      s["styles"][name] = {{"style", v.style}, {"agreement", v.agreement}, {"windows", v.windows}, {"body_speed_m_per_s", v.body_speed}};
    s["autocorrelations"] = json::array();
    for (const ChartSeries& curve : song.autocorrelations) s["autocorrelations"].push_back({{"name", curve.name}, {"lag_s", curve.x}, {"r", curve.y}});
    j["songs"].push_back(s);
  }
  for (const DistributionRow& row : report.distributions)
    j["distributions"].push_back({{"name", row.name}, {"fid_k", row.fid}, {"div_k", row.diversity}, {"windows", row.windows}});
  j["style"] = style_json(report);
  write_file_atomically((fs::path(folder) / "report.json").string(), j.dump(1) + "\n");

  std::string page =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>GrooveNet evaluation</title>\n"
      "<style>body{font:14px system-ui,sans-serif;margin:2em;max-width:1100px}table{border-collapse:collapse;margin-bottom:1.5em}"
      "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
      "svg{max-width:100%;height:auto}</style></head><body>\n<h1>Evaluation</h1>\n<p>" +
      escape_html(header(report)) + "</p>\n";
  for (const Table& table : tables(report)) page += html(table);
  page += "<h2>Periodicity per song</h2>\n<p>Autocorrelation of the music's onset envelope and of the motion's kinematic envelope over the lags the periodicity rules read, " +
          fixed(metrics::kMinPeriodS, 2) + " to " + fixed(metrics::kMaxPeriodS, 0) + " s: a dance that follows the music peaks where the music does (or at twice or half its lag). The dances to the song played faster and slower are drawn at their lags times the tempo factor: where such a dance followed, its peaks fall on the unchanged dance's.</p>\n";
  for (const SongReport& song : report.songs) page += line_chart_svg(song.name + ": autocorrelation", "lag (s)", song.autocorrelations) + "\n";
  page += "</body></html>\n";
  write_file_atomically((fs::path(folder) / "report.html").string(), page);
}

}  // namespace groovenet::cli
