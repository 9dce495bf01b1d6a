#include "util/log.hpp"

#include <utility>

namespace groovenet {
namespace {
LogCallback& current_callback() {
  static LogCallback callback;  // silent until a host installs one
  return callback;
}
}  // namespace

LogCallback set_log_callback(LogCallback callback) {
  return std::exchange(current_callback(), std::move(callback));
}

void log(LogLevel level, std::string_view message) {
  if (const auto& callback = current_callback()) callback(level, message);
}

}  // namespace groovenet
