#pragma once
// Diagnostics from the core go through one settable callback, never to a stream of its own:
// the CLI sends them to stderr, the page to the console, tests may capture them.
#include <functional>
#include <string_view>

namespace groovenet {

enum class LogLevel { debug, info, warning, error };

using LogCallback = std::function<void(LogLevel, std::string_view)>;

// Replaces the callback; an empty one silences the core. Returns the previous callback.
LogCallback set_log_callback(LogCallback callback);

void log(LogLevel level, std::string_view message);

}  // namespace groovenet
