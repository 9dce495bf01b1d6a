#pragma once
// The one-line progress counter the loading commands print on stderr: "\r<command>: <what> n/N",
// ending the line when n reaches N.
#include "tang_takes.hpp"

#include <string>

namespace groovenet::cli {

Progress console_progress(const std::string& command);

}  // namespace groovenet::cli
