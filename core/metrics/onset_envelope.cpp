#include "metrics/onset_envelope.hpp"

#include "audio/real_fft.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace groovenet::metrics {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::vector<double> onset_envelope(const float* samples, std::size_t count, double sample_rate, const OnsetSettings& settings) {
  if (!(sample_rate > 0) || !(settings.fps > 0) || settings.window < 4 || settings.window % 2 != 0) {
    throw Error("onset envelope: needs a positive sample rate and frame rate and an even window of at least 4 samples");
  }
  const double hop = sample_rate / settings.fps;
  const std::size_t frames = count == 0 ? 0 : std::size_t(std::floor(double(count - 1) / hop)) + 1;
  const std::size_t n = settings.window, bins = n / 2 + 1;
  std::vector<float> window(n), frame(n);
  for (std::size_t i = 0; i < n; ++i) window[i] = float(0.5 - 0.5 * std::cos(2.0 * kPi * double(i) / double(n)));
  RealFft fft(n);
  std::vector<std::complex<float>> spectrum(bins);
  std::vector<double> previous(bins, 0.0), current(bins), flux(frames, 0.0);
  for (std::size_t k = 0; k < frames; ++k) {
    const auto centre = std::ptrdiff_t(std::llround(double(k) * hop));
    for (std::size_t i = 0; i < n; ++i) {
      const std::ptrdiff_t at = centre - std::ptrdiff_t(n / 2) + std::ptrdiff_t(i);
      float x = at >= 0 && at < std::ptrdiff_t(count) ? samples[at] : 0.0f;
      if (!std::isfinite(x)) x = 0.0f;  // a corrupt sample must not poison the whole envelope
      frame[i] = x * window[i];
    }
    fft.forward(frame.data(), spectrum.data());
    double sum = 0.0;
    for (std::size_t b = 0; b < bins; ++b) {
      current[b] = std::log1p(settings.compression * double(std::abs(spectrum[b])) / double(n));
      if (k > 0) sum += std::max(0.0, current[b] - previous[b]);
    }
    flux[k] = sum;
    std::swap(previous, current);
  }
  if (settings.detrend_s <= 0 || frames == 0) return flux;
  // Subtract a centred moving mean (prefix sums), then rectify again.
  const auto half = std::size_t(std::lround(settings.detrend_s * settings.fps / 2));
  std::vector<double> prefix(frames + 1, 0.0);
  for (std::size_t k = 0; k < frames; ++k) prefix[k + 1] = prefix[k] + flux[k];
  std::vector<double> out(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    const std::size_t lo = k > half ? k - half : 0, hi = std::min(frames, k + half + 1);
    out[k] = std::max(0.0, flux[k] - (prefix[hi] - prefix[lo]) / double(hi - lo));
  }
  return out;
}

}  // namespace groovenet::metrics
