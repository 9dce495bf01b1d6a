#pragma once
// One analysis window in, one raw descriptor frame out (the layout of DescriptorConfig::names()).
// The chain follows Essentia's: normalised Hann window, zero padding to a power of two, magnitude
// spectrum, then each descriptor from the spectrum or its peaks. Every buffer is made in the
// constructor; analyze() does not allocate. Stateful only for the spectral flux (the spectrum one
// descriptor hop earlier), which reset() clears.
#include "audio/descriptor_config.hpp"
#include "audio/mel_filterbank.hpp"
#include "audio/peak_detection.hpp"
#include "audio/pitch_yin_fft.hpp"
#include "audio/real_fft.hpp"

#include <complex>
#include <cstddef>
#include <vector>

namespace groovenet {

class FrameAnalyzer {
 public:
  explicit FrameAnalyzer(const DescriptorConfig& config);

  // window: config.window_samples() samples; out: DescriptorConfig::size() values.
  void analyze(const float* window, float* out);
  void reset();

  // The magnitude spectrum of the last analyze() (spectrum_size() values), for tests and plots.
  const float* spectrum() const { return spectrum_.data(); }
  // The factor from Essentia's band energies (sums of |X_k|^2) to the ones computed here.
  float power_scale() const { return power_scale_; }
  std::size_t spectrum_size() const { return spectrum_.size(); }

 private:
  struct BinRange {
    std::size_t begin;  // first bin
    std::size_t end;    // one past the last bin
  };

  void spectral_shape(float* out) const;

  DescriptorConfig config_;
  std::size_t window_size_;
  std::vector<float> hann_;
  std::vector<float> padded_;
  std::vector<std::complex<float>> bins_;
  std::vector<float> spectrum_;
  std::vector<float> power_;  // spectrum_ squared, for the band energies, mel bands and YIN
  std::vector<float> previous_spectrum_;  // the flux compares each window with the one before
  float peak_magnitude_ = 0.0f;
  float power_scale_ = 1.0f;  // turns sums of |X_k|^2 into mean squares (see the constructor)
  RealFft fft_;
  struct BandWeights {
    std::size_t first_bin;
    std::size_t offset;  // into bark_weights_
    std::size_t count;
  };
  std::vector<BandWeights> bark_bands_;
  std::vector<float> bark_weights_;
  std::vector<BinRange> energy_bins_;
  MelFilterbank mel_;
  std::vector<float> mel_bands_;
  std::vector<float> dct_;  // kMfcc x mel bands, row-major
  PeakDetection complexity_peaks_;
  PeakDetection spectral_peaks_;
  PitchYinFft pitch_;
  PitchSalience salience_;
  std::vector<float> scratch_loudness_;
  std::vector<float> scratch_bandwidth_;
};

}  // namespace groovenet
