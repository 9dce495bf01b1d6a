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
// Lags of the meter's autocorrelation, in beat periods: the half beat (syncopation), the beat,
// and the groupings of two, three and four beats.
constexpr double kMeterBeats[] = {0.5, 1.0, 1.5, 2.0, 3.0, 4.0};
constexpr std::size_t kMeterLags = sizeof(kMeterBeats) / sizeof(kMeterBeats[0]);

// The per-frame values whose running mean and deviation are features, then those whose mean alone is.
const char* const kWithDeviation[] = {"log2_beat_period", "log_onset_strength", "log_rms"};
constexpr std::size_t kDeviations = sizeof(kWithDeviation) / sizeof(kWithDeviation[0]);
const char* const kMeanOnly[] = {"log_spectral_centroid", "spectral_flux", "spectral_complexity", "log_spectral_rolloff",
                                 "spectral_crest", "pitch_salience", "pitch_confidence", "dissonance", "inharmonicity",
                                 "mfcc_01", "mfcc_02", "mfcc_03", "mfcc_04", "mfcc_05", "mfcc_06", "mfcc_07", "mfcc_08",
                                 "mfcc_09", "mfcc_10", "mfcc_11", "mfcc_12", "energy_low_share", "energy_middle_low_share",
                                 "energy_middle_high_share", "energy_high_share"};
constexpr std::size_t kMeans = sizeof(kMeanOnly) / sizeof(kMeanOnly[0]);
constexpr std::size_t kScalars = kDeviations + kMeans + kMeterLags;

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
    for (const char* name : kMeanOnly) out.push_back(std::string(name) + ".mean");
    for (double beats : kMeterBeats) {
      char name[48];
      std::snprintf(name, sizeof name, "onset_autocorrelation.%gbeats.mean", beats);
      out.push_back(name);
    }
    // Tempo enters twice, as its log and its square about 120 BPM, so a linear model can
    // favour a band of tempi rather than only the faster or slower end.
    out.push_back("log2_beat_period.mean.squared");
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
  const double period_frames = std::clamp(finite_or(double(clock[BeatClock::kPeriodOutput]), 0.5), 0.05, 10.0) * fps_;

  std::size_t k = 0;
  double* s = scalars_.data();
  s[k++] = std::log2(period_frames / fps_);
  s[k++] = std::log1p(onset);
  s[k++] = std::log(positive(d[layout::kRms]) + 1e-4);
  s[k++] = std::log1p(positive(d[layout::kCentroid]));
  s[k++] = finite_or(d[layout::kFlux], 0);
  s[k++] = finite_or(d[layout::kComplexity], 0);
  s[k++] = std::log1p(positive(d[layout::kRolloff]));
  s[k++] = finite_or(d[layout::kCrest], 0);
  s[k++] = finite_or(d[layout::kPitchSalience], 0);
  s[k++] = finite_or(d[layout::kPitchConfidence], 0);
  s[k++] = finite_or(d[layout::kDissonance], 0);
  s[k++] = finite_or(d[layout::kInharmonicity], 0);
  for (std::size_t c = 1; c < layout::kMfcc; ++c) s[k++] = finite_or(d[layout::kMfccFirst + c], 0);
  double total = 0;
  for (std::size_t b = 0; b < 4; ++b) total += positive(d[layout::kEnergyLow + b]);
  for (std::size_t b = 0; b < 4; ++b) s[k++] = std::log((positive(d[layout::kEnergyLow + b]) + 1e-8) / (total + 4e-8));

  // The ring's newest value sits at head_ - 1; x(i) is the value i frames ago.
  const std::size_t n = filled_, size = onsets_.size();
  auto x = [&](std::size_t ago) { return onsets_[(head_ + size - 1 - ago) % size]; };
  double energy = 0;
  for (std::size_t i = 0; i < n; ++i) energy += x(i) * x(i);
  for (double beats : kMeterBeats) {
    const double lag = beats * period_frames;
    double r = 0;
    // A lag needs a few of its lengths of history (and a beat's worth at the least) to be read.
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
  const double tempo = sum_[0] / weight_ + 1.0;  // log2 of the period about half a second
  values_[out++] = float(tempo * tempo);
}

}  // namespace groovenet::dance
