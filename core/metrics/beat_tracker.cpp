#include "metrics/beat_tracker.hpp"

#include "metrics/periodicity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace groovenet::metrics {

BeatTrack track_beats(const std::vector<double>& onset, double fps, const BeatTrackerSettings& settings) {
  BeatTrack track;
  const auto min_lag = static_cast<std::size_t>(std::floor(60.0 * fps / settings.max_bpm));
  const auto max_lag = static_cast<std::size_t>(std::ceil(60.0 * fps / settings.min_bpm));
  if (onset.size() < 2 * max_lag + 2 || min_lag < 1) return track;

  // Normalise the envelope so that the tightness weight means the same on every song.
  double mean = 0, variance = 0;
  for (double x : onset) mean += x;
  mean /= double(onset.size());
  for (double x : onset) variance += (x - mean) * (x - mean);
  const double deviation = std::sqrt(variance / double(onset.size()));
  if (deviation <= 1e-12) return track;
  std::vector<double> strength(onset.size());
  for (std::size_t t = 0; t < onset.size(); ++t) strength[t] = (onset[t] - mean) / deviation;

  // Global tempo: autocorrelation times the log-Gaussian prior.
  const std::vector<double> r = autocorrelation(strength, max_lag + 1);
  double best = -std::numeric_limits<double>::infinity();
  double period = 0;
  for (std::size_t lag = std::max<std::size_t>(min_lag, 1); lag <= max_lag; ++lag) {
    const double bpm = 60.0 * fps / double(lag);
    const double octaves = std::log2(bpm / settings.prior_bpm) / settings.prior_octaves;
    const double weighted = r[lag] * std::exp(-0.5 * octaves * octaves);
    if (weighted > best) {
      best = weighted;
      period = double(lag);
    }
  }
  track.bpm = 60.0 * fps / period;

  // Dynamic programme over beat positions.
  const std::size_t n = strength.size();
  std::vector<double> score(n);
  std::vector<long> previous(n, -1);
  const auto lo = static_cast<long>(std::round(period / 2)), hi = static_cast<long>(std::round(2 * period));
  for (std::size_t t = 0; t < n; ++t) {
    double best_prior = 0;
    long best_index = -1;
    for (long back = lo; back <= hi; ++back) {
      const long tau = long(t) - back;
      if (tau < 0) break;
      const double penalty = std::log(double(back) / period);
      const double candidate = score[std::size_t(tau)] - settings.tightness * penalty * penalty;
      if (best_index < 0 || candidate > best_prior) {
        best_prior = candidate;
        best_index = tau;
      }
    }
    score[t] = strength[t] + (best_index >= 0 ? std::max(best_prior, 0.0) : 0.0);
    previous[t] = best_index >= 0 && best_prior > 0 ? best_index : -1;
  }

  // Backtrack from the best-scoring frame within the last period.
  const std::size_t tail = std::min<std::size_t>(n, std::size_t(std::round(period)));
  std::size_t end = n - 1;
  for (std::size_t t = n - tail; t < n; ++t) {
    if (score[t] > score[end]) end = t;
  }
  for (long t = long(end); t >= 0; t = previous[std::size_t(t)]) track.beats_s.push_back(double(t) / fps);
  std::reverse(track.beats_s.begin(), track.beats_s.end());
  return track;
}

}  // namespace groovenet::metrics
