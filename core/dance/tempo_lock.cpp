#include "dance/tempo_lock.hpp"

#include "metrics/dance_evaluation.hpp"
#include "metrics/periodicity.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {

double folded_ratio(double period, double reference) {
  if (!(period > 0) || !(reference > 0) || !std::isfinite(period) || !std::isfinite(reference)) return 1.0;
  double ratio = period / reference;
  const double top = std::sqrt(2.0);
  while (ratio >= top) ratio /= 2;
  while (ratio < top / 2) ratio *= 2;
  return ratio;
}

std::string tempo_lock_problem(const TempoLockSettings& settings) {
  // Shorter than two of the longest periods, the autocorrelation would not see one.
  if (!(settings.window_seconds >= 2 * metrics::kMaxPeriodS) || !std::isfinite(settings.window_seconds))
    return "the window must be at least " + std::to_string(int(2 * metrics::kMaxPeriodS)) + " s, twice the longest period";
  if (!(settings.smoothing_seconds >= 0) || !std::isfinite(settings.smoothing_seconds)) return "the smoothing time must be >= 0";
  return {};
}

TempoLock::TempoLock(double fps, std::size_t dimension, TempoLockSettings settings)
    : fps_(fps), settings_(settings), dimension_(dimension) {
  if (!(fps > 0)) throw Error("tempo lock: fps must be positive");
  if (dimension == 0) throw Error("tempo lock: a model frame has no values");
  if (const std::string problem = tempo_lock_problem(settings); !problem.empty()) throw Error("tempo lock: " + problem);
  min_lag_ = std::size_t(std::max(1.0, std::floor(metrics::kMinPeriodS * fps)));
  max_lag_ = std::size_t(std::ceil(metrics::kMaxPeriodS * fps));
  const auto window = std::max(2 * max_lag_ + 2, std::size_t(std::lround(settings.window_seconds * fps)));
  alpha_ = settings.smoothing_seconds > 0 ? 1.0 - std::exp(-1.0 / (settings.smoothing_seconds * fps)) : 1.0;
  previous_.assign(dimension, 0.0f);
  ring_.assign(window, 0.0);
  window_.assign(window, 0.0);
  correlation_.assign(max_lag_ + 2, 0.0);
  reset();
}

void TempoLock::reset() {
  std::fill(ring_.begin(), ring_.end(), 0.0);
  head_ = filled_ = 0;
  has_previous_ = false;
  log_rate_ = 0;
  dance_period_s_ = 0;
}

void TempoLock::observe(const float* frame) {
  double step = 0;
  for (std::size_t i = 0; i < dimension_; ++i) {
    const double d = double(frame[i]) - double(previous_[i]);
    step += d * d;
    previous_[i] = frame[i];
  }
  if (!has_previous_) {
    has_previous_ = true;
    return;
  }
  ring_[head_] = std::isfinite(step) ? std::sqrt(step) : 0.0;
  head_ = (head_ + 1) % ring_.size();
  filled_ = std::min(filled_ + 1, ring_.size());
}

double TempoLock::advance(double clock_period_s) {
  if (filled_ >= 2 * max_lag_ + 2) {
    // Oldest first, as the autocorrelation reads a signal.
    const std::size_t start = (head_ + ring_.size() - filled_) % ring_.size();
    for (std::size_t i = 0; i < filled_; ++i) window_[i] = ring_[(start + i) % ring_.size()];
    metrics::autocorrelation(window_.data(), filled_, max_lag_ + 1, correlation_.data());
    const metrics::Periodicity peak = metrics::dominant_peak(correlation_.data(), min_lag_, max_lag_, fps_);
    if (peak.period_s > 0) dance_period_s_ = peak.period_s;
  }
  if (engaged()) {
    const double goal = std::log(folded_ratio(dance_period_s_, clock_period_s));
    log_rate_ += alpha_ * (goal - log_rate_);
  }
  return rate();
}

double TempoLock::rate() const { return std::exp(log_rate_); }

}  // namespace groovenet::dance
