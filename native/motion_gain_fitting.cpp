#include "motion_gain_fitting.hpp"

namespace groovenet::cli {

void add_motion_gain_fit_options(CLI::App& command, MotionGainFit& fit) {
  command.add_flag("--fit-motion-gain", fit.enabled,
                   "after training, fit the model's motion gains as `fit-motion-gain` does, at the model's output smoothing");
  command.add_option("--max-gain", fit.max_gain, "with --fit-motion-gain: largest gain a dimension may get")
      ->check(CLI::Range(1.0, double(dance::MotionGain::kMaxGain)))
      ->capture_default_str();
  command.add_option("--max-jerk", fit.max_jerk,
                     "with --fit-motion-gain: raise the smoothing in steps of 0.05 until the gained dance's jerk on the training "
                     "songs is at most this many times the real dancers' (songs only; 0: keep the smoothing)")
      ->check(CLI::Range(0.0, 10.0));
  command.add_option("--gain-mean-seconds", fit.mean_seconds,
                     "with --fit-motion-gain: time constant of the running mean the gains scale the deviations from (a longer one "
                     "reaches the floor travel and the sway, which a short one passes unscaled)")
      ->check(CLI::Range(0.04, double(dance::MotionGain::kMaxMeanSeconds)))
      ->capture_default_str();
  command.add_option("--gain-fit-seconds", fit.seconds, "with --fit-motion-gain: seconds of each training song danced for the fit")
      ->check(CLI::Range(5.0, 3600.0))
      ->capture_default_str();
}

FitMotionGainOptions fit_options_for(const MotionGainFit& fit, const std::string& data, const std::string& output,
                                     const std::string& cache, bool no_cache) {
  FitMotionGainOptions options;
  options.data = data;
  options.model = options.output = output;
  options.max_gain = fit.max_gain;
  options.max_jerk = fit.max_jerk;
  options.mean_seconds = fit.mean_seconds;
  options.seconds = fit.seconds;
  options.cache = cache;
  options.no_cache = no_cache;
  return options;
}

}  // namespace groovenet::cli
