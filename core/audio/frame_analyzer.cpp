#include "audio/frame_analyzer.hpp"

#include "audio/spectrum_sums.hpp"
#include "audio/tonal_descriptors.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMelBands = 40;
constexpr double kMfccHighHz = 11000.0;
constexpr float kMfccSilence = 1e-10f;   // Essentia MFCC silenceThreshold
constexpr float kMfccSilenceDb = -200.0f;  // amp2db(1e-10)
constexpr double kRolloffFraction = 0.85;
// Dissonance peaks: at most 30 dB below the spectrum's maximum. Essentia's default threshold of 0
// lets every Hann side lobe (-31 dB and below) in as a partial, and each partial's roughness
// with its own side lobes then saturates the measure at 0.5 for any tonal sound.
constexpr float kDissonancePeakFloor = 0.0316227766f;  // -30 dB

// Bark band edges of Essentia's BarkBands (27 bands).
constexpr double kBarkEdges[28] = {0,    50,   100,  150,  200,  300,  400,   510,   630,  770,
                                   920,  1080, 1270, 1480, 1720, 2000, 2320,  2700,  3150, 3700,
                                   4400, 5300, 6400, 7700, 9500, 12000, 15500, 20500};
constexpr double kBarkLastEdge = 27000;

// Essentia's EnergyBand defaults used by its extractors: low, middle-low, middle-high, high.
constexpr double kEnergyEdges[4][2] = {{20, 150}, {150, 800}, {800, 4000}, {4000, 20000}};

double nyquist(const DescriptorConfig& c) { return c.sample_rate / 2.0; }

// Caps an Essentia frequency bound just below Nyquist for low sample rates (8 kHz), where
// Essentia itself would refuse to configure.
double below_nyquist(double hz, const DescriptorConfig& c) { return std::min(hz, 0.95 * nyquist(c)); }

PeakDetection::Settings complexity_settings(const DescriptorConfig& c) {
  PeakDetection::Settings s;  // SpectralComplexity's SpectralPeaks
  s.range = nyquist(c);
  s.max_peaks = 100;
  s.min_position = 100.0;
  s.max_position = 5000.0;
  s.threshold = 0.005;
  // Essentia sorts these peaks by value; the complexity is only their number (at most
  // max_peaks), which the order does not change, so they are left in position order.
  s.order = PeakDetection::Order::kByPosition;
  return s;
}

PeakDetection::Settings spectral_peak_settings(const DescriptorConfig& c) {
  PeakDetection::Settings s;  // SpectralPeaks, ascending frequency, for harmonics and dissonance
  s.range = nyquist(c);
  s.max_peaks = 100;
  s.min_position = 20.0;  // Essentia's default 0 would let a DC peak in, which HarmonicPeaks rejects
  s.max_position = 5000.0;
  s.threshold = 0.0;
  s.order = PeakDetection::Order::kByPosition;
  return s;
}
}  // namespace

FrameAnalyzer::FrameAnalyzer(const DescriptorConfig& config)
    : config_((config.validate(), config)),
      window_size_(config.window_samples()),
      hann_(window_size_),
      padded_(config.fft_size(), 0.0f),
      bins_(config.spectrum_size()),
      spectrum_(config.spectrum_size(), 0.0f),
      power_(config.spectrum_size(), 0.0f),
      previous_spectrum_(config.spectrum_size(), 0.0f),
      fft_(config.fft_size()),
      mel_(kMelBands, 0.0, below_nyquist(kMfccHighHz, config), config.sample_rate, config.spectrum_size()),
      mel_bands_(kMelBands),
      dct_(descriptor_index::kMfcc * kMelBands),
      complexity_peaks_(complexity_settings(config), config.spectrum_size()),
      spectral_peaks_(spectral_peak_settings(config), config.spectrum_size()),
      pitch_(config.sample_rate, config.fft_size(), 20.0, std::min(22050.0, nyquist(config))),
      salience_(config.sample_rate, config.spectrum_size(), 100.0, below_nyquist(5000.0, config)),
      scratch_loudness_(config.spectrum_size()),
      scratch_bandwidth_(config.spectrum_size()) {
  // Essentia's Windowing: symmetric Hann, normalised to unit area then doubled, so a full-scale
  // sine peaks at 1 in the magnitude spectrum.
  double area = 0.0;
  for (std::size_t i = 0; i < window_size_; ++i) {
    hann_[i] = float(0.5 - 0.5 * std::cos(2.0 * kPi * double(i) / (double(window_size_) - 1.0)));
    area += hann_[i];
  }
  double square_sum = 0.0;
  for (float& w : hann_) {
    w = float(2.0 * w / area);
    square_sum += double(w) * w;
  }
  // Sums of |X_k|^2 depend on the FFT size and the window length, so Essentia's band energies
  // change by ~9% between 44.1 and 48 kHz (2941 vs 3202 samples in a 4096 FFT). Scaled by
  // 2 / (N sum w^2) they become the mean square of the signal in the band (Parseval): a sine of
  // amplitude A gives A^2 / 2 at any rate. A constant factor per configuration, so correlation
  // with Essentia's values is untouched (docs/audio-descriptors.md).
  power_scale_ = float(2.0 / (double(padded_.size()) * square_sum));

  const std::size_t bins = spectrum_.size();
  const double bin_hz = nyquist(config) / double(bins - 1);
  // Bark bands with fractional edge bins: bin k stands for [k - 1/2, k + 1/2] bin widths and
  // counts with the share of that interval inside the band. Essentia's FrequencyBands rounds the
  // edges to whole bins instead; with bins 10.8 Hz (44.1 kHz) or 11.7 Hz (48 kHz) wide, its
  // 50 Hz-wide low bands then cover different spans at the two rates (up to 50% apart).
  for (std::size_t b = 0; b < descriptor_index::kBarkBands; ++b) {
    const double lo = kBarkEdges[b] / bin_hz;
    const double hi = std::min((b + 1 < 28 ? kBarkEdges[b + 1] : kBarkLastEdge) / bin_hz, double(bins - 1) + 0.5);
    BandWeights band{std::min(std::size_t(std::max(0.0, std::floor(lo + 0.5))), bins), bark_weights_.size(), 0};
    for (std::size_t k = band.first_bin; k < bins && double(k) - 0.5 < hi; ++k) {
      const double share = std::min(hi, double(k) + 0.5) - std::max(lo, double(k) - 0.5);
      bark_weights_.push_back(float(std::max(0.0, std::min(1.0, share))));
    }
    band.count = bark_weights_.size() - band.offset;
    bark_bands_.push_back(band);
  }
  // EnergyBand: bins round(lo/nyquist*(n-1)) ..= round(hi/nyquist*(n-1)); empty above Nyquist.
  for (const auto& edge : kEnergyEdges) {
    if (edge[0] >= nyquist(config)) {
      energy_bins_.push_back({0, 0});
      continue;
    }
    const double hi = std::min(edge[1], nyquist(config));
    const auto begin = std::size_t(std::lround(edge[0] / nyquist(config) * double(bins - 1)));
    const auto last = std::size_t(std::lround(hi / nyquist(config) * double(bins - 1)));
    energy_bins_.push_back({begin, std::min(last + 1, bins)});
  }
  // DCT type II with orthonormal scaling (Essentia's DCT, as used by its MFCC).
  for (std::size_t i = 0; i < descriptor_index::kMfcc; ++i) {
    const double scale = i == 0 ? std::sqrt(1.0 / kMelBands) : std::sqrt(2.0 / kMelBands);
    for (std::size_t j = 0; j < kMelBands; ++j) {
      dct_[i * kMelBands + j] = float(scale * std::cos(kPi / kMelBands * double(i) * (double(j) + 0.5)));
    }
  }
}

void FrameAnalyzer::reset() {
  std::fill(previous_spectrum_.begin(), previous_spectrum_.end(), 0.0f);
}

void FrameAnalyzer::analyze(const float* window, float* out) {
  using namespace descriptor_index;
  const std::size_t bins = spectrum_.size();

  for (std::size_t i = 0; i < window_size_; ++i) padded_[i] = window[i] * hann_[i];
  out[kRms] = float(std::sqrt(sum_squares_double(window, window_size_) / double(window_size_)));

  // Zero padding at the end; Essentia pads around a zero-phase window instead, which only
  // changes the phase, not the magnitude used here.
  fft_.forward(padded_.data(), bins_.data());
  peak_magnitude_ = magnitudes(bins_.data(), spectrum_.data(), bins);
  // |X_k|^2, shared by the band energies, the mel bands and YIN (the same float products each
  // of them computed before).
  squares(spectrum_.data(), power_.data(), bins);

  for (std::size_t b = 0; b < kBarkBands; ++b) {
    const BandWeights& band = bark_bands_[b];
    const float energy = dot_float(power_.data() + band.first_bin, bark_weights_.data() + band.offset, band.count);
    out[kBark + b] = energy * power_scale_;
  }
  for (std::size_t b = 0; b < 4; ++b) {
    const BinRange& range = energy_bins_[b];
    out[kEnergyLow + b] = sum_float(power_.data() + range.begin, range.end - range.begin) * power_scale_;
  }

  spectral_shape(out);
  // Crest of the Bark bands, as Essentia's LowLevelSpectralExtractor computes its spectral_crest:
  // max over mean, 0 for silence.
  float band_max = 0.0f;
  double band_sum = 0.0;
  for (std::size_t b = 0; b < kBarkBands; ++b) {
    band_max = std::max(band_max, out[kBark + b]);
    band_sum += out[kBark + b];
  }
  out[kCrest] = band_max == 0.0f ? 0.0f : float(band_max / (band_sum / double(kBarkBands)));

  const double flux = squared_distance_double(spectrum_.data(), previous_spectrum_.data(), bins);
  out[kFlux] = float(std::sqrt(flux * power_scale_));
  std::copy(spectrum_.begin(), spectrum_.end(), previous_spectrum_.begin());

  out[kComplexity] = float(complexity_peaks_.detect(spectrum_.data(), bins));

  mel_.apply_to_power(power_.data(), mel_bands_.data());
  for (float& band : mel_bands_) band = band < kMfccSilence ? kMfccSilenceDb : 20.0f * std::log10(band);
  for (std::size_t i = 0; i < kMfcc; ++i) {
    float c = 0.0f;
    for (std::size_t j = 0; j < kMelBands; ++j) c += dct_[i * kMelBands + j] * mel_bands_[j];
    out[kMfccFirst + i] = c;
  }

  const PitchEstimate pitch = pitch_.estimate_from_power(power_.data());
  out[kPitch] = pitch.pitch;
  out[kPitchConfidence] = pitch.confidence;
  out[kPitchSalience] = salience_.salience(spectrum_.data());

  spectral_peaks_.set_threshold(0.0);
  const std::size_t peak_count = spectral_peaks_.detect(spectrum_.data(), bins);
  const HarmonicPeaks harmonics = harmonic_peaks(spectral_peaks_.peaks(), peak_count, pitch.pitch);
  const auto t = tristimulus(harmonics);
  for (std::size_t i = 0; i < 3; ++i) out[kTristimulus + i] = t[i];
  out[kInharmonicity] = inharmonicity(harmonics);

  spectral_peaks_.set_threshold(kDissonancePeakFloor * peak_magnitude_);
  const std::size_t strong_count = spectral_peaks_.detect(spectrum_.data(), bins);
  out[kDissonance] = dissonance(spectral_peaks_.peaks(), strong_count, scratch_loudness_.data(),
                                scratch_bandwidth_.data());
}

// Centroid, central moments (Essentia's 'pdf' mode over 0..Nyquist) with spread, skewness and
// kurtosis (DistributionShape), and roll-off, all of the magnitude spectrum.
void FrameAnalyzer::spectral_shape(float* out) const {
  using namespace descriptor_index;
  const std::size_t bins = spectrum_.size();
  const double range = nyquist(config_);
  const ShapeSums sums = shape_sums(spectrum_.data(), bins);
  const double norm = sums.norm;
  double spread = 0.0, skewness = 0.0, kurtosis = -3.0, centroid = 0.0;
  if (norm > 0.0) {
    const double scale = 1.0 / double(bins - 1);
    const double c = sums.weighted / norm * scale;  // on 0..1
    centroid = c * range;
    Moments m = central_moments(spectrum_.data(), bins, scale, c);
    m.m2 /= norm;
    m.m3 /= norm;
    m.m4 /= norm;
    spread = m.m2 * range * range;
    if (m.m2 > 0.0) {
      // Ratios of moments do not depend on the range: computed on 0..1 to stay in range of float.
      skewness = m.m3 / std::pow(m.m2, 1.5);
      kurtosis = m.m4 / (m.m2 * m.m2) - 3.0;
    }
  }
  out[kCentroid] = float(centroid);
  out[kSpread] = float(spread);
  out[kSkewness] = float(skewness);
  out[kKurtosis] = float(kurtosis);

  // The first bin where the cumulative energy reaches the fraction (0 if none does).
  const std::size_t crossing = first_cumulative_crossing(spectrum_.data(), bins, kRolloffFraction * sums.energy);
  const double rolloff = crossing < bins ? double(crossing) : 0.0;
  out[kRolloff] = float(rolloff * range / double(bins - 1));
}

}  // namespace groovenet
