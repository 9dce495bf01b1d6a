#include "audio/descriptor_config.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace groovenet {
namespace {
std::string field_error(const char* field, double value, const char* problem) {
  char text[64];
  std::snprintf(text, sizeof text, "%g", value);
  return std::string("descriptor config: ") + field + " = " + text + " " + problem;
}
}  // namespace

void DescriptorConfig::validate() const {
  if (!(sample_rate >= 4000.0 && sample_rate <= 768000.0)) {
    throw Error(field_error("sample_rate", sample_rate, "is outside 4000..768000 Hz"));
  }
  if (!(fps > 0.0 && fps <= 1000.0)) throw Error(field_error("fps", fps, "is outside (0, 1000]"));
  if (!(window_seconds >= 0.005 && window_seconds <= 1.0)) {
    throw Error(field_error("window_seconds", window_seconds, "is outside 0.005..1 s"));
  }
  if (!std::isfinite(lowpass_hz)) throw Error(field_error("lowpass_hz", lowpass_hz, "is not finite"));
  if (lowpass_hz > 0.0 && lowpass_hz >= fps / 2.0) {
    throw Error(field_error("lowpass_hz", lowpass_hz, "is not below half the frame rate"));
  }
  if (lowpass_delay_frames > 1000) {
    throw Error(field_error("lowpass_delay_frames", double(lowpass_delay_frames), "is above 1000"));
  }
  if (hop_samples() == 0) throw Error(field_error("fps", fps, "gives a hop of zero samples"));
}

std::size_t DescriptorConfig::window_samples() const {
  return static_cast<std::size_t>(std::lround(window_seconds * sample_rate));
}

std::size_t DescriptorConfig::hop_samples() const { return static_cast<std::size_t>(std::lround(sample_rate / fps)); }

std::size_t fast_fft_size(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(4, (n + 3) / 4 * 4);; m += 4) {
    std::size_t r = m;
    for (std::size_t p : {2u, 3u, 5u}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

std::size_t DescriptorConfig::fft_size() const { return fast_fft_size(window_samples()); }

std::size_t DescriptorConfig::delay_frames() const {
  if (lowpass_hz <= 0.0) return 0;
  if (lowpass_delay_frames > 0) return lowpass_delay_frames;
  return static_cast<std::size_t>(std::ceil(fps / lowpass_hz - 1e-9));
}

std::vector<std::string> DescriptorConfig::names() {
  using namespace descriptor_index;
  std::vector<std::string> names;
  names.reserve(kCount);
  names.push_back("rms");
  char text[32];
  for (std::size_t i = 0; i < kBarkBands; ++i) {
    std::snprintf(text, sizeof text, "bark_%02zu", i);
    names.push_back(text);
  }
  for (const char* name : {"energy_low", "energy_middle_low", "energy_middle_high", "energy_high",
                           "spectral_centroid", "spectral_spread", "spectral_skewness",
                           "spectral_kurtosis", "spectral_rolloff", "spectral_crest",
                           "spectral_flux", "spectral_complexity"}) {
    names.push_back(name);
  }
  for (std::size_t i = 0; i < kMfcc; ++i) {
    std::snprintf(text, sizeof text, "mfcc_%02zu", i);
    names.push_back(text);
  }
  for (const char* name : {"tristimulus_1", "tristimulus_2", "tristimulus_3", "pitch",
                           "pitch_salience", "pitch_confidence", "inharmonicity", "dissonance"}) {
    names.push_back(name);
  }
  return names;
}

std::size_t DescriptorConfig::size() { return descriptor_index::kCount; }

}  // namespace groovenet
