#pragma once
// What the descriptor extractor computes and at what rate: the one value that a trained model
// stores (names() in order) so it knows its inputs, and that the page rebuilds to feed it.
#include <cstddef>
#include <string>
#include <vector>

namespace groovenet {

struct DescriptorConfig {
  double sample_rate = 48000.0;   // Hz of the mono input
  double fps = 60.0;              // descriptor frames per second (hop = sample_rate / fps)
  double window_seconds = 0.0667; // analysis window, 66.7 ms as in the paper
  double lowpass_hz = 5.0;        // cut-off of the linear-phase FIR; <= 0 turns the filter off
  // Half-length of the FIR in frames = its group delay d; 0 picks ceil(fps / lowpass_hz).
  std::size_t lowpass_delay_frames = 0;

  // Throws groovenet::Error naming the field for a value the extractor cannot work with.
  void validate() const;

  std::size_t window_samples() const;  // round(window_seconds * sample_rate)
  // Samples between analysis windows, one window per descriptor frame: round(sample_rate / fps).
  std::size_t hop_samples() const;
  // Zero padded to the smallest multiple of 4 >= window with no prime factor above 5 (the radices
  // of RealFft's Stockham FFT; the half-length transforms need N/2 even): 3000 at 44.1 kHz, 3240 at 48 kHz.
  // Close to the window, so bins per Hz differ little between rates, and cheaper than 4096.
  std::size_t fft_size() const;
  std::size_t spectrum_size() const { return fft_size() / 2 + 1; }
  // Group delay of the FIR in descriptor frames (0 with the filter off). Streaming frame k is emitted once input frame k + delay_frames() is complete.
  std::size_t delay_frames() const;

  // The descriptor layout: one name per value of a frame, in order (see descriptor_layout.cpp).
  static std::vector<std::string> names();
  static std::size_t size();
};

// The smallest multiple of 4 >= n whose prime factors are 2, 3 and 5.
std::size_t fast_fft_size(std::size_t n);

// Offsets of the descriptor groups inside a frame (the order of names()).
namespace descriptor_index {
constexpr std::size_t kBarkBands = 27;
constexpr std::size_t kMfcc = 13;
constexpr std::size_t kRms = 0;
constexpr std::size_t kBark = 1;
constexpr std::size_t kEnergyLow = kBark + kBarkBands;  // then middle-low, middle-high, high
constexpr std::size_t kCentroid = kEnergyLow + 4;
constexpr std::size_t kSpread = kCentroid + 1;
constexpr std::size_t kSkewness = kCentroid + 2;
constexpr std::size_t kKurtosis = kCentroid + 3;
constexpr std::size_t kRolloff = kCentroid + 4;
constexpr std::size_t kCrest = kCentroid + 5;
constexpr std::size_t kFlux = kCentroid + 6;
constexpr std::size_t kComplexity = kCentroid + 7;
constexpr std::size_t kMfccFirst = kCentroid + 8;
constexpr std::size_t kTristimulus = kMfccFirst + kMfcc;  // 3 values
constexpr std::size_t kPitch = kTristimulus + 3;
constexpr std::size_t kPitchSalience = kPitch + 1;
constexpr std::size_t kPitchConfidence = kPitch + 2;
constexpr std::size_t kInharmonicity = kPitch + 3;
constexpr std::size_t kDissonance = kPitch + 4;
constexpr std::size_t kCount = kDissonance + 1;
}  // namespace descriptor_index

}  // namespace groovenet
