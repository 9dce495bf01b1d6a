// The `groovenet` command-line tool: each subcommand lives in its own file under commands/ and
// registers itself here.
#include "commands/commands.hpp"
#include "util/error.hpp"
#include "util/log.hpp"
#include "util/version.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  groovenet::set_log_callback([](groovenet::LogLevel level, std::string_view message) {
    if (level == groovenet::LogLevel::debug) return;
    std::cerr << message << '\n';
  });

  CLI::App app{"GrooveNet: music-driven dance generation with a factored conditional RBM"};
  app.set_version_flag("--version", std::string(groovenet::version()));
  app.require_subcommand(1);
  groovenet::cli::register_commands(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const groovenet::Error& error) {
    std::cerr << "groovenet: " << error.what() << '\n';
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "groovenet: unexpected error: " << error.what() << '\n';
    return 2;
  }
  return 0;
}
