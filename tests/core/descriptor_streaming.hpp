#pragma once
// Streams a signal through a DescriptorExtractor the way the AudioWorklet does, for the tests of
// the streamed frames (test_descriptor_streaming.cpp).
#include "audio/descriptor_extractor.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace groovenet::testing {

// Pushes x in blocks of `block` (at most the extractor's capacity), then finishes, appending every
// frame to `frames`; reserve it first and the stream itself allocates nothing. Returns the frames.
inline std::size_t stream_through(DescriptorExtractor& extractor, const std::vector<float>& x, std::size_t block,
                                  std::vector<float>& frames) {
  std::size_t emitted = 0;
  for (std::size_t start = 0; start < x.size(); start += block) {
    const std::size_t n = std::min(block, x.size() - start);
    std::copy_n(x.data() + start, n, extractor.input());
    const std::size_t got = extractor.push(n);
    frames.insert(frames.end(), extractor.output(), extractor.output() + got * extractor.dimension());
    emitted += got;
  }
  const std::size_t got = extractor.finish();
  frames.insert(frames.end(), extractor.output(), extractor.output() + got * extractor.dimension());
  return emitted + got;
}

inline std::vector<float> streamed(const std::vector<float>& x, const DescriptorConfig& config, std::size_t block) {
  DescriptorExtractor extractor(config, block);
  std::vector<float> frames;
  stream_through(extractor, x, block, frames);
  return frames;
}

// Samples pushed, in whole blocks, when the first frame comes out (0: none within x).
inline std::size_t samples_until_first_frame(DescriptorExtractor& extractor, const std::vector<float>& x, std::size_t block) {
  std::size_t pushed = 0;
  for (std::size_t start = 0; start + block <= x.size(); start += block) {
    std::copy_n(x.data() + start, block, extractor.input());
    pushed += block;
    if (extractor.push(block) > 0) return pushed;
  }
  return 0;
}

}  // namespace groovenet::testing
