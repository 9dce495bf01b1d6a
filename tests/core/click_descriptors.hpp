#pragma once
// Descriptor frames of a click track, for the beat clock's and the tempo warp's tests: every
// Bark band jumps from quiet to loud for one frame on every beat. A beat every period_frames
// frames, the first at frame `first`; the other descriptors are 0.
#include "audio/descriptor_config.hpp"

#include <cmath>
#include <vector>

namespace groovenet::testing {

inline std::vector<float> click_descriptors(std::size_t frames, double period_frames, double first) {
  namespace layout = groovenet::descriptor_index;
  const std::size_t dimension = DescriptorConfig::size();
  std::vector<float> descriptors(frames * dimension, 0.0f);
  for (std::size_t t = 0; t < frames; ++t)
    for (std::size_t b = 0; b < layout::kBarkBands; ++b) descriptors[t * dimension + layout::kBark + b] = 1e-4f;
  for (double beat = first; beat < double(frames); beat += period_frames) {
    const auto t = std::size_t(std::lround(beat));
    for (std::size_t b = 0; b < layout::kBarkBands; ++b) descriptors[t * dimension + layout::kBark + b] = 1.0f;
  }
  return descriptors;
}

}  // namespace groovenet::testing
