#pragma once
// Descriptors of the spectral peaks, as Essentia defines them: HarmonicPeaks (20 harmonics,
// tolerance 0.2), Tristimulus, Inharmonicity and Dissonance. Peaks come in ascending frequency.
// None of these allocate; where Essentia would throw on odd input (unordered or duplicate
// peaks), these compute on regardless, because a live audio stream must never stop.
#include "audio/peak_detection.hpp"

#include <array>
#include <cstddef>

namespace groovenet {

constexpr std::size_t kMaxHarmonics = 20;

// One entry per harmonic 1..20; a missing harmonic is (h * f0, 0). Empty (count 0) when f0 <= 0.
struct HarmonicPeaks {
  std::array<Peak, kMaxHarmonics> peaks{};
  std::size_t count = 0;
};

HarmonicPeaks harmonic_peaks(const Peak* peaks, std::size_t count, float f0);
std::array<float, 3> tristimulus(const HarmonicPeaks& harmonics);
float inharmonicity(const HarmonicPeaks& harmonics);
// scratch: room for `count` floats (loudness, bark and critical bandwidth of each peak).
float dissonance(const Peak* peaks, std::size_t count, float* scratch_loudness,
                 float* scratch_bandwidth);

}  // namespace groovenet
