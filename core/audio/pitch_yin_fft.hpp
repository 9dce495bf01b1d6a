#pragma once
// Pitch and its confidence by YIN computed through the FFT (Essentia's PitchYinFFT with its
// default spectral weighting and interpolated minimum): the squared magnitude spectrum's inverse transform is the
// autocorrelation, from which the cumulative-mean-normalised difference follows in O(N log N).
#include "audio/peak_detection.hpp"
#include "audio/real_fft.hpp"

#include <complex>
#include <cstddef>
#include <vector>

namespace groovenet {

struct PitchEstimate {
  float pitch = 0.0f;       // Hz; 0 when no pitch was found (silence)
  float confidence = 0.0f;  // 1 - the YIN minimum
};

class PitchYinFft {
 public:
  // frame_size: the FFT size the spectrum was computed with (spectrum has frame_size/2 + 1 bins).
  PitchYinFft(double sample_rate, std::size_t frame_size, double min_hz = 20.0, double max_hz = 22050.0);

  PitchEstimate estimate(const float* spectrum);
  // The same from the squared spectrum (power[k] = spectrum[k]^2), which the caller may share.
  PitchEstimate estimate_from_power(const float* power);

 private:
  PitchEstimate estimate_weighted();  // from squared_, already weighted

  double sample_rate_;
  std::size_t frame_size_;
  EvenRealTransform transform_;              // of the mirrored weighted power spectrum
  std::vector<float> squared_;               // frame_size/2 + 1: the unique half
  std::vector<float> weights_;               // per-bin power weighting (Essentia's 'custom')
  std::vector<float> autocorrelation_;       // frame_size/2 + 1
  std::vector<float> yin_;                   // frame_size/2 + 1, negated for peak detection
  PeakDetection minimum_;
};

// Essentia's PitchSalience: the spectrum's autocorrelation maximum for lags between low_hz and
// high_hz, over its value at lag 0. Computed through an FFT long enough to avoid wrap-around.
class PitchSalience {
 public:
  PitchSalience(double sample_rate, std::size_t spectrum_size, double low_hz = 100.0, double high_hz = 5000.0);

  float salience(const float* spectrum);

 private:
  std::size_t spectrum_size_;
  std::size_t low_index_;
  std::size_t high_index_;
  RealFft fft_;
  EvenRealTransform inverse_;  // |X|^2 is real and even: its inverse transform, at half the cost
  std::vector<float> padded_;
  std::vector<std::complex<float>> transform_;
  std::vector<float> power_;
  std::vector<float> autocorrelation_;
};

}  // namespace groovenet
