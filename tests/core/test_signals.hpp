#pragma once
// Known test signals for the descriptor tests. Noise comes from raw std::mt19937 bits through
// our own transform, so native and WASM builds test the very same samples.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace groovenet::testing {

inline std::vector<float> sine(double hz, double amplitude, double sample_rate, double seconds) {
  const auto n = std::size_t(seconds * sample_rate);
  std::vector<float> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = float(amplitude * std::sin(2.0 * M_PI * hz * double(i) / sample_rate));
  return x;
}

// Sum of harmonics h = 1..amplitudes.size() of f0, harmonic h with amplitudes[h - 1].
inline std::vector<float> harmonic_tone(double f0, const std::vector<double>& amplitudes, double sample_rate,
                                        double seconds) {
  const auto n = std::size_t(seconds * sample_rate);
  std::vector<float> x(n, 0.0f);
  for (std::size_t h = 0; h < amplitudes.size(); ++h) {
    for (std::size_t i = 0; i < n; ++i) {
      x[i] += float(amplitudes[h] * std::sin(2.0 * M_PI * f0 * double(h + 1) * double(i) / sample_rate));
    }
  }
  return x;
}

// Uniform white noise in [-amplitude, amplitude).
inline std::vector<float> white_noise(double amplitude, std::size_t n, std::uint32_t seed) {
  std::mt19937 bits(seed);
  std::vector<float> x(n);
  for (auto& v : x) v = float(amplitude * (double(bits()) / 2147483648.0 - 1.0));
  return x;
}

// Decaying 1 kHz bursts every `period` seconds from `first`, over quiet noise: a metronome.
inline std::vector<float> click_train(double sample_rate, double seconds, double period, double first) {
  std::vector<float> x(std::size_t(sample_rate * seconds));
  std::uint32_t state = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    state = state * 1664525u + 1013904223u;
    x[i] = 1e-3f * (float(state >> 8) / float(1u << 24) - 0.5f);
    const double t = double(i) / sample_rate;
    if (t < first) continue;
    const double since = std::fmod(t - first, period);
    x[i] += float(0.5 * std::exp(-since / 0.02) * std::sin(2.0 * M_PI * 1000.0 * t));
  }
  return x;
}

}  // namespace groovenet::testing
