#pragma once
// The core reports failures by throwing groovenet::Error with a message that names the input and
// the problem ("model.gnm: tensor 'W_hid' has shape [500,400], expected [500,500]"). The CLI
// prints it; the WASM layer turns it into a JavaScript Error with the same message.
#include <stdexcept>
#include <string>

namespace groovenet {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace groovenet
