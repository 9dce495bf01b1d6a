#pragma once
// Frequency scales and weightings exactly as Essentia defines them (essentiamath.h and
// dissonance.cpp), so the descriptors built on them match Essentia's values.
#include <cmath>

namespace groovenet::essentia_scales {

inline double hz_to_bark(double f) {
  double b = ((26.81 * f) / (1960.0 + f)) - 0.53;
  if (b < 2) b += 0.15 * (2 - b);
  if (b > 20.1) b += 0.22 * (b - 20.1);
  return b;
}

inline double bark_to_hz(double z) {
  if (z < 2) z = (z - 0.3) / 0.85;
  if (z > 20.1) z = (z - 4.422) / 1.22;
  return 1960.0 * (z + 0.53) / (26.28 - z);
}

inline double bark_critical_bandwidth(double z) { return 52548.0 / (z * z - 52.56 * z + 690.39); }

// HTK mel scale (Essentia's hz2mel10 / mel102hz), the default warping of MelBands and MFCC.
inline double hz_to_mel(double hz) { return 2595.0 * std::log10(hz / 700.0 + 1.0); }
inline double mel_to_hz(double mel) { return 700.0 * (std::pow(10.0, mel / 2595.0) - 1.0); }

// A-weighting as an amplitude factor (+2 dB at 1 kHz normalisation, as in Essentia).
inline double a_weighting(double f) {
  const double f2 = f * f;
  return 1.25893 * 12200.0 * 12200.0 * (f2 * f2) /
         ((f2 + 20.6 * 20.6) * (f2 + 12200.0 * 12200.0) * std::sqrt(f2 + 107.7 * 107.7) *
          std::sqrt(f2 + 737.9 * 737.9));
}

// Plomp & Levelt's consonance curve as fitted by Essentia; df in critical bandwidths.
inline double plomp_levelt(double df) {
  if (df < 0) return 1;
  if (df > 1.18) return 1;
  const double res = -6.58977878 * df * df * df * df * df + 28.58224226 * df * df * df * df +
                     -47.36739986 * df * df * df + 35.70679761 * df * df + -10.36526344 * df +
                     1.00026609;
  if (res < 0) return 0;
  if (res > 1) return 1;
  return res;
}

}  // namespace groovenet::essentia_scales
