#include "audio/rms_meter.hpp"

#include "audio/rms.hpp"
#include "util/error.hpp"

#include <string>

namespace groovenet {

RmsMeter::RmsMeter(std::size_t window, std::size_t hop, std::size_t capacity)
    : framer_(window, hop), input_(capacity), output_(capacity / hop + 2) {
  if (capacity == 0) throw Error("rms meter: capacity must be positive");
}

std::size_t RmsMeter::push(std::size_t n) {
  if (n > input_.size()) {
    throw Error("rms meter: pushed " + std::to_string(n) + " samples, capacity is " +
                std::to_string(input_.size()));
  }
  std::size_t produced = 0;
  const std::size_t window = framer_.window();
  framer_.push(input_.data(), n, [&](const float* frame) { output_[produced++] = rms(frame, window); });
  return produced;
}

}  // namespace groovenet
