// The report of `groovenet eval`: the tempo test at +-10%, the same at more changes
// (--extra-stretch, each change counted on its own), its control at +-1% and the control of the
// song heard later, each in its own table with the verdicts that core/metrics' rules gave
// (tests/core/test_metrics_tempo_following.cpp tests the rules), and the JSON report keeps every
// set of changes, with the unchanged dance time-scaled by each factor counted beside them.
#include "evaluation_report.hpp"
#include "temporary_folder.hpp"
#include "text_files.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace groovenet;
using namespace groovenet::cli;

namespace {
// The report.json that write_evaluation_report wrote into `folder`.
nlohmann::json report_json(const test::TemporaryFolder& folder) {
  return nlohmann::json::parse(read_text_file((folder.path / "report.json").string()));
}

// exact_period_s: the unchanged dance time-scaled by the factor, the test's positive control.
// The music's period (0.5 s unchanged) follows unless music_period_s is given.
metrics::TempoChange change(double factor, double motion_period_s, double motion_ratio, double exact_period_s, double music_period_s = 0) {
  metrics::TempoChange c;
  c.exact_motion_period_s = exact_period_s;
  c.factor = factor;
  c.music_period_s = music_period_s > 0 ? music_period_s : 0.5 / factor;
  c.motion_period.period_s = motion_period_s;
  c.motion_ratio = motion_ratio;
  c.motion_ratio_fit = 0.9;
  return c;
}

SongReport song(const std::string& name, double motion_period_s, bool takes_music_period) {
  SongReport s;
  s.name = name;
  s.music_period_s = 0.5;
  s.conditions["model"].motion_period.period_s = motion_period_s;
  s.conditions["model"].tempo_match = takes_music_period;
  return s;
}

// Every change of the report judged against its song's unchanged dance, as eval judges them.
EvaluationReport& judged(EvaluationReport& report) {
  for (SongReport& s : report.songs) {
    const metrics::UnchangedTempo unchanged{s.conditions["model"].motion_period.period_s, s.music_period_s, s.clock_period_s};
    for (auto* changes : {&s.tempo_changes, &s.control_changes, &s.delay_changes, &s.extra_changes})
      for (metrics::TempoChange& c : *changes) c.verdict = metrics::judge_tempo_change(c, unchanged);
  }
  return report;
}

// Two songs whose dances are at 1.0 s and 2.0 s; only B's takes the music's period. At +-10%: A
// follows at 1.1 by both rules; at 0.9 its peak jumps to the bar (2.2 s) while its whole
// autocorrelation follows; B follows at 1.1 and misses at 0.9 by both. The control: A's peak
// jumps at 0.99 (0.5 s), the rest follow. The unchanged dances time-scaled follow, except A's at
// 0.9, whose peak jumps to the bar as well. The music's own period follows everywhere but in B's
// song at 0.9, where its onset envelope's peak jumps to the bar (1.111 s against 0.556).
EvaluationReport report_with_control(double control_stretch) {
  EvaluationReport report;
  report.model = "m.gnm";
  report.fps = 25;
  report.stretch = 0.1;
  report.control_stretch = control_stretch;
  SongReport a = song("A", 1.0, false);
  a.tempo_changes = {change(1.1, 1.0 / 1.1, 1.1, 1.0 / 1.1), change(0.9, 2.2, 0.905, 2.2)};
  a.control_changes = {change(1.01, 0.99, 1.01, 1.0 / 1.01), change(0.99, 0.5, 0.99, 1.0 / 0.99)};
  SongReport b = song("B", 2.0, true);
  b.tempo_changes = {change(1.1, 1.83, 1.09, 2.0 / 1.1), change(0.9, 2.0, 1.0, 2.0 / 0.9, 1.0 / 0.9)};
  b.control_changes = {change(1.01, 1.985, 1.012, 2.0 / 1.01), change(0.99, 2.01, 0.992, 2.0 / 0.99)};
  report.songs = {a, b};
  return judged(report);
}
}  // namespace

TEST_CASE("the test and its control are counted apart by both rules") {
  const EvaluationReport report = report_with_control(0.01);
  const metrics::TempoFollowing test = tempo_following(report);
  CHECK(test.changes == 4);
  CHECK(test.peak_rule == 2);
  CHECK(test.whole_autocorrelation == 3);
  CHECK(test.matched_changes == 2);  // B's
  CHECK(test.matched_peak_rule == 1);
  CHECK(test.time_scaled_peak_rule == 3);  // all but A's at 0.9
  CHECK(test.music_peak_rule == 3);  // all but B's song at 0.9
  const metrics::TempoFollowing control = tempo_following(report, TempoTest::control);
  CHECK(control.changes == 4);
  CHECK(control.peak_rule == 3);
  CHECK(control.whole_autocorrelation == 4);
  CHECK(control.matched_changes == 2);
  CHECK(control.matched_peak_rule == 2);
  CHECK(control.time_scaled_peak_rule == 4);
  CHECK(control.music_peak_rule == 4);
}

TEST_CASE("the report shows the control in its own table, and only when it was run") {
  const std::string with = evaluation_summary_markdown(report_with_control(0.01));
  CHECK(with.find("tempo changes of ±10% (control ±1%) by Rubber Band's finer engine, each danced over the span of music that the "
                  "unchanged clip covers.") != std::string::npos);
  CHECK(with.find("within 3% of the factor): peak rule 2 of 4, whole autocorrelation 3 of 4; on the songs whose unchanged dance "
                  "takes the music's period, peak rule 1 of 2; the unchanged dance time-scaled by the factor (a dance that follows "
                  "exactly), peak rule 3 of 4; the music's own period (its onset envelope's) by the peak rule 3 of 4\n") != std::string::npos);
  const std::size_t control = with.find("### Control of that test: the same with the song ±1% faster or slower");
  REQUIRE(control != std::string::npos);
  CHECK(with.find("not the dance failing to follow: peak rule 3 of 4, whole autocorrelation 4 of 4; on the songs whose unchanged "
                  "dance takes the music's period, peak rule 2 of 2; the unchanged dance time-scaled by the factor (a dance that "
                  "follows exactly), peak rule 4 of 4; the music's own period (its onset envelope's) by the peak rule 4 of 4\n", control) !=
        std::string::npos);
  // A's jump at 0.99 is a row of the control's table: expected 1.010 s, found 0.500 s; the
  // unchanged dance time-scaled peaks at 1.010 s and follows.
  CHECK(with.find("| A | 0.99 | 0.500 | 0.505 | yes | 1.000 | 0.500 | 1.010 | no | 0.990 (0.90) | yes | no | 1.010 | yes |", control) !=
        std::string::npos);
  // A's time-scaled dance at 0.9 misses with it: a row of the test's table.
  CHECK(with.find("| A | 0.90 | 0.500 | 0.556 | yes | 1.000 | 2.200 | 1.111 | no | 0.905 (0.90) | yes | no | 2.200 | no |") < control);
  // B's song at 0.9: the music's own period jumps to the bar, and the row says so.
  CHECK(with.find("| B | 0.90 | 0.500 | 1.111 | no | 2.000 | 2.000 | 2.222 | no |") < control);

  // A change finer than a whole percent is named to a tenth.
  CHECK(evaluation_summary_markdown(report_with_control(0.005)).find("tempo changes of ±10% (control ±0.5%) by Rubber Band's") != std::string::npos);
  // The engine that stretched is named (time_stretch.hpp).
  EvaluationReport older = report_with_control(0.01);
  older.stretch_engine = "faster";
  CHECK(evaluation_summary_markdown(older).find("(control ±1%) by Rubber Band's faster engine, each danced") != std::string::npos);
  older.stretch_engine = "exact";
  CHECK(evaluation_summary_markdown(older).find("(control ±1%) without a stretcher (the unchanged song's descriptors read at the "
                                                "changed times), each danced") != std::string::npos);

  const std::string without = evaluation_summary_markdown(report_with_control(0.0));
  CHECK(without.find("Control of that test") == std::string::npos);
  CHECK(without.find("(control") == std::string::npos);
}

namespace {
// The song heard 20 ms later: A keeps its period (1.01 s against 1.0), B's peak jumps to the
// beat (1.0 s against 2.0); there is no time-scaled dance to compare with.
EvaluationReport report_with_delay(double delay_ms) {
  EvaluationReport report = report_with_control(0.01);
  report.delay_control_ms = delay_ms;
  report.songs[0].delay_changes = {change(1.0, 1.01, 1.0, NAN)};
  report.songs[1].delay_changes = {change(1.0, 1.0, 0.99, NAN)};
  return judged(report);
}
}  // namespace

TEST_CASE("the song heard later is counted as a third test, with no positive control") {
  const EvaluationReport report = report_with_delay(20);
  const metrics::TempoFollowing delay = tempo_following(report, TempoTest::delay);
  CHECK(delay.changes == 2);
  CHECK(delay.peak_rule == 1);              // A's 1.01 s is within 3% of 1.0; B's 1.0 s is not 2.0
  CHECK(delay.whole_autocorrelation == 2);  // ratios 1.0 and 0.99
  CHECK(delay.matched_changes == 1);        // B's
  CHECK(delay.matched_peak_rule == 0);
  CHECK(delay.time_scaled_peak_rule == 0);
  // The other tests' counts are not changed by it.
  CHECK(tempo_following(report).peak_rule == 2);
  CHECK(tempo_following(report, TempoTest::control).peak_rule == 3);

  const std::string md = evaluation_summary_markdown(report);
  CHECK(md.find("tempo changes of ±10% (control ±1%; the song heard 20 ms later) by Rubber Band's finer engine") != std::string::npos);
  const std::size_t table = md.find("### Second control: the song heard 20 ms later (silence in front)");
  REQUIRE(table != std::string::npos);
  CHECK(md.find("where the descriptor frames fall: peak rule 1 of 2, whole autocorrelation 2 of 2; on the songs whose unchanged dance "
                "takes the music's period, peak rule 0 of 1; the music's own period (its onset envelope's) by the peak rule 2 of 2\n",
                table) != std::string::npos);
  // B's row: expected 2.000 s, found 1.000 s; the time-scaled columns are empty, not a miss.
  CHECK(md.find("| B | 1.00 | 0.500 | 0.500 | yes | 2.000 | 1.000 | 2.000 | no | 0.990 (0.90) | yes | yes | — | — |", table) != std::string::npos);
  // A delay finer than a whole millisecond is named to a tenth; without it there is no table.
  CHECK(evaluation_summary_markdown(report_with_delay(2.5)).find("(control ±1%; the song heard 2.5 ms later)") != std::string::npos);
  const std::string without = evaluation_summary_markdown(report_with_delay(0));
  CHECK(without.find("Second control") == std::string::npos);
  CHECK(without.find("ms later") == std::string::npos);
  EvaluationReport delay_only = report_with_delay(20);
  delay_only.control_stretch = 0;
  CHECK(evaluation_summary_markdown(delay_only).find("tempo changes of ±10% (the song heard 20 ms later) by") != std::string::npos);
}

TEST_CASE("the JSON report keeps the controls' changes beside the test's") {
  const test::TemporaryFolder folder("groovenet-eval-report");
  write_evaluation_report(folder.path.string(), report_with_control(0.01));
  const nlohmann::json j = report_json(folder);
  CHECK(j["stretch"].get<double>() == doctest::Approx(0.1));
  CHECK(j["control_stretch"].get<double>() == doctest::Approx(0.01));
  CHECK(j["stretch_engine"].get<std::string>() == "finer");
  CHECK_FALSE(j.contains("tempo_lock"));
  REQUIRE(j["songs"].size() == 2);
  const nlohmann::json& a = j["songs"][0];
  REQUIRE(a["tempo_changes"].size() == 2);
  REQUIRE(a["control_tempo_changes"].size() == 2);
  CHECK(a["control_tempo_changes"][1]["factor"].get<double>() == doctest::Approx(0.99));
  CHECK(a["control_tempo_changes"][1]["motion_period_s"].get<double>() == doctest::Approx(0.5));
  CHECK(a["tempo_changes"][1]["motion_period_s"].get<double>() == doctest::Approx(2.2));
  CHECK(a["tempo_changes"][1]["exact_motion_period_s"].get<double>() == doctest::Approx(2.2));
  CHECK(a["control_tempo_changes"][1]["exact_motion_period_s"].get<double>() == doctest::Approx(1.0 / 0.99));
  CHECK(a["delay_changes"].empty());
  CHECK(j["delay_control_ms"].get<double>() == 0.0);

  write_evaluation_report(folder.path.string(), report_with_delay(20));
  const nlohmann::json k = report_json(folder);
  CHECK(k["delay_control_ms"].get<double>() == doctest::Approx(20));
  REQUIRE(k["songs"][1]["delay_changes"].size() == 1);
  CHECK(k["songs"][1]["delay_changes"][0]["factor"].get<double>() == doctest::Approx(1.0));
  CHECK(k["songs"][1]["delay_changes"][0]["motion_period_s"].get<double>() == doctest::Approx(1.0));
  CHECK(k["songs"][1]["delay_changes"][0]["exact_motion_period_s"].is_null());  // no time-scaled dance
}

TEST_CASE("stability is reported only when long runs were made") {
  EvaluationReport report = report_with_control(0.01);
  report.long_seconds = 0;
  CHECK(evaluation_summary_markdown(report).find("Stability over") == std::string::npos);
  report.long_seconds = 600;
  report.songs[0].long_run.longest_freeze_s = 2.5;  // A froze: not stable
  const std::string with = evaluation_summary_markdown(report);
  CHECK(with.find("### Stability over 10 minutes of generation per song") != std::string::npos);
  CHECK(with.find("| A | yes | 0.00% | 2.50 | 0.000 | NO |") != std::string::npos);
  CHECK(with.find("| B | yes | 0.00% | 0.00 | 0.000 | yes |") != std::string::npos);

  const test::TemporaryFolder folder("groovenet-eval-stability");
  write_evaluation_report(folder.path.string(), report);
  nlohmann::json j = report_json(folder);
  CHECK(j["songs"][0]["long_run"]["stable"].get<bool>() == false);
  CHECK(j["songs"][0]["long_run"]["longest_freeze_s"].get<double>() == doctest::Approx(2.5));
  report.long_seconds = 0;
  write_evaluation_report(folder.path.string(), report);
  j = report_json(folder);
  CHECK(j["songs"][0]["long_run"].is_null());
}

TEST_CASE("the autocorrelation plots are kept in the JSON report") {
  const ChartSeries a{"unchanged", {0.28, 0.32, 0.36, 0.40}, {-0.1, 0.2, 0.5, 0.95}};
  const ChartSeries b{"faster", {0.25, 0.30, 0.35, 0.40}, {0.0, -0.2, 0.3, 0.92}};
  EvaluationReport report = report_with_control(0.01);
  report.songs[0].autocorrelations = {a, b};
  const test::TemporaryFolder folder("groovenet-eval-curves");
  write_evaluation_report(folder.path.string(), report);
  const nlohmann::json j = report_json(folder);
  const nlohmann::json& curves = j["songs"][0]["autocorrelations"];
  REQUIRE(curves.size() == 2);
  CHECK(curves[1]["name"].get<std::string>() == "faster");
  REQUIRE(curves[1]["lag_s"].size() == b.x.size());
  CHECK(curves[1]["lag_s"][0].get<double>() == doctest::Approx(b.x[0]));
  CHECK(curves[1]["r"][3].get<double>() == doctest::Approx(b.y[3]));
  CHECK(j["songs"][1]["autocorrelations"].empty());
}

TEST_CASE("the tempo table gives each dance's runner-up peak beside the one the rule chose") {
  EvaluationReport report = report_with_control(0.01);
  // A's unchanged dance: 1.0 s chosen at 0.15, the bar 2.0 s at 0.144 (0.96 of it); at 1.1 the
  // changed dance's runner-up 1.818 s at 0.9 of its 0.14. B's has no other peak.
  metrics::Periodicity& a = report.songs[0].conditions["model"].motion_period;
  a.strength = 0.15;
  a.runner_up_period_s = 2.0;
  a.runner_up_strength = 0.144;
  metrics::TempoChange& faster = report.songs[0].tempo_changes[0];
  faster.motion_period.strength = 0.14;
  faster.motion_period.runner_up_period_s = 1.818;
  faster.motion_period.runner_up_strength = 0.126;
  report.songs[1].conditions["model"].motion_period.strength = 0.2;
  const std::string md = evaluation_summary_markdown(report);
  CHECK(md.find("next peak, unchanged / changed: period (s), height over the chosen's") != std::string::npos);
  CHECK(md.find("| yes | 2.000 (0.96) / 1.818 (0.90) |") != std::string::npos);
  CHECK(md.find("| 2.000 (0.96) / — |") != std::string::npos);  // A at 0.9: no runner-up recorded
  CHECK(md.find("| — / — |") != std::string::npos);            // B

  const test::TemporaryFolder folder("groovenet-eval-runner-up");
  write_evaluation_report(folder.path.string(), report);
  const nlohmann::json j = report_json(folder);
  CHECK(j["songs"][0]["conditions"]["model"]["motion_runner_up_period_s"].get<double>() == doctest::Approx(2.0));
  CHECK(j["songs"][0]["tempo_changes"][0]["motion_runner_up_strength"].get<double>() == doctest::Approx(0.126));
  CHECK(j["songs"][0]["tempo_changes"][0]["motion_period_strength"].get<double>() == doctest::Approx(0.14));
}

TEST_CASE("songs given with --song are counted apart from the data's unheard songs, and with them") {
  EvaluationReport report = report_with_control(0.01);
  // Without given songs the report reads as it always has: one summary over every song.
  const std::string plain = evaluation_summary_markdown(report);
  CHECK(plain.find("### Summary over the unheard songs\n") != std::string::npos);
  CHECK(plain.find("songs given") == std::string::npos);

  // C, a song of one's own: its dance follows at 1.1 and misses at 0.9 by the peak rule; it
  // takes the music's period; the model danced it with a BAS of 0.4 (A and B: 0.2).
  report.songs[0].conditions["model"].beat_align = 0.2;
  report.songs[1].conditions["model"].beat_align = 0.2;
  SongReport c = song("C", 0.5, true);
  c.given = true;
  c.conditions["model"].beat_align = 0.4;
  c.tempo_changes = {change(1.1, 0.5 / 1.1, 1.1, 0.5 / 1.1), change(0.9, 0.25, 0.9, 0.5 / 0.9)};
  c.control_changes = {change(1.01, 0.5 / 1.01, 1.01, 0.5 / 1.01), change(0.99, 0.5 / 0.99, 0.99, 0.5 / 0.99)};
  report.songs.push_back(c);
  judged(report);

  const metrics::TempoFollowing all = tempo_following(report);
  const metrics::TempoFollowing data = tempo_following(report, TempoTest::change, SongSet::data);
  const metrics::TempoFollowing given = tempo_following(report, TempoTest::change, SongSet::given);
  CHECK(all.changes == 6);
  CHECK(all.peak_rule == 3);
  CHECK(data.changes == 4);
  CHECK(data.peak_rule == 2);  // as without C
  CHECK(data.whole_autocorrelation == 3);
  CHECK(given.changes == 2);
  CHECK(given.peak_rule == 1);
  CHECK(given.whole_autocorrelation == 2);
  CHECK(tempo_following(report, TempoTest::control, SongSet::given).peak_rule == 2);

  const std::string md = evaluation_summary_markdown(report);
  // Two summaries: the data's songs (A and B, BAS 0.200) and the given one (C, BAS 0.400).
  const std::size_t data_summary = md.find("### Summary over the unheard songs of the data\n");
  const std::size_t given_summary = md.find("### Summary over the songs given with --song (outside the data: no real motion of their own)\n");
  REQUIRE(data_summary != std::string::npos);
  REQUIRE(given_summary != std::string::npos);
  CHECK(md.find("| model | 2 | 1 / 2 | 0.200 |", data_summary) < given_summary);
  CHECK(md.find("| model | 1 | 1 / 1 | 0.400 |", given_summary) != std::string::npos);
  CHECK(md.find("### Summary over the unheard songs\n") == std::string::npos);
  // The test's title gives the counts over all songs, then apart.
  CHECK(md.find("exactly), peak rule 5 of 6; the music's own period (its onset envelope's) by the peak rule 5 of 6; apart, the data's "
                "unheard songs: peak rule 2 of 4, whole autocorrelation 3 of 4, the music's own 3 of 4; the songs given with --song: peak "
                "rule 1 of 2, whole autocorrelation 2 of 2, the music's own 2 of 2\n") != std::string::npos);

  const test::TemporaryFolder folder("groovenet-eval-given");
  write_evaluation_report(folder.path.string(), report);
  const nlohmann::json j = report_json(folder);
  REQUIRE(j["songs"].size() == 3);
  CHECK(j["songs"][0]["given"].get<bool>() == false);
  CHECK(j["songs"][2]["given"].get<bool>() == true);
}

namespace {
// More tempo changes, ±8% and ±12%: A follows both ways at ±8% and misses at 0.88 (its peak
// jumps to the bar); B follows at 1.08 only, and at ±12% both ways. So A and B follow 3 of 4 at
// each change. The music's own period follows everywhere but in B's song at 1.12, where its
// onset envelope's peak jumps to the half beat.
EvaluationReport report_with_extra_changes() {
  EvaluationReport report = report_with_control(0.01);
  report.extra_stretches = {0.08, 0.12};
  report.songs[0].extra_changes = {change(1.08, 1.0 / 1.08, 1.08, 1.0 / 1.08), change(0.92, 1.0 / 0.92, 0.92, 1.0 / 0.92),
                                   change(1.12, 1.0 / 1.12, 1.12, 1.0 / 1.12), change(0.88, 2.0 / 0.88, 0.885, 1.0 / 0.88)};
  report.songs[1].extra_changes = {change(1.08, 2.0 / 1.08, 1.08, 2.0 / 1.08), change(0.92, 1.0, 0.95, 2.0 / 0.92),
                                   change(1.12, 2.0 / 1.12, 1.12, 2.0 / 1.12, 0.25 / 1.12), change(0.88, 2.0 / 0.88, 0.88, 2.0 / 0.88)};
  return judged(report);
}
}  // namespace

TEST_CASE("more tempo changes are counted apart from the test's, each change on its own") {
  const EvaluationReport report = report_with_extra_changes();
  const metrics::TempoFollowing all = tempo_following(report, TempoTest::extra);
  CHECK(all.changes == 8);
  CHECK(all.peak_rule == 6);
  CHECK(all.whole_autocorrelation == 7);  // B's 0.95 at 0.92 is 3.3% off
  CHECK(all.time_scaled_peak_rule == 8);
  CHECK(all.music_peak_rule == 7);
  const metrics::TempoFollowing at8 = tempo_following(report, TempoTest::extra, SongSet::all, 0.08);
  CHECK(at8.changes == 4);
  CHECK(at8.peak_rule == 3);  // B's 1.0 s at 0.92 is the beat, not the 2.17-s bar
  const metrics::TempoFollowing at12 = tempo_following(report, TempoTest::extra, SongSet::all, 0.12);
  CHECK(at12.changes == 4);
  CHECK(at12.peak_rule == 3);  // A's 2.27 s at 0.88
  CHECK(tempo_following(report, TempoTest::extra, SongSet::all, 0.1).changes == 0);
  // The test's own count is not changed by them.
  CHECK(tempo_following(report).changes == 4);
  CHECK(tempo_following(report).peak_rule == 2);

  const std::string md = evaluation_summary_markdown(report);
  CHECK(md.find("tempo changes of ±10% and, counted apart, ±8% and ±12% (control ±1%) by Rubber Band's finer engine") != std::string::npos);
  const std::size_t table = md.find("### Tempo following at more tempo changes, counted apart from the ±10% test");
  REQUIRE(table != std::string::npos);
  CHECK(md.find("the dance's): at ±8%: peak rule 3 of 4 (the music's own 4), at ±12%: peak rule 3 of 4 (the music's own 3); all of "
                "them: peak rule 6 of 8, whole autocorrelation 7 of 8",
                table) != std::string::npos);
  // After the test's table, before the control's.
  CHECK(md.find("### Tempo following when the song is played faster or slower") < table);
  CHECK(md.find("### Control of that test") > table);
  CHECK(md.find("| A | 0.88 | 0.500 | 0.568 | yes | 1.000 | 2.273 | 1.136 | no | 0.885 (0.90) | yes | no | 1.136 | yes |", table) != std::string::npos);
  // With songs given, each change is counted on the data's songs and on the given ones apart.
  EvaluationReport with_given = report_with_extra_changes();
  with_given.songs[1].given = true;
  CHECK(evaluation_summary_markdown(with_given)
            .find("the dance's): the data's unheard songs at ±8%: peak rule 2 of 2 (the music's own 2), at ±12%: peak rule 1 of 2 (the "
                  "music's own 2); the songs given with --song at ±8%: peak rule 1 of 2 (the music's own 2), at ±12%: peak rule 2 of 2 (the "
                  "music's own 1); all of them: peak rule 6 of 8") != std::string::npos);
  // Three changes are listed with commas; none, and there is no table.
  EvaluationReport three = report_with_extra_changes();
  three.extra_stretches = {0.05, 0.08, 0.12};
  CHECK(evaluation_summary_markdown(three).find("counted apart, ±5%, ±8% and ±12% (control") != std::string::npos);
  const std::string without = evaluation_summary_markdown(report_with_control(0.01));
  CHECK(without.find("more tempo changes") == std::string::npos);
  CHECK(without.find("counted apart") == std::string::npos);

  const test::TemporaryFolder folder("groovenet-eval-extra");
  write_evaluation_report(folder.path.string(), report);
  const nlohmann::json j = report_json(folder);
  REQUIRE(j["extra_stretches"].size() == 2);
  CHECK(j["extra_stretches"][1].get<double>() == doctest::Approx(0.12));
  REQUIRE(j["songs"][1]["extra_tempo_changes"].size() == 4);
  CHECK(j["songs"][1]["extra_tempo_changes"][1]["motion_period_s"].get<double>() == doctest::Approx(1.0));
  CHECK(j["songs"][1]["tempo_changes"].size() == 2);
}

TEST_CASE("the beat clock's table gives its verdicts, and is left out for a model without one") {
  EvaluationReport report = report_with_control(0.01);
  CHECK(evaluation_summary_markdown(report).find("Beat clock") == std::string::npos);
  // A's clock at the music's 0.5 s: it follows at 1.1, and slips to the bar at 0.9, where it
  // still matches the music's tempo (twice its period).
  SongReport& a = report.songs[0];
  a.clock_period_s = 0.5;
  a.clock_matches_music = true;
  a.tempo_changes[0].clock_period_s = 0.5 / 1.1;
  a.tempo_changes[1].clock_period_s = 1.0 / 0.9;
  judged(report);
  const std::string md = evaluation_summary_markdown(report);
  const std::size_t table = md.find("### Beat clock of the model's context: its median period against the music's (match: within 5% of "
                                    "1/2, 1 or 2 times): 3 of 3; the clock follows the tempo change within 3%: 1 of 2\n");
  REQUIRE(table != std::string::npos);
  CHECK(md.find("| A | 1.00 | 0.500 | 0.500 | yes | — | 1.000 |", table) != std::string::npos);
  CHECK(md.find("| A | 1.10 | 0.455 | 0.455 | yes | yes | 0.909 |", table) != std::string::npos);
  CHECK(md.find("| A | 0.90 | 0.556 | 1.111 | yes | no | 2.200 |", table) != std::string::npos);
  CHECK(md.find("| B |", table) > md.find("###", table + 1));  // B's dance had no clock
}

TEST_CASE("the style tables: the judge's cross-validation, the style recognised per condition, speeds and medleys") {
  EvaluationReport report = report_with_control(0);
  report.songs[0].name = "DANCE_C_1";
  report.songs[0].style = "C";
  report.songs[0].styles["model"] = {"W", 0.75, 8, 0.3};
  report.songs[0].styles["model, another song's descriptors"] = {"W", 1.0, 8, 0.3};
  report.songs[1].name = "DANCE_W_28";
  report.songs[1].style = "W";
  report.songs[1].styles["model"] = {"W", 0.5, 8, 0.5};
  report.songs[1].styles["model, another song's descriptors"] = {"C", 0.6, 8, 0.4};
  report.songs[1].styles["real motion"] = {"W", 0.9, 8, 0.8};
  StyleJudgeReport& j = report.style_judge;
  j.window_s = 8;
  j.hop_s = 2;
  j.k = 10;
  j.reference_clips = 300;
  j.reference_takes = 34;
  j.real_body_speed = {{"C", 0.6}, {"W", 1.0}};
  j.real_body_speed_all = 0.8;
  metrics::StyleCrossValidation& cv = j.leave_one_take_out;
  cv.styles = {"C", "W"};
  cv.per_style = {{"C", 10, 7, 2, 1, {7, 3}}, {"W", 20, 18, 3, 3, {2, 18}}};
  cv.clips = 30;
  cv.clips_correct = 25;
  cv.takes = 5;
  cv.takes_correct = 4;
  j.validation.styles = {"C", "W"};
  j.validation.per_style = {{"C", 4, 4, 1, 1, {4, 0}}, {"W", 0, 0, 0, 0, {0, 0}}};
  j.validation.clips = j.validation.clips_correct = 4;
  j.validation.takes = j.validation.takes_correct = 1;
  report.medley_seconds = 35;
  MedleyReport m;
  m.first = "DANCE_W_28";
  m.second = "DANCE_C_1";
  m.first_style = "W";
  m.second_style = "C";
  m.join_s = 35.2;
  m.before_join = "W";
  m.switch_s = 6.0;
  MedleyReport never = m;
  never.switch_s.reset();
  never.real = true;
  never.real_switch_s = 4.0;
  report.medleys = {m, never, m};

  const std::string md = evaluation_summary_markdown(report);
  CHECK(md.find("leave one take out over all 5 takes: clips 25 / 30, takes 4 / 5 (by their clips' majority); the validation takes against "
                "the training takes: clips 4 / 4, takes 1 / 1") != std::string::npos);
  CHECK(md.find("| C | 7 / 10 | 1 / 2 | 7 | 3 | 4 / 4 | 1 / 1 |") != std::string::npos);
  CHECK(md.find("| W | 18 / 20 | 3 / 3 | 2 | 18 | — | — |") != std::string::npos);
  // Speeds against the song's style: C at 0.3 / 0.6, W at 0.5 / 1.0.
  CHECK(md.find("| model | 2 | 1 / 2 | 0.400 | 0.50 |") != std::string::npos);
  CHECK(md.find("| model, another song's descriptors | 2 | 0 / 2 | 0.350 | 0.45 |") != std::string::npos);
  CHECK(md.find("| real motion | 1 | 1 / 1 | 0.800 | 0.80 |") != std::string::npos);
  CHECK(md.find("| DANCE_C_1 | C | — | — | W (0.75) | W (1.00) | — | 0.300 | 0.600 |") != std::string::npos);
  CHECK(md.find("| C | 1 | 0.300 | 0.600 | 0.50 |") != std::string::npos);
  CHECK(md.find("| all (every real window) | 2 | 0.400 | 0.800 | 0.50 |") != std::string::npos);
  // Medians: 6, never, 6 -> 6; the real motion's only medley: 4.
  CHECK(md.find("Median: model 6.0 s, real motion joined 4.0 s") != std::string::npos);
  CHECK(md.find("| DANCE_W_28 → DANCE_C_1 | W → C | 35.2 | W | never | 4.0 |") != std::string::npos);

  const test::TemporaryFolder folder("groovenet-eval-style");
  write_evaluation_report(folder.path.string(), report);
  const nlohmann::json json = report_json(folder);
  CHECK(json["style"]["leave_one_take_out"]["per_style"][0]["judged_as"] == std::vector<int>{7, 3});
  CHECK(json["style"]["median_switch_s"].get<double>() == doctest::Approx(6.0));
  CHECK(json["style"]["medleys"][1]["switch_s"].is_null());
  CHECK(json["songs"][0]["styles"]["model"]["style"] == "W");
  CHECK(json["songs"][1]["style"] == "W");
}
