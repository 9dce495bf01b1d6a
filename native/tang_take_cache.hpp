#pragma once
// A cache of loaded Tang takes (fitted motion and song descriptors), so that training and
// evaluation runs after the first skip minutes of skeleton fitting and audio analysis. One file
// per selection of takes, named by a hash of everything the result depends on: the program's
// version, the descriptor settings, the selected folders and each input file's size and
// modification time. A stale, foreign or damaged cache file is ignored (and rebuilt), never
// trusted.
#include "tang_takes.hpp"

#include <optional>
#include <string>
#include <vector>

namespace groovenet::cli {

// $XDG_CACHE_HOME/groovenet, else $HOME/.cache/groovenet, else "" (no cache).
std::string default_cache_folder();

// The cache file for these takes of root under folder.
std::string tang_cache_path(const std::string& folder, const std::string& root, const std::vector<std::string>& names,
                            const DescriptorConfig& config);

// The cached takes, or nothing when the file is absent or unreadable (the reason goes to `why`).
std::optional<LoadedTakes> read_tang_cache(const std::string& path, std::string* why = nullptr);
void write_tang_cache(const std::string& path, const LoadedTakes& takes);

}  // namespace groovenet::cli
