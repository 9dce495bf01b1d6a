#pragma once
// The motion-gain fit of `fit-motion-gain` (native/commands/fit_motion_gain.cpp), for the commands
// that run it too: `train` and `train-patterns` fit the gains of the model they trained when
// asked (--fit-motion-gain), so one command makes a shipped model from its recipe.
#include "generation_options.hpp"
#include "model/model_file.hpp"
#include "dance/motion_gain.hpp"
#include "tang_take_cache.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace groovenet::cli {

constexpr float kDefaultMaxGain = 3;
constexpr float kDefaultGainMeanSeconds = 2.0f;
constexpr double kDefaultGainFitSeconds = 30;

struct FitMotionGainOptions {
  std::string data, model, output;  // model: names the model in messages
  std::vector<std::string> only;  // restrict to these take folders (the validation ones are never used)
  double seconds = kDefaultGainFitSeconds;
  float mean_seconds = kDefaultGainMeanSeconds;
  float max_gain = kDefaultMaxGain;
  std::string pattern_match = "speed";  // a pattern model's criterion: speed or features (fit_on_patterns)
  double max_jerk = 0;  // > 0: raise the smoothing until the gained dance's jerk on the songs is within this many times the real
  GenerationOptions generation;
  std::string cache = default_cache_folder();
  bool no_cache = false;
};

// Fits the gains of `file` (a music model on the training songs of options.data, a pattern model
// on its take's parts) and stores them, with the smoothing they were fitted at, in its header.
void fit_motion_gain(ModelFile& file, const FitMotionGainOptions& options);

// What a training command asks of the fit: whether to run it, its two bounds, the running mean the
// deviations are measured from and how much of each training song it dances.
struct MotionGainFit {
  bool enabled = false;
  float max_gain = kDefaultMaxGain;
  double max_jerk = 0;
  float mean_seconds = kDefaultGainMeanSeconds;
  double seconds = kDefaultGainFitSeconds;
};
void add_motion_gain_fit_options(CLI::App& command, MotionGainFit& fit);
// The fit a training command runs on the model it wrote to `output`, from the takes in `data`.
FitMotionGainOptions fit_options_for(const MotionGainFit& fit, const std::string& data, const std::string& output,
                                     const std::string& cache, bool no_cache);

}  // namespace groovenet::cli
