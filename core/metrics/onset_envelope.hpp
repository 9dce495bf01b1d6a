#pragma once
// The music's onset-strength envelope, the input of the beat tracker and of the music's
// periodicity in the evaluation: spectral flux of the log-compressed magnitude spectrum,
// half-wave rectified and summed over bins (Böck et al. 2012; librosa's onset_strength is the
// same idea on a mel spectrogram), with the mean removed over a sliding second so that loud
// passages do not dominate. Computed at its own rate (100 frames per second by default), not at
// the model's: beat times need finer steps than 25 fps, and the model's descriptors are low-passed
// at 5 Hz, which blurs onsets.
#include <cstddef>
#include <vector>

namespace groovenet::metrics {

struct OnsetSettings {
  double fps = 100.0;          // envelope frames per second
  std::size_t window = 2048;   // FFT size, samples (Hann window)
  double compression = 1000.0; // log(1 + compression * |X|)
  double detrend_s = 1.0;      // width of the moving mean that is subtracted (0 = none)
};

// Onset envelope of mono samples at sample_rate. Frame k is centred at time k / fps.
std::vector<double> onset_envelope(const float* samples, std::size_t count, double sample_rate, const OnsetSettings& settings = {});

}  // namespace groovenet::metrics
