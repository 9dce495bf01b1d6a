#include "audio/tonal_descriptors.hpp"

#include "audio/essentia_scales.hpp"

#include <cmath>

namespace groovenet {

HarmonicPeaks harmonic_peaks(const Peak* peaks, std::size_t count, float f0) {
  HarmonicPeaks out;
  if (!(f0 > 0.0f) || count == 0) return out;
  constexpr double kTolerance = 0.2;
  const double ratio_max = double(kMaxHarmonics) + kTolerance;
  std::array<int, kMaxHarmonics> chosen;
  std::array<double, kMaxHarmonics> distance{};
  chosen.fill(-1);
  for (std::size_t i = 0; i < count; ++i) {
    const double ratio = double(peaks[i].position) / double(f0);
    const long number = std::lround(ratio);
    const double d = std::fabs(ratio - double(number));
    if (d <= kTolerance && ratio <= ratio_max && number > 0) {
      const std::size_t h = std::size_t(number - 1);
      if (chosen[h] == -1 || d < distance[h]) {
        chosen[h] = int(i);
        distance[h] = d;
      } else if (d == distance[h] && peaks[i].value > peaks[chosen[h]].value) {
        chosen[h] = int(i);
      }
    }
  }
  for (std::size_t h = 0; h < kMaxHarmonics; ++h) {
    out.peaks[h] = chosen[h] < 0 ? Peak{float(double(h + 1) * f0), 0.0f} : peaks[chosen[h]];
  }
  out.count = kMaxHarmonics;
  return out;
}

std::array<float, 3> tristimulus(const HarmonicPeaks& harmonics) {
  std::array<float, 3> t{0.0f, 0.0f, 0.0f};
  double sum = 0.0;
  for (std::size_t i = 0; i < harmonics.count; ++i) sum += harmonics.peaks[i].value;
  if (sum == 0.0) return t;
  t[0] = float(harmonics.peaks[0].value / sum);
  if (harmonics.count < 4) return t;
  t[1] = float((double(harmonics.peaks[1].value) + harmonics.peaks[2].value + harmonics.peaks[3].value) / sum);
  if (harmonics.count < 5) return t;
  double rest = 0.0;
  for (std::size_t i = 4; i < harmonics.count; ++i) rest += harmonics.peaks[i].value;
  t[2] = float(rest / sum);
  return t;
}

float inharmonicity(const HarmonicPeaks& harmonics) {
  if (harmonics.count == 0) return 0.0f;
  const double f0 = harmonics.peaks[0].position;
  if (!(f0 > 0.0)) return 0.0f;
  double num = 0.0;
  double den = double(harmonics.peaks[0].value) * harmonics.peaks[0].value;
  for (std::size_t i = 1; i < harmonics.count; ++i) {
    const double f = harmonics.peaks[i].position;
    const double m2 = double(harmonics.peaks[i].value) * harmonics.peaks[i].value;
    num += std::fabs(f - std::round(f / f0) * f0) * m2;
    den += m2;
  }
  return den == 0.0 ? 1.0f : float(num / (den * f0));
}

float dissonance(const Peak* peaks, std::size_t count, float* loudness, float* bandwidth) {
  using namespace essentia_scales;
  double total_loudness = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    // Essentia applies the A-weighting factor twice: the peak values stand for intensities.
    const double a = a_weighting(peaks[i].position);
    loudness[i] = float(double(peaks[i].value) * a * a);
    total_loudness += loudness[i];
    bandwidth[i] = float(bark_critical_bandwidth(hz_to_bark(peaks[i].position)));
  }
  if (total_loudness == 0.0) return 0.0f;

  double total = 0.0;
  for (std::size_t p1 = 0; p1 < count; ++p1) {
    const double f1 = peaks[p1].position;
    if (f1 <= 50.0) continue;  // Essentia ignores peaks below 50 Hz
    const double bark = hz_to_bark(f1);
    const double start = bark_to_hz(bark - 1.18);
    const double end = bark_to_hz(bark + 1.18);
    std::size_t p2 = 0;
    while (p2 < count && peaks[p2].position < start && peaks[p2].position < 50.0) ++p2;
    double peak_dissonance = 0.0;
    for (; p2 < count && peaks[p2].position < end && peaks[p2].position < 10000.0; ++p2) {
      const double cbw = std::fmin(bandwidth[p1], bandwidth[p2]);
      const double d = 1.0 - plomp_levelt(std::fabs(double(peaks[p2].position) - f1) / cbw);
      if (d > 0) peak_dissonance += d * (double(loudness[p2]) + loudness[p1]) / total_loudness;
    }
    const double partial = loudness[p1] / total_loudness;
    total += peak_dissonance > partial ? partial : peak_dissonance;
  }
  return float(total / 2.0);
}

}  // namespace groovenet
