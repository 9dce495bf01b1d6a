#include "audio/pitch_yin_fft.hpp"

#include "audio/descriptor_config.hpp"
#include "audio/spectrum_sums.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet {
namespace {
PeakDetection::Settings yin_minimum_settings(double sample_rate, std::size_t frame_size,
                                             double min_hz, double max_hz) {
  const double half = double(frame_size / 2);
  PeakDetection::Settings s;
  // Essentia scales lags by range / (size - 1) with range = frame_size/2 + 1: kept as it is.
  s.range = half + 1.0;
  s.max_peaks = 1;
  s.min_position = std::min(std::floor(sample_rate / max_hz), half);
  s.max_position = std::min(std::ceil(sample_rate / min_hz), half);
  s.order = PeakDetection::Order::kByValue;
  if (s.max_position <= s.min_position) throw Error("pitch: frequency range too narrow for the frame size");
  return s;
}

// The spectral weighting of Essentia's PitchYinFFT ('custom', its default, the curve designed
// for this estimator): dB gains at these frequencies, interpolated per bin.
constexpr double kMaskHz[] = {0.,     20.,    25.,    31.5,   40.,    50.,    63.,    80.,    100.,
                              125.,   160.,   200.,   250.,   315.,   400.,   500.,   630.,   800.,
                              1000.,  1250.,  1600.,  2000.,  2500.,  3150.,  4000.,  5000.,  6300.,
                              8000.,  9000.,  10000., 12500., 15000., 20000., 25100.};
constexpr double kMaskDb[] = {-75.8, -70.1, -60.8, -52.1, -44.2, -37.5, -31.3, -25.6, -20.9,
                              -16.5, -12.6, -9.6,  -7.0,  -4.7,  -3.0,  -1.8,  -0.8,  -0.2,
                              -0.0,  0.5,   1.6,   3.2,   5.4,   7.8,   8.1,   5.3,   -2.4,
                              -11.1, -12.8, -12.2, -7.4,  -17.8, -17.8, -17.8};
constexpr std::size_t kMaskSize = sizeof kMaskHz / sizeof kMaskHz[0];

// Per-bin power weights, following PitchYinFFT::spectralWeights (the same interpolation, kept
// as Essentia writes it); above the table's last frequency the last gain holds.
std::vector<float> spectral_weights(double sample_rate, std::size_t frame_size) {
  std::vector<float> weights(frame_size / 2 + 1);
  std::size_t j = 1;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double freq = double(i) / double(frame_size) * sample_rate;
    while (j + 1 < kMaskSize && freq > kMaskHz[j]) ++j;
    const double a0 = kMaskDb[j - 1], f0 = kMaskHz[j - 1], a1 = kMaskDb[j], f1 = kMaskHz[j];
    double db;
    if (freq > kMaskHz[kMaskSize - 1]) {
      db = kMaskDb[kMaskSize - 1];
    } else if (f0 == f1) {
      db = a0;
    } else if (f0 == 0) {
      db = (a1 - a0) / f1 * freq + a0;
    } else {
      db = (a1 - a0) / (f1 - f0) * freq + (a0 - (a1 - a0) / (f1 / f0 - 1.0));
    }
    weights[i] = float(std::pow(10.0, db / 20.0));  // db2lin(db / 2): a power gain
  }
  return weights;
}

}  // namespace

PitchYinFft::PitchYinFft(double sample_rate, std::size_t frame_size, double min_hz, double max_hz)
    : sample_rate_(sample_rate),
      frame_size_(frame_size),
      transform_(frame_size / 2),
      squared_(frame_size / 2 + 1, 0.0f),
      weights_(spectral_weights(sample_rate, frame_size)),
      autocorrelation_(frame_size / 2 + 1),
      yin_(frame_size / 2 + 1),
      minimum_(yin_minimum_settings(sample_rate, frame_size, min_hz, max_hz), frame_size / 2 + 1) {}

PitchEstimate PitchYinFft::estimate(const float* spectrum) {
  const std::size_t bins = frame_size_ / 2 + 1;
  for (std::size_t l = 0; l < bins; ++l) squared_[l] = spectrum[l] * spectrum[l] * weights_[l];
  return estimate_weighted();
}

PitchEstimate PitchYinFft::estimate_from_power(const float* power) {
  const std::size_t bins = frame_size_ / 2 + 1;
  for (std::size_t l = 0; l < bins; ++l) squared_[l] = power[l] * weights_[l];
  return estimate_weighted();
}

PitchEstimate PitchYinFft::estimate_weighted() {
  const std::size_t bins = frame_size_ / 2 + 1;
  const double sum = 2.0 * sum_double(squared_.data(), bins);
  if (sum == 0.0) return {};

  // The autocorrelation: the FFT of the mirrored squared_ (frame_size values), real and even.
  transform_.forward(squared_.data(), autocorrelation_.data());
  // YIN difference d(tau) = sum - r(tau), cumulatively mean-normalised; negated so that its
  // minimum is a peak for PeakDetection. The running sum moves on once per four lags (their
  // partial sums are formed beside it), so its chain of dependent adds is a quarter as long;
  // the divisions are independent of each other.
  yin_[0] = -1.0f;
  double running = 0.0;
  std::size_t tau = 1;
  for (; tau + 4 <= bins; tau += 4) {
    double d[4], r[4];
    for (std::size_t l = 0; l < 4; ++l) d[l] = sum - double(autocorrelation_[tau + l]);
    const double p1 = d[0] + d[1], p2 = p1 + d[2], p3 = p2 + d[3];
    r[0] = running + d[0], r[1] = running + p1, r[2] = running + p2, r[3] = running + p3;
    running = r[3];
    for (std::size_t l = 0; l < 4; ++l) {
      const double q = d[l] * double(tau + l) / (r[l] > 0.0 ? r[l] : 1.0);
      yin_[tau + l] = float(-(r[l] > 0.0 ? q : 1.0));
    }
  }
  for (; tau < bins; ++tau) {
    double d = sum - double(autocorrelation_[tau]);
    running += d;
    d = running > 0.0 ? d * double(tau) / running : 1.0;
    yin_[tau] = float(-d);
  }
  const std::size_t found = minimum_.detect(yin_.data(), bins);
  if (found == 0 || minimum_.peaks()[0].position <= 0.0f) return {};
  const Peak& best = minimum_.peaks()[0];
  PitchEstimate estimate;
  estimate.pitch = float(sample_rate_ / best.position);
  estimate.confidence = 1.0f + best.value;  // 1 - yin minimum
  if (!std::isfinite(estimate.pitch) || !std::isfinite(estimate.confidence)) return {};
  return estimate;
}

PitchSalience::PitchSalience(double sample_rate, std::size_t spectrum_size, double low_hz, double high_hz)
    : spectrum_size_(spectrum_size),
      low_index_(std::size_t(low_hz * double(spectrum_size) / (sample_rate / 2.0))),
      high_index_(std::size_t(high_hz * double(spectrum_size) / (sample_rate / 2.0))),
      fft_(fast_fft_size(spectrum_size + high_index_ + 1)),
      inverse_(fft_.size() / 2),
      padded_(fft_.size(), 0.0f),
      transform_(fft_.size() / 2 + 1),
      power_(fft_.size() / 2 + 1),
      autocorrelation_(fft_.size() / 2 + 1) {
  if (!(low_hz < high_hz) || high_index_ >= spectrum_size || low_index_ >= high_index_) {
    throw Error("pitch salience: needs low < high < Nyquist");
  }
}

float PitchSalience::salience(const float* spectrum) {
  std::copy(spectrum, spectrum + spectrum_size_, padded_.begin());
  std::fill(padded_.begin() + long(spectrum_size_), padded_.end(), 0.0f);
  fft_.forward(padded_.data(), transform_.data());
  for (std::size_t m = 0; m < power_.size(); ++m) power_[m] = std::norm(transform_[m]);
  inverse_.forward(power_.data(), autocorrelation_.data());  // the autocorrelation, times fft size
  const float at_zero = autocorrelation_[0];
  if (!(at_zero > 0.0f)) return 0.0f;
  const float best = *std::max_element(autocorrelation_.begin() + long(low_index_),
                                       autocorrelation_.begin() + long(high_index_));
  const float s = best / at_zero;
  return std::isfinite(s) ? s : 0.0f;
}

}  // namespace groovenet
