// `groovenet bench`: FCRBM speed in the paper's configuration (D=52, H=500, F=500, N=30, K=84,
// 30 Gibbs iterations): ms per generated frame for the Dancer (folded algebra) and for the
// reference factored step, ms per CD-10 training mini-batch of 100 frames with 1 and 2 threads,
// and, with --numpy-script, the plain numpy step (bench/fcrbm_numpy_reference.py) with the
// ratio. Prints figures; it is not a timed test. --save-model/--save-frames write the random
// model and the frames it generated, for the WASM parity test and the node benchmark.
#include "commands.hpp"
#include "model/cd_trainer.hpp"
#include "model/dancer.hpp"
#include "model/model_file.hpp"
#include "model_io.hpp"
#include "util/error.hpp"
#include "util/median.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {
struct BenchOptions {
  FcrbmDims dims;
  int gibbs = 30;
  int frames = 300;
  int rounds = 5;
  int train_batches = 4;
  float init_scale = 0.05f;
  std::uint32_t seed = 1;
  bool skip_training = false;
  bool skip_reference = false;
  std::string model_path, save_model, save_frames, numpy_script;
};

// The deterministic inputs the node parity test rebuilds in JavaScript.
float history_value(int d, int n) { return 0.5f * std::sin(0.37f * float(d) + 0.11f * float(n)); }
float context_value(int k, int t) { return std::sin(0.1f * float(t) + 0.5f * float(k)); }

// Wall-clock and CPU time: on a shared machine the CPU time (std::clock, this process) is the
// fairer figure for a single-threaded loop; both are printed.
struct Timing {
  double wall_ms = 0, cpu_ms = 0;
};

template <class D>
Timing time_frames(D& dancer, const FcrbmDims& dims, int frames, int rounds, Eigen::MatrixXf* record) {
  std::vector<double> per_frame, per_frame_cpu;
  Eigen::MatrixXf history(dims.visible, dims.order);
  for (int n = 0; n < dims.order; ++n)
    for (int d = 0; d < dims.visible; ++d) history(d, n) = history_value(d, n);
  std::vector<float> context(std::size_t(dims.context) * frames);
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < dims.context; ++k) context[std::size_t(t) * dims.context + k] = context_value(k, t);
  for (int r = 0; r < rounds + 1; ++r) {  // round 0 warms the caches
    dancer.seed_history(history.data(), dims.order);
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    for (int t = 0; t < frames; ++t) {
      const float* pose = dims.label_mode() ? dancer.step_label(t % dims.labels) : dancer.step(&context[std::size_t(t) * dims.context]);
      if (record && r == 0) std::copy(pose, pose + dims.visible, record->col(t).data());
    }
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    const double cpu = 1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (r > 0) per_frame.push_back(elapsed.count() / frames);
    if (r > 0) per_frame_cpu.push_back(cpu / frames);
  }
  return {upper_median(per_frame), upper_median(per_frame_cpu)};
}

double time_training(const Fcrbm& source, int batches, int threads, std::uint32_t seed) {
  Fcrbm model = source;
  const FcrbmDims& dims = model.dims;
  TrainingSequence sequence;
  const int frames = dims.order + 100 * batches;
  Rng rng(seed);
  sequence.motion.resize(dims.visible, frames);
  for (Eigen::Index i = 0; i < sequence.motion.size(); ++i) sequence.motion.data()[i] = rng.normal();
  if (dims.label_mode()) {
    for (int t = 0; t < frames; ++t) sequence.labels.push_back(t % dims.labels);
  } else {
    sequence.context.resize(dims.context, frames);
    for (Eigen::Index i = 0; i < sequence.context.size(); ++i) sequence.context.data()[i] = rng.normal();
  }
  TrainingOptions options;  // Taylor's defaults: CD-10, batches of 100
  options.threads = threads;
  CdTrainer trainer(model, {sequence}, options);
  trainer.run_epoch();  // warm-up
  const auto start = std::chrono::steady_clock::now();
  trainer.run_epoch();
  const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count() / batches;
}

double run_numpy(const BenchOptions& o, const std::string& model_path) {
  // Debian's python (its python3-numpy), one BLAS thread: the Dancer runs on one core too.
  const std::string command = "OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 /usr/bin/python3 '" + o.numpy_script + "' '" + model_path + "' --frames " +
                              std::to_string(std::min(o.frames, 100)) + " --gibbs " + std::to_string(o.gibbs);
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw Error("bench: cannot run " + command);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = ::pclose(pipe);
  const std::string key = "numpy_ms_per_frame=";
  const auto at = output.find(key);
  if (status != 0 || at == std::string::npos) throw Error("bench: the numpy reference failed: " + command + "\n" + output);
  return std::stod(output.substr(at + key.size()));
}

void run_bench(const BenchOptions& o) {
  ModelFile file;
  if (!o.model_path.empty()) {
    file = load_model_file(o.model_path);
  } else {
    file.model = Fcrbm::initialised(o.dims, o.seed, o.init_scale);
    file.metadata.provenance = {{"made_by", "groovenet bench"}, {"init_scale", o.init_scale}, {"seed", o.seed}};
  }
  const Fcrbm& model = file.model;
  const FcrbmDims& d = model.dims;
  std::printf("FCRBM D=%d H=%d F=%d FA=%d FB=%d N=%d K=%d labels=%d, %zu parameters, %d Gibbs iterations\n", d.visible,
              d.hidden, d.factors, d.factors_a, d.factors_b, d.order, d.context, d.labels, model.params.parameter_count(), o.gibbs);
  DancerOptions dancer_options;
  dancer_options.gibbs_iterations = o.gibbs;
  dancer_options.seed = o.seed;

  const auto build_start = std::chrono::steady_clock::now();
  Dancer dancer(model, dancer_options);
  const std::chrono::duration<double, std::milli> build = std::chrono::steady_clock::now() - build_start;
  ReferenceDancer reference(model, dancer_options);
  Eigen::MatrixXf fast_frames(d.visible, o.frames), reference_frames(d.visible, o.frames);
  const Timing fast = time_frames(dancer, d, o.frames, o.rounds, &fast_frames);
  const Timing slow = o.skip_reference ? Timing{} : time_frames(reference, d, o.frames, std::max(1, o.rounds / 2), &reference_frames);
  const double fast_ms = fast.wall_ms;
  const double difference = (fast_frames - reference_frames).cwiseAbs().maxCoeff();
  std::printf("generation, Dancer (folded):    %.4f ms/frame wall, %.4f ms/frame CPU (median of %d rounds of %d frames; setup %.1f ms)\n",
              fast.wall_ms, fast.cpu_ms, o.rounds, o.frames, build.count());
  if (!o.skip_reference) {
  std::printf("generation, reference factored: %.4f ms/frame wall, %.4f ms/frame CPU (%.1fx the Dancer's CPU time)\n",
              slow.wall_ms, slow.cpu_ms, slow.cpu_ms / fast.cpu_ms);
  std::printf("max |Dancer - reference| over %d frames: %.3g\n", o.frames, difference);
  }

  if (!o.skip_training) {
    const double one = time_training(model, o.train_batches, 1, o.seed);
    const double two = time_training(model, o.train_batches, 2, o.seed);
    std::printf("training, CD-10, batches of 100: %.1f ms/batch with 1 thread, %.1f ms/batch with 2 threads\n", one, two);
  }

  std::string model_path = o.save_model;
  if (model_path.empty() && !o.numpy_script.empty()) model_path = "/tmp/groovenet-bench-model.gnm";
  if (!model_path.empty()) save_model_file(model_path, file);
  if (!o.save_frames.empty()) {
    nlohmann::json frames = nlohmann::json::array();
    for (int t = 0; t < o.frames; ++t)
      frames.push_back(std::vector<float>(fast_frames.col(t).data(), fast_frames.col(t).data() + d.visible));
    const std::string text = nlohmann::json{{"seed", o.seed}, {"gibbs", o.gibbs}, {"frames", frames}}.dump();
    write_file_atomically(o.save_frames, std::vector<std::uint8_t>(text.begin(), text.end()));
  }
  if (!o.numpy_script.empty()) {
    const double numpy_ms = run_numpy(o, model_path);
    std::printf("numpy reference (same step, plain numpy): %.4f ms/frame wall; Dancer is %.1fx faster (wall)\n", numpy_ms,
                numpy_ms / fast_ms);
  }
}

void register_bench(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* command = app.add_subcommand("bench", "FCRBM generation and training speed (the paper's configuration by default)");
  command->add_option("--visible", o->dims.visible, "D")->capture_default_str();
  command->add_option("--hidden", o->dims.hidden, "H")->capture_default_str();
  command->add_option("--factors", o->dims.factors, "F (also FA and FB unless given)")->capture_default_str();
  command->add_option("--factors-a", o->dims.factors_a, "FA")->capture_default_str();
  command->add_option("--factors-b", o->dims.factors_b, "FB")->capture_default_str();
  command->add_option("--order", o->dims.order, "N")->capture_default_str();
  command->add_option("--context", o->dims.context, "K")->capture_default_str();
  command->add_option("--labels", o->dims.labels, "label classes (0: real-valued context)")->capture_default_str();
  command->add_option("--gibbs", o->gibbs, "Gibbs iterations per frame")->capture_default_str();
  command->add_option("--frames", o->frames, "frames per timing round")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--rounds", o->rounds, "timing rounds")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--train-batches", o->train_batches, "mini-batches per training timing")->check(CLI::PositiveNumber)->capture_default_str();
  command->add_option("--init-scale", o->init_scale, "std of the random weights")->capture_default_str();
  command->add_option("--seed", o->seed, "model and Dancer seed")->capture_default_str();
  command->add_flag("--no-training", o->skip_training, "skip the training timing");
  command->add_flag("--no-reference", o->skip_reference, "skip the reference factored step");
  command->add_option("--model", o->model_path, "time this model file instead of a random model");
  command->add_option("--save-model", o->save_model, "write the model used (atomically)");
  command->add_option("--save-frames", o->save_frames, "write the Dancer's frames of the first round as JSON");
  command->add_option("--numpy-script", o->numpy_script, "bench/fcrbm_numpy_reference.py: time it and print the ratio");
  command->callback([o, command] {
    if (command->count("--factors") && !command->count("--factors-a")) o->dims.factors_a = o->dims.factors;
    if (command->count("--factors") && !command->count("--factors-b")) o->dims.factors_b = o->dims.factors;
    run_bench(*o);
  });
}
}  // namespace

GROOVENET_COMMAND(register_bench);

}  // namespace groovenet::cli
