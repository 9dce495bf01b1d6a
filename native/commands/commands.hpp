#pragma once
// Every subcommand lives in its own file under commands/ and registers itself with
// GROOVENET_COMMAND(register_function); main() then adds them all to the app.
// The callback of a subcommand does the work and throws groovenet::Error for bad input; main()
// prints the message and exits non-zero.
#include <CLI/CLI.hpp>

namespace groovenet::cli {

using RegisterCommand = void (*)(CLI::App& app);

struct CommandRegistrar {
  explicit CommandRegistrar(RegisterCommand register_command);
};

// Called once by main(): adds every registered subcommand.
void register_commands(CLI::App& app);

}  // namespace groovenet::cli

#define GROOVENET_COMMAND_CONCAT_INNER(a, b) a##b
#define GROOVENET_COMMAND_CONCAT(a, b) GROOVENET_COMMAND_CONCAT_INNER(a, b)
#define GROOVENET_COMMAND(register_function)                                                   \
  static const ::groovenet::cli::CommandRegistrar GROOVENET_COMMAND_CONCAT(groovenet_command_, \
                                                                           __LINE__)(register_function)
