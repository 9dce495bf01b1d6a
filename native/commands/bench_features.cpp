// `groovenet bench-features [audio]`: how fast the descriptor extractor runs on one core, as
// multiples of real time, pushing 128-sample blocks as the AudioWorklet does. Without a file it
// uses 60 s of a synthetic tone-plus-noise signal at 48 kHz. Prints figures; it is not a test.
#include "audio/descriptor_extractor.hpp"
#include "audio_file.hpp"
#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {
struct BenchOptions {
  std::string input;
  // The shipped models' descriptor rate (models/*.md): 25 fps, 66.7 ms windows. The page uses the
  // rate of the model it dances to; --fps 60 gives the paper's mocap rate (2.4x the frames).
  double fps = 25.0;
  double seconds = 60.0;
  int rounds = 5;
  std::size_t block = 128;
};

std::vector<float> synthetic(double rate, double seconds) {
  std::mt19937 bits(1);
  std::vector<float> x(std::size_t(rate * seconds));
  double phase = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i) / rate;
    phase += 2 * M_PI * (220.0 * (1.0 + 0.5 * std::sin(0.5 * t))) / rate;
    x[i] = float(0.3 * std::sin(phase) + 0.05 * (double(bits()) / 2147483648.0 - 1.0));
  }
  return x;
}

void run_bench(const BenchOptions& o) {
  DescriptorConfig config;
  config.fps = o.fps;
  std::vector<float> samples;
  std::string source = "synthetic tone + noise";
  if (o.input.empty()) {
    config.sample_rate = 48000;
    samples = synthetic(config.sample_rate, o.seconds);
  } else {
    MonoAudio audio = read_mono_audio(o.input);
    config.sample_rate = audio.sample_rate;
    samples = std::move(audio.samples);
    source = o.input;
  }
  const double duration = double(samples.size()) / config.sample_rate;
  DescriptorExtractor extractor(config, o.block);
  // CPU time of this process is the figure for "one core": on a shared machine the wall clock
  // also counts the time other jobs held the core. Both are printed.
  std::vector<double> times, cpu_times;
  std::size_t frames = 0;
  for (int r = 0; r < o.rounds; ++r) {
    extractor.reset();
    frames = 0;
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < samples.size(); i += o.block) {
      const std::size_t n = std::min(o.block, samples.size() - i);
      std::copy_n(samples.data() + i, n, extractor.input());
      frames += extractor.push(n);
    }
    frames += extractor.finish();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu_times.push_back(double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu_times.begin(), cpu_times.end());
  const double median = times[times.size() / 2];
  const double cpu = cpu_times[cpu_times.size() / 2];
  std::printf("bench-features: %s, %.1f s at %.0f Hz, %.4g fps (window %zu, FFT %zu), %zu frames of %zu descriptors, blocks of %zu\n",
              source.c_str(), duration, config.sample_rate, config.fps, config.window_samples(), config.fft_size(), frames,
              extractor.dimension(), o.block);
  std::printf("native: CPU median %.3f s over %d rounds = %.0fx real time, %.1f us per frame\n", cpu,
              o.rounds, duration / cpu, cpu / double(frames) * 1e6);
  std::printf("native: wall median %.3f s = %.0fx real time\n", median, duration / median);
}

void register_bench_features(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* command = app.add_subcommand("bench-features", "speed of the audio descriptor extractor (x real time)");
  command->add_option("audio", o->input, "audio file to run on (default: synthetic signal)");
  command->add_option("--fps", o->fps, "descriptor frames per second (25: the shipped models; 60: the paper)")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--seconds", o->seconds, "length of the synthetic signal")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--rounds", o->rounds, "timed rounds (the median is reported)")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--block", o->block, "samples per push")->check(CLI::PositiveNumber)->capture_default_str();
  command->callback([o] { run_bench(*o); });
}
}  // namespace

GROOVENET_COMMAND(register_bench_features);

}  // namespace groovenet::cli
