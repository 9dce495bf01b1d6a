#include "metrics/time_scaling.hpp"

#include "util/catmull_rom.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::metrics {

std::vector<float> time_scaled_frames(const float* data, std::size_t count, std::size_t values, double factor, const char* what) {
  if (count < 2) throw Error(std::string(what) + ": needs at least 2 frames, got " + std::to_string(count));
  if (!(factor >= 1.0 / 16 && factor <= 16.0))
    throw Error(std::string(what) + ": factor " + std::to_string(factor) + " is outside [1/16, 16]");
  const double last = double(count - 1);
  // The last output frame is the last whose time stays within the input (a small epsilon
  // keeps a factor that lands exactly on the last frame from losing it to rounding).
  const std::size_t frames = std::size_t(std::floor(last / factor + 1e-9)) + 1;
  std::vector<float> out(frames * values);
  for (std::size_t t = 0; t < frames; ++t) {
    const double time = std::min(double(t) * factor, last);
    const std::size_t i = std::min(std::size_t(time), count - 2);
    const double w = time - double(i);
    // Catmull-Rom between frames i and i + 1; past either end the neighbour is extrapolated
    // linearly, so a motion along a straight line at constant speed stays exactly that.
    const float* p1 = data + i * values;
    const float* p2 = p1 + values;
    const float* p0 = i > 0 ? p1 - values : nullptr;
    const float* p3 = i + 2 < count ? p2 + values : nullptr;
    float* y = out.data() + t * values;
    for (std::size_t k = 0; k < values; ++k) {
      const double b = p1[k], c = p2[k];
      const double a = p0 ? double(p0[k]) : 2 * b - c;
      const double d = p3 ? double(p3[k]) : 2 * c - b;
      y[k] = float(catmull_rom(a, b, c, d, w));
    }
  }
  return out;
}

std::vector<float> time_scaled_positions(const JointPositions& motion, double factor) {
  motion.require(2, "time scaling");
  return time_scaled_frames(motion.xyz, motion.frames, 3 * motion.joints, factor);
}

}  // namespace groovenet::metrics
