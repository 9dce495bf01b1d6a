#pragma once
// The model the CLI dances with when no -m is given: the shipped default, the one the page
// starts with. Its name is the one line of models/default-model, which the site builder reads
// too, so the page and the CLI cannot disagree.
#include <string>

namespace groovenet::cli {

// The folder holding the shipped models: $GROOVENET_MODELS_DIR if set (a CLI moved away from
// its source tree), else the source tree's models/ the CLI was built from.
std::string shipped_models_dir();

// The path of the shipped default model. Throws groovenet::Error naming what is missing and
// suggesting -m when the folder, its default-model file or the model is not there.
std::string default_model_path();

// `explicit_path` when given (the -m option), else the default; says which on stderr for the
// default so that a user knows what danced.
std::string model_path_or_default(const std::string& explicit_path, const char* command);

}  // namespace groovenet::cli
