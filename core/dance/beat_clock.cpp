#include "dance/beat_clock.hpp"

#include "audio/descriptor_config.hpp"
#include "metrics/dance_evaluation.hpp"
#include "metrics/periodicity.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {
namespace {
constexpr double kTwoPi = 6.283185307179586;
// Bands are compressed as log(1 + kCompression * energy), as the evaluation's onset envelope
// compresses magnitudes (onset_envelope.hpp). A plain log would turn the near-zero and slightly
// negative values that the 5 Hz low-pass leaves in quiet bands into huge spurious onsets. Typical
// Bark energies of music are 1e-5 to 1e-1, so this maps them to about 0.7 to 9.
constexpr double kCompression = 1e5;

double wrap_half(double x) { return x - std::floor(x + 0.5); }  // into [-0.5, 0.5)
}  // namespace

std::vector<std::string> BeatClock::names() { return {"onset_strength", "beat_period", "beat_phase.sin", "beat_phase.cos"}; }

BeatClock::BeatClock(double fps, std::size_t descriptor_dimension, BeatClockSettings settings) : fps_(fps), settings_(settings) {
  if (!(fps > 0)) throw Error("beat clock: fps must be positive");
  if (descriptor_dimension < descriptor_index::kBark + descriptor_index::kBarkBands)
    throw Error("beat clock: a descriptor frame of " + std::to_string(descriptor_dimension) + " values has no Bark bands");
  if (!(settings.phase_gain >= 0 && settings.phase_gain <= 1)) throw Error("beat clock: phase gain must be in [0, 1]");
  min_lag_ = std::size_t(std::max(1.0, std::floor(metrics::kMinPeriodS * fps)));
  max_lag_ = std::size_t(std::ceil(metrics::kMaxPeriodS * fps));
  const auto window = std::size_t(std::lround(settings.window_seconds * fps));
  if (window < max_lag_ + 2)
    throw Error("beat clock: a window of " + std::to_string(settings.window_seconds) + " s is shorter than the longest period");
  if (!(settings.default_period_seconds * fps >= double(min_lag_))) throw Error("beat clock: the default period is too short");
  previous_log_bark_.assign(descriptor_index::kBarkBands, 0.0);
  ring_.assign(window, 0.0);
  detrend_.assign(std::max<std::size_t>(1, std::size_t(std::lround(settings.detrend_seconds * fps))), 0.0);
  window_.assign(window, 0.0);
  correlation_.assign(max_lag_ + 2, 0.0);
  reset();
}

void BeatClock::reset() {
  std::fill(ring_.begin(), ring_.end(), 0.0);
  std::fill(detrend_.begin(), detrend_.end(), 0.0);
  head_ = filled_ = detrend_head_ = detrend_filled_ = 0;
  detrend_sum_ = 0;
  has_previous_ = false;
  period_frames_ = settings_.default_period_seconds * fps_;
  phase_ = 0;
}

double BeatClock::onset_strength(const float* descriptors) {
  double rise = 0;
  for (std::size_t b = 0; b < descriptor_index::kBarkBands; ++b) {
    const double energy = double(descriptors[descriptor_index::kBark + b]);
    // A non-finite band (it should not happen) reads as silence rather than poisoning the clock.
    const double log_energy = std::log1p(kCompression * (std::isfinite(energy) ? std::max(energy, 0.0) : 0.0));
    if (has_previous_) rise += std::max(0.0, log_energy - previous_log_bark_[b]);
    previous_log_bark_[b] = log_energy;
  }
  has_previous_ = true;
  return rise;
}

double BeatClock::history(double frames_ago) const {
  // ring_[head_ - 1] is the newest value; frames_ago is in [0, filled_ - 1].
  const auto base = std::size_t(frames_ago);
  const double fraction = frames_ago - double(base);
  auto at = [&](std::size_t ago) { return ring_[(head_ + ring_.size() - 1 - ago) % ring_.size()]; };
  const double a = at(base);
  return base + 1 < filled_ ? a + fraction * (at(base + 1) - a) : a;
}

double BeatClock::measured_phase() const {
  // The comb of beats at t - offset - k * period (k = 0, 1, ...) that collects the most onset
  // strength; the phase now is offset / period after its latest beat.
  const auto offsets = std::size_t(std::ceil(period_frames_));
  double best = -1, best_offset = 0, before = 0, after = 0, previous = 0;
  auto comb = [&](double offset) {
    double sum = 0;
    for (double ago = offset; ago <= double(filled_ - 1); ago += period_frames_) sum += history(ago);
    return sum;
  };
  for (std::size_t o = 0; o < offsets; ++o) {
    const double score = comb(double(o));
    if (score > best) {
      best = score;
      best_offset = double(o);
      before = o ? previous : comb(period_frames_ - 1.0 > 0 ? period_frames_ - 1.0 : 0.0);
      after = comb(double(o + 1 < offsets ? o + 1 : 0));
    }
    previous = score;
  }
  const double denominator = before - 2 * best + after;
  const double refinement = std::abs(denominator) > 1e-12 ? std::clamp(0.5 * (before - after) / denominator, -0.5, 0.5) : 0.0;
  const double phase = (best_offset + refinement) / period_frames_;
  return phase - std::floor(phase);
}

void BeatClock::step(const float* descriptors, float* out) {
  const double onset = onset_strength(descriptors);
  // The mean of the last second is taken off, as the evaluation's envelope does, so that a
  // crescendo does not read as a long period.
  detrend_sum_ += onset - detrend_[detrend_head_];
  detrend_[detrend_head_] = onset;
  detrend_head_ = (detrend_head_ + 1) % detrend_.size();
  detrend_filled_ = std::min(detrend_filled_ + 1, detrend_.size());
  ring_[head_] = onset - detrend_sum_ / double(detrend_filled_);
  head_ = (head_ + 1) % ring_.size();
  filled_ = std::min(filled_ + 1, ring_.size());

  // The period, once the window holds two of the longest.
  if (filled_ >= max_lag_ + 2) {
    for (std::size_t i = 0; i < filled_; ++i) window_[i] = history(double(filled_ - 1 - i));
    metrics::autocorrelation(window_.data(), filled_, max_lag_ + 1, correlation_.data());
    const metrics::Periodicity peak = metrics::dominant_peak(correlation_.data(), min_lag_, max_lag_, fps_);
    if (peak.period_s > 0) period_frames_ = peak.period_s * fps_;
  }

  // The loop: one period per period, pulled towards the comb's phase once there is a beat to see.
  double phase = phase_ + 1.0 / period_frames_;
  if (filled_ >= std::size_t(std::ceil(2 * period_frames_))) phase += settings_.phase_gain * wrap_half(measured_phase() - phase);
  phase_ = phase - std::floor(phase);

  out[0] = float(onset);
  out[kPeriodOutput] = float(period_frames_ / fps_);
  out[2] = float(std::sin(kTwoPi * phase_));
  out[3] = float(std::cos(kTwoPi * phase_));
}

std::vector<float> with_beat_clock(const std::vector<float>& descriptors, std::size_t dimension, double fps,
                                   const BeatClockSettings& settings) {
  if (dimension == 0 || descriptors.size() % dimension) throw Error("beat clock: descriptor rows are not whole frames");
  BeatClock clock(fps, dimension, settings);
  const std::size_t frames = descriptors.size() / dimension, width = dimension + BeatClock::kOutputs;
  std::vector<float> out(frames * width);
  for (std::size_t t = 0; t < frames; ++t) {
    std::copy_n(descriptors.data() + t * dimension, dimension, out.data() + t * width);
    clock.step(descriptors.data() + t * dimension, out.data() + t * width + dimension);
  }
  return out;
}

}  // namespace groovenet::dance
