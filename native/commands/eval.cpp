// `groovenet eval <tang-dir> -m <model.gnm> -o <report-dir>`: measures a model's dances against
// real ones on songs it was not trained on (the validation takes and the songs without motion,
// plus any --song, summed apart from the data's songs as well as with them), with the metrics
// of ../shared/notes/references.md, every figure beside its baselines: the real motion, the
// real motion of another take set against the song, the model driven by another song's
// descriptors, and the model with its context zeroed (the training mean: a motion-only model).
// Also: stability over --long-seconds of generation per song, tempo following when the song is
// played 10% faster and slower (with two controls: the song 1% faster and slower, and the song
// heard 20 ms later), and FID_k / Div_k against the real data, beside the FID_k between two
// halves of the real data. Writes report.md, report.json and report.html (tables and plots).
#include "audio/descriptor_config.hpp"
#include "audio_file.hpp"
#include "commands.hpp"
#include "console_progress.hpp"
#include "generation_options.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/performer.hpp"
#include "eval_songs.hpp"
#include "evaluation_report.hpp"
#include "metrics/dance_evaluation.hpp"
#include "metrics/beat_alignment.hpp"
#include "metrics/periodicity.hpp"
#include "metrics/kinetic_features.hpp"
#include "metrics/time_scaling.hpp"
#include "model_io.hpp"
#include "motion/kinematics.hpp"
#include "tang_take_cache.hpp"
#include "tang_takes.hpp"
#include "time_stretch.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

namespace groovenet::cli {
namespace {
namespace fs = std::filesystem;
using metrics::JointPositions;

struct EvalOptions {
  std::string data, model, output;
  std::vector<std::string> songs;  // extra audio files
  double seconds = 120, long_seconds = 600, stretch = 0.10, control_stretch = 0.01, window_s = 10.0;
  double delay_control_ms = 20;  // half the 40-ms hop at 25 fps
  std::vector<double> extra_stretches;  // none: the test at `stretch` only
  std::string stretch_engine = "finer";
  GenerationOptions generation;
  std::string cache = default_cache_folder();
  bool no_cache = false;
};

// Frame-major x y z per joint, metres: what the metrics read.
struct Clip {
  std::vector<float> xyz;
  std::size_t joints = 0;
  double fps = 0;
  double clock_period_s = 0;  // median period of the Performer's beat clock (0: the model has none)
  JointPositions view() const { return {xyz.data(), joints ? xyz.size() / (3 * joints) : 0, joints, fps}; }
};

Clip real_clip(const dance::DanceTake& take, double units_per_metre, double fps, std::size_t max_frames) {
  const Eigen::MatrixXd p = motion::joint_positions(take.motion);  // 3J x frames, skeleton units
  const std::size_t frames = std::min<std::size_t>(std::size_t(p.cols()), max_frames);
  Clip clip{std::vector<float>(std::size_t(p.rows()) * frames), std::size_t(p.rows() / 3), fps};
  for (std::size_t t = 0; t < frames; ++t)
    for (Eigen::Index i = 0; i < p.rows(); ++i) clip.xyz[t * std::size_t(p.rows()) + std::size_t(i)] = float(p(i, Eigen::Index(t)) / units_per_metre);
  return clip;
}

// The performer danced for `frames` frames; descriptor frame t comes from `frame(t)`, or with
// the context at its mean when `frame` is empty.
Clip perform(dance::Performer& performer, std::size_t frames, const std::function<const float*(std::size_t)>& frame) {
  performer.reset();
  Clip clip{std::vector<float>(), performer.joint_count(), performer.fps()};
  clip.xyz.reserve(frames * 3 * clip.joints);
  std::vector<double> clock_periods;
  for (std::size_t t = 0; t < frames; ++t) {
    const float* positions = frame ? performer.step(frame(t)) : performer.step_without_music();
    clip.xyz.insert(clip.xyz.end(), positions, positions + 3 * clip.joints);
    if (performer.beat_clock()) clock_periods.push_back(performer.beat_clock()->period_seconds());
  }
  if (!clock_periods.empty()) {
    clip.clock_period_s = upper_median(std::move(clock_periods));
  }
  return clip;
}

// The part of a take's song that its motion covers.
MonoAudio take_audio(const std::string& data, const dance::DanceTake& take, double fps) {
  MonoAudio audio = read_mono_audio((fs::path(data) / take.name / "audio.mp3").string());
  const auto begin = std::min(audio.samples.size(), std::size_t(std::lround(double(take.song_offset_frames) / fps * audio.sample_rate)));
  const auto end = std::min(audio.samples.size(), begin + std::size_t(std::lround(double(take.motion.frames.rows()) / fps * audio.sample_rate)));
  audio.samples = std::vector<float>(audio.samples.begin() + std::ptrdiff_t(begin), audio.samples.begin() + std::ptrdiff_t(end));
  return audio;
}

void run_eval(const EvalOptions& options) {
  const ModelFile file = load_model_file(options.model);
  const std::unique_ptr<dance::Performer> performer_owner = make_performer(file, options.model, options.generation);
  dance::Performer& performer = *performer_owner;
  const DescriptorConfig config = dance::descriptor_config_for(file, options.model);
  const double fps = performer.fps();
  const std::size_t dimension = DescriptorConfig::size();
  if (performer.descriptor_dimension() != dimension) throw Error(options.model + ": the model's descriptors are not the extractor's layout");

  const Progress progress = console_progress("eval");
  DescriptorConfig take_config = config;
  const LoadedTakes takes = load_tang_takes(options.data, take_config, {}, progress, options.no_cache ? "" : options.cache);
  const double units = performer.motion_block().units_per_metre;
  std::vector<std::size_t> feet(performer.motion_block().foot_joints.begin(), performer.motion_block().foot_joints.end());

  // The real data: every take, for the reference figures, stability bounds and FID_k.
  std::vector<Clip> real_all;
  for (const auto* set : {&takes.train, &takes.validation})
    for (const auto& take : *set) real_all.push_back(real_clip(take, units, fps, std::size_t(-1)));
  if (real_all.front().joints != performer.joint_count())
    throw Error(options.model + ": its skeleton has " + std::to_string(performer.joint_count()) + " joints, the data's " +
                std::to_string(real_all.front().joints) + "; was it trained on this data?");
  std::vector<JointPositions> real_views;
  for (const Clip& c : real_all) real_views.push_back(c.view());
  const metrics::StabilityReference reference = metrics::stability_reference(real_views);
  TempoCalibration calibration;
  std::vector<MonoAudio> validation_audio;  // in takes.validation's order

  // Calibration on every take: how often real motion matches its own song's tempo, and how
  // often the motion of another take does (the chance level of the tempo test).
  {
    std::vector<const dance::DanceTake*> all;
    for (const auto* set : {&takes.train, &takes.validation})
      for (const auto& take : *set) all.push_back(&take);
    std::vector<metrics::MusicAnalysis> music;
    for (const auto* take : all) {
      MonoAudio audio = take_audio(options.data, *take, fps);
      music.push_back(metrics::analyse_music(audio.samples.data(), audio.samples.size(), audio.sample_rate));
      // The validation songs are described below: kept so they are not decoded again.
      if (music.size() > takes.train.size()) validation_audio.push_back(std::move(audio));
      progress("analysing every take", music.size(), all.size());
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
      const metrics::ClipMetrics own = metrics::measure_clip(real_views[i], music[i], feet, reference);
      const metrics::ClipMetrics other = metrics::measure_clip(real_views[i], music[(i + 1) % all.size()], feet, reference);
      calibration.takes += 1;
      calibration.own_matches += own.tempo_match ? 1 : 0;
      calibration.other_matches += other.tempo_match ? 1 : 0;
      calibration.own_beat_align += own.beat_align / double(all.size());
      calibration.other_beat_align += other.beat_align / double(all.size());
    }
  }

  // The songs it was not trained on.
  std::vector<Song> songs;
  const TangFolders folders = list_tang_folders(options.data);
  for (std::size_t i = 0; i < takes.validation.size(); ++i) {
    const dance::DanceTake& take = takes.validation[i];
    MonoAudio& audio = validation_audio[i];
    songs.push_back(make_song(take.name, std::move(audio.samples), audio.sample_rate, config));
    songs.back().take = &take;
    progress("describing songs", songs.size(), takes.validation.size() + folders.songs_only.size() + options.songs.size());
  }
  std::vector<std::string> paths;
  for (const auto& name : folders.songs_only) paths.push_back((fs::path(options.data) / name / "audio.mp3").string());
  paths.insert(paths.end(), options.songs.begin(), options.songs.end());
  for (std::size_t k = 0; k < paths.size(); ++k) {
    MonoAudio audio = read_mono_audio(paths[k]);
    const fs::path p(paths[k]);
    const std::string name = p.filename() == "audio.mp3" ? p.parent_path().filename().string() : p.filename().string();
    songs.push_back(make_song(name, std::move(audio.samples), audio.sample_rate, config));
    songs.back().given = k >= folders.songs_only.size();
    progress("describing songs", songs.size(), takes.validation.size() + paths.size());
  }
  if (songs.size() < 2) throw Error(options.data + ": the evaluation needs at least two songs");

  const auto clip_frames = [&](const Song& s) { return std::min(s.frames, std::size_t(std::lround(options.seconds * fps))); };
  const auto looped = [&](const Song& s) {
    return [&s, dimension](std::size_t t) { return s.descriptors.data() + (t % s.frames) * dimension; };
  };

  EvaluationReport report;
  report.model = options.model;
  report.fps = fps;
  report.gibbs = options.generation.gibbs;
  report.smoothing = performer.playback().output_smoothing;
  report.motion_gain = performer.playback().motion_gain;
  report.foot_contact_height_m = performer.playback().foot_contact_height_m;
  report.seconds = options.seconds;
  report.long_seconds = options.long_seconds;
  report.stretch = options.stretch;
  report.control_stretch = options.control_stretch;
  report.delay_control_ms = options.delay_control_ms;
  report.extra_stretches = options.extra_stretches;
  report.stretch_engine = options.stretch_engine;
  report.calibration = calibration;
  Eigen::MatrixXd model_windows, other_windows, zero_windows;
  auto append_rows = [](Eigen::MatrixXd& all, const Eigen::MatrixXd& rows) {
    if (rows.rows() == 0) return;
    Eigen::MatrixXd merged(all.rows() + rows.rows(), rows.cols());
    if (all.rows()) merged.topRows(all.rows()) = all;
    merged.bottomRows(rows.rows()) = rows;
    all = std::move(merged);
  };

  // The tempo changes' stretcher; none for the exact change.
  const std::optional<StretchEngine> engine =
      options.stretch_engine == kExactStretch ? std::nullopt : std::optional(stretch_engine_named(options.stretch_engine, "eval"));
  // The baseline's other song: the next one of the same set (the data's unheard songs, or those
  // given with --song), so that songs of one's own leave the data's figures as they were; the
  // next song of all where its set has no other.
  const auto other_song = [&](std::size_t i) -> const Song& {
    for (std::size_t k = 1; k < songs.size(); ++k) {
      const Song& next = songs[(i + k) % songs.size()];
      if (next.given == songs[i].given) return next;
    }
    return songs[(i + 1) % songs.size()];
  };
  Eigen::MatrixXd given_model_windows;  // the dances to the songs given with --song: FID_k's row of their own
  for (std::size_t i = 0; i < songs.size(); ++i) {
    const Song& song = songs[i];
    const Song& other = other_song(i);
    SongReport row;
    row.name = song.name;
    row.given = song.given;
    row.music_period_s = song.music.period.period_s;
    row.music_bpm = song.music.beats.bpm;
    const std::size_t frames = clip_frames(song);
    row.seconds = double(frames) / fps;
    auto measure = [&](const Clip& clip) { return metrics::measure_clip(clip.view(), song.music, feet, reference); };

    std::fprintf(stderr, "eval: %s (%.0f s, music period %.3f s)\n", song.name.c_str(), row.seconds, row.music_period_s);
    const Clip model = perform(performer, frames, looped(song));
    row.conditions["model"] = measure(model);
    row.clock_period_s = model.clock_period_s;
    append_rows(song.given ? given_model_windows : model_windows, metrics::windowed_kinetic_features(model.view(), options.window_s));
    const Clip with_other = perform(performer, frames, looped(other));
    row.conditions["model, another song's descriptors"] = measure(with_other);
    if (!song.given) append_rows(other_windows, metrics::windowed_kinetic_features(with_other.view(), options.window_s));
    const Clip zero = perform(performer, frames, nullptr);
    row.conditions["model, context zeroed"] = measure(zero);
    if (!song.given) append_rows(zero_windows, metrics::windowed_kinetic_features(zero.view(), options.window_s));
    // Autocorrelations for the report's plots: where their peaks fall is the tempo.
    auto curve = [&](const std::string& name, const std::vector<double>& signal, double rate, double lag_scale = 1.0) {
      row.autocorrelations.push_back(autocorrelation_series(name, signal, rate, lag_scale));
    };
    curve("music: onset envelope", song.music.onset, song.music.onset_fps);
    if (song.take) {
      const Clip real = real_clip(*song.take, units, fps, frames);
      row.conditions["real motion"] = measure(real);
      curve("real motion: kinematic envelope", metrics::kinematic_envelope(real.view()), fps);
    }
    // Also the reference of the tempo-change test below.
    const std::vector<double> model_envelope = metrics::kinematic_envelope(model.view());
    curve("model: kinematic envelope", model_envelope, fps);
    // The real motion of another take with motion, set against this song.
    for (std::size_t k = 1; k < songs.size(); ++k) {
      const Song& donor = songs[(i + k) % songs.size()];
      if (!donor.take) continue;
      row.conditions["real motion of another take"] = measure(real_clip(*donor.take, units, fps, frames));
      break;
    }

    // Stability over a long run: the song looped.
    if (options.long_seconds > 0) {
      const Clip long_run = perform(performer, std::size_t(std::lround(options.long_seconds * fps)), looped(song));
      row.long_run = metrics::stability(long_run.view(), reference);
      row.long_run_energy_median = upper_median(metrics::motion_energy(long_run.view()));
    }

    // Tempo following: the same song faster and slower, and the controls (evaluation_report.hpp).
    // The dance to `changed`, the song played `factor` times as fast, over `dance_frames`.
    const auto measure_change = [&](const Song& changed, double factor, std::size_t dance_frames, bool plotted) {
      const Clip dance = perform(performer, dance_frames, looped(changed));
      TempoChange change;
      change.factor = factor;
      change.music_period_s = changed.music.period.period_s;
      // The dance's period as measure_clip reads it, from the one envelope the tempo ratio reads too.
      const std::vector<double> envelope = metrics::kinematic_envelope(dance.view());
      change.motion_period = metrics::envelope_periodicity(envelope, fps);
      if (plotted) {
        char name[96];
        std::snprintf(name, sizeof name, "model, song %.2fx as fast: kinematic envelope, lag x %.2f", factor, factor);
        curve(name, envelope, fps, factor);
      }
      change.clock_period_s = dance.clock_period_s;
      const metrics::TempoRatio ratio = metrics::tempo_ratio(model_envelope, envelope, fps, metrics::kMinPeriodS, metrics::kMaxPeriodS);
      change.motion_ratio = ratio.ratio;
      change.motion_ratio_fit = ratio.correlation;
      return change;
    };
    const auto tempo_change = [&](double factor, bool plotted) {
      const Song stretched =
          engine ? make_song(song.name, change_tempo(song.audio, song.sample_rate, factor, *engine), song.sample_rate, config)
                 : exactly_faster(song, factor);
      TempoChange change = measure_change(stretched, factor, changed_clip_frames(frames, stretched.frames, factor), plotted);
      const Clip exact{metrics::time_scaled_positions(model.view(), factor), model.joints, fps};
      change.exact_motion_period_s = metrics::motion_periodicity(exact.view()).period_s;
      return change;
    };
    if (options.stretch > 0)
      for (const double factor : {1.0 + options.stretch, 1.0 - options.stretch}) row.tempo_changes.push_back(tempo_change(factor, true));
    for (const double stretch : options.extra_stretches)
      for (const double factor : {1.0 + stretch, 1.0 - stretch}) row.extra_changes.push_back(tempo_change(factor, false));
    if (options.control_stretch > 0)
      for (const double factor : {1.0 + options.control_stretch, 1.0 - options.control_stretch})
        row.control_changes.push_back(tempo_change(factor, false));
    // The same music on another descriptor grid: the dance should keep its period. The unchanged
    // dance time-scaled by 1 is the unchanged dance, so there is no positive control to give.
    if (options.delay_control_ms > 0) {
      const Song later = heard_later(song, options.delay_control_ms / 1000.0, config);
      row.delay_changes.push_back(measure_change(later, 1.0, std::min(frames, later.frames), false));
      row.delay_changes.back().exact_motion_period_s = NAN;
    }
    report.songs.push_back(std::move(row));
  }

  // FID_k and Div_k against the real data, normalised by the real data's statistics.
  Eigen::MatrixXd real_windows, half_a, half_b;
  for (std::size_t i = 0; i < real_all.size(); ++i) {
    const Eigen::MatrixXd rows = metrics::windowed_kinetic_features(real_all[i].view(), options.window_s);
    append_rows(real_windows, rows);
    append_rows(i % 2 == 0 ? half_a : half_b, rows);
  }
  const metrics::FeatureNormaliser normaliser(real_windows);
  auto fid = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return metrics::frechet_distance(normaliser.apply(a), normaliser.apply(b)); };
  auto div = [&](const Eigen::MatrixXd& a) { return metrics::diversity(normaliser.apply(a)); };
  report.distributions = {
      {"real motion, one half of the takes vs the other", fid(half_a, half_b), div(half_a), std::size_t(half_a.rows())},
      {"model", fid(real_windows, model_windows), div(model_windows), std::size_t(model_windows.rows())},
      {"model, another song's descriptors", fid(real_windows, other_windows), div(other_windows), std::size_t(other_windows.rows())},
      {"model, context zeroed", fid(real_windows, zero_windows), div(zero_windows), std::size_t(zero_windows.rows())},
  };
  if (given_model_windows.rows() > 1)
    report.distributions.push_back({"model, the songs given with --song", fid(real_windows, given_model_windows), div(given_model_windows),
                                    std::size_t(given_model_windows.rows())});
  report.real_diversity = div(real_windows);
  report.real_windows = std::size_t(real_windows.rows());
  double skating = 0, jerk = 0;
  for (const JointPositions& v : real_views) {
    skating += metrics::foot_skating(v, feet);
    jerk += metrics::mean_jerk(v);
  }
  report.real_foot_skating = skating / double(real_views.size());
  report.real_jerk = jerk / double(real_views.size());
  report.real_median_energy = reference.median_energy;

  write_evaluation_report(options.output, report);
  std::fprintf(stderr, "eval: wrote %s/report.md, report.json, report.html\n", options.output.c_str());
  std::fputs(evaluation_summary_markdown(report).c_str(), stdout);
}

void register_eval(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Measure a model's dances on unheard songs against real motion and baselines");
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-m,--model", options->model, "model file (.gnm)")->required();
  command->add_option("-o,--output", options->output, "report folder to write")->required();
  command->add_option("--song", options->songs,
                      "more songs to evaluate on (audio files), summed apart from the data's unheard songs in the report");
  command->add_option("--seconds", options->seconds, "clip length per song and condition, seconds")->capture_default_str();
  command->add_option("--long-seconds", options->long_seconds, "length of the stability run per song, seconds (0: none)")->capture_default_str();
  command->add_option("--stretch", options->stretch, "tempo change for the tempo-following test (0.1 = +-10%; 0: none)")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  command->add_option("--extra-stretch", options->extra_stretches,
                      "more tempo changes for the same test, counted apart from --stretch's (0.08 0.12: also +-8% and +-12%): "
                      "the peak rule is decided by near-equal peaks, so what a dance reaches at the changes beside the test's "
                      "shows whether its count there is its own or the draw of that one change")
      ->check(CLI::Range(0.001, 0.5));
  command->add_option("--control-stretch", options->control_stretch,
                      "tempo change of the test's control, too small to matter (0.01 = +-1%; 0: none): a miss there is the "
                      "measurement's, not the dance's")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  command->add_option("--delay-control", options->delay_control_ms,
                      "milliseconds of silence in front of the song for the second control: the same music with every "
                      "descriptor window that much later (20: half the 40-ms hop at 25 fps), so a dance that keeps its period "
                      "passes, and a miss is the dance moved by where the frames fall (0: none)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  command->add_option("--stretch-engine", options->stretch_engine,
                      "Rubber Band's engine for the tempo changes: finer (R3; it moves the songs' descriptors about half as "
                      "much) or faster (R2, short window; the reports before it); or exact: no stretcher, the unchanged song's "
                      "descriptors read at the changed times (what a perfect stretcher would give)")
      ->check(CLI::IsMember([] {
        std::vector<std::string> names = stretch_engine_names();
        names.push_back(kExactStretch);
        return names;
      }()))
      ->capture_default_str();
  command->add_option("--window", options->window_s, "window of the kinetic features for FID_k, seconds")->capture_default_str();
  add_generation_options(*command, options->generation);
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes and descriptors")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit and describe every take again, and store nothing");
  command->callback([options] { run_eval(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_eval);

}  // namespace groovenet::cli
