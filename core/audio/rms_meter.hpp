#pragma once
// Streaming RMS per analysis frame: the simplest descriptor, and the first thing the AudioWorklet
// computes in WASM. Samples go into a caller-visible input buffer of fixed capacity (so the
// browser can write straight into WASM memory), frames come out in a fixed output buffer.
#include "audio/framer.hpp"

#include <cstddef>
#include <vector>

namespace groovenet {

class RmsMeter {
 public:
  // capacity: the most samples one push() may carry; also bounds the frames one push can emit.
  RmsMeter(std::size_t window, std::size_t hop, std::size_t capacity);

  float* input() { return input_.data(); }
  std::size_t capacity() const { return input_.size(); }

  // Consumes the first n samples of input(); returns how many frames completed. Their RMS values
  // are output()[0 .. returned). Throws if n exceeds capacity().
  std::size_t push(std::size_t n);
  const float* output() const { return output_.data(); }
  std::size_t output_capacity() const { return output_.size(); }

  const Framer& framer() const { return framer_; }

 private:
  Framer framer_;
  std::vector<float> input_;
  std::vector<float> output_;
};

}  // namespace groovenet
