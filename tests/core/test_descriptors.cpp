// Known signals in, known descriptor values out: each expected value follows from the signal
// and Essentia's definition of the descriptor (noted at each check).
#include "audio/descriptor_extractor.hpp"
#include "audio/frame_analyzer.hpp"
#include "test_signals.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numeric>
#include <set>
#include <vector>

using namespace groovenet;
using namespace groovenet::descriptor_index;
using groovenet::testing::harmonic_tone;
using groovenet::testing::sine;
using groovenet::testing::white_noise;

namespace {
DescriptorConfig raw_config(double sample_rate) {
  DescriptorConfig c;
  c.sample_rate = sample_rate;
  c.lowpass_hz = 0.0;  // raw frames: the filter is tested on its own
  return c;
}

// Descriptor `index` of a frame in the middle of a steady signal.
std::vector<float> middle_frame(const std::vector<float>& x, const DescriptorConfig& c) {
  const auto frames = extract_descriptors(x.data(), x.size(), c);
  const std::size_t count = frames.size() / DescriptorConfig::size();
  REQUIRE(count > 4);
  const std::size_t k = count / 2;
  return std::vector<float>(frames.begin() + long(k * DescriptorConfig::size()),
                            frames.begin() + long((k + 1) * DescriptorConfig::size()));
}
}  // namespace

TEST_CASE("descriptors: the layout has 61 unique names in a fixed order") {
  const auto names = DescriptorConfig::names();
  REQUIRE(names.size() == 61);
  CHECK(DescriptorConfig::size() == 61);
  CHECK(std::set<std::string>(names.begin(), names.end()).size() == 61);
  CHECK(names[kRms] == "rms");
  CHECK(names[kBark] == "bark_00");
  CHECK(names[kBark + 26] == "bark_26");
  CHECK(names[kEnergyLow + 3] == "energy_high");
  CHECK(names[kCentroid] == "spectral_centroid");
  CHECK(names[kComplexity] == "spectral_complexity");
  CHECK(names[kMfccFirst + 12] == "mfcc_12");
  CHECK(names[kTristimulus] == "tristimulus_1");
  CHECK(names[kPitch] == "pitch");
  CHECK(names[kPitchSalience] == "pitch_salience");
  CHECK(names[kPitchConfidence] == "pitch_confidence");
  CHECK(names.back() == "dissonance");
}

TEST_CASE("descriptors: config sizes at 44.1 and 48 kHz, and errors naming the field") {
  DescriptorConfig c;
  c.sample_rate = 44100;
  CHECK(c.window_samples() == 2941);  // 66.7 ms
  CHECK(c.hop_samples() == 735);      // 60 fps
  CHECK(c.fft_size() == 3000);       // 2^3 * 3 * 5^3
  CHECK(fast_fft_size(3202) == 3240);  // 2^3 * 3^4 * 5
  CHECK(fast_fft_size(2476) == 2500);
  CHECK(c.delay_frames() == 12);      // ceil(60 / 5)
  c.sample_rate = 48000;
  CHECK(c.window_samples() == 3202);
  CHECK(c.hop_samples() == 800);
  c.sample_rate = 1000;
  CHECK_THROWS_WITH(c.validate(), "descriptor config: sample_rate = 1000 is outside 4000..768000 Hz");
  c.sample_rate = 48000;
  c.lowpass_hz = 40;
  CHECK_THROWS_WITH(c.validate(), "descriptor config: lowpass_hz = 40 is not below half the frame rate");
}

TEST_CASE("descriptors: a 440 Hz sine gives its pitch, RMS, centroid and band") {
  const auto c = raw_config(44100);
  const auto f = middle_frame(sine(440.0, 0.5, 44100, 1.0), c);
  CHECK(f[kRms] == doctest::Approx(0.5 / std::sqrt(2.0)).epsilon(0.002));
  CHECK(f[kPitch] == doctest::Approx(440.0).epsilon(0.005));
  CHECK(f[kPitchConfidence] > 0.95f);
  CHECK(f[kPitchSalience] > 0.0f);
  // One partial: the magnitude-weighted mean frequency sits on it (Hann leakage is symmetric).
  CHECK(f[kCentroid] == doctest::Approx(440.0).epsilon(0.05));
  // 85% of the energy is reached at the partial's bin (bin width 10.8 Hz).
  CHECK(std::fabs(f[kRolloff] - 440.0f) < 22.0f);  // within two bins of 10.8 Hz
  // 440 Hz lies in Bark band 6 (400-510 Hz) and in the middle-low energy band (150-800 Hz).
  float bark_total = 0;
  for (std::size_t b = 0; b < kBarkBands; ++b) bark_total += f[kBark + b];
  CHECK(f[kBark + 6] / bark_total > 0.99f);
  const float energy_total = f[kEnergyLow] + f[kEnergyLow + 1] + f[kEnergyLow + 2] + f[kEnergyLow + 3];
  CHECK(f[kEnergyLow + 1] / energy_total > 0.99f);
  // Band energies are mean squares (Parseval): a sine of amplitude A holds A^2 / 2 = 0.125.
  CHECK(f[kEnergyLow + 1] == doctest::Approx(0.125).epsilon(0.01));
  CHECK(f[kBark + 6] == doctest::Approx(0.125).epsilon(0.01));
  // One band holds everything: crest of the 27 Bark bands is 27 / (1 + leakage), nearly 27.
  CHECK(f[kCrest] == doctest::Approx(27.0).epsilon(0.02));
  // A pure tone: the first harmonic holds the harmonic energy, no inharmonicity.
  CHECK(f[kTristimulus] > 0.99f);
  CHECK(f[kInharmonicity] < 0.01f);
  // One partial is never rough with itself.
  CHECK(f[kDissonance] < 0.01f);
}

TEST_CASE("descriptors: two close tones are dissonant, an octave is not (Plomp & Levelt)") {
  const auto c = raw_config(44100);
  auto two_tones = [&](double f2) {
    auto x = sine(1000.0, 0.3, 44100, 1.0);
    const auto y = sine(f2, 0.3, 44100, 1.0);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += y[i];
    return middle_frame(x, c)[kDissonance];
  };
  // 60 Hz apart, 0.36 critical bandwidths (167 Hz at 1 kHz): near the roughest distance, and
  // resolved by the 67 ms window. An octave is 6 bandwidths away: no roughness at all.
  CHECK(two_tones(1060.0) > 0.3f);
  CHECK(two_tones(2000.0) < 0.01f);
}

TEST_CASE("descriptors: a harmonic tone gives Pollard's tristimulus of its amplitudes") {
  const std::vector<double> amplitudes{0.4, 0.2, 0.1333, 0.1, 0.08};  // 1/h, scaled
  const auto c = raw_config(48000);
  const auto f = middle_frame(harmonic_tone(220.0, amplitudes, 48000, 1.0), c);
  const double sum = std::accumulate(amplitudes.begin(), amplitudes.end(), 0.0);
  CHECK(f[kPitch] == doctest::Approx(220.0).epsilon(0.005));
  CHECK(f[kTristimulus] == doctest::Approx(amplitudes[0] / sum).epsilon(0.02));
  CHECK(f[kTristimulus + 1] == doctest::Approx((amplitudes[1] + amplitudes[2] + amplitudes[3]) / sum).epsilon(0.02));
  CHECK(f[kTristimulus + 2] == doctest::Approx(amplitudes[4] / sum).epsilon(0.05));
  CHECK(f[kInharmonicity] < 0.01f);
}

TEST_CASE("descriptors: white noise has the moments of a flat spectrum") {
  const auto c = raw_config(44100);
  const auto f = middle_frame(white_noise(0.5, 44100, 7), c);
  const double nyquist = 22050.0;
  // A flat spectrum over 0..Nyquist is a uniform distribution: mean N/2, variance N^2/12,
  // skewness 0, excess kurtosis -1.2.
  CHECK(f[kCentroid] == doctest::Approx(nyquist / 2).epsilon(0.05));
  CHECK(f[kSpread] == doctest::Approx(nyquist * nyquist / 12).epsilon(0.08));
  CHECK(std::fabs(f[kSkewness]) < 0.1f);
  CHECK(f[kKurtosis] == doctest::Approx(-1.2).epsilon(0.08));
  CHECK(f[kRolloff] == doctest::Approx(0.85 * nyquist).epsilon(0.03));
  // RMS of uniform noise in [-a, a) is a / sqrt(3); the Bark bands (0 Hz to beyond Nyquist)
  // share its mean square a^2 / 3 between them.
  CHECK(f[kRms] == doctest::Approx(0.5 / std::sqrt(3.0)).epsilon(0.03));
  float bark_total = 0;
  for (std::size_t b = 0; b < kBarkBands; ++b) bark_total += f[kBark + b];
  CHECK(bark_total == doctest::Approx(0.25 / 3.0).epsilon(0.05));
  CHECK(f[kComplexity] > 20.0f);  // many peaks between 100 Hz and 5 kHz
}

TEST_CASE("descriptors: silence gives finite values (zero, or Essentia's silence values)") {
  DescriptorConfig c;  // with the low-pass filter
  const std::vector<float> x(48000, 0.0f);
  const auto frames = extract_descriptors(x.data(), x.size(), c);
  REQUIRE(frames.size() == (48000 / 800 + 1) * DescriptorConfig::size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::size_t d = i % DescriptorConfig::size();
    CAPTURE(DescriptorConfig::names()[d]);
    REQUIRE(std::isfinite(frames[i]));
    if (d == kKurtosis) {
      CHECK(frames[i] == doctest::Approx(-3.0));  // DistributionShape of an all-zero spectrum
    } else if (d == kMfccFirst) {
      CHECK(frames[i] == doctest::Approx(-200.0 * std::sqrt(40.0)));  // -200 dB in all 40 bands
    } else if (d > kMfccFirst && d < kMfccFirst + kMfcc) {
      CHECK(std::fabs(frames[i]) < 1e-3f);
    } else {
      CHECK(frames[i] == 0.0f);
    }
  }
}

TEST_CASE("descriptors: 44.1 and 48 kHz copies of a tone agree") {
  const std::vector<double> amplitudes{0.3, 0.2, 0.1};
  const auto a = middle_frame(harmonic_tone(330.0, amplitudes, 44100, 1.0), raw_config(44100));
  const auto b = middle_frame(harmonic_tone(330.0, amplitudes, 48000, 1.0), raw_config(48000));
  // 330, 660 and 990 Hz fall in Bark bands 5, 7 and 9.
  for (std::size_t d : {kRms, kBark + 5, kBark + 7, kBark + 9, kEnergyLow + 1, kCentroid, kCrest, kPitch,
                        kPitchConfidence, kTristimulus, kTristimulus + 1}) {
    CAPTURE(DescriptorConfig::names()[d]);
    CHECK(a[d] == doctest::Approx(b[d]).epsilon(0.02));
  }
}

TEST_CASE("descriptors: white noise has the same mean Bark energies at 44.1 and 48 kHz") {
  // Uniform noise of the same amplitude has the same power density at both rates below 22 kHz:
  // mean squares per band agree, including the 50 Hz-wide low bands (fractional edge bins).
  auto mean_bands = [](double rate) {
    const auto x = white_noise(0.5, std::size_t(rate * 4), 5);
    const auto frames = extract_descriptors(x.data(), x.size(), raw_config(rate));
    std::vector<double> mean(kBarkBands, 0.0);
    const std::size_t count = frames.size() / DescriptorConfig::size();
    for (std::size_t k = 2; k + 2 < count; ++k) {
      for (std::size_t b = 0; b < kBarkBands; ++b) mean[b] += frames[k * DescriptorConfig::size() + kBark + b];
    }
    return mean;
  };
  const auto a = mean_bands(44100), b = mean_bands(48000);
  const double frames_ratio = double(4 * 48000 / 800 - 3) / double(4 * 44100 / 735 - 3);
  for (std::size_t band = 0; band < 26; ++band) {  // band 26 (20.5-27 kHz) is cut by Nyquist
    CAPTURE(band);
    // Power density of the noise: a^2/3 over the Nyquist band, i.e. (a^2/3) / (rate/2) per Hz.
    CHECK(a[band] / (2.0 / 44100) == doctest::Approx(b[band] / frames_ratio / (2.0 / 48000)).epsilon(0.08));
  }
}

TEST_CASE("descriptors: 8 kHz and 192 kHz input give finite frames") {
  for (double rate : {8000.0, 192000.0}) {
    CAPTURE(rate);
    DescriptorConfig c;
    c.sample_rate = rate;
    const auto x = white_noise(0.3, std::size_t(rate / 2), 3);
    const auto frames = extract_descriptors(x.data(), x.size(), c);
    CHECK(frames.size() == (x.size() / c.hop_samples() + 1) * DescriptorConfig::size());
    for (float v : frames) REQUIRE(std::isfinite(v));
  }
}
