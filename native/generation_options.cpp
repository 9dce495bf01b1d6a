#include "generation_options.hpp"

#include "dance/style_units.hpp"
#include "util/error.hpp"

namespace groovenet::cli {

void add_output_smoothing_options(CLI::App& command, GenerationOptions& options) {
  command.add_option("--output-smoothing", options.output_smoothing, "output smoothing in [0, 1) (default: the model's)")
      ->check(CLI::Range(0.0, 0.999));
  command.add_option("--output-smoothing-order", options.output_smoothing_order,
                     "one-pole sections of the output smoothing in cascade (default: the model's; dance/output_smoother.hpp)")
      ->check(CLI::Range(1, dance::OutputSmoothing::kMaxOrder));
}

void add_generation_options(CLI::App& command, GenerationOptions& options) {
  command.add_option("--gibbs", options.gibbs, "Gibbs iterations per frame (0: the final mean-field pass only)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--seed", options.seed, "random seed")->capture_default_str();
  command.add_option("--init-noise", options.init_noise, "noise on the previous frame that starts each frame's Gibbs chain")
      ->capture_default_str();
  add_output_smoothing_options(command, options);
  command.add_option("--motion-gain", options.motion_gain,
                     "scale each shown frame's deviation from its slow running mean by this, times the model's per-dimension gains "
                     "(default: the model's; 1: off; dance/motion_gain.hpp)")
      ->check(CLI::Range(double(dance::MotionGain::kMinGain), double(dance::MotionGain::kMaxGain)));
  command.add_option("--motion-gain-seconds", options.motion_gain_seconds,
                     "time constant of that running mean, seconds (default: the model's)")
      ->check(CLI::Range(0.04, double(dance::MotionGain::kMaxMeanSeconds)));
  command.add_flag("--no-fitted-motion-gain", options.no_fitted_gains, "leave out the model's fitted motion gains (fit-motion-gain)");
  command.add_option("--foot-cleanup", options.foot_cleanup_m,
                     "foot-contact clean-up: contact height in metres, 0: off (default: the model's; dance/foot_contact.hpp)")
      ->check(CLI::Range(0.0, 0.99));
  command.add_option("--style", options.style,
                     "a model with style units: dance this style whatever the music (cha-cha, rumba, tango or waltz; "
                     "default: every style alike)");
}

dance::PlaybackConfig playback_config(const ModelFile& file, const std::string& source, const GenerationOptions& options) {
  dance::PlaybackConfig playback = dance::playback_config_for(file, source);
  if (options.output_smoothing >= 0) playback.output_smoothing.amount = options.output_smoothing;
  if (options.output_smoothing_order > 0) playback.output_smoothing.order = options.output_smoothing_order;
  if (options.motion_gain >= 0) playback.motion_gain.gain = options.motion_gain;
  if (options.motion_gain_seconds >= 0) playback.motion_gain.mean_seconds = options.motion_gain_seconds;
  if (options.no_fitted_gains) {
    playback.motion_gain.per_dimension.clear();
    playback.motion_gain.per_pattern.clear();
  }
  if (options.foot_cleanup_m >= 0) playback.foot_contact_height_m = options.foot_cleanup_m;
  return playback;
}

std::unique_ptr<dance::Performer> make_performer(const ModelFile& file, const std::string& source, const GenerationOptions& options) {
  DancerOptions dancer;
  dancer.gibbs_iterations = options.gibbs;
  dancer.seed = options.seed;
  dancer.init_noise = options.init_noise;
  auto performer = std::make_unique<dance::Performer>(file, playback_config(file, source, options), source, dancer);
  if (!options.style.empty()) set_fixed_style(*performer, options.style, source);
  return performer;
}

void set_fixed_style(dance::Performer& performer, const std::string& style, const std::string& source) {
  int index = 0;
  try {
    index = dance::style_index(style, performer.styles());
  } catch (const Error& e) {
    throw Error(source + ": --style: " + e.what());
  }
  std::vector<float> one_hot(performer.styles().size(), 0.0f);
  one_hot[std::size_t(index)] = 1.0f;
  performer.set_style(one_hot.data(), one_hot.size());
}

}  // namespace groovenet::cli
