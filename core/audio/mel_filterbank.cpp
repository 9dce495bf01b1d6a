#include "audio/mel_filterbank.hpp"

#include "audio/essentia_scales.hpp"
#include "audio/spectrum_sums.hpp"
#include "util/error.hpp"

#include <cmath>

namespace groovenet {

MelFilterbank::MelFilterbank(std::size_t bands, double low_hz, double high_hz, double sample_rate,
                             std::size_t spectrum_size) {
  using essentia_scales::hz_to_mel;
  using essentia_scales::mel_to_hz;
  if (bands == 0 || spectrum_size < 2 || !(high_hz > low_hz) || high_hz > sample_rate / 2) {
    throw Error("mel filterbank: needs bands > 0 and 0 <= low < high <= Nyquist");
  }
  // Band edges equally spaced in mel: band b is the triangle edges[b] .. edges[b + 2].
  std::vector<double> edges(bands + 2);
  const double low_mel = hz_to_mel(low_hz);
  const double step = (hz_to_mel(high_hz) - low_mel) / double(bands + 1);
  for (std::size_t i = 0; i < edges.size(); ++i) edges[i] = mel_to_hz(low_mel + step * double(i));

  const double bin_hz = (sample_rate / 2.0) / double(spectrum_size - 1);
  for (std::size_t b = 0; b < bands; ++b) {
    const double rise = hz_to_mel(edges[b + 1]) - hz_to_mel(edges[b]);
    const double fall = hz_to_mel(edges[b + 2]) - hz_to_mel(edges[b + 1]);
    const auto begin = std::size_t(std::ceil(edges[b] / bin_hz));
    const auto end = std::min(std::size_t(std::floor(edges[b + 2] / bin_hz)), spectrum_size - 1);
    first_bin_.push_back(begin);
    weight_offset_.push_back(weights_.size());
    double sum = 0.0;
    const std::size_t offset = weights_.size();
    for (std::size_t j = begin; j <= end; ++j) {
      const double f = double(j) * bin_hz;
      const double w = f < edges[b + 1] ? (hz_to_mel(f) - hz_to_mel(edges[b])) / rise
                                        : (hz_to_mel(edges[b + 2]) - hz_to_mel(f)) / fall;
      weights_.push_back(float(w));
      sum += w;
    }
    if (sum <= 0.0) {
      throw Error("mel filterbank: band " + std::to_string(b) +
                  " holds no spectrum bin (spectrum too short for this many bands)");
    }
    for (std::size_t k = offset; k < weights_.size(); ++k) weights_[k] = float(weights_[k] / sum);
  }
  weight_offset_.push_back(weights_.size());
}

void MelFilterbank::apply(const float* spectrum, float* out) const {
  for (std::size_t b = 0; b < first_bin_.size(); ++b) {
    const float* w = weights_.data() + weight_offset_[b];
    const std::size_t n = weight_offset_[b + 1] - weight_offset_[b];
    const float* x = spectrum + first_bin_[b];
    float sum = 0.0f;
    for (std::size_t k = 0; k < n; ++k) sum += x[k] * x[k] * w[k];
    out[b] = sum;
  }
}

void MelFilterbank::apply_to_power(const float* power, float* out) const {
  for (std::size_t b = 0; b < first_bin_.size(); ++b) {
    const std::size_t n = weight_offset_[b + 1] - weight_offset_[b];
    out[b] = dot_float(power + first_bin_[b], weights_.data() + weight_offset_[b], n);
  }
}

}  // namespace groovenet
