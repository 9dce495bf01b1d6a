#pragma once
// The auto-conditioning options (model/self_fed_history.hpp) on `train` and `train-patterns`.
#include "model/self_fed_history.hpp"

#include <CLI/CLI.hpp>

namespace groovenet::cli {

void add_self_feeding_options(CLI::App& command, SelfFeeding& feeding);

}  // namespace groovenet::cli
