#include "metrics/periodicity.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::metrics {
namespace {
// A period's multiples correlate as well as the period itself, but land nearer or farther from
// the frame grid, so their sampled peaks differ by a few percent: among peaks this close to the
// highest, the shortest period wins.
constexpr double kPeakTolerance = 0.05;
}  // namespace

std::vector<double> autocorrelation(const std::vector<double>& signal, std::size_t max_lag) {
  std::vector<double> r(max_lag + 1, 0.0);
  autocorrelation(signal.data(), signal.size(), max_lag, r.data());
  return r;
}

void autocorrelation(const double* signal, std::size_t n, std::size_t max_lag, double* r) {
  std::fill(r, r + max_lag + 1, 0.0);
  if (n < 2) return;
  double mean = 0;
  for (std::size_t t = 0; t < n; ++t) mean += signal[t];
  mean /= double(n);
  double energy = 0;
  for (std::size_t t = 0; t < n; ++t) energy += (signal[t] - mean) * (signal[t] - mean);
  energy /= double(n);
  if (energy <= 1e-300) return;
  for (std::size_t lag = 0; lag <= max_lag && lag < n; ++lag) {
    double sum = 0;
    for (std::size_t t = 0; t + lag < n; ++t) sum += (signal[t] - mean) * (signal[t + lag] - mean);
    r[lag] = sum / double(n) / energy;
  }
}

namespace {
// A local maximum refined by the parabola through it and its neighbours: returns the vertex's
// height and sets `offset` to its position relative to `lag`.
double refine_peak(const double* r, std::size_t lag, double& offset) {
  const double a = r[lag - 1], b = r[lag], c = r[lag + 1];
  const double denominator = a - 2 * b + c;
  offset = std::abs(denominator) > 1e-12 ? 0.5 * (a - c) / denominator : 0.0;
  return b - 0.25 * (a - c) * offset;
}
bool is_peak(const double* r, std::size_t lag) { return r[lag] > r[lag - 1] && r[lag] >= r[lag + 1]; }

// The near-tie rule's choice; returns its lag (0 when no peak lies in the range).
std::size_t choose_dominant_peak(const double* r, std::size_t min_lag, std::size_t max_lag, double fps, Periodicity& chosen) {
  min_lag = std::max<std::size_t>(min_lag, 1);
  double highest = -2, offset = 0;
  for (std::size_t lag = min_lag; lag <= max_lag; ++lag)
    if (is_peak(r, lag)) highest = std::max(highest, refine_peak(r, lag, offset));
  for (std::size_t lag = min_lag; lag <= max_lag; ++lag) {
    if (!is_peak(r, lag)) continue;
    const double height = refine_peak(r, lag, offset);
    if (height >= highest - kPeakTolerance * std::abs(highest)) {
      chosen = {(double(lag) + offset) / fps, height};
      return lag;
    }
  }
  chosen = {};
  return 0;
}

// The highest peak other than the one at chosen_lag, into chosen's runner-up fields.
void add_runner_up(const double* r, std::size_t min_lag, std::size_t max_lag, double fps, std::size_t chosen_lag, Periodicity& chosen) {
  bool any_other = false;
  double offset = 0;
  for (std::size_t lag = std::max<std::size_t>(min_lag, 1); lag <= max_lag; ++lag) {
    if (lag == chosen_lag || !is_peak(r, lag)) continue;
    const double height = refine_peak(r, lag, offset);
    if (!any_other || height > chosen.runner_up_strength) {
      chosen.runner_up_period_s = (double(lag) + offset) / fps;
      chosen.runner_up_strength = height;
      any_other = true;
    }
  }
}
}  // namespace

Periodicity dominant_peak(const double* r, std::size_t min_lag, std::size_t max_lag, double fps) {
  Periodicity chosen;
  choose_dominant_peak(r, min_lag, max_lag, fps, chosen);
  return chosen;
}

Periodicity preferred_peak(const double* r, std::size_t min_lag, std::size_t max_lag, double fps, double prior_period_s,
                           double prior_octaves) {
  if (!(prior_period_s > 0) || !(prior_octaves > 0)) throw Error("preferred peak: the prior's period and width must be positive");
  min_lag = std::max<std::size_t>(min_lag, 1);
  Periodicity best;
  double best_score = 0;
  bool found = false;
  for (std::size_t lag = min_lag; lag <= max_lag; ++lag) {
    if (!is_peak(r, lag)) continue;
    double offset = 0;
    const double height = refine_peak(r, lag, offset), period = (double(lag) + offset) / fps;
    const double octaves = std::log2(period / prior_period_s) / prior_octaves;
    const double score = height * std::exp(-0.5 * octaves * octaves);
    // Only positive correlation is periodicity; a lone negative peak is no tempo.
    if (height > 0 && (!found || score > best_score)) {
      best = {period, height};
      best_score = score;
      found = true;
    }
  }
  return best;
}

Periodicity dominant_period(const std::vector<double>& signal, double fps, double min_period_s, double max_period_s) {
  if (fps <= 0 || min_period_s <= 0 || max_period_s <= min_period_s) {
    throw Error("dominant period: invalid range [" + std::to_string(min_period_s) + ", " + std::to_string(max_period_s) +
                "] s at " + std::to_string(fps) + " fps");
  }
  const auto min_lag = static_cast<std::size_t>(std::max(1.0, std::floor(min_period_s * fps)));
  const auto max_lag = static_cast<std::size_t>(std::ceil(max_period_s * fps));
  if (signal.size() < max_lag + 2) return {};
  const std::vector<double> r = autocorrelation(signal, max_lag + 1);
  Periodicity chosen;
  const std::size_t lag = choose_dominant_peak(r.data(), min_lag, max_lag, fps, chosen);
  if (lag > 0) add_runner_up(r.data(), min_lag, max_lag, fps, lag, chosen);
  return chosen;
}

TempoRatio tempo_ratio(const std::vector<double>& reference, const std::vector<double>& changed, double fps, double min_period_s,
                       double max_period_s, double min_ratio, double max_ratio) {
  if (!(fps > 0) || !(min_period_s > 0) || !(max_period_s > min_period_s) || !(min_ratio > 0) || !(max_ratio > min_ratio))
    throw Error("tempo ratio: invalid periods or ratios");
  const auto min_lag = std::size_t(std::max(1.0, std::floor(min_period_s * fps)));
  const auto max_lag = std::size_t(std::ceil(max_period_s * fps));
  const auto reference_lags = std::size_t(std::ceil(double(max_lag) * max_ratio)) + 1;
  if (changed.size() < max_lag + 2 || reference.size() < reference_lags + 2) return {};
  const std::vector<double> r_changed = autocorrelation(changed, max_lag), r_reference = autocorrelation(reference, reference_lags);
  const std::size_t n = max_lag - min_lag + 1;
  std::vector<double> scaled(n);
  TempoRatio best;
  best.correlation = -2;
  const auto steps = std::size_t(std::lround((max_ratio - min_ratio) / 0.001));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double s = min_ratio + double(i) * 0.001;
    for (std::size_t k = 0; k < n; ++k) {
      const double lag = s * double(min_lag + k);
      const auto base = std::size_t(lag);
      const double fraction = lag - double(base);
      scaled[k] = r_reference[base] + fraction * (r_reference[std::min(base + 1, reference_lags)] - r_reference[base]);
    }
    // Pearson correlation of r_changed[min_lag..max_lag] with scaled.
    double mean_a = 0, mean_b = 0;
    for (std::size_t k = 0; k < n; ++k) {
      mean_a += r_changed[min_lag + k];
      mean_b += scaled[k];
    }
    mean_a /= double(n);
    mean_b /= double(n);
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = r_changed[min_lag + k] - mean_a, b = scaled[k] - mean_b;
      ab += a * b;
      aa += a * a;
      bb += b * b;
    }
    const double correlation = aa > 0 && bb > 0 ? ab / std::sqrt(aa * bb) : 0.0;
    if (correlation > best.correlation) best = {s, correlation};
  }
  return best;
}

bool period_matches(double period, double reference, double tolerance) {
  if (period <= 0 || reference <= 0) return false;
  for (double factor : {0.5, 1.0, 2.0}) {
    if (std::abs(period - factor * reference) <= tolerance * factor * reference) return true;
  }
  return false;
}

}  // namespace groovenet::metrics
