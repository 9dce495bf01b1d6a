#include "audio/framer.hpp"

#include "util/error.hpp"

#include <string>

namespace groovenet {

Framer::Framer(std::size_t window, std::size_t hop) : window_(window), hop_(hop), buffer_(window) {
  if (window == 0 || hop == 0) {
    throw Error("framer: window and hop must be positive (window " + std::to_string(window) +
                ", hop " + std::to_string(hop) + ")");
  }
}

void Framer::reset() {
  filled_ = 0;
  skip_ = 0;
  frames_emitted_ = 0;
}

}  // namespace groovenet
