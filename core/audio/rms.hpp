#pragma once
// Root mean square of a block of samples, Essentia's `RMS`: sqrt(mean(x²)).
#include <cstddef>

namespace groovenet {

// Accumulates in double so that a long window of small samples keeps its precision.
float rms(const float* samples, std::size_t n);

}  // namespace groovenet
