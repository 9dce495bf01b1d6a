#include "dance/style_features.hpp"

#include "audio/descriptor_config.hpp"
#include "dance/beat_clock.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace groovenet::dance {
namespace {
namespace layout = descriptor_index;
constexpr double kOnsetSeconds = 12.0;   // the onset history the meter is read from
constexpr double kDetrendSeconds = 1.0;  // the onset's running mean over this is taken off
// The lags of the onset autocorrelation, in seconds: a log-spaced grid (six per octave) from a
// quarter second to beyond a bar of the slowest dance. It is the music's periodicity profile, free
// of the beat clock's choice of metrical level: tempo and meter (a waltz's strongest repetition is
// three beats, the others' two and four) both show in it.
constexpr double kFirstLagSeconds = 0.25;
constexpr double kLagsPerOctave = 6;
constexpr std::size_t kMeterLags = 22;

// The per-frame values whose running mean and deviation are features: tempo and its stability,
// onset density and sharpness, loudness and dynamics. Timbre (MFCC, spectral shape, band energies)
// was left out: it tells recordings apart more than dances, and measured worse on unheard songs.
const char* const kWithDeviation[] = {"log2_beat_period", "log_onset_strength", "log_rms"};
constexpr std::size_t kDeviations = sizeof(kWithDeviation) / sizeof(kWithDeviation[0]);
constexpr std::size_t kScalars = kDeviations + kMeterLags;

double lag_seconds(std::size_t i) { return kFirstLagSeconds * std::exp2(double(i) / kLagsPerOctave); }
double finite_or(double x, double fallback) { return std::isfinite(x) ? x : fallback; }
double positive(float x) { return std::isfinite(x) ? std::max(double(x), 0.0) : 0.0; }
}  // namespace

const std::vector<std::string>& StyleFeatures::names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const char* name : kWithDeviation) {
      out.push_back(std::string(name) + ".mean");
      out.push_back(std::string(name) + ".deviation");
    }
    for (std::size_t i = 0; i < kMeterLags; ++i) {
      char name[48];
      std::snprintf(name, sizeof name, "onset_autocorrelation.%.3fs.mean", lag_seconds(i));
      out.push_back(name);
    }
    return out;
  }();
  return names;
}

StyleFeatures::StyleFeatures(double fps, double window_seconds) : fps_(fps) {
  if (!(fps > 0)) throw Error("style features: fps must be positive");
  if (!(window_seconds > 0)) throw Error("style features: the window must be positive");
  decay_ = std::exp(-1.0 / (window_seconds * fps));
  scalars_.assign(kScalars, 0.0);
  sum_.assign(kScalars, 0.0);
  sum_squares_.assign(kScalars, 0.0);
  onsets_.assign(std::size_t(std::lround(kOnsetSeconds * fps)), 0.0);
  values_.assign(names().size(), 0.0f);
  reset();
}

void StyleFeatures::reset() {
  std::fill(sum_.begin(), sum_.end(), 0.0);
  std::fill(sum_squares_.begin(), sum_squares_.end(), 0.0);
  std::fill(onsets_.begin(), onsets_.end(), 0.0);
  std::fill(values_.begin(), values_.end(), 0.0f);
  head_ = filled_ = frames_ = 0;
  weight_ = onset_mean_ = loudness_ = 0;
}

void StyleFeatures::step(const float* d, const float* clock) {
  // The onset ring, detrended by its running mean, and its autocorrelation at the meter's lags.
  const double onset = positive(clock[0]);
  const double detrend = std::exp(-1.0 / (kDetrendSeconds * fps_));
  onset_mean_ = frames_ ? detrend * onset_mean_ + (1 - detrend) * onset : onset;
  onsets_[head_] = onset - onset_mean_;
  head_ = (head_ + 1) % onsets_.size();
  filled_ = std::min(filled_ + 1, onsets_.size());
  const double period_seconds = std::clamp(finite_or(double(clock[BeatClock::kPeriodOutput]), 0.5), 0.05, 10.0);

  std::size_t k = 0;
  double* s = scalars_.data();
  s[k++] = std::log2(period_seconds);
  s[k++] = std::log1p(onset);
  s[k++] = std::log(positive(d[layout::kRms]) + 1e-4);

  // The ring's newest value sits at head_ - 1; x(i) is the value i frames ago.
  const std::size_t n = filled_, size = onsets_.size();
  auto x = [&](std::size_t ago) { return onsets_[(head_ + size - 1 - ago) % size]; };
  double energy = 0;
  for (std::size_t i = 0; i < n; ++i) energy += x(i) * x(i);
  for (std::size_t l = 0; l < kMeterLags; ++l) {
    const double lag = lag_seconds(l) * fps_;
    double r = 0;
    // A lag is read once the history is a third longer than it.
    if (energy > 1e-12 && lag + 1 < double(n) * 0.75) {
      const auto whole = std::size_t(lag);
      const double fraction = lag - double(whole);
      for (std::size_t i = 0; i + whole + 1 < n; ++i) r += x(i) * ((1 - fraction) * x(i + whole) + fraction * x(i + whole + 1));
      r /= energy;
    }
    s[k++] = r;
  }

  // Running sums, normalised by the running weight so the statistics are unbiased from the start.
  weight_ = decay_ * weight_ + (1 - decay_);
  for (std::size_t i = 0; i < kScalars; ++i) {
    const double v = finite_or(s[i], 0);
    sum_[i] = decay_ * sum_[i] + (1 - decay_) * v;
    sum_squares_[i] = decay_ * sum_squares_[i] + (1 - decay_) * v * v;
  }
  loudness_ = decay_ * loudness_ + (1 - decay_) * positive(d[layout::kRms]);
  ++frames_;

  std::size_t out = 0;
  for (std::size_t i = 0; i < kScalars; ++i) {
    const double mean = sum_[i] / weight_;
    values_[out++] = float(mean);
    if (i < kDeviations) values_[out++] = float(std::sqrt(std::max(0.0, sum_squares_[i] / weight_ - mean * mean)));
  }
}

}  // namespace groovenet::dance
