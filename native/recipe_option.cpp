#include "recipe_option.hpp"

#include "util/error.hpp"

#include <string>
#include <vector>

namespace groovenet::cli {

void add_recipe_option(CLI::App& command) {
  CLI::App* app = &command;
  // Options' values are taken in the order the options were added: --recipe, added first, puts
  // the file's values on the options after it before they are taken.
  command
      .add_option_function<std::string>(
          "--recipe",
          [app](const std::string& path) {
            std::vector<CLI::ConfigItem> items;
            try {
              items = CLI::ConfigTOML().from_file(path);
            } catch (const CLI::ParseError& error) {
              throw Error(path + ": not a recipe: " + error.what());
            }
            for (const CLI::ConfigItem& item : items) {
              if (!item.parents.empty()) throw Error(path + ": a recipe has no sections ([" + item.parents.front() + "])");
              CLI::Option* option = app->get_option_no_throw("--" + item.name);
              if (option == nullptr || item.name == "recipe" || item.name == "help")
                throw Error(path + ": `" + app->get_name() + "` has no option --" + item.name);
              if (option->count() == 0) option->add_result(item.inputs);  // the command line wins
            }
          },
          "read the options from this file (lines `option = value`; the command line wins)")
      ->check(CLI::ExistingFile);
}

}  // namespace groovenet::cli
