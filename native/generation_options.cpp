#include "generation_options.hpp"

#include "util/error.hpp"

namespace groovenet::cli {

void add_generation_options(CLI::App& command, GenerationOptions& options) {
  command.add_option("--gibbs", options.gibbs, "Gibbs iterations per frame (0: the final mean-field pass only)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--seed", options.seed, "random seed")->capture_default_str();
  command.add_option("--init-noise", options.init_noise, "noise on the previous frame that starts each frame's Gibbs chain")
      ->capture_default_str();
  command.add_option("--smoothing", options.smoothing, "output smoothing in [0, 1) (default: the model's)");
  command.add_option("--foot-cleanup", options.foot_cleanup_m,
                     "foot-contact clean-up: contact height in metres, 0: off (default: the model's; dance/foot_contact.hpp)")
      ->check(CLI::Range(0.0, 0.99));
  command.add_flag("--foot-cleanup-turns", options.foot_cleanup_turns, "with --foot-cleanup: also hold the heading while feet are down");
}

std::unique_ptr<dance::Performer> make_performer(const ModelFile& file, const std::string& source, const GenerationOptions& options) {
  DancerOptions dancer;
  dancer.gibbs_iterations = options.gibbs;
  dancer.seed = options.seed;
  dancer.init_noise = options.init_noise;
  auto performer = std::make_unique<dance::Performer>(file, source, dancer);
  if (options.smoothing >= 0) performer->set_output_smoothing(options.smoothing);
  if (options.foot_cleanup_turns && options.foot_cleanup_m < 0) throw Error("--foot-cleanup-turns needs --foot-cleanup");
  if (options.foot_cleanup_m >= 0) performer->set_foot_cleanup({options.foot_cleanup_m, options.foot_cleanup_turns});
  return performer;
}

}  // namespace groovenet::cli
