#pragma once
// `--recipe FILE`: a training command's options read from a file, one `name = value` line per
// long option without its dashes (CLI11's TOML config format), lists in brackets:
//   epochs = 8
//   leave-out-descriptors = ["rms", "dissonance"]
// Options given on the command line win over the file's. The shipped models' recipes are
// models/*.recipe. CLI11 reads the file; the values are handed to the subcommand's options here
// because this CLI11 (2.1) applies a config file to the top-level command only.
#include <CLI/CLI.hpp>

namespace groovenet::cli {

// Adds --recipe to `command`; call it before adding the options a recipe may set.
void add_recipe_option(CLI::App& command);

}  // namespace groovenet::cli
