// `groovenet eval <tang-dir> -m <model.gnm> -o <report-dir>`: measures a model's dances against
// real ones on songs it was not trained on (the validation takes and the songs without motion,
// plus any --song, summed apart from the data's songs as well as with them), every figure beside
// its baselines: the real motion, the real motion of another take set against the song, the
// model driven by another song's descriptors, and the model with its context zeroed (the
// training mean: a motion-only model). The style of each dance, judged by the k nearest clips of
// the training takes' real motion (the judge cross-validated on the real takes first), and
// medleys of two songs of different styles, for how soon the dance takes the second one's. Also: stability over --long-seconds of generation per
// song, tempo following when the song is played faster and slower (with two controls: a change
// too small to matter, and the song heard later), and FID_k / Div_k against the real data,
// beside the FID_k between two halves of the real data. One function per measurement below; the
// rules that judge them are core/metrics', the report (evaluation_report.hpp) only formats.
#include "audio/descriptor_config.hpp"
#include "audio_file.hpp"
#include "commands.hpp"
#include "default_model.hpp"
#include "console_progress.hpp"
#include "generation_options.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/performer.hpp"
#include "dance/style_units.hpp"
#include "eval_songs.hpp"
#include "evaluation_report.hpp"
#include "metrics/beat_alignment.hpp"
#include "metrics/dance_evaluation.hpp"
#include "metrics/periodicity.hpp"
#include "metrics/kinetic_features.hpp"
#include "metrics/style_judge.hpp"
#include "metrics/tempo_following.hpp"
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
#include <map>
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
  double style_window_s = 8, style_hop_s = 2, medley_seconds = 35, medley_hop_s = 1;
  int style_k = 10;
  std::vector<double> extra_stretches;  // none: the test at `stretch` only
  std::string stretch_engine = "finer";
  GenerationOptions generation;
  bool true_style = false;  // a model with style units: each song of the data danced in its own style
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

// Frame t of a song's descriptors, the song looped.
std::function<const float*(std::size_t)> looped(const Song& song) {
  return [&song](std::size_t t) { return song.descriptors.data() + (t % song.frames) * DescriptorConfig::size(); };
}

ChartSeries autocorrelation_plot(const std::string& name, const std::vector<double>& signal, double rate, double lag_scale = 1.0) {
  metrics::LagCurve curve = metrics::autocorrelation_curve(signal, rate, lag_scale);
  return {name, std::move(curve.lag_s), std::move(curve.r)};
}

void append_rows(Eigen::MatrixXd& all, const Eigen::MatrixXd& rows) {
  if (rows.rows() == 0) return;
  Eigen::MatrixXd merged(all.rows() + rows.rows(), rows.cols());
  if (all.rows()) merged.topRows(all.rows()) = all;
  merged.bottomRows(rows.rows()) = rows;
  all = std::move(merged);
}

// Every take's real motion, on the model's skeleton: what the figures are measured against.
struct RealData {
  LoadedTakes takes;
  std::vector<Clip> clips;  // the training takes, then the validation takes
  std::vector<JointPositions> views;
  metrics::StabilityReference reference;
  std::vector<std::size_t> feet;
  metrics::BodyParts parts;
  double units_per_metre = 1;
};

// The parts of the body the style judge reads, by the skeleton's joint names (the Tang
// importer's: Hips, Head*, *Hand*, *Foot* and *Toe*).
metrics::BodyParts body_parts(const motion::Skeleton& skeleton, const std::string& model) {
  metrics::BodyParts parts;
  bool pelvis = false;
  for (std::size_t j = 0; j < skeleton.joints().size(); ++j) {
    const std::string& name = skeleton.joint(j).name;
    const auto has = [&](const char* part) { return name.find(part) != std::string::npos; };
    if (name == "Hips") {
      parts.pelvis = j;
      pelvis = true;
    }
    if (has("Head")) parts.head.push_back(j);
    if (has("Hand")) parts.hands.push_back(j);
    if (has("Foot") || has("Toe")) parts.feet.push_back(j);
  }
  if (!pelvis || parts.head.empty() || parts.hands.empty() || parts.feet.empty())
    throw Error(model + ": its skeleton lacks a joint named Hips, Head*, *Hand* or *Foot*, which the style judge reads");
  return parts;
}

RealData load_real_data(const EvalOptions& options, const dance::Performer& performer, const DescriptorConfig& config,
                        const Progress& progress) {
  RealData real;
  DescriptorConfig take_config = config;
  real.takes = load_tang_takes(options.data, take_config, {}, progress, options.no_cache ? "" : options.cache);
  real.units_per_metre = performer.motion_block().units_per_metre;
  real.feet.assign(performer.motion_block().foot_joints.begin(), performer.motion_block().foot_joints.end());
  for (const auto* set : {&real.takes.train, &real.takes.validation})
    for (const auto& take : *set) real.clips.push_back(real_clip(take, real.units_per_metre, performer.fps(), std::size_t(-1)));
  if (real.clips.empty()) throw Error(options.data + ": no takes with motion");
  if (real.clips.front().joints != performer.joint_count())
    throw Error(options.model + ": its skeleton has " + std::to_string(performer.joint_count()) + " joints, the data's " +
                std::to_string(real.clips.front().joints) + "; was it trained on this data?");
  for (const Clip& c : real.clips) real.views.push_back(c.view());
  real.reference = metrics::stability_reference(real.views);
  real.parts = body_parts(performer.skeleton(), options.model);
  return real;
}

// How often real motion matches its own song's tempo, and how often the motion of another take
// does (the chance level of the tempo test), on every take. The validation songs' audio is
// kept, in takes.validation's order, so that it is not decoded again.
struct Calibration {
  TempoCalibration figures;
  std::vector<MonoAudio> validation_audio;
};

Calibration calibrate_on_real_motion(const EvalOptions& options, const RealData& real, double fps, const Progress& progress) {
  Calibration calibration;
  std::vector<const dance::DanceTake*> all;
  for (const auto* set : {&real.takes.train, &real.takes.validation})
    for (const auto& take : *set) all.push_back(&take);
  std::vector<metrics::MusicAnalysis> music;
  for (const auto* take : all) {
    MonoAudio audio = take_audio(options.data, *take, fps);
    music.push_back(metrics::analyse_music(audio.samples.data(), audio.samples.size(), audio.sample_rate));
    if (music.size() > real.takes.train.size()) calibration.validation_audio.push_back(std::move(audio));
    progress("analysing every take", music.size(), all.size());
  }
  TempoCalibration& c = calibration.figures;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const metrics::ClipMetrics own = metrics::measure_clip(real.views[i], music[i], real.feet, real.reference);
    const metrics::ClipMetrics other = metrics::measure_clip(real.views[i], music[(i + 1) % all.size()], real.feet, real.reference);
    c.takes += 1;
    c.own_matches += own.tempo_match ? 1 : 0;
    c.other_matches += other.tempo_match ? 1 : 0;
    c.own_beat_align += own.beat_align / double(all.size());
    c.other_beat_align += other.beat_align / double(all.size());
  }
  return calibration;
}

// The songs it was not trained on: the validation takes' (with their real motion), the data's
// songs without motion, then those given with --song.
std::vector<Song> unheard_songs(const EvalOptions& options, const RealData& real, std::vector<MonoAudio> validation_audio,
                                const DescriptorConfig& config, const Progress& progress) {
  std::vector<Song> songs;
  const TangFolders folders = list_tang_folders(options.data);
  for (std::size_t i = 0; i < real.takes.validation.size(); ++i) {
    const dance::DanceTake& take = real.takes.validation[i];
    MonoAudio& audio = validation_audio[i];
    songs.push_back(make_song(take.name, std::move(audio.samples), audio.sample_rate, config));
    songs.back().take = &take;
    progress("describing songs", songs.size(), real.takes.validation.size() + folders.songs_only.size() + options.songs.size());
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
    progress("describing songs", songs.size(), real.takes.validation.size() + paths.size());
  }
  if (songs.size() < 2) throw Error(options.data + ": the evaluation needs at least two songs");
  return songs;
}

// The baseline's other song: the next one of the same set (the data's unheard songs, or those
// given with --song), so that songs of one's own leave the data's figures as they were; the next
// song of all where its set has no other.
const Song& other_song(const std::vector<Song>& songs, std::size_t i) {
  for (std::size_t k = 1; k < songs.size(); ++k) {
    const Song& next = songs[(i + k) % songs.size()];
    if (next.given == songs[i].given) return next;
  }
  return songs[(i + 1) % songs.size()];
}

// The next song with real motion after song i: its take is the baseline "real motion of another
// take" (none when no song has motion).
const Song* next_song_with_motion(const std::vector<Song>& songs, std::size_t i) {
  for (std::size_t k = 1; k < songs.size(); ++k)
    if (songs[(i + k) % songs.size()].take) return &songs[(i + k) % songs.size()];
  return nullptr;
}

// The kinetic-feature windows of the dances, for FID_k / Div_k.
struct DanceWindows {
  Eigen::MatrixXd model, other, zero;
  Eigen::MatrixXd given_model;  // the dances to the songs given with --song: a row of their own
};

// Quality and beat alignment of the dance against real motion and the baselines, on one song:
// every condition measured the same way (metrics::measure_clip). Returns the model's dance, the
// reference of the tempo tests.
struct SongDances {
  Clip model;
  std::map<std::string, metrics::ClipMetrics> conditions;
  std::map<std::string, Clip> baselines;  // the other conditions' dances, for the style judge
};

SongDances dance_conditions(dance::Performer& performer, const std::vector<Song>& songs, std::size_t i, const RealData& real,
                            std::size_t frames, double window_s, DanceWindows& windows) {
  const Song& song = songs[i];
  const auto measure = [&](const Clip& clip) { return metrics::measure_clip(clip.view(), song.music, real.feet, real.reference); };
  SongDances dances;
  dances.model = perform(performer, frames, looped(song));
  dances.conditions["model"] = measure(dances.model);
  append_rows(song.given ? windows.given_model : windows.model, metrics::windowed_kinetic_features(dances.model.view(), window_s));
  const Clip with_other = perform(performer, frames, looped(other_song(songs, i)));
  dances.conditions["model, another song's descriptors"] = measure(with_other);
  if (!song.given) append_rows(windows.other, metrics::windowed_kinetic_features(with_other.view(), window_s));
  dances.baselines["model, another song's descriptors"] = with_other;
  const Clip zero = perform(performer, frames, nullptr);
  dances.conditions["model, context zeroed"] = measure(zero);
  if (!song.given) append_rows(windows.zero, metrics::windowed_kinetic_features(zero.view(), window_s));
  dances.baselines["model, context zeroed"] = zero;
  if (song.take) {
    dances.baselines["real motion"] = real_clip(*song.take, real.units_per_metre, performer.fps(), frames);
    dances.conditions["real motion"] = measure(dances.baselines["real motion"]);
  }
  if (const Song* donor = next_song_with_motion(songs, i)) {
    dances.baselines["real motion of another take"] = real_clip(*donor->take, real.units_per_metre, performer.fps(), frames);
    dances.conditions["real motion of another take"] = measure(dances.baselines["real motion of another take"]);
  }
  return dances;
}

// The style a take's folder name gives ("DANCE_C_7": "C"); "" for any other name.
std::string style_of(const std::string& name) {
  if (name.rfind("DANCE_", 0) != 0 || name.size() < 8 || name[7] != '_') return "";
  return name.substr(6, 1);
}

// Waltz is in three, the other styles of the data in four.
int beats_per_bar(const std::string& style) { return style == "W" ? 3 : 4; }

std::vector<metrics::StyleExample> style_clips(const Clip& clip, const std::string& take, const EvalOptions& options, const RealData& real) {
  std::vector<metrics::StyleExample> out;
  for (const JointPositions& w : metrics::style_windows(clip.view(), options.style_window_s, options.style_hop_s))
    out.push_back({style_of(take), take, metrics::style_features(w, real.parts)});
  return out;
}

// The style judge: the training takes' clips vote. Cross-validated first on real motion: every
// take against all the others, and the validation takes against the training takes.
struct StyleSetup {
  std::unique_ptr<metrics::StyleJudge> judge;
  StyleJudgeReport report;
};

StyleSetup style_judge(const EvalOptions& options, const RealData& real) {
  std::vector<metrics::StyleExample> train, validation;
  std::map<std::string, std::pair<double, int>> speed;  // per style: sum of window speeds, windows
  for (std::size_t i = 0; i < real.clips.size(); ++i) {
    const bool is_train = i < real.takes.train.size();
    const std::string& name = is_train ? real.takes.train[i].name : real.takes.validation[i - real.takes.train.size()].name;
    if (style_of(name).empty()) continue;
    for (metrics::StyleExample& e : style_clips(real.clips[i], name, options, real)) {
      speed[e.style].first += e.features(metrics::kBodySpeed);
      speed[e.style].second += 1;
      (is_train ? train : validation).push_back(std::move(e));
    }
  }
  if (train.empty()) throw Error(options.data + ": no training take is long enough for the style judge's " +
                                 std::to_string(options.style_window_s) + "-s clips");
  StyleSetup setup;
  StyleJudgeReport& r = setup.report;
  r.window_s = options.style_window_s;
  r.hop_s = options.style_hop_s;
  r.k = options.style_k;
  r.reference_clips = int(train.size());
  r.reference_takes = int(real.takes.train.size());
  double speed_sum = 0;
  int windows = 0;
  for (const auto& [style, sum] : speed) {
    r.real_body_speed[style] = sum.first / sum.second;
    speed_sum += sum.first;
    windows += sum.second;
  }
  r.real_body_speed_all = windows ? speed_sum / windows : 0.0;
  std::vector<metrics::StyleExample> all = train;
  all.insert(all.end(), validation.begin(), validation.end());
  r.leave_one_take_out = metrics::leave_one_take_out(all, options.style_k);
  if (!validation.empty()) r.validation = metrics::judge_held_out(train, validation, options.style_k);
  setup.judge = std::make_unique<metrics::StyleJudge>(std::move(train), options.style_k);
  return setup;
}

StyleJudgement judge_style(const metrics::StyleJudge& judge, const Clip& clip, const EvalOptions& options, const RealData& real) {
  StyleJudgement out;
  std::vector<std::string> labels;
  for (const metrics::StyleExample& e : style_clips(clip, "", options, real)) {
    labels.push_back(judge.judge(e.features).style);
    out.body_speed += e.features(metrics::kBodySpeed);
  }
  out.windows = int(labels.size());
  if (labels.empty()) return out;
  out.body_speed /= double(labels.size());
  out.style = metrics::majority_style(labels);
  out.agreement = double(std::count(labels.begin(), labels.end(), out.style)) / double(labels.size());
  return out;
}

// Real motion of two takes joined as a medley joins their songs: the first take up to the join,
// the second from `start_s` of its song on, moved on the floor so that its pelvis starts where
// the first one's ended (a jump there would read as speed).
Clip joined_real_motion(const RealData& real, const dance::DanceTake& first, const dance::DanceTake& second, double join_s, double start_s,
                        double seconds, double fps) {
  const Clip a = real_clip(first, real.units_per_metre, fps, std::size_t(std::lround(join_s * fps)));
  const Clip b = real_clip(second, real.units_per_metre, fps, std::size_t(-1));
  const std::size_t stride = 3 * b.joints, from = std::min(b.xyz.size() / stride, std::size_t(std::lround(start_s * fps)));
  const std::size_t to = std::min(b.xyz.size() / stride, from + std::size_t(std::lround(seconds * fps)));
  Clip out = a;
  if (a.xyz.empty() || from >= to) return out;
  const std::size_t pelvis = real.parts.pelvis;
  const float dx = a.xyz[a.xyz.size() - stride + 3 * pelvis] - b.xyz[from * stride + 3 * pelvis];
  const float dz = a.xyz[a.xyz.size() - stride + 3 * pelvis + 2] - b.xyz[from * stride + 3 * pelvis + 2];
  for (std::size_t t = from; t < to; ++t)
    for (std::size_t j = 0; j < b.joints; ++j) {
      const float* p = &b.xyz[t * stride + 3 * j];
      out.xyz.insert(out.xyz.end(), {p[0] + dx, p[1], p[2] + dz});
    }
  return out;
}

// The judge on sliding windows of a medley's dance, each labelled at its end.
void judge_windows(const metrics::StyleJudge& judge, const Clip& clip, const EvalOptions& options, const RealData& real,
                   std::vector<double>& end_s, std::vector<std::string>& labels) {
  const JointPositions whole = clip.view();
  for (const JointPositions& w : metrics::style_windows(whole, options.style_window_s, options.medley_hop_s)) {
    end_s.push_back(double(std::size_t(w.xyz - whole.xyz) / (3 * whole.joints) + w.frames) / whole.fps);
    labels.push_back(judge.judge(metrics::style_features(w, real.parts)).style);
  }
}

// Each of the data's unheard songs followed by the next one of another style (of the same kind,
// with motion or without, where there is one), joined at a bar line and danced: how many seconds
// after the join the judge turns to the second style and stays, for the model's dance and, where
// both songs have motion, for their real motion joined (the judge's own delay).
std::vector<MedleyReport> medleys(const EvalOptions& options, dance::Performer& performer, const DescriptorConfig& config,
                                  const RealData& real, const std::vector<Song>& songs, const metrics::StyleJudge& judge) {
  std::vector<MedleyReport> out;
  if (!(options.medley_seconds > 0)) return out;
  std::vector<const Song*> data;
  for (const Song& song : songs)
    if (!song.given && !style_of(song.name).empty()) data.push_back(&song);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Song& first = *data[i];
    const Song* second = nullptr;
    for (const bool same_kind : {true, false})
      for (std::size_t k = 1; k < data.size() && !second; ++k) {
        const Song* next = data[(i + k) % data.size()];
        if (style_of(next->name) != style_of(first.name) && (!same_kind || bool(next->take) == bool(first.take))) second = next;
      }
    if (!second) break;
    MedleyReport m;
    m.first = first.name;
    m.second = second->name;
    m.first_style = style_of(first.name);
    m.second_style = style_of(second->name);
    const Medley medley = join_songs(first, beats_per_bar(m.first_style), *second, beats_per_bar(m.second_style), options.medley_seconds, config);
    m.join_s = medley.join_s;
    m.seconds = double(medley.song.frames) / performer.fps();
    std::fprintf(stderr, "eval: medley %s (join at %.1f s)\n", medley.song.name.c_str(), m.join_s);
    judge_windows(judge, perform(performer, medley.song.frames, looped(medley.song)), options, real, m.window_end_s, m.labels);
    std::vector<std::string> before;
    for (std::size_t w = 0; w < m.labels.size(); ++w)
      if (m.window_end_s[w] <= m.join_s) before.push_back(m.labels[w]);
    m.before_join = metrics::majority_style(before);
    m.switch_s = metrics::style_switch_seconds(m.window_end_s, m.labels, m.join_s, m.second_style);
    if (first.take && second->take) {
      const double start = bar_line_near(second->music.beats.beats_s, beats_per_bar(m.second_style), 0.0);
      std::vector<double> end_s;
      std::vector<std::string> labels;
      judge_windows(judge, joined_real_motion(real, *first.take, *second->take, m.join_s, start, options.medley_seconds, performer.fps()),
                    options, real, end_s, labels);
      m.real = true;
      m.real_switch_s = metrics::style_switch_seconds(end_s, labels, m.join_s, m.second_style);
    }
    out.push_back(std::move(m));
  }
  return out;
}

// Stability over a long run, the song looped.
struct LongRun {
  metrics::StabilityReport stability;
  double median_energy = 0;
};

LongRun long_run(dance::Performer& performer, const Song& song, double seconds, const metrics::StabilityReference& reference) {
  const Clip clip = perform(performer, std::size_t(std::lround(seconds * performer.fps())), looped(song));
  return {metrics::stability(clip.view(), reference), upper_median(metrics::motion_energy(clip.view()))};
}

// The dance to `changed`, the song played `factor` times as fast, over `frames`, against the
// unchanged dance's kinematic envelope; its envelope is given back for the plots.
metrics::TempoChange dance_to_changed_song(dance::Performer& performer, const Song& changed, double factor, std::size_t frames,
                                           const std::vector<double>& unchanged_envelope, std::vector<double>& envelope) {
  const double fps = performer.fps();
  const Clip dance = perform(performer, frames, looped(changed));
  metrics::TempoChange change;
  change.factor = factor;
  change.music_period_s = changed.music.period.period_s;
  // The dance's period as measure_clip reads it, from the one envelope the tempo ratio reads too.
  envelope = metrics::kinematic_envelope(dance.view());
  change.motion_period = metrics::envelope_periodicity(envelope, fps);
  change.clock_period_s = dance.clock_period_s;
  const metrics::TempoRatio ratio = metrics::tempo_ratio(unchanged_envelope, envelope, fps, metrics::kMinPeriodS, metrics::kMaxPeriodS);
  change.motion_ratio = ratio.ratio;
  change.motion_ratio_fit = ratio.correlation;
  return change;
}

// The tempo tests of one song: the change at +-stretch (plotted), the more changes, the control
// and the song heard later, each judged against the unchanged dance (metrics::judge_tempo_change).
struct TempoTests {
  std::vector<metrics::TempoChange> change, extra, control, delay;
  std::vector<ChartSeries> plots;
};

TempoTests tempo_tests(const EvalOptions& options, dance::Performer& performer, const Song& song, const Clip& model,
                       const std::vector<double>& model_envelope, const metrics::UnchangedTempo& unchanged, std::size_t frames,
                       const std::optional<StretchEngine>& engine, const DescriptorConfig& config) {
  const double fps = performer.fps();
  TempoTests tests;
  const auto tempo_change = [&](double factor, bool plotted) {
    const Song stretched = engine ? make_song(song.name, change_tempo(song.audio, song.sample_rate, factor, *engine), song.sample_rate, config)
                                  : exactly_faster(song, factor);
    std::vector<double> envelope;
    metrics::TempoChange change = dance_to_changed_song(performer, stretched, factor,
                                                        metrics::changed_clip_frames(frames, stretched.frames, factor), model_envelope, envelope);
    if (plotted) {
      char name[96];
      std::snprintf(name, sizeof name, "model, song %.2fx as fast: kinematic envelope, lag x %.2f", factor, factor);
      tests.plots.push_back(autocorrelation_plot(name, envelope, fps, factor));
    }
    const Clip exact{metrics::time_scaled_positions(model.view(), factor), model.joints, fps};
    change.exact_motion_period_s = metrics::motion_periodicity(exact.view()).period_s;
    change.verdict = metrics::judge_tempo_change(change, unchanged);
    return change;
  };
  if (options.stretch > 0)
    for (const double factor : {1.0 + options.stretch, 1.0 - options.stretch}) tests.change.push_back(tempo_change(factor, true));
  for (const double stretch : options.extra_stretches)
    for (const double factor : {1.0 + stretch, 1.0 - stretch}) tests.extra.push_back(tempo_change(factor, false));
  if (options.control_stretch > 0)
    for (const double factor : {1.0 + options.control_stretch, 1.0 - options.control_stretch})
      tests.control.push_back(tempo_change(factor, false));
  // The same music on another descriptor grid: the dance should keep its period. The unchanged
  // dance time-scaled by 1 is the unchanged dance, so there is no positive control to give.
  if (options.delay_control_ms > 0) {
    const Song later = heard_later(song, options.delay_control_ms / 1000.0, config);
    std::vector<double> envelope;
    metrics::TempoChange change = dance_to_changed_song(performer, later, 1.0, std::min(frames, later.frames), model_envelope, envelope);
    change.exact_motion_period_s = NAN;
    change.verdict = metrics::judge_tempo_change(change, unchanged);
    tests.delay.push_back(change);
  }
  return tests;
}

// Every measurement of one song, in the order the Performer dances them.
SongReport evaluate_song(const EvalOptions& options, dance::Performer& performer, const DescriptorConfig& config, const RealData& real,
                         const std::vector<Song>& songs, std::size_t i, const std::optional<StretchEngine>& engine, DanceWindows& windows,
                         const metrics::StyleJudge& judge) {
  const double fps = performer.fps();
  const Song& song = songs[i];
  SongReport row;
  row.name = song.name;
  row.given = song.given;
  row.music_period_s = song.music.period.period_s;
  row.music_bpm = song.music.beats.bpm;
  const std::size_t frames = std::min(song.frames, std::size_t(std::lround(options.seconds * fps)));
  row.seconds = double(frames) / fps;
  std::fprintf(stderr, "eval: %s (%.0f s, music period %.3f s)\n", song.name.c_str(), row.seconds, row.music_period_s);
  if (options.true_style) {
    // A song from outside the data keeps the style given with --style (or every style alike).
    const int style = dance::style_of_take(song.name);
    if (style >= 0) set_fixed_style(performer, dance::dance_styles()[std::size_t(style)], options.model);
    else if (!options.generation.style.empty()) set_fixed_style(performer, options.generation.style, options.model);
    else {
      const std::vector<float> alike(performer.styles().size(), 1.0f / float(performer.styles().size()));
      performer.set_style(alike.data(), alike.size());
    }
  }

  const SongDances dances = dance_conditions(performer, songs, i, real, frames, options.window_s, windows);
  row.conditions = dances.conditions;
  row.style = song.given ? "" : style_of(song.name);
  row.styles["model"] = judge_style(judge, dances.model, options, real);
  for (const auto& [condition, clip] : dances.baselines) row.styles[condition] = judge_style(judge, clip, options, real);
  row.clock_period_s = dances.model.clock_period_s;
  if (row.clock_period_s > 0) row.clock_matches_music = metrics::period_matches(row.clock_period_s, row.music_period_s);
  // Autocorrelations for the report's plots: where their peaks fall is the tempo.
  row.autocorrelations.push_back(autocorrelation_plot("music: onset envelope", song.music.onset, song.music.onset_fps));
  if (song.take)
    row.autocorrelations.push_back(autocorrelation_plot(
        "real motion: kinematic envelope",
        metrics::kinematic_envelope(real_clip(*song.take, real.units_per_metre, fps, frames).view()), fps));
  const std::vector<double> model_envelope = metrics::kinematic_envelope(dances.model.view());
  row.autocorrelations.push_back(autocorrelation_plot("model: kinematic envelope", model_envelope, fps));

  if (options.long_seconds > 0) {
    const LongRun run = long_run(performer, song, options.long_seconds, real.reference);
    row.long_run = run.stability;
    row.long_run_energy_median = run.median_energy;
  }

  const metrics::UnchangedTempo unchanged{dances.conditions.at("model").motion_period.period_s, row.music_period_s, row.clock_period_s};
  TempoTests tests = tempo_tests(options, performer, song, dances.model, model_envelope, unchanged, frames, engine, config);
  row.tempo_changes = std::move(tests.change);
  row.extra_changes = std::move(tests.extra);
  row.control_changes = std::move(tests.control);
  row.delay_changes = std::move(tests.delay);
  for (ChartSeries& plot : tests.plots) row.autocorrelations.push_back(std::move(plot));
  return row;
}

// FID_k and Div_k against the real data, normalised by the real data's statistics, beside the
// FID_k between two halves of the real takes.
struct Distributions {
  std::vector<DistributionRow> rows;
  double real_diversity = 0;
  std::size_t real_windows = 0;
};

Distributions distributions(const RealData& real, const DanceWindows& windows, double window_s) {
  Eigen::MatrixXd real_windows, half_a, half_b;
  for (std::size_t i = 0; i < real.clips.size(); ++i) {
    const Eigen::MatrixXd rows = metrics::windowed_kinetic_features(real.clips[i].view(), window_s);
    append_rows(real_windows, rows);
    append_rows(i % 2 == 0 ? half_a : half_b, rows);
  }
  const metrics::FeatureNormaliser normaliser(real_windows);
  const auto fid = [&](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return metrics::frechet_distance(normaliser.apply(a), normaliser.apply(b));
  };
  const auto div = [&](const Eigen::MatrixXd& a) { return metrics::diversity(normaliser.apply(a)); };
  Distributions out;
  out.rows = {
      {"real motion, one half of the takes vs the other", fid(half_a, half_b), div(half_a), std::size_t(half_a.rows())},
      {"model", fid(real_windows, windows.model), div(windows.model), std::size_t(windows.model.rows())},
      {"model, another song's descriptors", fid(real_windows, windows.other), div(windows.other), std::size_t(windows.other.rows())},
      {"model, context zeroed", fid(real_windows, windows.zero), div(windows.zero), std::size_t(windows.zero.rows())},
  };
  if (windows.given_model.rows() > 1)
    out.rows.push_back({"model, the songs given with --song", fid(real_windows, windows.given_model), div(windows.given_model),
                        std::size_t(windows.given_model.rows())});
  out.real_diversity = div(real_windows);
  out.real_windows = std::size_t(real_windows.rows());
  return out;
}

// The settings the dances were made and tested with, as the report's first line gives them.
EvaluationReport report_settings(const EvalOptions& options, const dance::Performer& performer) {
  EvaluationReport report;
  report.model = options.model;
  report.fps = performer.fps();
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
  return report;
}

void run_eval(const EvalOptions& options) {
  const ModelFile file = load_model_file(options.model);
  const std::unique_ptr<dance::Performer> performer = make_performer(file, options.model, options.generation);
  if (options.true_style && performer->styles().empty()) throw Error(options.model + ": --true-style: the model has no style units");
  const DescriptorConfig config = dance::descriptor_config_for(file, options.model);
  if (performer->descriptor_dimension() != DescriptorConfig::size()) throw Error(options.model + ": the model's descriptors are not the extractor's layout");
  // The tempo changes' stretcher; none for the exact change.
  const std::optional<StretchEngine> engine =
      options.stretch_engine == kExactStretch ? std::nullopt : std::optional(stretch_engine_named(options.stretch_engine, "eval"));
  const Progress progress = console_progress("eval");

  const RealData real = load_real_data(options, *performer, config, progress);
  const StyleSetup style = style_judge(options, real);
  Calibration calibration = calibrate_on_real_motion(options, real, performer->fps(), progress);
  const std::vector<Song> songs = unheard_songs(options, real, std::move(calibration.validation_audio), config, progress);

  EvaluationReport report = report_settings(options, *performer);
  report.calibration = calibration.figures;
  DanceWindows windows;
  for (std::size_t i = 0; i < songs.size(); ++i)
    report.songs.push_back(evaluate_song(options, *performer, config, real, songs, i, engine, windows, *style.judge));
  report.style_judge = style.report;
  report.medley_seconds = options.medley_seconds;
  report.medleys = medleys(options, *performer, config, real, songs, *style.judge);
  Distributions d = distributions(real, windows, options.window_s);
  report.distributions = std::move(d.rows);
  report.real_diversity = d.real_diversity;
  report.real_windows = d.real_windows;
  double skating = 0, jerk = 0;
  for (const JointPositions& v : real.views) {
    skating += metrics::foot_skating(v, real.feet);
    jerk += metrics::mean_jerk(v);
  }
  report.real_foot_skating = skating / double(real.views.size());
  report.real_jerk = jerk / double(real.views.size());
  report.real_median_energy = real.reference.median_energy;

  write_evaluation_report(options.output, report);
  std::fprintf(stderr, "eval: wrote %s/report.md, report.json, report.html\n", options.output.c_str());
  std::fputs(evaluation_summary_markdown(report).c_str(), stdout);
}

void register_eval(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = app.add_subcommand("eval", "Measure a model's dances on unheard songs against real motion and baselines");
  command->add_option("data", options->data, "the Tang data folder (DANCE_* takes)")->required()->check(CLI::ExistingDirectory);
  command->add_option("-m,--model", options->model, "model file (.gnm); default: the shipped default model (models/default-model)");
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
  command->add_option("--style-window", options->style_window_s, "clip length of the style judge, seconds")
      ->check(CLI::Range(1.0, 60.0))
      ->capture_default_str();
  command->add_option("--style-hop", options->style_hop_s, "hop between the style judge's clips of real motion and of each dance, seconds")
      ->check(CLI::Range(0.1, 60.0))
      ->capture_default_str();
  command->add_option("--style-k", options->style_k, "nearest real clips that vote in the style judge")->check(CLI::Range(1, 1000))->capture_default_str();
  command->add_option("--medley-seconds", options->medley_seconds,
                      "seconds of each song in the medley test, two unheard songs of different styles joined at a bar line (0: none)")
      ->check(CLI::Range(0.0, 300.0))
      ->capture_default_str();
  command->add_option("--medley-hop", options->medley_hop_s, "hop of the style judge's sliding windows over a medley's dance, seconds")
      ->check(CLI::Range(0.04, 10.0))
      ->capture_default_str();
  add_generation_options(*command, options->generation);
  command->add_flag("--true-style", options->true_style,
                    "a model with style units: dance each song of the data in its own style (DANCE_C_1 as a cha-cha), "
                    "the others as --style says");
  command->add_option("--cache", options->cache, "folder of the cache of fitted takes and descriptors")->capture_default_str();
  command->add_flag("--no-cache", options->no_cache, "fit and describe every take again, and store nothing");
  command->callback([options] {
    options->model = model_path_or_default(options->model, "eval");
    run_eval(*options);
  });
}
}  // namespace

GROOVENET_COMMAND(register_eval);

}  // namespace groovenet::cli
