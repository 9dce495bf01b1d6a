#pragma once
// Every subcommand registers itself on the app; its callback does the work. Callbacks throw
// groovenet::Error for bad input, and main() prints the message and exits non-zero.
#include <CLI/CLI.hpp>

namespace groovenet::cli {

void register_rms(CLI::App& app);

// Called once by main(): adds every subcommand above.
inline void register_commands(CLI::App& app) {
  register_rms(app);
}

}  // namespace groovenet::cli
