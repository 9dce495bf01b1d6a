// Embind layer for the page and node module: what the project is and how it reports itself.
#include "util/version.hpp"

#include <emscripten/bind.h>

#include <string>

EMSCRIPTEN_BINDINGS(groovenet_core) {
  emscripten::function("version", +[]() { return std::string(groovenet::version()); });
}
