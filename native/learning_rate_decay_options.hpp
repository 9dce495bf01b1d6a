#pragma once
// The learning-rate decay options (model/learning_rate_decay.hpp) on `train` and `train-patterns`.
#include "model/learning_rate_decay.hpp"

#include <CLI/CLI.hpp>

namespace groovenet::cli {

void add_learning_rate_decay_options(CLI::App& command, LearningRateDecay& decay);

}  // namespace groovenet::cli
