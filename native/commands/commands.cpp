#include "commands.hpp"

#include <vector>

namespace groovenet::cli {
namespace {
std::vector<RegisterCommand>& registry() {
  static std::vector<RegisterCommand> commands;  // filled during static initialisation
  return commands;
}
}  // namespace

CommandRegistrar::CommandRegistrar(RegisterCommand register_command) {
  registry().push_back(register_command);
}

void register_commands(CLI::App& app) {
  for (RegisterCommand register_command : registry()) register_command(app);
}

}  // namespace groovenet::cli
