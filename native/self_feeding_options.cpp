#include "self_feeding_options.hpp"

namespace groovenet::cli {

void add_self_feeding_options(CLI::App& command, SelfFeeding& feeding) {
  command
      .add_option("--self-fed", feeding.self_fed,
                  "auto-conditioning: frames of each span of the past that the model generates itself "
                  "(model/self_fed_history.hpp; 0: the real past only)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  command.add_option("--true-fed", feeding.true_fed, "with --self-fed: real frames between the generated spans")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command.add_option("--self-fed-gibbs", feeding.gibbs_iterations, "Gibbs iterations of that generation")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  command
      .add_option("--self-fed-pose-limit", feeding.pose_limit,
                  "clip of the generated values, in standard deviations (the page clips at 5; 0: none)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
}

}  // namespace groovenet::cli
