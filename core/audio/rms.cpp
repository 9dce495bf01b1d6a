#include "audio/rms.hpp"

#include <cmath>

namespace groovenet {

float rms(const float* samples, std::size_t n) {
  if (n == 0) return 0.0f;
  double sum_of_squares = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum_of_squares += double(samples[i]) * samples[i];
  return static_cast<float>(std::sqrt(sum_of_squares / double(n)));
}

}  // namespace groovenet
