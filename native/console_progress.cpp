#include "console_progress.hpp"

#include <cstdio>

namespace groovenet::cli {

Progress console_progress(const std::string& command) {
  return [command](const std::string& what, std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\r%s: %-24s %zu/%zu", command.c_str(), what.c_str(), done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

}  // namespace groovenet::cli
