// `--recipe FILE` sets a command's options from the file, the command line wins over it, and a
// file that names an option the command lacks is refused naming the file and the option.
#include "recipe_option.hpp"
#include "temporary_folder.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace groovenet;

namespace {
struct Parsed {
  int epochs = 30;
  double lr = 0.01;
  bool clock = false;
  std::vector<std::string> left_out;
};

Parsed parse(std::vector<std::string> args) {
  Parsed parsed;
  CLI::App app("test");
  CLI::App* command = app.add_subcommand("train");
  cli::add_recipe_option(*command);
  command->add_option("--epochs", parsed.epochs);
  command->add_option("--lr", parsed.lr);
  command->add_flag("--beat-clock", parsed.clock);
  command->add_option("--leave-out-descriptors", parsed.left_out);
  args.insert(args.begin(), "train");
  std::reverse(args.begin(), args.end());  // CLI11 takes a reversed argument list
  app.parse(args);
  return parsed;
}
}  // namespace

TEST_CASE("a recipe sets the options it names, and the command line wins over it") {
  test::TemporaryFolder folder("groovenet-recipe");
  const std::string recipe = (folder.path / "r.recipe").string();
  cli::write_file_atomically(recipe, "# a comment\nepochs = 8\nlr = 0.5\nbeat-clock = true\nleave-out-descriptors = [\"rms\", \"pitch\"]\n");
  const Parsed from_file = parse({"--recipe", recipe});
  CHECK(from_file.epochs == 8);
  CHECK(from_file.lr == 0.5);
  CHECK(from_file.clock);
  CHECK(from_file.left_out == std::vector<std::string>{"rms", "pitch"});
  const Parsed overridden = parse({"--recipe", recipe, "--epochs", "3"});
  CHECK(overridden.epochs == 3);
  CHECK(overridden.lr == 0.5);
  const Parsed before = parse({"--epochs", "4", "--recipe", recipe});
  CHECK(before.epochs == 4);
  CHECK(parse({}).epochs == 30);
}

TEST_CASE("a recipe naming an option the command lacks, or a section, is refused naming the file") {
  test::TemporaryFolder folder("groovenet-recipe");
  const std::string recipe = (folder.path / "old.recipe").string();
  cli::write_file_atomically(recipe, "epochs = 8\ntempo-warp = 0.55\n");
  CHECK_THROWS_WITH_AS(parse({"--recipe", recipe}), (recipe + ": `train` has no option --tempo-warp").c_str(), Error);
  cli::write_file_atomically(recipe, "[train]\nepochs = 8\n");
  CHECK_THROWS_WITH_AS(parse({"--recipe", recipe}), (recipe + ": a recipe has no sections ([train])").c_str(), Error);
}
