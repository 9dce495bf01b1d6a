#include "dance/tempo_warp.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {

TempoWarp::TempoWarp(double fps, TempoWarpSettings settings) : settings_(settings) {
  if (!(fps > 0)) throw Error("tempo warp: fps must be positive");
  if (!(settings.reference_period_s > 0)) throw Error("tempo warp: the reference period must be positive");
  if (!(settings.min_rate > 0 && settings.min_rate <= 1 && settings.max_rate >= 1))
    throw Error("tempo warp: the rate limits must satisfy 0 < min <= 1 <= max");
  // Two model frames per output frame at most: the Performer's cost per frame stays bounded.
  if (settings.max_rate > 2) throw Error("tempo warp: the maximum rate is 2 model frames per output frame");
  if (!(settings.smoothing_seconds >= 0)) throw Error("tempo warp: the smoothing time must be >= 0");
  alpha_ = settings.smoothing_seconds > 0 ? 1.0 - std::exp(-1.0 / (settings.smoothing_seconds * fps)) : 1.0;
  reset();
}

void TempoWarp::reset() {
  log_rate_ = 0;
  started_ = false;
}

double TempoWarp::target(double clock_period_s) const {
  // A period that is not a positive number (no clock yet) keeps the reference tempo.
  const double rate = clock_period_s > 0 && std::isfinite(clock_period_s) ? settings_.reference_period_s / clock_period_s : 1.0;
  return std::log(std::clamp(rate, settings_.min_rate, settings_.max_rate));
}

double TempoWarp::advance(double clock_period_s) {
  const double goal = target(clock_period_s);
  log_rate_ = started_ ? log_rate_ + alpha_ * (goal - log_rate_) : goal;
  started_ = true;
  return rate();
}

double TempoWarp::rate() const { return std::exp(log_rate_); }

WarpedFrames warp_frames(const float* clock_periods, std::size_t stride, std::size_t frames, double fps,
                         const TempoWarpSettings& settings) {
  WarpedFrames out;
  if (frames == 0) return out;
  TempoWarp warp(fps, settings);
  out.positions.reserve(std::size_t(double(frames) * settings.max_rate) + 2);
  out.made_at.reserve(out.positions.capacity());
  out.rates.reserve(out.positions.capacity());
  out.frame_rates.reserve(frames);
  double rate = warp.advance(double(clock_periods[0]));  // real frame 0 makes model frame 0
  out.frame_rates.push_back(rate);
  out.positions.push_back(0.0);
  out.made_at.push_back(0);
  out.rates.push_back(rate);
  double phase = 0;
  for (std::size_t t = 1; t < frames; ++t) {
    rate = warp.advance(double(clock_periods[t * stride]));
    out.frame_rates.push_back(rate);
    phase += rate;
    while (phase >= 1) {
      phase -= 1;
      // The accumulated rate reached the next whole frame phase / rate of a frame ago.
      out.positions.push_back(std::max(0.0, double(t) - phase / rate));
      out.made_at.push_back(t);
      out.rates.push_back(rate);
    }
  }
  return out;
}

}  // namespace groovenet::dance
