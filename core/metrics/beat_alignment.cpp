#include "metrics/beat_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace groovenet::metrics {

std::vector<double> kinematic_envelope(const JointPositions& positions) {
  positions.require(2, "kinematic envelope");
  std::vector<double> envelope(positions.frames - 1, 0.0);
  for (std::size_t t = 0; t + 1 < positions.frames; ++t) {
    for (std::size_t j = 0; j < positions.joints; ++j) envelope[t] += (positions.at(t + 1, j) - positions.at(t, j)).norm();
  }
  return envelope;
}

std::vector<std::size_t> local_minima(const std::vector<double>& values, std::size_t order) {
  std::vector<std::size_t> minima;
  const std::size_t n = values.size();
  if (n == 0 || order == 0) return minima;
  for (std::size_t i = 0; i < n; ++i) {
    bool is_minimum = true;
    for (std::size_t s = 1; s <= order && is_minimum; ++s) {
      const std::size_t before = i >= s ? i - s : 0;
      const std::size_t after = std::min(i + s, n - 1);
      is_minimum = values[i] < values[before] && values[i] < values[after];
    }
    if (is_minimum) minima.push_back(i);
  }
  return minima;
}

std::vector<double> motion_beats(const JointPositions& positions, const BeatAlignSettings& settings) {
  const auto order = static_cast<std::size_t>(std::max(1.0, std::round(settings.minimum_half_width_s * positions.fps)));
  std::vector<double> beats;
  for (std::size_t index : local_minima(kinematic_envelope(positions), order)) beats.push_back(double(index) / positions.fps);
  return beats;
}

double beat_align_score(const std::vector<double>& motion_beats_s, const std::vector<double>& music_beats_s,
                        const BeatAlignSettings& settings) {
  if (motion_beats_s.empty() || music_beats_s.empty()) return 0.0;
  std::vector<double> music = music_beats_s;
  std::sort(music.begin(), music.end());
  double sum = 0;
  for (double m : motion_beats_s) {
    // Nearest music beat by binary search.
    const auto it = std::lower_bound(music.begin(), music.end(), m);
    double nearest = std::numeric_limits<double>::infinity();
    if (it != music.end()) nearest = std::min(nearest, std::abs(*it - m));
    if (it != music.begin()) nearest = std::min(nearest, std::abs(*(it - 1) - m));
    sum += std::exp(-nearest * nearest / (2 * settings.sigma_s * settings.sigma_s));
  }
  return sum / double(motion_beats_s.size());
}

}  // namespace groovenet::metrics
