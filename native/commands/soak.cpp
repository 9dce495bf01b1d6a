// `groovenet soak -m model.gnm --minutes 60 [--song file]...`: a long run of one model in one
// process, as the page runs it. The song (looped, or several songs in turn; a synthetic beat
// without one) goes through the streaming descriptor extractor in 128-sample blocks and every
// frame it emits drives the Performer. Every few minutes of dance it prints the figures, and at
// the end a verdict:
//   * memory flat: VmRSS / VmHWM from /proc/self/status; RSS may grow by at most --rss-slack-kib
//     between the first report and the end;
//   * no NaN: every joint position and channel of every frame is finite;
//   * no drift: the root stays within --bound-m metres of the origin horizontally and its height
//     within [-0.5, 3] m;
//   * no freeze: motion energy (mean joint speed) never stays under --freeze-speed m/s for more
//     than --freeze-seconds.
// --realtime paces the frames to the wall clock (the page's rate), so that an hour of dance takes
// an hour. Exit status 0 when every check passes, 1 otherwise.
#include "audio/descriptor_extractor.hpp"
#include "audio_file.hpp"
#include "commands.hpp"
#include "default_model.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/performer.hpp"
#include "model_io.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace groovenet::cli {
namespace {
struct SoakOptions {
  std::string model;
  std::vector<std::string> songs;
  double minutes = 60;
  double report_minutes = 5;
  double bound_m = 20;
  double freeze_speed = 0.02;
  double freeze_seconds = 2;
  double rss_slack_kib = 1024;
  bool realtime = false;
  int gibbs = 30;
  std::uint32_t seed = 1;
};

struct Memory {
  long rss_kib = -1, hwm_kib = -1;
};

Memory read_memory() {
  Memory memory;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) memory.rss_kib = std::stol(line.substr(6));
    if (line.rfind("VmHWM:", 0) == 0) memory.hwm_kib = std::stol(line.substr(6));
  }
  return memory;
}

// A synthetic song: a kick at a tempo that wanders between 90 and 150 BPM, a hi-hat on the
// off-beats and a chord whose root changes every bar, with a little noise. Deterministic.
MonoAudio synthetic_song(double rate, double seconds) {
  MonoAudio audio;
  audio.sample_rate = rate;
  audio.source_channels = 1;
  audio.samples.resize(std::size_t(rate * seconds));
  std::mt19937 bits(7);
  double beat_phase = 0, chord_phase = 0;
  int beat = 0;
  double since_beat = 1e9;
  for (std::size_t i = 0; i < audio.samples.size(); ++i) {
    const double t = double(i) / rate;
    const double bpm = 120 + 30 * std::sin(2 * M_PI * t / 50.0);
    beat_phase += bpm / 60.0 / rate;
    since_beat += 1.0 / rate;
    if (beat_phase >= 1) {
      beat_phase -= 1;
      ++beat;
      since_beat = 0;
    }
    const double kick = std::exp(-since_beat * 25) * std::sin(2 * M_PI * 55 * since_beat * (1 + 2 * std::exp(-since_beat * 40)));
    const double noise = double(bits()) / 2147483648.0 - 1.0;
    const double hat = (beat_phase > 0.5 && beat_phase < 0.53) ? noise * 0.3 : 0.0;
    const double root = 110.0 * std::pow(2.0, double((beat / 4) % 4) * 5 / 12.0);
    chord_phase += 2 * M_PI * root / rate;
    const double chord = 0.15 * (std::sin(chord_phase) + std::sin(chord_phase * 1.25) + std::sin(chord_phase * 1.5));
    audio.samples[i] = float(0.6 * kick + hat + chord + 0.02 * noise);
  }
  return audio;
}

struct Figures {
  std::size_t frames = 0;
  std::size_t non_finite = 0;
  double max_distance = 0, min_height = 1e9, max_height = -1e9;
  double longest_still = 0;  // seconds
  double energy_sum = 0, energy_min = 1e9, energy_max = 0;
  std::size_t energy_frames = 0;
};

void run_soak(const SoakOptions& o) {
  const ModelFile file = load_model_file(o.model);
  DancerOptions dancer;
  dancer.gibbs_iterations = o.gibbs;
  dancer.seed = o.seed;
  dance::Performer performer(file, o.model, dancer);
  if (performer.label_count() > 0) throw Error(o.model + ": a label-driven model; soak needs a music-driven one");

  std::vector<MonoAudio> songs;
  std::vector<std::string> names;
  for (const std::string& path : o.songs) {
    songs.push_back(read_mono_audio(path));
    names.push_back(path);
  }
  if (songs.empty()) {
    songs.push_back(synthetic_song(44100, 120));
    names.push_back("synthetic beat (120 s, looped)");
  }
  const double rate = songs.front().sample_rate;
  for (std::size_t s = 1; s < songs.size(); ++s)
    if (songs[s].sample_rate != rate) throw Error(names[s] + ": sample rate differs from " + names[0] + "'s; soak streams them as one");

  DescriptorConfig config = dance::descriptor_config_for(file, o.model);
  config.sample_rate = rate;
  constexpr std::size_t kBlock = 128;
  DescriptorExtractor extractor(config, kBlock);
  const double fps = performer.fps();
  const auto total_frames = std::size_t(std::llround(o.minutes * 60 * fps));
  const auto report_every = std::max<std::size_t>(1, std::size_t(std::llround(o.report_minutes * 60 * fps)));
  const std::size_t joints = performer.joint_count();
  const std::size_t channels = performer.skeleton().channel_count();

  std::printf("soak: %s, %.1f min of dance at %g fps (%zu frames), %s%s\n", o.model.c_str(), o.minutes, fps, total_frames,
              names.size() == 1 ? names[0].c_str() : (std::to_string(names.size()) + " songs in turn").c_str(),
              o.realtime ? ", paced to real time" : "");
  std::printf("%9s %9s %9s %9s %10s %9s %9s %9s %9s %10s\n", "dance_min", "wall_s", "rss_kib", "hwm_kib", "non_finite", "root_m",
              "h_min_m", "h_max_m", "still_s", "energy_m/s");
  std::fflush(stdout);

  Figures f;
  std::vector<float> previous(3 * joints), frames_out;
  frames_out.reserve(64 * DescriptorConfig::size());
  std::size_t song = 0, position = 0;
  double still = 0;
  long first_rss = -1;
  Memory memory;
  const auto start = std::chrono::steady_clock::now();
  const std::size_t dimension = DescriptorConfig::size();

  auto report = [&] {
    memory = read_memory();
    if (first_rss < 0 && (double(f.frames) >= 60 * fps || f.frames == total_frames)) first_rss = memory.rss_kib;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%9.1f %9.1f %9ld %9ld %10zu %9.2f %9.2f %9.2f %9.2f %10.3f\n", double(f.frames) / fps / 60, wall, memory.rss_kib,
                memory.hwm_kib, f.non_finite, f.max_distance, f.min_height, f.max_height, f.longest_still,
                f.energy_frames ? f.energy_sum / double(f.energy_frames) : 0.0);
    std::fflush(stdout);
  };

  while (f.frames < total_frames) {
    // Next block of the stream: the songs in turn, looped, with no gap.
    const MonoAudio& audio = songs[song];
    const std::size_t n = std::min(kBlock, audio.samples.size() - position);
    frames_out.clear();
    extractor.push(audio.samples.data() + position, n, frames_out);
    position += n;
    if (position == audio.samples.size()) {
      position = 0;
      song = (song + 1) % songs.size();
    }
    for (std::size_t k = 0; k * dimension < frames_out.size() && f.frames < total_frames; ++k) {
      const float* positions = performer.step(frames_out.data() + k * dimension);
      const double* ch = performer.channels();
      bool finite = true;
      for (std::size_t i = 0; i < 3 * joints; ++i) finite = finite && std::isfinite(positions[i]);
      for (std::size_t i = 0; i < channels; ++i) finite = finite && std::isfinite(ch[i]);
      if (!finite) ++f.non_finite;
      // Root: joint 0, metres, y up.
      const double x = positions[0], y = positions[1], z = positions[2];
      if (std::isfinite(x) && std::isfinite(z)) f.max_distance = std::max(f.max_distance, std::hypot(x, z));
      if (std::isfinite(y)) {
        f.min_height = std::min(f.min_height, y);
        f.max_height = std::max(f.max_height, y);
      }
      if (f.frames > 0) {
        double speed = 0;
        for (std::size_t j = 0; j < joints; ++j) {
          const double dx = positions[3 * j] - previous[3 * j], dy = positions[3 * j + 1] - previous[3 * j + 1],
                       dz = positions[3 * j + 2] - previous[3 * j + 2];
          speed += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        speed = speed / double(joints) * fps;
        if (std::isfinite(speed)) {
          f.energy_sum += speed;
          f.energy_min = std::min(f.energy_min, speed);
          f.energy_max = std::max(f.energy_max, speed);
          ++f.energy_frames;
        }
        still = (std::isfinite(speed) && speed >= o.freeze_speed) ? 0.0 : still + 1.0 / fps;
        f.longest_still = std::max(f.longest_still, still);
      }
      std::copy_n(positions, 3 * joints, previous.begin());
      ++f.frames;
      if (f.frames == std::min<std::size_t>(total_frames, std::size_t(60 * fps)) || f.frames % report_every == 0 || f.frames == total_frames)
        report();
      if (o.realtime) std::this_thread::sleep_until(start + std::chrono::duration<double>(double(f.frames) / fps));
    }
  }

  const long growth = memory.rss_kib - first_rss;
  const bool memory_ok = growth <= long(o.rss_slack_kib);
  const bool finite_ok = f.non_finite == 0;
  const bool bounds_ok = f.max_distance <= o.bound_m && f.min_height >= -0.5 && f.max_height <= 3.0;
  const bool freeze_ok = f.longest_still <= o.freeze_seconds;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("soak: %zu frames (%.1f min of dance) in %.1f s of wall time\n", f.frames, double(f.frames) / fps / 60, wall);
  std::printf("  memory   %s: VmRSS %ld KiB after the first minute, %ld KiB at the end (%+ld KiB, slack %.0f); VmHWM %ld KiB\n",
              memory_ok ? "ok  " : "FAIL", first_rss, memory.rss_kib, growth, o.rss_slack_kib, memory.hwm_kib);
  std::printf("  finite   %s: %zu frames with a non-finite value\n", finite_ok ? "ok  " : "FAIL", f.non_finite);
  std::printf("  bounds   %s: root at most %.2f m from the origin (bound %.1f), height %.2f..%.2f m (bound -0.5..3)\n",
              bounds_ok ? "ok  " : "FAIL", f.max_distance, o.bound_m, f.min_height, f.max_height);
  std::printf("  freeze   %s: longest span under %.3f m/s: %.2f s (limit %.1f); mean joint speed %.3f m/s (min %.4f, max %.3f)\n",
              freeze_ok ? "ok  " : "FAIL", o.freeze_speed, f.longest_still, o.freeze_seconds,
              f.energy_frames ? f.energy_sum / double(f.energy_frames) : 0.0, f.energy_min, f.energy_max);
  const bool ok = memory_ok && finite_ok && bounds_ok && freeze_ok;
  std::printf("soak: %s\n", ok ? "PASS" : "FAIL");
  std::fflush(stdout);
  if (!ok) throw Error("soak: " + o.model + " failed the long run (see the figures above)");
}

void register_soak(CLI::App& app) {
  auto o = std::make_shared<SoakOptions>();
  CLI::App* command = app.add_subcommand("soak", "long run of one model in one process: memory, NaN, root drift and freezes");
  command->add_option("-m,--model", o->model, "model file (.gnm); default: the shipped default model (models/default-model)");
  command->add_option("--song", o->songs, "audio file(s), streamed in turn and looped (default: a synthetic beat)");
  command->add_option("--minutes", o->minutes, "minutes of dance")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--report-every", o->report_minutes, "minutes of dance between reports")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--bound-m", o->bound_m, "largest horizontal distance of the root from the origin, metres")->capture_default_str();
  command->add_option("--freeze-speed", o->freeze_speed, "mean joint speed under which the dancer counts as still, m/s")->capture_default_str();
  command->add_option("--freeze-seconds", o->freeze_seconds, "longest stillness allowed, seconds")->capture_default_str();
  command->add_option("--rss-slack-kib", o->rss_slack_kib, "largest RSS growth allowed after the first minute, KiB")->capture_default_str();
  command->add_flag("--realtime", o->realtime, "pace frames to the wall clock, as the page does");
  command->add_option("--gibbs", o->gibbs, "Gibbs iterations per frame")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--seed", o->seed, "random seed")->capture_default_str();
  command->callback([o] {
    o->model = model_path_or_default(o->model, "soak");
    run_soak(*o);
  });
}
}  // namespace

GROOVENET_COMMAND(register_soak);

}  // namespace groovenet::cli
