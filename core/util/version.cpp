#include "util/version.hpp"

namespace groovenet {

// GROOVENET_VERSION comes from project(VERSION) in the root CMakeLists.
const char* version() { return GROOVENET_VERSION; }

}  // namespace groovenet
