#include "metrics/descriptor_stability.hpp"

#include "util/error.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace groovenet::metrics {

std::vector<double> descriptor_change(const std::vector<float>& original, const std::vector<float>& changed, std::size_t dimension,
                                      double tempo_factor, std::size_t skip_edge_frames) {
  if (dimension == 0) throw Error("descriptor change: a dimension of 0");
  if (original.size() % dimension || changed.size() % dimension) {
    throw Error("descriptor change: " + std::to_string(original.size()) + " and " + std::to_string(changed.size()) +
                " values are not whole frames of " + std::to_string(dimension));
  }
  if (!(tempo_factor >= 1.0 / 16 && tempo_factor <= 16)) throw Error("descriptor change: a tempo factor outside [1/16, 16]");
  const std::size_t frames = original.size() / dimension, changed_frames = changed.size() / dimension;
  std::vector<double> sum(dimension, 0), square(dimension, 0), difference(dimension, 0);
  std::size_t compared = 0;
  for (std::size_t t = skip_edge_frames; t + skip_edge_frames < frames; ++t) {
    const double at = double(t) / tempo_factor;
    const auto below = std::size_t(std::floor(at));
    if (below + 1 + skip_edge_frames >= changed_frames) break;  // the changed song's end
    if (below < skip_edge_frames) continue;
    const double w = at - double(below);
    ++compared;
    for (std::size_t k = 0; k < dimension; ++k) {
      const double x = original[t * dimension + k];
      const double y = (1 - w) * changed[below * dimension + k] + w * changed[(below + 1) * dimension + k];
      sum[k] += x;
      square[k] += x * x;
      difference[k] += (x - y) * (x - y);
    }
  }
  if (compared < 2) throw Error("descriptor change: fewer than 2 frames to compare");
  std::vector<double> change(dimension);
  for (std::size_t k = 0; k < dimension; ++k) {
    const double mean = sum[k] / double(compared);
    const double variance = std::max(0.0, square[k] / double(compared) - mean * mean);
    const double rms_difference = std::sqrt(difference[k] / double(compared));
    // A constant descriptor (silence in a band) has no spread to measure against.
    if (variance <= 1e-24) {
      change[k] = rms_difference <= 1e-12 ? 0.0 : std::numeric_limits<double>::infinity();
    } else {
      change[k] = rms_difference / std::sqrt(variance);
    }
  }
  return change;
}

}  // namespace groovenet::metrics
