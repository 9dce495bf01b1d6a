#include "learning_rate_decay_options.hpp"

namespace groovenet::cli {

void add_learning_rate_decay_options(CLI::App& command, LearningRateDecay& decay) {
  command
      .add_option("--lr-decay", decay.per_epoch,
                  "factor applied to every learning rate and the update cap once per epoch after --lr-decay-from "
                  "(model/learning_rate_decay.hpp; 1: none)")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  command.add_option("--lr-decay-from", decay.from_epoch, "the last epoch run at the full learning rate")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
}

}  // namespace groovenet::cli
